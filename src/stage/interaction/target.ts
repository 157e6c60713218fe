// What a press means: a joint, the whole frame (Shift: its ALL piece) or a part's image (Alt:
// its BODYPARTS anchor).
import type { DragTarget, Modifiers } from './types.ts';

/** The drag target for a press on `hit` (a joint name, or null over empty pixels). */
export function dragTargetFor(hit: string | null, m: Modifiers): DragTarget | null {
  if (m.alt) return hit ? { kind: 'anchor', part: hit } : null;
  if (m.shift) return { kind: 'all' };
  return hit ? { kind: 'joint', joint: hit } : null;
}
