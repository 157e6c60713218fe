// Direct manipulation and the editing commands, installed into the running app: the stage's
// drag/select/nudge interaction, the stage ↔ cursor selection sync, the Edit toolbar, the rename
// dialog and the notices. Installed before the stage view, which is given the interaction.
import { EditorView } from '@codemirror/view';
import { cursorSelectsJoint, cursorShowsView } from '../../editor/selection-sync.ts';
import { sameView } from '../view-choice.ts';
import type { Hub } from '../hub.ts';
import { registerEditCommands } from './commands.ts';
import { installAnimEdits } from '../anim-edit.ts';
import { createConfirmDialog } from '../confirm-dialog.ts';
import { installPartEdits } from '../part-edit.ts';
import { installPartReorder } from '../part-reorder.ts';
import { installPartVisibility } from '../part-visibility.ts';
import { mountEditToolbar } from './toolbar.ts';
import { mountNotice } from '../notice.ts';
import { createRenameDialog } from '../rename-dialog.ts';
import type { Shell } from '../shell.ts';
import { DirectManipulation } from './direct-manipulation.ts';
import type { StageInteraction } from '../stage-view.ts';

export interface Editing {
  /** What presses, drags and keys on the stage do. */
  interaction: StageInteraction;
  /** Which edit buttons apply (after the document is in; later on every text or view change). */
  update(): void;
}

/** `hovered`: the part under the pointer on stage changed (for the hint line). */
export function installEditing(hub: Hub, shell: Shell, hovered: (part: string | null) => void): Editing {
  const { ui, commands, editor, studio, resolved } = hub;
  const notice = mountNotice(shell.stage);
  const dialog = createRenameDialog(shell.root);
  const list = registerEditCommands(commands, { ui, editor, studio, resolved, notice, dialog });
  // Delay, Delete animation, copy and paste a pose (anim-edit.ts), asked first where they remove things.
  const confirm = createConfirmDialog(shell.root);
  const animEdits = installAnimEdits({ ui, editor, studio, resolved, notice, confirm, commands, timeline: shell.timeline, stage: shell.stage });
  commands.register(...animEdits.commands);
  installPartEdits(shell.root, { ui, editor, studio, notice, confirm });
  installPartReorder(shell.root, { editor, studio, notice, commands });
  const syncVisibility = installPartVisibility(shell.root, shell.stage, ui);
  list.push(...animEdits.commands);
  const updateEditBar = mountEditToolbar(shell.editorHost, list, commands);
  const updateBar = () => {
    updateEditBar();
    animEdits.update();
    syncVisibility();
  };
  const interaction = new DirectManipulation({ ui, resolved, stageElement: shell.stage, editor, studio, notice, hovered });
  // Escape and undo end a drag under way; arrows nudge (listed in the help sheet's keys).
  commands.register(...interaction.keyCommands());
  hub.extend([
    cursorSelectsJoint((joint) => ui.set({ selectedPart: joint })),
    cursorShowsView((view) => {
      const s = ui.get();
      if (s.picked && sameView(s.picked, view) && !s.playing) return;
      ui.set({ picked: view, playing: false, run: null });
    }),
    EditorView.updateListener.of((u) => {
      if (u.docChanged) updateBar();
    }),
  ]);
  ui.subscribe((s, prev) => {
    if (s.picked !== prev.picked || s.selectedPart !== prev.selectedPart) updateBar();
  });
  // Gestures handled by direct manipulation (direct-manipulation.ts), listed in the help sheet.
  commands.describe(
    { group: 'Stage', input: 'Click a part', does: 'Select it (the text jumps to what places it)' },
    { group: 'Stage', input: 'Drag a part', does: 'Move it with the Drag moves tool: its joint, its anchor or the whole body' },
    { group: 'Stage', input: 'Alt+drag a part', does: "Move the part's image against its joint (its BODYPARTS anchor)" },
    { group: 'Stage', input: 'Shift+drag', does: "Move the whole body: the frame's ALL move, or every joint of a rest pose" },
    { group: 'Stage', input: 'Ctrl+C', does: "Copy the shown frame's moves (or the selected part's move)" },
    { group: 'Stage', input: 'Ctrl+V', does: 'Paste moves into the shown frame' },
  );
  updateBar();
  return { interaction, update: updateBar };
}
