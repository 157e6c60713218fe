// Deleting a part from the Parts panel: asked first, then one transaction removing its BODYPARTS
// piece, its joint in every skeleton and its moves in every frame (src/adl/edit/delete-part.ts).
import type { EditorView } from '@codemirror/view';
import { deletePart } from '../adl/index.ts';
import type { Studio } from '../editor/state.ts';
import type { Confirm } from './confirm-dialog.ts';
import { DELETE_PART_EVENT } from './files/panel.ts';
import type { Notice } from './notice.ts';
import type { Ui } from './ui.ts';
import './part-edit.css';

export function installPartEdits(root: HTMLElement, host: { ui: Ui; editor: EditorView; studio: () => Studio; notice: Notice; confirm: Confirm }): void {
  root.addEventListener(DELETE_PART_EVENT, (e) => {
    const name = String((e as CustomEvent<string>).detail);
    const model = host.studio().doc.model;
    const upper = name.toUpperCase();
    const skeletons = [...model.skeletons.values()].filter((s) => s.joints.some((j) => j.name === upper)).length;
    const frames = [...model.animations.values()].reduce((n, a) => n + [...a.frames.values()].filter((f) => f.moves.some((m) => m.joint === upper)).length, 0);
    host.confirm({
      title: `Delete ${name}?`,
      message: `${name} is removed from BODYPARTS, from ${skeletons} skeleton${skeletons === 1 ? '' : 's'} and from the moves of ${frames} frame${frames === 1 ? '' : 's'} (Undo brings it all back).`,
      action: 'Delete',
      run: () => {
        const r = deletePart(host.studio().doc, name);
        if (!r.ok) return host.notice.alert(r.reason);
        host.editor.dispatch({ changes: r.changes, userEvent: 'delete.part', scrollIntoView: true, ...(r.selection !== undefined ? { selection: { anchor: r.selection } } : {}) });
        if (host.ui.get().selectedPart === name) host.ui.set({ selectedPart: null });
      },
    });
  });
}
