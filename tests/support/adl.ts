// Shared test material: a small valid ADL text and our own test characters.
import { readFileSync, readdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

/** The head of a valid file: the four reserved keys. */
export const HEAD_LINES = [
  'SPRITESHEET=mods/basegame/sprites/t/t_',
  'EXTENSION=.tga',
  'CONFIG=SIZE 48,56;ORIGINX 29',
  'BODYPARTS=HEAD 11,11;TORSO 10,4',
];

/** A small file the game loads without complaint. */
export const VALID_LINES = [
  ...HEAD_LINES,
  'SKELETON_STAND=HEAD 0,32;TORSO 0,22',
  'ANIM_IDLE=DELAY 2;ROW 1;SKELETON SKELETON_STAND',
  'ANIM_IDLE_1=',
  'ANIM_IDLE_2=HEAD 0,-1',
];

export const VALID = VALID_LINES.join('\n') + '\n';

/** VALID with lines replaced: `{ 3: 'BODYPARTS=…' }`, or null to drop a line; extra lines appended. */
export function variant(replace: Record<number, string | null>, ...extra: string[]): string {
  const lines = VALID_LINES.map((l, i) => (i in replace ? replace[i] : l)).filter((l): l is string => l !== null);
  return [...lines, ...extra].join('\n') + '\n';
}

/** Our own test characters (tests/fixtures/characters/README.md); the game's files are checked apart (npm run check:corpus). */
export const CHARACTERS_DIR = fileURLToPath(new URL('../fixtures/characters/', import.meta.url));

export function characterNames(): string[] {
  return readdirSync(CHARACTERS_DIR).filter((f) => f.endsWith('.properties')).sort();
}

/** A test character as the game reads it (UTF-8). */
export function character(name: string): string {
  return readFileSync(CHARACTERS_DIR + name, 'utf8');
}
