// `adl check` and `adl inspect` as a user runs them: output format, JSON shapes, exit statuses.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { VALID, character, variant } from './support/adl.ts';

const ADL = fileURLToPath(new URL('../bin/adl.mjs', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'adl-cli-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

function file(name: string, text: string): string {
  const path = join(dir, name);
  writeFileSync(path, text, 'utf8');
  return path;
}

function adl(...args: string[]) {
  const r = spawnSync(process.execPath, [ADL, ...args], { encoding: 'utf8', timeout: 30000 });
  return { status: r.status, stdout: r.stdout, stderr: r.stderr };
}

// A player character needs ANIM_RUN (ADL-ENGINE.md §8): without it `check` reports an error.
const RUN = ['ANIM_RUN=DELAY 0.1;ROW 2;SKELETON SKELETON_STAND', 'ANIM_RUN_1='];
const good = file('good.properties', variant({}, ...RUN));
const warned = file('warned.properties', variant({ 2: 'CONFIG=SIZE 48,56;ORIGINX 29.5' }, ...RUN));
// Line 4, column 28: the "10" of TORSO 10 (a position without y).
const bad = file('bad.properties', variant({ 3: 'BODYPARTS=HEAD 11,11;TORSO 10' }, ...RUN));
const crlf = file('crlf.properties', variant({ 3: 'BODYPARTS=HEAD 11,11;TORSO 10' }, ...RUN).replace(/\n/g, '\r\n'));
const escape = file('escape.properties', VALID + 'NOTE=\\u12\n');
const refused = file('refused.properties', character('refused.properties'));

describe('adl check', () => {
  it('prints nothing and exits 0 for a file the game loads cleanly', () => {
    expect(adl('check', good)).toEqual({ status: 0, stdout: '', stderr: '' });
  });

  it('prints warnings and still exits 0', () => {
    const r = adl('check', warned);
    expect(r.status).toBe(0);
    expect(r.stdout).toBe(`${warned}:3:27: warning: The game drops the fraction: ORIGINX 29.5 is column 29. [originx-fraction]\n`);
  });

  it('prints FILE:LINE:COL: severity: message [code] and exits 1 on an error', () => {
    const r = adl('check', bad);
    expect(r.status).toBe(1);
    const lines = r.stdout.trimEnd().split('\n');
    expect(lines).toHaveLength(1);
    expect(lines[0]).toMatch(new RegExp(`^${bad.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}:4:28: error: .+ \\[vector-expected\\]$`));
    expect(r.stderr).toBe('');
  });

  it('counts lines and columns the same with CRLF line ends', () => {
    expect(adl('check', crlf).stdout).toMatch(/:4:28: error: /);
  });

  it('reports each file; exit 1 if any has an error', () => {
    const r = adl('check', good, bad, warned);
    expect(r.status).toBe(1);
    expect(r.stdout.split('\n').filter(Boolean).map((l) => l.split(':')[0])).toEqual([bad, warned]);
  });

  it('puts the missing BODYPARTS of a refused file on the line where it belongs (11, after the comments)', () => {
    const r = adl('check', refused);
    expect(r.status).toBe(1);
    expect(r.stdout).toMatch(new RegExp(`^.*refused\\.properties:11:1: error: BODYPARTS is missing: .* \\[missing-reserved-key\\]\\n$`));
  });

  it('--json prints one object per file with 1-based positions', () => {
    const r = adl('check', '--json', good, bad);
    expect(r.status).toBe(1);
    const out = JSON.parse(r.stdout);
    expect(out).toEqual([
      { file: good, diagnostics: [] },
      {
        file: bad,
        diagnostics: [{
          severity: 'error', code: 'vector-expected', message: expect.stringContaining('TORSO'),
          line: 4, column: 28, endLine: 4, endColumn: 30,
        }],
      },
    ]);
    expect(Object.keys(out[1].diagnostics[0])).toEqual(['severity', 'code', 'message', 'line', 'column', 'endLine', 'endColumn']);
  });

  it('--json may come after the files; exit 0 with warnings only', () => {
    const r = adl('check', warned, '--json');
    expect(r.status).toBe(0);
    expect(JSON.parse(r.stdout)[0].diagnostics[0]).toMatchObject({ severity: 'warning', code: 'originx-fraction', line: 3, column: 27, endColumn: 31 });
  });
});

describe('adl inspect --json', () => {
  it('prints the properties, the model and the diagnostics', () => {
    const r = adl('inspect', '--json', good);
    expect(r.status).toBe(0);
    const [report] = JSON.parse(r.stdout);
    expect(Object.keys(report)).toEqual(['file', 'properties', 'model', 'diagnostics']);
    expect(report.file).toBe(good);
    expect(report.properties).toMatchObject({ SPRITESHEET: 'mods/basegame/sprites/t/t_', ANIM_IDLE_1: '', ANIM_IDLE_2: 'HEAD 0,-1' });
    expect(report.model).toEqual({
      frameWidth: 80, frameHeight: 72, originX: 29, rows: 2, cols: 2,
      bodyparts: { HEAD: [11, 11], TORSO: [10, 4] },
      files: { HEAD: 'mods/basegame/sprites/t/t_head.tga', TORSO: 'mods/basegame/sprites/t/t_torso.tga' },
      skeletons: { SKELETON_STAND: [['HEAD', 0, 32], ['TORSO', 0, 22]] },
      animations: { ANIM_IDLE: { delay: 2, row: 1, frames: 2, skeleton: 'SKELETON_STAND' }, ANIM_RUN: { delay: expect.closeTo(0.1, 6), row: 2, frames: 1, skeleton: 'SKELETON_STAND' } },
    });
    expect(report.diagnostics).toEqual([]);
  });

  it('model is null when the game would refuse the file; exit 1', () => {
    const r = adl('inspect', '--json', bad);
    expect(r.status).toBe(1);
    const [report] = JSON.parse(r.stdout);
    expect(report.model).toBeNull();
    expect(report.properties.BODYPARTS).toBe('HEAD 11,11;TORSO 10');
    expect(report.diagnostics[0]).toMatchObject({ code: 'vector-expected', line: 4, column: 28 });
  });

  it('properties are null too when the properties layer itself fails (\\u)', () => {
    const r = adl('inspect', '--json', escape);
    expect(r.status).toBe(1);
    const [report] = JSON.parse(r.stdout);
    expect([report.properties, report.model]).toEqual([null, null]);
    expect(report.diagnostics.map((d: { code: string }) => d.code)).toContain('bad-unicode-escape');
  });

  it('reports several files in order', () => {
    const r = adl('inspect', '--json', good, warned);
    expect(r.status).toBe(0);
    expect(JSON.parse(r.stdout).map((x: { file: string; model: { originX: number } }) => [x.file, x.model.originX])).toEqual([[good, 29], [warned, 29]]);
  });
});

describe('exit status 2', () => {
  const missing = join(dir, 'nope.properties');

  it.each([
    ['check of a missing file', ['check', missing], /cannot read .*nope\.properties/],
    ['check --json of a missing file', ['check', '--json', good, missing], /cannot read/],
    ['inspect of a missing file', ['inspect', '--json', missing], /cannot read/],
    ['check of a directory', ['check', dir], /cannot read/],
    ['check with no file', ['check'], /usage: adl check/],
    ['check with an unknown option', ['check', '--fix', good], /unknown option --fix/],
    ['inspect without --json', ['inspect', good], /usage: adl inspect --json/],
    ['inspect with no file', ['inspect', '--json'], /usage: adl inspect/],
    ['an unknown command', ['lint', good], /unknown command lint/],
    ['no command', [], /usage: adl/],
  ])('%s', (_name, args, message) => {
    const r = adl(...args);
    expect(r.status).toBe(2);
    expect(r.stderr).toMatch(message);
    expect(r.stdout).toBe('');
  });
});
