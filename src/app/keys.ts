// The one keyboard listener: every key goes through the command registry's keymap (each
// command's keys and chords, where they count, Commands.forKey), the stage's own keys (Space held
// to pan, Escape, arrow nudges) and those that end a drag under way included. Keys held for a
// gesture (Alt, Shift) are watched here too.
import type { Command, Commands, KeyPlace } from './commands.ts';

export interface KeyRouter {
  /** Called with every keydown and keyup first (e.g. the held Alt/Shift that switch the drag tool). */
  watch(listener: (e: KeyboardEvent) => void): void;
}

/** Where a key press happened, for the keymap. */
export function placeOf(e: KeyboardEvent, stage: HTMLElement): KeyPlace {
  const t = e.target instanceof Element ? e.target : null;
  // The editor lives in a shadow root: outside it, its events come from the host element.
  const field = t !== null && (/^(INPUT|TEXTAREA|SELECT)$/.test(t.tagName) || (t as HTMLElement).isContentEditable);
  return {
    inStage: stage.contains(document.activeElement),
    onStage: t === stage,
    inText: t?.closest('.cm-editor, [data-text-input]') != null,
    inField: field,
    inDialog: t?.closest('dialog') != null,
  };
}

export function routeKeys(commands: Commands, stage: HTMLElement): KeyRouter {
  const watchers: ((e: KeyboardEvent) => void)[] = [];
  /** Held keys (KeyboardEvent.key) to the command that runs when they are let go. */
  const held = new Map<string, Command>();
  document.addEventListener('keydown', (e) => {
    for (const w of watchers) w(e);
    const c = commands.forKey(e, placeOf(e, stage));
    if (!c) return;
    e.preventDefault();
    if (!c.release) {
      commands.run(c.id, e);
    } else if (!e.repeat) {
      held.set(e.key, c);
      commands.run(c.id, e);
    }
  });
  document.addEventListener('keyup', (e) => {
    for (const w of watchers) w(e);
    const c = held.get(e.key);
    held.delete(e.key);
    c?.release?.();
  });
  return { watch: (l) => void watchers.push(l) };
}
