// The one keyboard listener: every shortcut goes through the command registry's keymap (each
// command's keys and chords, Commands.forKey). Keys held for a gesture (Alt, Shift) are watched
// here too; keys that steer a gesture in progress stay with the stage and the Parts list.
import type { Commands, KeyPlace } from './commands.ts';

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
    inText: t?.closest('.cm-editor, [data-text-input]') != null,
    inField: field,
    inDialog: t?.closest('dialog') != null,
  };
}

export function routeKeys(commands: Commands, stage: HTMLElement): KeyRouter {
  const watchers: ((e: KeyboardEvent) => void)[] = [];
  document.addEventListener('keydown', (e) => {
    for (const w of watchers) w(e);
    const c = commands.forKey(e, placeOf(e, stage));
    if (!c) return;
    e.preventDefault();
    commands.run(c.id);
  });
  document.addEventListener('keyup', (e) => {
    for (const w of watchers) w(e);
  });
  return { watch: (l) => void watchers.push(l) };
}
