// The text-editing commands: frames (add, duplicate, delete, move), animations (new, duplicate,
// rename), renaming a joint everywhere, undo and redo. They live in the one command registry, so
// toolbar buttons, shortcuts and tests run the same code; each edit is one undoable transaction.
//
// Shortcuts are Ctrl+Alt+key (Ctrl+Option on a Mac), which CodeMirror leaves free, so they work
// from the stage and from the editor alike; AltGr (which some layouts report as Ctrl+Alt) never
// triggers them. Undo and redo are the editor's own keys, Ctrl+Z and Ctrl+Shift+Z (or Ctrl+Y),
// made to work on the stage too.
import { redo, undo } from '@codemirror/commands';
import type { EditorView } from '@codemirror/view';
import type { AdlDocument, View } from '../../adl/index.ts';
import {
  addFrameAfter, deleteFrame, duplicateAnimation, duplicateFrame, moveFrame, newAnimation, renameAnimation, renameJoint,
  type EditResult,
} from '../../adl/index.ts';
import type { Studio } from '../../editor/state.ts';
import type { Command, Commands } from '../commands.ts';
import type { Notice } from '../notice.ts';
import type { RenameDialog } from '../rename-dialog.ts';
import type { Resolved } from '../view-choice.ts';
import type { Ui } from '../ui.ts';

export interface Shortcut {
  /** KeyboardEvent.code, pressed with Ctrl+Alt (and Shift if set). */
  code: string;
  shift?: boolean;
  /** As shown in tooltips, e.g. "Ctrl+Alt+N". */
  text: string;
  /** For aria-keyshortcuts, e.g. "Control+Alt+N". */
  aria: string;
}

export interface EditCommand extends Command {
  group: 'frame' | 'animation' | 'joint' | 'history';
  /** What it does, for the button's tooltip. */
  title: string;
  shortcut?: Shortcut;
  /** False when it cannot apply to what is on stage (its button is disabled). */
  available: () => boolean;
}

export interface EditHost {
  ui: Ui;
  editor: EditorView;
  studio: () => Studio;
  resolved: () => Resolved;
  notice: Notice;
  dialog: RenameDialog;
}

const key = (k: string, code: string, shift = false): Shortcut => ({
  code, shift, text: `Ctrl+Alt+${shift ? 'Shift+' : ''}${k}`, aria: `Control+Alt+${shift ? 'Shift+' : ''}${k}`,
});

export function registerEditCommands(commands: Commands, host: EditHost): EditCommand[] {
  const { ui, notice } = host;
  const doc = (): AdlDocument => host.studio().doc;
  const frameView = (): Extract<View, { kind: 'animation' }> | null => {
    const v = host.resolved().view;
    return v?.kind === 'animation' ? v : null;
  };
  const needFrame = () => {
    const v = frameView();
    if (!v) notice.alert('Show an animation frame first: frame commands work on the frame on stage.');
    return v;
  };
  /** Writes an edit as one transaction, or says why not; then shows what it made. */
  const write = (r: EditResult, then?: () => void): boolean => {
    if (!r.ok) {
      notice.alert(r.reason);
      return false;
    }
    if (r.changes.length > 0) {
      host.editor.dispatch({
        changes: r.changes, userEvent: 'input.edit', scrollIntoView: true,
        ...(r.selection !== undefined ? { selection: { anchor: r.selection } } : {}),
      });
    }
    then?.();
    if (r.note) notice.status(r.note);
    else notice.clear();
    return true;
  };
  const show = (animation: string, frame: number) => ui.set({ picked: { kind: 'animation', animation, frame }, playing: false, run: null });
  /** The animation the last edit added (by comparing names before and after). */
  const added = (before: Set<string>) => [...doc().model.animations.keys()].find((n) => !before.has(n));
  const count = (name: string) => doc().model.animations.get(name)?.frameCount ?? 0;

  const list: EditCommand[] = [
    {
      id: 'add-frame', label: 'Add frame', group: 'frame', shortcut: key('N', 'KeyN'),
      title: 'Insert an empty frame after this one; the frames after it are renumbered',
      available: () => frameView() !== null,
      run() {
        const v = needFrame();
        if (v) write(addFrameAfter(doc(), v.animation, v.frame), () => show(v.animation, v.frame + 1));
      },
    },
    {
      id: 'duplicate-frame', label: 'Duplicate frame', group: 'frame', shortcut: key('D', 'KeyD'),
      title: 'Insert a copy of this frame after it; the frames after it are renumbered',
      available: () => frameView() !== null,
      run() {
        const v = needFrame();
        if (v) write(duplicateFrame(doc(), v.animation, v.frame), () => show(v.animation, v.frame + 1));
      },
    },
    {
      id: 'delete-frame', label: 'Delete frame', group: 'frame', shortcut: key('X', 'KeyX'),
      title: 'Delete this frame; the frames after it are renumbered',
      available: () => (frameView() ? host.resolved().count > 1 : false),
      run() {
        const v = needFrame();
        if (v) write(deleteFrame(doc(), v.animation, v.frame), () => show(v.animation, Math.min(v.frame, count(v.animation))));
      },
    },
    {
      id: 'move-frame-left', label: 'Move frame left', group: 'frame', shortcut: key(',', 'Comma'),
      title: 'Swap this frame with the one before it',
      available: () => (frameView()?.frame ?? 1) > 1,
      run() {
        const v = needFrame();
        if (v) write(moveFrame(doc(), v.animation, v.frame, -1), () => show(v.animation, v.frame - 1));
      },
    },
    {
      id: 'move-frame-right', label: 'Move frame right', group: 'frame', shortcut: key('.', 'Period'),
      title: 'Swap this frame with the one after it',
      available: () => {
        const v = frameView();
        return v !== null && v.frame < host.resolved().count;
      },
      run() {
        const v = needFrame();
        if (v) write(moveFrame(doc(), v.animation, v.frame, 1), () => show(v.animation, v.frame + 1));
      },
    },
    {
      id: 'new-animation', label: 'New animation', group: 'animation', shortcut: key('A', 'KeyA'),
      title: 'Add an animation with one empty frame on the next free row, using the first skeleton',
      available: () => doc().model.skeletons.size > 0,
      run() {
        const before = new Set(doc().model.animations.keys());
        write(newAnimation(doc()), () => {
          const name = added(before);
          if (name) show(name, 1);
        });
      },
    },
    {
      id: 'duplicate-animation', label: 'Duplicate animation', group: 'animation', shortcut: key('A', 'KeyA', true),
      title: 'Copy this animation and its frames under a new name, on the next free row',
      available: () => frameView() !== null,
      run() {
        const v = frameView();
        if (!v) return notice.alert('Show an animation first: it is the one copied.');
        const before = new Set(doc().model.animations.keys());
        write(duplicateAnimation(doc(), v.animation), () => {
          const name = added(before);
          if (name) show(name, v.frame);
        });
      },
    },
    {
      id: 'rename-animation', label: 'Rename animation…', group: 'animation', shortcut: key('R', 'KeyR'),
      title: 'Rename this animation and all its frame keys',
      available: () => frameView() !== null,
      run() {
        const v = frameView();
        if (!v) return notice.alert('Show an animation first: it is the one renamed.');
        host.dialog.open({
          title: `Rename ${v.animation}`, label: 'New name', value: v.animation, action: 'Rename',
          submit: (_c, name) => {
            const r = renameAnimation(doc(), v.animation, name.trim());
            if (!r.ok) return r.reason;
            write(r, () => show(name.trim().toUpperCase(), v.frame));
            return null;
          },
        });
      },
    },
    {
      id: 'rename-joint', label: 'Rename joint…', group: 'joint', shortcut: key('J', 'KeyJ'),
      title: 'Rename a joint everywhere: BODYPARTS, every skeleton and every frame',
      available: () => jointNames(doc()).length > 0,
      run() {
        const names = jointNames(doc());
        if (names.length === 0) return notice.alert('There is no joint to rename yet.');
        const selected = ui.get().selectedPart;
        const value = selected && names.includes(selected) ? selected : names[0]!;
        host.dialog.open({
          title: 'Rename joint', label: 'New name', value, action: 'Rename',
          choice: { label: 'Joint', options: names, value },
          submit: (old, name) => {
            const r = renameJoint(doc(), old, name.trim());
            if (!r.ok) return r.reason;
            write(r, () => {
              if (ui.get().selectedPart === old) ui.set({ selectedPart: name.trim().toUpperCase() });
            });
            return null;
          },
        });
      },
    },
    {
      id: 'undo', label: 'Undo', group: 'history', keyText: ['Ctrl+Z'], title: 'Undo the last edit (Ctrl+Z, on the stage too)',
      chords: [{ key: 'z', mod: 'ctrl', shift: false, where: 'outside-text' }],
      available: () => true, run: () => void undo(host.editor),
    },
    {
      id: 'redo', label: 'Redo', group: 'history', keyText: ['Ctrl+Shift+Z', 'Ctrl+Y'], title: 'Redo (Ctrl+Shift+Z or Ctrl+Y, on the stage too)',
      chords: [{ key: 'z', mod: 'ctrl', shift: true, where: 'outside-text' }, { key: 'y', mod: 'ctrl', shift: false, where: 'outside-text' }],
      available: () => true, run: () => void redo(host.editor),
    },
  ];
  // Ctrl+Alt chords go by the physical key; a held-down Ctrl+Alt+N adds one frame, not thirty.
  for (const c of list) if (c.shortcut) c.chords = [{ code: c.shortcut.code, mod: 'ctrl-alt', shift: !!c.shortcut.shift, where: 'not-in-fields', once: true }];
  commands.register(...list);
  return list;
}

/** Every joint of every skeleton and every BODYPARTS name, in file order, each once. */
export function jointNames(doc: AdlDocument): string[] {
  const out: string[] = [];
  const add = (n: string) => {
    if (!out.includes(n)) out.push(n);
  };
  for (const p of doc.model.parts) add(p.name);
  for (const s of doc.model.skeletons.values()) for (const j of s.joints) add(j.name);
  return out;
}
