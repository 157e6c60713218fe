// A character's files on disk: NAME.properties beside NAME_glow.properties and NAME_emsv.properties
// (ADL-ENGINE.md §5), found by name in the file's own folder, letter case aside.
import { readdir } from 'node:fs/promises';
import { basename, dirname, join } from 'node:path';
import { fileRole } from '../adl/index.ts';

export interface Siblings {
  main: string | null;
  glow: string | null;
  emsv: string | null;
}

const EXT = /\.properties$/i;

/** The main file and the layers of the character `file` belongs to (`file` itself included). */
export async function findSiblings(file: string): Promise<Siblings> {
  const dir = dirname(file);
  const own = basename(file);
  const out: Siblings = { main: null, glow: null, emsv: null };
  if (!EXT.test(own)) return out;
  const role = fileRole(own);
  const stem = own.replace(EXT, '');
  const mainStem = role === 'main' ? stem : stem.slice(0, -'_glow'.length);
  let names: string[];
  try {
    names = await readdir(dir);
  } catch {
    return out;
  }
  const pick = (want: string): string | null => {
    if (names.includes(want)) return join(dir, want);
    const other = names.find((n) => n.toLowerCase() === want.toLowerCase());
    return other === undefined ? null : join(dir, other);
  };
  out.main = role === 'main' ? file : pick(`${mainStem}.properties`);
  out.glow = role === 'glow' ? file : pick(`${mainStem}_glow.properties`);
  out.emsv = role === 'emsv' ? file : pick(`${mainStem}_emsv.properties`);
  return out;
}
