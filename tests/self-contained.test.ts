// The tests run on a fresh clone with nothing beside it: no test, spec, script or benchmark
// names a path above the repository (a sibling folder, an absolute machine path). The game's own
// files are checked apart, on a folder given on the command line (npm run check:corpus -- DIR).
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, isAbsolute, join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = resolve(import.meta.dirname, '..');
const SCANNED = ['tests', 'e2e', 'scripts', 'bench'];
// Code only: bench/*.json are recorded results, which name the machine that made them.
const SOURCE = /\.(ts|mts|mjs|js|cjs)$/;

/** Where a file's text reaches outside root: each offending snippet (empty when it stays inside). */
export function escapes(text: string, file: string, root: string): string[] {
  const out: string[] = [];
  const inside = (p: string) => {
    const r = relative(root, p);
    return !r.startsWith('..') && !isAbsolute(r);
  };
  const here = dirname(file);
  // A relative path in a string literal, as given to new URL(…, import.meta.url) or readFileSync.
  for (const m of text.matchAll(/['"`]((?:\.\.?\/)+[^'"`]*)['"`]/g)) {
    if (!inside(resolve(here, m[1]!))) out.push(m[0]);
  }
  // join(import.meta.dirname, …) with string pieces: the pieces resolved in order.
  for (const m of text.matchAll(/(?:import\.meta\.dirname|__dirname)\s*,((?:\s*['"][^'"]*['"]\s*,?)+)/g)) {
    const parts = [...m[1]!.matchAll(/['"]([^'"]*)['"]/g)].map((p) => p[1]!);
    if (!inside(resolve(here, ...parts))) out.push(m[0]);
  }
  // Absolute paths of this machine's shared folders, whatever builds them.
  for (const m of text.matchAll(new RegExp(['/wo' + 'rk/', '/' + 'shared/samples', '\\.\\./' + 'shared'].join('|'), 'g'))) out.push(m[0]);
  return out;
}

function files(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = join(dir, e.name);
    if (e.isDirectory()) return e.name === 'node_modules' ? [] : files(p);
    return SOURCE.test(e.name) ? [p] : [];
  });
}

describe('the tests are self-contained', () => {
  it('no test, spec, script or benchmark reaches outside the repository', () => {
    const found: string[] = [];
    for (const top of SCANNED) {
      for (const f of files(join(ROOT, top))) {
        for (const e of escapes(readFileSync(f, 'utf8'), f, ROOT)) found.push(`${relative(ROOT, f)}: ${e}`);
      }
    }
    expect(found).toEqual([]);
  });

  it('the check finds each way of reaching out', () => {
    const file = join(ROOT, 'tests', 'x.test.ts');
    const up = '..';
    expect(escapes(`new URL('${up}/${up}/other/samples/', import.meta.url)`, file, ROOT)).toHaveLength(1);
    expect(escapes(`join(import.meta.dirname, '${up}', '${up}', 'other')`, file, ROOT)).toHaveLength(1);
    expect(escapes(`readFileSync('/wor' + 'k/x')`.replace("' + '", ''), file, ROOT)).toHaveLength(1);
    expect(escapes(['const d = "', up, '/', 'shared', '/samples"'].join(''), join(ROOT, 'tests', 'deep', 'x.ts'), ROOT)).toHaveLength(1);
    // Inside the repository is fine.
    expect(escapes(`new URL('${up}/public/demo/kit.properties', import.meta.url)`, file, ROOT)).toEqual([]);
    expect(escapes(`join(import.meta.dirname, '${up}', 'src')`, file, ROOT)).toEqual([]);
    expect(escapes(`import { x } from './support/adl.ts'`, file, ROOT)).toEqual([]);
  });
});
