// One registry of user actions, used by toolbar buttons, keyboard shortcuts and tests alike.

export interface Command {
  id: string;
  label: string;
  /** KeyboardEvent.key values that run it (Shift may be held: `run` is given the press). */
  keys?: string[];
  /**
   * Where its keys count: 'stage' only while the stage has focus; 'global' (the default)
   * anywhere but text fields; 'anywhere' in text fields too (Escape ending a drag of the page).
   */
  scope?: 'stage' | 'global' | 'anywhere';
  /** Its keys are pressed with Alt (Alt+arrows); without this, a key with Alt is not its. */
  alt?: boolean;
  /**
   * Its keys and chords count only while this holds (a drag under way, a joint selected); else the
   * press goes on to the next command with that key. Such commands are asked first.
   */
  when?: (place: KeyPlace) => boolean;
  /** A held key: it runs once per press (repeats do nothing) and this runs when the key is let go. */
  release?: () => void;
  /** `press`: the key press that ran it (none from a button or a test). */
  run: (press?: KeyPress) => void;
  enabled?: () => boolean;
  /** Keys with Ctrl (or Ctrl+Alt) that run it; the one key listener (keys.ts) matches them. */
  chords?: Chord[];
  /**
   * The keys as shown to people in the help sheet (e.g. Ctrl+Z, Arrow keys), in place of `keys`;
   * none ([]) for keys the sheet tells among the gestures (Space+drag pans).
   */
  keyText?: string[];
}

/** A key pressed with modifiers, and where it counts. */
export interface Chord {
  /** KeyboardEvent.key, either case (Shift is told by `shift`). */
  key?: string;
  /** KeyboardEvent.code: Ctrl+Alt chords go by the physical key, which AltGr layouts do not change. */
  code?: string;
  /** 'ctrl-or-cmd': Ctrl or Cmd; 'ctrl': Ctrl alone (Cmd+Z is the browser's); 'ctrl-alt': Ctrl+Alt, never AltGr or Cmd. */
  mod: 'ctrl-or-cmd' | 'ctrl' | 'ctrl-alt';
  shift: boolean;
  /**
   * 'anywhere': in text fields and dialogs too (Save); 'not-in-fields': in the editor too, but not
   * in form fields or dialogs; 'outside-text': not in the editor either (undo there is its own).
   */
  where: 'anywhere' | 'not-in-fields' | 'outside-text';
  /** A held-down key runs it once, not on every repeat. */
  once?: boolean;
}

/** Where a key press happened, as the keymap needs to know. */
export interface KeyPlace {
  /** The stage, or something in it, has the focus. */
  inStage: boolean;
  /** The key went to the stage element itself (not to a control in it). */
  onStage: boolean;
  /** In the editor's text (or another element marked as a text input). */
  inText: boolean;
  /** In a form field: input, textarea, select, contenteditable. */
  inField: boolean;
  /** In an open dialog. */
  inDialog: boolean;
}

/** The key event fields the keymap reads. */
export type KeyPress = Pick<KeyboardEvent, 'key' | 'code' | 'ctrlKey' | 'metaKey' | 'altKey' | 'shiftKey' | 'repeat' | 'defaultPrevented'>
  & { getModifierState?: (key: string) => boolean };

/** A mouse gesture or key that is not a command (drags, the wheel, nudges), for the help sheet. */
export interface InputHelp {
  /** As shown, e.g. "Alt+drag a part". */
  input: string;
  does: string;
  group: 'Stage' | 'Editing' | 'Text' | 'Files';
}

/** How a KeyboardEvent.key value is written for people. */
export function keyName(key: string): string {
  return key === ' ' ? 'Space' : key.length === 1 ? key.toUpperCase() : key;
}

export class Commands {
  private readonly byId = new Map<string, Command>();
  private readonly inputs: InputHelp[] = [];
  /** The commands in the order keys are matched: those with a condition first. */
  private keyOrder: Command[] | null = null;

  register(...commands: Command[]): void {
    for (const c of commands) this.byId.set(c.id, c);
    this.keyOrder = null;
  }

  get(id: string): Command {
    const c = this.byId.get(id);
    if (!c) throw new Error(`no command ${id}`);
    return c;
  }

  list(): Command[] {
    return [...this.byId.values()];
  }

  /** Registers gestures and keys handled outside commands, next to the code that handles them. */
  describe(...inputs: InputHelp[]): void {
    this.inputs.push(...inputs);
  }

  described(): readonly InputHelp[] {
    return this.inputs;
  }

  run(id: string, press?: KeyPress): boolean {
    const c = this.get(id);
    if (c.enabled && !c.enabled()) return false;
    c.run(press);
    return true;
  }

  private ordered(): Command[] {
    if (!this.keyOrder) {
      const all = [...this.byId.values()];
      this.keyOrder = [...all.filter((c) => c.when), ...all.filter((c) => !c.when)];
    }
    return this.keyOrder;
  }

  /** The command a key press means in this place, if any: a chord, else a plain key. */
  forKey(e: KeyPress, place: KeyPlace): Command | null {
    if (e.ctrlKey || e.metaKey) return this.forChord(e, place);
    // Space is the stage's (play / pause, and pan while held) and a button's press elsewhere.
    if (e.key === ' ' && !place.inStage) return null;
    const outside = !e.defaultPrevented && !place.inText && !place.inField;
    for (const c of this.ordered()) {
      if (!c.keys?.includes(e.key) || !!c.alt !== e.altKey) continue;
      const scope = c.scope ?? 'global';
      if (scope !== 'anywhere' && !outside) continue;
      if (scope === 'stage' && !place.inStage) continue;
      if (c.when && !c.when(place)) continue;
      return c;
    }
    return null;
  }

  private forChord(e: KeyPress, place: KeyPlace): Command | null {
    const altGraph = e.getModifierState?.('AltGraph') ?? false;
    for (const c of this.ordered()) {
      if (c.chords && c.when && !c.when(place)) continue;
      for (const k of c.chords ?? []) {
        if (k.where !== 'anywhere' && (e.defaultPrevented || place.inField || place.inDialog)) continue;
        if (k.where === 'outside-text' && place.inText) continue;
        if (k.once && e.repeat) continue;
        if (k.shift !== e.shiftKey) continue;
        const mods = k.mod === 'ctrl-or-cmd' ? !e.altKey
          : k.mod === 'ctrl' ? e.ctrlKey && !e.metaKey && !e.altKey && !altGraph
          : e.ctrlKey && e.altKey && !e.metaKey && !altGraph;
        if (!mods) continue;
        if (k.code !== undefined ? e.code === k.code : e.key.toLowerCase() === k.key) return c;
      }
    }
    return null;
  }
}

/** Where a key press must be left alone: text fields, the editor, and controls that use the key. */
export function isTextTarget(target: EventTarget | null): boolean {
  if (!(target instanceof Element)) return false;
  // The editor lives in a shadow root: outside it, its events come from the host element.
  if (target.closest('.cm-editor, [data-text-input]')) return true;
  const tag = target.tagName;
  return tag === 'INPUT' || tag === 'TEXTAREA' || tag === 'SELECT' || (target as HTMLElement).isContentEditable;
}
