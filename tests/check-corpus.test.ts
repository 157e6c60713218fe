// The corpus check (scripts/check-corpus.ts) notices any change in what the core makes of a file,
// and a file that comes or goes; run here on our own test characters in a temporary folder.
import { spawnSync } from 'node:child_process';
import { cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { differences, summarise } from '../scripts/check-corpus.ts';
import { CHARACTERS_DIR, character } from './support/adl.ts';

const work = mkdtempSync(join(tmpdir(), 'adl-corpus-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

function check(dir: string, ...args: string[]) {
  const r = spawnSync(process.execPath, ['--import', 'tsx', join(import.meta.dirname, '..', 'scripts', 'check-corpus.ts'), dir, '--expect', join(work, 'expected.json'), ...args], { encoding: 'utf8' });
  return { status: r.status, stdout: r.stdout, stderr: r.stderr };
}

describe('check:corpus', () => {
  it('summarises a file: diagnostics with their places, frame, sheet, parts, skeletons, animations', () => {
    const s = summarise(character('tall.properties'));
    expect(s).toMatchObject({ refused: false, frame: [96, 114, 44], sheet: [3 * 96, 2 * 114] });
    expect(s.diagnostics).toEqual(['16:16-16:24 info joint-no-bodypart']); // HEADGEAR, no part
    expect(s.animations.ANIM_RUN).toEqual({ delay: 0.2, row: 2, frames: 3, skeleton: 'SKELETON_STAND' });
    expect(summarise(character('refused.properties'))).toMatchObject({ refused: true, frame: null, sheet: null });
  });

  it('passes on an unchanged folder and fails on a changed, an added or a removed file', () => {
    const dir = join(work, 'chars');
    cpSync(CHARACTERS_DIR, dir, { recursive: true });
    expect(check(dir, '--update').status).toBe(0);
    const same = check(dir);
    expect(same.status).toBe(0);
    expect(same.stdout).toContain('5 files as expected');

    // One number changed: ANIM_RUN of tall gets a 4th frame.
    writeFileSync(join(dir, 'tall.properties'), readFileSync(join(dir, 'tall.properties'), 'utf8') + 'ANIM_RUN_4=\n');
    const changed = check(dir);
    expect(changed.status).toBe(1);
    expect(changed.stdout).toContain('changed: tall.properties: sheet was [288,228], is now [384,228]');
    expect(changed.stdout).toContain('changed: tall.properties: animations was');

    rmSync(join(dir, 'slots.properties'));
    writeFileSync(join(dir, 'extra.properties'), character('hero.properties'));
    const moved = check(dir);
    expect(moved.stdout).toContain('changed: slots.properties: expected, but not in the folder');
    expect(moved.stdout).toContain('changed: extra.properties: new file, not in the expectations');
    expect(check(join(work, 'nowhere')).status).toBe(2);
  });

  it('differences lists nothing for equal summaries', () => {
    const a = { 'x.properties': summarise(character('hero.properties')) };
    expect(differences(a, structuredClone(a))).toEqual([]);
  });
});
