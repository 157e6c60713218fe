// What a drag on the stage will do, said before it happens: the tool in effect (the "Drag moves"
// choice, or the one Alt/Shift switch to while held) and the part under the pointer or selected.
import type { View } from '../adl/index.ts';
import type { DragTool } from './ui.ts';

/** Alt: the anchor; Shift: the whole body; otherwise the chosen tool (as a drag reads its keys). */
export function toolFor(chosen: DragTool, keys: { alt: boolean; shift: boolean }): DragTool {
  if (keys.alt) return 'anchor';
  if (keys.shift) return 'all';
  return chosen;
}

/** The place a joint or ALL move is written for this view: "ANIM_RUN frame 2" or "SKELETON_STAND". */
export function viewPlace(view: View): string {
  return view.kind === 'animation' ? `${view.animation} frame ${view.frame}` : view.skeleton;
}

/** The hint line, e.g. "Drag moves HEAD's joint in ANIM_RUN frame 2". */
export function dragHint(view: View | null, tool: DragTool, part: string | null): string {
  if (!view) return 'Nothing on stage to drag.';
  if (tool === 'all') {
    return view.kind === 'animation' ? `Drag moves the whole body (ALL) in ${viewPlace(view)}` : `Drag moves every joint of ${view.skeleton}`;
  }
  if (!part) return tool === 'anchor' ? 'Point at a part: a drag moves its anchor (every frame)' : 'Point at a part: a drag moves its joint';
  if (tool === 'anchor') return `Drag moves ${part}'s anchor in BODYPARTS (every frame)`;
  return `Drag moves ${part}'s joint in ${viewPlace(view)}`;
}
