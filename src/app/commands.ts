// One registry of user actions, used by toolbar buttons, keyboard shortcuts and tests alike.

export interface Command {
  id: string;
  label: string;
  /** KeyboardEvent.key values that run it. */
  keys?: string[];
  /** 'stage': only while the stage has focus (Space); 'global': anywhere but text fields. */
  scope?: 'stage' | 'global';
  run: () => void;
  enabled?: () => boolean;
  /** Keys bound outside `keys` (e.g. Ctrl+Z), as shown to people, for the help sheet. */
  keyText?: string[];
}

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

  register(...commands: Command[]): void {
    for (const c of commands) this.byId.set(c.id, c);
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

  run(id: string): boolean {
    const c = this.get(id);
    if (c.enabled && !c.enabled()) return false;
    c.run();
    return true;
  }

  /** The command a key press means in this place, if any. */
  forKey(key: string, inStage: boolean): Command | null {
    for (const c of this.byId.values()) {
      if (!c.keys?.includes(key)) continue;
      if ((c.scope ?? 'global') === 'stage' && !inStage) continue;
      return c;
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
