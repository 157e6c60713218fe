// The one keymap (Commands.forKey, used by src/app/keys.ts): plain keys, and chords with Ctrl,
// Cmd or Ctrl+Alt, each where it counts.
import { describe, expect, it } from 'vitest';
import { Commands, type KeyPlace, type KeyPress } from '../src/app/commands.ts';
import { registerEditCommands } from '../src/app/editing/commands.ts';
import { DirectManipulation } from '../src/app/editing/direct-manipulation.ts';
import { createUi } from '../src/app/ui.ts';

type Mods = Partial<Record<'ctrlKey' | 'altKey' | 'shiftKey' | 'metaKey' | 'repeat' | 'defaultPrevented', boolean>>;
const key = (k: string, code: string, m: Mods = {}, altGraph = false): KeyPress => ({
  key: k, code, ctrlKey: false, altKey: false, shiftKey: false, metaKey: false, repeat: false, defaultPrevented: false, ...m,
  getModifierState: (s: string) => s === 'AltGraph' && altGraph,
});
const STAGE: KeyPlace = { inStage: true, onStage: true, inText: false, inField: false, inDialog: false };
const TEXT: KeyPlace = { ...STAGE, inStage: false, onStage: false, inText: true };
const FIELD: KeyPlace = { ...STAGE, inStage: false, onStage: false, inField: true };
const DIALOG: KeyPlace = { ...STAGE, inStage: false, onStage: false, inDialog: true };

/** The app's edit commands (with their real chords) and Save / Open as files/index.ts registers them. */
function registry(): Commands {
  const c = new Commands();
  const none = () => { throw new Error('not run here'); };
  registerEditCommands(c, { ui: createUi(), editor: null as never, studio: none, resolved: none, notice: { alert: none, status: none, clear: none } as never, dialog: { open: none } as never });
  c.register(
    { id: 'file-save', label: 'Save', chords: [{ key: 's', mod: 'ctrl-or-cmd', shift: false, where: 'anywhere' }], run: () => undefined },
    { id: 'file-save-as', label: 'Save as', chords: [{ key: 's', mod: 'ctrl-or-cmd', shift: true, where: 'anywhere' }], run: () => undefined },
    { id: 'zoom-in', label: 'Zoom in', keys: ['+'], run: () => undefined },
  );
  return c;
}

describe('the keymap', () => {
  const c = registry();
  const id = (e: KeyPress, place: KeyPlace = STAGE) => c.forKey(e, place)?.id ?? null;
  it('Ctrl+Alt+key by physical key, Shift told apart, in the editor too, once per press', () => {
    expect(id(key('n', 'KeyN', { ctrlKey: true, altKey: true }), TEXT)).toBe('add-frame');
    expect(id(key('a', 'KeyA', { ctrlKey: true, altKey: true }))).toBe('new-animation');
    expect(id(key('A', 'KeyA', { ctrlKey: true, altKey: true, shiftKey: true }))).toBe('duplicate-animation');
    expect(id(key('n', 'KeyN', { ctrlKey: true }))).toBeNull();
    expect(id(key('n', 'KeyN', { ctrlKey: true, altKey: true, repeat: true }))).toBeNull();
    expect(id(key('n', 'KeyN', { ctrlKey: true, altKey: true }), FIELD)).toBeNull();
    expect(id(key('n', 'KeyN', { ctrlKey: true, altKey: true }), DIALOG)).toBeNull();
    expect(id(key('n', 'KeyN', { ctrlKey: true, altKey: true, defaultPrevented: true }))).toBeNull();
  });
  it('never on AltGr (typed characters) or with Cmd', () => {
    expect(id(key('ñ', 'KeyN', { ctrlKey: true, altKey: true }, true))).toBeNull();
    expect(id(key('n', 'KeyN', { ctrlKey: true, altKey: true, metaKey: true }))).toBeNull();
  });
  it('undo and redo outside the editor (the editor has its own), whichever case the key reports', () => {
    expect(id(key('z', 'KeyZ', { ctrlKey: true }))).toBe('undo');
    expect(id(key('Z', 'KeyZ', { ctrlKey: true, shiftKey: true }))).toBe('redo');
    expect(id(key('z', 'KeyZ', { ctrlKey: true, shiftKey: true }))).toBe('redo');
    expect(id(key('y', 'KeyY', { ctrlKey: true }))).toBe('redo');
    expect(id(key('z', 'KeyZ', { ctrlKey: true, repeat: true }))).toBe('undo');
    expect(id(key('z', 'KeyZ', { ctrlKey: true }), TEXT)).toBeNull();
    expect(id(key('z', 'KeyZ', { ctrlKey: true }), FIELD)).toBeNull();
    expect(id(key('z', 'KeyZ', { metaKey: true }))).toBeNull();
  });
  it('Save with Ctrl or Cmd anywhere, text fields, dialogs and handled keys included', () => {
    for (const place of [STAGE, TEXT, FIELD, DIALOG]) expect(id(key('s', 'KeyS', { ctrlKey: true }), place)).toBe('file-save');
    expect(id(key('S', 'KeyS', { metaKey: true, shiftKey: true }))).toBe('file-save-as');
    expect(id(key('s', 'KeyS', { ctrlKey: true, defaultPrevented: true }))).toBe('file-save');
    expect(id(key('s', 'KeyS', { ctrlKey: true, altKey: true }))).toBeNull();
  });
  it('plain keys outside text and fields only, and never with a modifier but Shift', () => {
    expect(id(key('+', 'Equal', { shiftKey: true }), { ...STAGE, inStage: false })).toBe('zoom-in');
    expect(id(key('+', 'Equal'), TEXT)).toBeNull();
    expect(id(key('+', 'Equal'), FIELD)).toBeNull();
    expect(id(key('+', 'Equal', { altKey: true }))).toBeNull();
    expect(id(key('+', 'Equal', { defaultPrevented: true }))).toBeNull();
  });
});

describe('keys that count only at times (a drag under way, a joint selected), the stage keys among them', () => {
  /** The stage's keys: direct manipulation's own, and copies of the stage view's and the Parts list's (which need a page). */
  function stageKeys(state: { dragging: boolean; rowDrag: boolean }) {
    const c = registry();
    const ui = createUi();
    c.register(
      { id: 'play-pause', label: 'Play / Pause', keys: [' '], scope: 'stage', run: () => undefined },
      { id: 'stage-escape', label: 'Clear the selection', keys: ['Escape'], scope: 'stage', run: () => undefined },
    );
    const manipulation = new DirectManipulation({ ui, resolved: null as never, stageElement: null as never, editor: null as never, studio: null as never, notice: null as never });
    // The machine's state is its own: a drag under way is told through `kind`.
    Object.defineProperty(manipulation, 'kind', { get: () => (state.dragging ? 'dragging' : 'idle') });
    c.register(...manipulation.keyCommands());
    c.register({ id: 'stage-space', label: 'Pan while held', keys: [' '], scope: 'stage', keyText: [], when: (p) => p.onStage, run: () => undefined, release: () => undefined });
    c.register({ id: 'part-row-drag-cancel', label: 'Cancel the row drag', keys: ['Escape'], scope: 'anywhere', keyText: [], when: () => state.rowDrag, run: () => undefined });
    return { c, ui };
  }
  const CONTROL_IN_STAGE: KeyPlace = { ...STAGE, onStage: false };

  it('Escape and undo end a drag under way first; without one, Escape is the stage\'s and Ctrl+Z undoes', () => {
    const state = { dragging: true, rowDrag: false };
    const { c } = stageKeys(state);
    expect(c.forKey(key('Escape', 'Escape'), STAGE)?.id).toBe('drag-cancel');
    expect(c.forKey(key('z', 'KeyZ', { ctrlKey: true }), STAGE)?.id).toBe('drag-cancel');
    expect(c.forKey(key('Y', 'KeyY', { metaKey: true, shiftKey: true }), STAGE)?.id).toBe('drag-cancel');
    state.dragging = false;
    expect(c.forKey(key('Escape', 'Escape'), STAGE)?.id).toBe('stage-escape');
    expect(c.forKey(key('z', 'KeyZ', { ctrlKey: true }), STAGE)?.id).toBe('undo');
    expect(c.forKey(key('Escape', 'Escape'), TEXT)).toBeNull();
  });

  it('arrows nudge only with a joint selected and no drag, with Alt the anchor, Shift allowed', () => {
    const state = { dragging: false, rowDrag: false };
    const { c, ui } = stageKeys(state);
    expect(c.forKey(key('ArrowLeft', 'ArrowLeft'), STAGE)).toBeNull();
    ui.set({ selectedPart: 'HEAD' });
    expect(c.forKey(key('ArrowLeft', 'ArrowLeft'), STAGE)?.id).toBe('nudge');
    expect(c.forKey(key('ArrowUp', 'ArrowUp', { shiftKey: true }), STAGE)?.id).toBe('nudge');
    expect(c.forKey(key('ArrowDown', 'ArrowDown', { altKey: true }), STAGE)?.id).toBe('nudge-anchor');
    expect(c.forKey(key('ArrowLeft', 'ArrowLeft', { ctrlKey: true }), STAGE)).toBeNull();
    expect(c.forKey(key('ArrowLeft', 'ArrowLeft'), { ...STAGE, inStage: false, onStage: false })).toBeNull();
    expect(c.forKey(key('ArrowLeft', 'ArrowLeft'), TEXT)).toBeNull();
    state.dragging = true;
    expect(c.forKey(key('ArrowLeft', 'ArrowLeft'), STAGE)).toBeNull();
  });

  it('Space on the stage itself is held to pan (its tap plays); on a control in the stage it plays at once', () => {
    const { c } = stageKeys({ dragging: false, rowDrag: false });
    const space = c.forKey(key(' ', 'Space'), STAGE);
    expect(space?.id).toBe('stage-space');
    expect(space?.release).toBeTypeOf('function');
    expect(c.forKey(key(' ', 'Space'), CONTROL_IN_STAGE)?.id).toBe('play-pause');
    expect(c.forKey(key(' ', 'Space'), { ...STAGE, inStage: false, onStage: false })).toBeNull();
  });

  it('Escape ends a row drag of the Parts list wherever the focus is, text fields included', () => {
    const state = { dragging: false, rowDrag: true };
    const { c } = stageKeys(state);
    for (const place of [TEXT, FIELD, DIALOG, STAGE]) expect(c.forKey(key('Escape', 'Escape'), place)?.id).toBe('part-row-drag-cancel');
    state.rowDrag = false;
    expect(c.forKey(key('Escape', 'Escape'), FIELD)).toBeNull();
  });
});
