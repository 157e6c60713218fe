// `adl check` and `adl export` on a character's files (ADL-ENGINE.md §8): ANIM_RUN/ANIM_IDLE by
// the file's name, and layer files drifting from the main file found beside them.
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { runCheck } from '../src/cli/check.ts';
import { runExport } from '../src/cli/export.ts';
import { put } from './fixtures/sheet/files.ts';
import { HEAD_LINES } from './support/adl.ts';

const tmp = mkdtempSync(join(tmpdir(), 'adl-layers-'));
afterAll(() => rmSync(tmp, { recursive: true, force: true }));
let n = 0;

const STAND = 'SKELETON_STAND=HEAD 0,32;TORSO 0,22';
const run = (frames: number, delay = '0.1') => [`ANIM_RUN=DELAY ${delay};ROW 1;SKELETON SKELETON_STAND`, ...Array.from({ length: frames }, (_, i) => `ANIM_RUN_${i + 1}=`)];
const IDLE = ['ANIM_IDLE=DELAY 1;ROW 2;SKELETON SKELETON_STAND', 'ANIM_IDLE_1='];
const text = (...lines: string[]) => [...HEAD_LINES, STAND, ...lines].join('\n') + '\n';

/** A folder with the given files. */
function folder(files: Record<string, string>): string {
  const dir = join(tmp, `c${++n}`);
  for (const [name, t] of Object.entries(files)) put(dir, name, t);
  return dir;
}

async function check(...args: string[]) {
  let stdout = '', stderr = '';
  const code = await runCheck(args, { stdout: (s) => (stdout += s), stderr: (s) => (stderr += s) });
  return { code, stdout, stderr, lines: stdout.split('\n').filter(Boolean) };
}

describe('adl check: player animations', () => {
  it('a main file without ANIM_RUN exits 1; export still writes it, exit 0', async () => {
    const dir = folder({ 'kit.properties': text(...IDLE) });
    const r = await check(join(dir, 'kit.properties'));
    expect(r.code).toBe(1);
    expect(r.lines).toEqual([`${join(dir, 'kit.properties')}:6:1: error: There is no ANIM_RUN: the game loads this file, but crashes as soon as the player walks (it asks for ANIM_RUN's DELAY). Add ANIM_RUN. [player-run-missing]`]);
    let out = '';
    const code = await runExport([join(dir, 'kit.properties'), '-o', join(dir, 'sheet.tga')], { stdout: () => undefined, stderr: (s) => (out += s) });
    expect(code).toBe(0);
    expect(existsSync(join(dir, 'sheet.tga'))).toBe(true);
    expect(out).toContain('[player-run-missing]');
  });
  it('without ANIM_IDLE a warning, exit 0', async () => {
    const dir = folder({ 'kit.properties': text(...run(2)) });
    const r = await check(join(dir, 'kit.properties'));
    expect(r.code).toBe(0);
    expect(r.lines).toEqual([expect.stringMatching(/:6:1: warning: There is no ANIM_IDLE: nothing is drawn while the player stands\. .*\[player-idle-missing\]$/)]);
  });
  it('a layer file (any case) without either: two warnings, exit 0', async () => {
    const dir = folder({ 'KIT_GLOW.Properties': text('ANIM_SIT=DELAY 1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_SIT_1=') });
    const r = await check(join(dir, 'KIT_GLOW.Properties'));
    expect(r.code).toBe(0);
    expect(r.lines.map((l) => /\[([a-z-]+)\]$/.exec(l)![1])).toEqual(['layer-run-missing', 'layer-idle-missing']);
  });
});

describe('adl check: layers in step', () => {
  it('the main file given: drift of its siblings is reported on the sibling files', async () => {
    const dir = folder({
      'kit.properties': text(...run(6), ...IDLE),
      'kit_glow.properties': text(...run(4), ...IDLE),
      'kit_emsv.properties': text(...run(6, '0.2'), ...IDLE),
    });
    const r = await check(join(dir, 'kit.properties'));
    expect(r.code).toBe(0);
    expect(r.lines).toEqual([
      `${join(dir, 'kit_glow.properties')}:6:1: warning: The glow layer has 4 frames of ANIM_RUN, the body 6: the glow runs ahead (it starts over after 4 while the body plays 6). [layer-frames-differ]`,
      `${join(dir, 'kit_emsv.properties')}:6:16: warning: The emissive layer's ANIM_RUN has DELAY 0.2, the body's 0.1: the emissive lags behind (its frames change slower). [layer-delay-differs]`,
    ]);
    const json = JSON.parse((await check('--json', join(dir, 'kit.properties'))).stdout);
    expect(json.map((x: { file: string; besideOf?: string }) => [x.file, x.besideOf])).toEqual([
      [join(dir, 'kit.properties'), undefined], [join(dir, 'kit_glow.properties'), join(dir, 'kit.properties')], [join(dir, 'kit_emsv.properties'), join(dir, 'kit.properties')],
    ]);
  });
  it('a layer file given: compared with the main file beside it, reported once when both are given', async () => {
    const dir = folder({ 'kit.properties': text(...run(6), ...IDLE), 'kit_glow.properties': text(...run(4)) });
    const alone = await check(join(dir, 'kit_glow.properties'));
    expect(alone.lines.map((l) => /\[([a-z-]+)\]$/.exec(l)![1])).toEqual(['layer-idle-missing', 'layer-anim-missing', 'layer-frames-differ']);
    const both = await check(join(dir, 'kit_glow.properties'), join(dir, 'kit.properties'));
    expect(both.lines).toEqual(alone.lines);
  });
  it('a sibling missing entirely: nothing is compared and nothing is said', async () => {
    const dir = folder({ 'kit.properties': text(...run(6), ...IDLE), 'kit_glow.properties': text(...run(6), ...IDLE) });
    expect(await check(join(dir, 'kit.properties'))).toMatchObject({ code: 0, stdout: '' });
    const lone = folder({ 'kit_emsv.properties': text(...run(3), ...IDLE) });
    expect(await check(join(lone, 'kit_emsv.properties'))).toMatchObject({ code: 0, stdout: '' });
  });
  it('a skeleton drifting: the joint position in the layer, which way', async () => {
    const dir = folder({ 'kit.properties': text(...run(6), ...IDLE), 'kit_glow.properties': text(...run(6), ...IDLE).replace('HEAD 0,32', 'HEAD 0,33') });
    const r = await check(join(dir, 'kit.properties'));
    expect(r.lines).toEqual([expect.stringMatching(/kit_glow\.properties:5:21: warning: HEAD is at 0,33 in the glow layer's SKELETON_STAND, at 0,32 in the body's: the glow layer is drawn 1 px higher than the body\. \[layer-skeleton-differs\]$/)]);
  });
});
