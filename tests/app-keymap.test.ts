// The one keymap (Commands.forKey, used by src/app/keys.ts): plain keys, and chords with Ctrl,
// Cmd or Ctrl+Alt, each where it counts.
import { describe, expect, it } from 'vitest';
import { Commands, type KeyPlace, type KeyPress } from '../src/app/commands.ts';
import { registerEditCommands } from '../src/app/editing/commands.ts';
import { createUi } from '../src/app/ui.ts';

type Mods = Partial<Record<'ctrlKey' | 'altKey' | 'shiftKey' | 'metaKey' | 'repeat' | 'defaultPrevented', boolean>>;
const key = (k: string, code: string, m: Mods = {}, altGraph = false): KeyPress => ({
  key: k, code, ctrlKey: false, altKey: false, shiftKey: false, metaKey: false, repeat: false, defaultPrevented: false, ...m,
  getModifierState: (s: string) => s === 'AltGraph' && altGraph,
});
const STAGE: KeyPlace = { inStage: true, inText: false, inField: false, inDialog: false };
const TEXT: KeyPlace = { ...STAGE, inStage: false, inText: true };
const FIELD: KeyPlace = { ...STAGE, inStage: false, inField: true };
const DIALOG: KeyPlace = { ...STAGE, inStage: false, inDialog: true };

/** The app's edit commands (with their real chords) and Save / Open as files/index.ts registers them. */
function registry(): Commands {
  const c = new Commands();
  const none = () => { throw new Error('not run here'); };
  registerEditCommands(c, { ui: createUi(), editor: none, studio: none, resolved: none, notice: { alert: none, status: none, clear: none } as never, dialog: { open: none } as never });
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
