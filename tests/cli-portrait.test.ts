// `adl export --portrait` and `adl check --assets` (ADL-ENGINE.md §8, the portrait), run in-process.
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { decodeImage } from '../src/adl/index.ts';
import type { RgbaImage } from '../src/adl/index.ts';
import { runCheck } from '../src/cli/check.ts';
import { runExport } from '../src/cli/export.ts';
import { pixel, solid } from './fixtures/sheet/characters.ts';
import { encodePart, put } from './fixtures/sheet/files.ts';

const tmp = mkdtempSync(join(tmpdir(), 'adl-portrait-'));
afterAll(() => rmSync(tmp, { recursive: true, force: true }));
let n = 0;

const adlText = (bodyparts: string) => [
  'SPRITESHEET=mods/test/sprites/kit/kit_', 'EXTENSION=.tga', 'CONFIG=SIZE 16,16;ORIGINX 20', `BODYPARTS=${bodyparts}`,
  'SKELETON_STAND=HEAD 0,10;HAIR 0,10;HAIR_FORE 0,10;BODY 0,0', 'ANIM_IDLE=DELAY 1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_IDLE_1=',
  'ANIM_RUN=DELAY 0.1;ROW 2;SKELETON SKELETON_STAND', 'ANIM_RUN_1=', '',
].join('\n');

/** DIR/chars/kit.properties, and the given images in DIR/mods/test/sprites/kit/. */
function game(bodyparts: string, images: Record<string, RgbaImage>) {
  const dir = join(tmp, `g${++n}`);
  const file = put(dir, 'chars/kit.properties', adlText(bodyparts));
  put(dir, 'mods/test/sprites/kit/kit_body.tga', encodePart(solid(2, 2, [9, 9, 9, 255]), 'engine-tga'));
  for (const [name, img] of Object.entries(images)) put(dir, `mods/test/sprites/kit/kit_${name}.tga`, encodePart(img, 'engine-tga'));
  return { dir, file };
}

async function run(fn: typeof runExport, ...args: string[]) {
  let stdout = '', stderr = '';
  const code = await fn(args, { stdout: (s) => (stdout += s), stderr: (s) => (stderr += s) });
  return { code, stdout, stderr };
}

function read(path: string): RgbaImage {
  const r = decodeImage(new Uint8Array(readFileSync(path)), path);
  if (!r.ok) throw new Error(r.error);
  return r.image;
}

const HEAD = solid(10, 12, [200, 0, 0, 255]);
const HAIR = solid(4, 4, [0, 0, 250, 128]);

describe('adl export --portrait', () => {
  it.each(['png', 'tga'])('writes the 48 × 48 portrait as %s, HAIR over HEAD by their anchors', async (ext) => {
    const g = game('HEAD 5,6;HAIR 3,2;HAIR_FORE 0,0;BODY 0,0', { head: HEAD, hair: HAIR });
    const out = join(g.dir, `face.${ext}`);
    const r = await run(runExport, g.file, '--portrait', '-o', out);
    expect({ code: r.code, stdout: r.stdout }).toEqual({ code: 0, stdout: `${out}: portrait, 48 × 48, ${ext.toUpperCase()}\n` });
    expect(r.stderr).not.toContain('error');
    const img = read(out);
    expect([img.width, img.height]).toEqual([48, 48]);
    expect(pixel(img, 19, 18)).toEqual([200, 0, 0, 255]);
    // HAIR at (19 - (3 - 5), 18 - (2 - 6)) = (21, 22): translucent blue over the red head.
    expect(pixel(img, 21, 22)).toEqual([99, 0, 125, 255]);
    expect(pixel(img, 20, 22)).toEqual([200, 0, 0, 255]);
  });
  it('uses --assets with the same lookup as the sheet', async () => {
    const g = game('HEAD 5,6;BODY 0,0', {});
    const assets = join(g.dir, 'elsewhere');
    put(assets, 'kit_head.tga', encodePart(HEAD, 'png'));
    const out = join(g.dir, 'face.png');
    expect((await run(runExport, g.file, '--assets', assets, '--portrait', '-o', out)).code).toBe(0);
    expect(pixel(read(out), 28, 29)).toEqual([200, 0, 0, 255]);
  });
  it('no HEAD image: exit 1 with a message, nothing written (a HAIR image alone makes none)', async () => {
    const g = game('HEAD 5,6;HAIR 3,2;BODY 0,0', { hair: HAIR });
    const out = join(g.dir, 'face.png');
    const r = await run(runExport, g.file, '--portrait', '-o', out);
    expect(r.code).toBe(1);
    expect(r.stderr).toContain('no portrait: There is no HEAD image');
    expect(r.stderr).toContain('mods/test/sprites/kit/kit_head.tga');
    expect(existsSync(out)).toBe(false);
  });
  it('cannot be combined with --anim', async () => {
    const g = game('HEAD 5,6;BODY 0,0', { head: HEAD });
    expect((await run(runExport, g.file, '--portrait', '--anim', 'ANIM_RUN', '--frame', '1', '-o', join(g.dir, 'x.png'))).code).toBe(2);
  });
  it('a HAIR image without a HAIR entry: the sheet is still written, with the error said; the portrait is not', async () => {
    const g = game('HEAD 5,6;BODY 0,0', { head: HEAD, hair: HAIR });
    const sheet = join(g.dir, 'sheet.tga');
    const r = await run(runExport, g.file, '-o', sheet);
    expect(r.code).toBe(0);
    expect(existsSync(sheet)).toBe(true);
    expect(r.stderr).toMatch(/kit\.properties:4:1: error: HAIR has an image .* crashes when the player's sprite is created .*\[portrait-part-missing\]/);
    const face = await run(runExport, g.file, '--portrait', '-o', join(g.dir, 'face.png'));
    expect(face.code).toBe(1);
    expect(face.stderr).toContain('crashes when the player\'s sprite is created');
  });
});

describe('adl check --assets', () => {
  it('a HEAD image without a HEAD entry is an error only when the images are known', async () => {
    const g = game('BODY 0,0', { head: HEAD });
    const without = await run(runCheck, g.file);
    expect(without.code).toBe(0);
    expect(without.stdout).not.toContain('portrait-part-missing');
    const withAssets = await run(runCheck, '--assets', join(g.dir), g.file);
    expect(withAssets.code).toBe(1);
    expect(withAssets.stdout).toMatch(/kit\.properties:4:1: error: HEAD has an image \(mods\/test\/sprites\/kit\/kit_head\.tga\) but no BODYPARTS entry: the game crashes when the player's sprite is created/);
  });
  it('HAIR_FORE too; with every entry present nothing is said', async () => {
    const g = game('HEAD 5,6;BODY 0,0', { head: HEAD, hair_fore: HAIR });
    expect((await run(runCheck, `--assets=${g.dir}`, g.file)).stdout).toContain('error: HAIR_FORE has an image');
    const ok = game('HEAD 5,6;HAIR 1,1;HAIR_FORE 1,1;BODY 0,0', { head: HEAD, hair_fore: HAIR });
    expect(await run(runCheck, '--assets', ok.dir, ok.file)).toEqual({ code: 0, stdout: '', stderr: '' });
  });
  it('a missing assets folder is a usage problem', async () => {
    const g = game('HEAD 5,6;BODY 0,0', {});
    const r = await run(runCheck, '--assets', join(g.dir, 'nope'), g.file);
    expect(r.code).toBe(2);
    expect(r.stderr).toContain(join(g.dir, 'nope'));
    expect((await run(runCheck, g.file, '--assets')).code).toBe(2);
  });
});
