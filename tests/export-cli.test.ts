import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { decodeImage } from '../src/adl/index.ts';
import type { RgbaImage } from '../src/adl/index.ts';
import { runExport } from '../src/cli/export.ts';
import { EXPORT_ADL } from './fixtures/export-kit.ts';
import { pixel, solid } from './fixtures/sheet/characters.ts';
import { encodePart, put } from './fixtures/sheet/files.ts';

const tmp = mkdtempSync(join(tmpdir(), 'adl-export-'));
afterAll(() => rmSync(tmp, { recursive: true, force: true }));
let n = 0;

// 40 × 20 frames, origin column 5; two animations, 3 frames wide, 2 rows: the export tests'
// character with HEAD anchored at its image's corner, so its solid colours land where counted.
const ADL = EXPORT_ADL.replace('HEAD 1,1;', 'HEAD 0,0;');
const RED = [255, 0, 0, 255] as const, GREEN = [0, 255, 0, 255] as const, BLUE = [0, 0, 255, 255] as const;

interface Run {
  code: number;
  stdout: string;
  stderr: string;
}

async function exp(...args: string[]): Promise<Run> {
  let stdout = '', stderr = '';
  const code = await runExport(args, { stdout: (s) => (stdout += s), stderr: (s) => (stderr += s) });
  return { code, stdout, stderr };
}

/** A game-like tree: DIR/chars/kit.properties and DIR/mods/test/sprites/kit/kit_*.tga. */
function game(text = ADL): { dir: string; file: string; sprites: string } {
  const dir = join(tmp, `g${++n}`);
  const file = put(dir, 'chars/kit.properties', text);
  const sprites = join(dir, 'mods/test/sprites/kit');
  put(sprites, 'kit_body.tga', encodePart(solid(1, 1, [...RED]), 'engine-tga'));
  put(sprites, 'kit_head.tga', encodePart(solid(1, 1, [...GREEN]), 'png')); // a PNG named .tga
  put(sprites, 'kit_tail.tga', encodePart(solid(1, 1, [...BLUE]), 'rle-tga-top-left'));
  return { dir, file, sprites };
}

function image(path: string): RgbaImage {
  const r = decodeImage(new Uint8Array(readFileSync(path)), path);
  if (!r.ok) throw new Error(r.error);
  return r.image;
}

describe('adl export: output', () => {
  it('writes the whole sheet as the engine\'s TGA, finding the assets folder above FILE', async () => {
    const g = game();
    const out = join(g.dir, 'kit.tga');
    const r = await exp(g.file, '-o', out);
    expect(r.code, r.stderr).toBe(0);
    expect(r.stderr).toBe('');
    expect(r.stdout).toContain('sheet, 120 × 40, TGA');
    const bytes = readFileSync(out);
    expect(bytes.subarray(bytes.length - 18).toString('latin1')).toBe('TerrarumHappyTGA.\0');
    const sheet = image(out);
    expect([sheet.width, sheet.height]).toEqual([120, 40]);
    expect(pixel(sheet, 5, 19)).toEqual(RED);
    expect(pixel(sheet, 5, 16)).toEqual(GREEN);
    expect(pixel(sheet, 3, 19)).toEqual(BLUE);
    expect(pixel(sheet, 40 + 6, 19)).toEqual(RED);
    expect(pixel(sheet, 80 + 7, 19)).toEqual(RED);
    expect(pixel(sheet, 5, 20 + 17)).toEqual(GREEN);
    expect(readdirSync(g.dir).filter((f) => f.endsWith('.tmp'))).toEqual([]);
  });

  it('writes a PNG for .png, and one frame with --anim (any case) and --frame', async () => {
    const g = game();
    const sheet = join(g.dir, 'kit.PNG');
    expect((await exp(g.file, '-o', sheet)).code).toBe(0);
    expect(readFileSync(sheet).subarray(1, 4).toString()).toBe('PNG');
    expect(image(sheet).width).toBe(120);
    const frame = join(g.dir, 'run2.png');
    const r = await exp(g.file, '--anim', 'anim_run', '--frame', '2', '-o', frame);
    expect(r.code, r.stderr).toBe(0);
    expect(r.stdout).toContain('ANIM_RUN frame 2, 40 × 20');
    const f = image(frame);
    expect([f.width, f.height]).toEqual([40, 20]);
    expect(pixel(f, 6, 19)).toEqual(RED);
  });

  it('writes a skeleton\'s rest pose with --skeleton, and accepts --opt=value', async () => {
    const g = game();
    const out = join(g.dir, 'rest.tga');
    const r = await exp(g.file, '--skeleton=skeleton_stand', `--out=${out}`, `--assets=${g.dir}`);
    expect(r.code, r.stderr).toBe(0);
    expect(r.stdout).toContain('SKELETON_STAND rest pose, 40 × 20');
    expect(pixel(image(out), 5, 16)).toEqual(GREEN);
  });

  it('prints --help', async () => {
    const r = await exp('--help');
    expect(r.code).toBe(0);
    expect(r.stdout).toContain('usage: adl export');
  });
});

describe('adl export: part images', () => {
  it('warns once per missing or unreadable image, with its expected path, and skips the part', async () => {
    const g = game();
    rmSync(join(g.sprites, 'kit_head.tga'));
    put(g.sprites, 'kit_tail.tga', 'not an image');
    const out = join(g.dir, 'kit.tga');
    const r = await exp(g.file, '--assets', g.dir, '-o', out);
    expect(r.code).toBe(0);
    const lines = r.stderr.trim().split('\n');
    expect(lines).toHaveLength(2);
    expect(lines[0]).toBe(`${g.file}:4:20: warning: HEAD: no image at ${join(g.sprites, 'kit_head.tga')}; the game skips this part. [part-image-missing]`);
    expect(lines[1]).toMatch(new RegExp(`^${g.file}:4:29: warning: TAIL: the image ${join(g.sprites, 'kit_tail.tga')} cannot be read \\(.+\\); the game skips this part\\. \\[part-image-unreadable\\]$`));
    const sheet = image(out);
    expect(pixel(sheet, 5, 19)).toEqual(RED);
    expect(pixel(sheet, 5, 16)).toEqual([0, 0, 0, 0]);
    expect(pixel(sheet, 3, 19)).toEqual([0, 0, 0, 0]);
  });

  it('falls back to the bare file name directly inside DIR', async () => {
    const g = game();
    const flat = join(g.dir, 'flat');
    mkdirSync(flat);
    put(flat, 'kit_head.tga', encodePart(solid(1, 1, [...BLUE]), 'tga-bottom-up'));
    const out = join(g.dir, 'kit.tga');
    const r = await exp(g.file, '--assets', flat, '-o', out);
    expect(r.code).toBe(0);
    expect(r.stderr).toContain(`no image at ${join(flat, 'mods/test/sprites/kit/kit_body.tga')}`);
    expect(r.stderr).not.toContain('HEAD');
    expect(pixel(image(out), 5, 16)).toEqual(BLUE);
  });

  it('uses FILE\'s folder when no folder above holds SPRITESHEET\'s folder', async () => {
    const dir = join(tmp, `lone${++n}`);
    const file = put(dir, 'kit.properties', ADL);
    put(dir, 'kit_body.tga', encodePart(solid(1, 1, [...RED]), 'png'));
    const out = join(dir, 'kit.tga');
    const r = await exp(file, '-o', out);
    expect(r.code).toBe(0);
    expect(r.stderr.trim().split('\n')).toHaveLength(2); // HEAD and TAIL
    expect(pixel(image(out), 5, 19)).toEqual(RED);
  });

  it('treats a folder in place of an image as unreadable', async () => {
    const g = game();
    rmSync(join(g.sprites, 'kit_body.tga'));
    mkdirSync(join(g.sprites, 'kit_body.tga'));
    const r = await exp(g.file, '-o', join(g.dir, 'kit.tga'));
    expect(r.code).toBe(0);
    expect(r.stderr).toMatch(/BODY: the image .* cannot be read \(it is a folder/);
  });
});

describe('adl export: exit status', () => {
  it('is 1 for an ADL the game refuses, printing its errors and writing nothing', async () => {
    const g = game(ADL.replace('ANIM_RUN_2=ALL 1,0\n', ''));
    const out = join(g.dir, 'kit.tga');
    const r = await exp(g.file, '-o', out);
    expect(r.code).toBe(1);
    expect(r.stderr).toMatch(/kit\.properties:\d+:\d+: error: .*\[frame-missing\]/);
    expect(existsSync(out)).toBe(false);
  });

  it('is 1 when no sheet can be built (every ROW below 1)', async () => {
    const g = game(ADL.replace('ROW 1', 'ROW 0').replace('ROW 2', 'ROW -1'));
    const r = await exp(g.file, '-o', join(g.dir, 'kit.tga'));
    expect(r.code).toBe(1);
    expect(r.stderr).toMatch(/no sheet can be built.*ROW is below 1/);
  });

  it.each([
    [[], /no ADL file/],
    [['a.properties'], /no output file/],
    [['a.properties', '-o', 'x.bmp'], /must end in \.tga or \.png/],
    [['a.properties', '-o', 'x.tga', '--anim', 'ANIM_RUN'], /--anim and --frame go together/],
    [['a.properties', '-o', 'x.tga', '--frame', '1'], /--anim and --frame go together/],
    [['a.properties', '-o', 'x.tga', '--anim', 'A', '--frame', '1', '--skeleton', 'S'], /cannot be combined/],
    [['a.properties', '-o', 'x.tga', '--anim', 'A', '--frame', '1.5'], /whole number/],
    [['a.properties', '-o', 'x.tga', '--bogus'], /unknown option --bogus/],
    [['a.properties', 'b.properties', '-o', 'x.tga'], /one ADL file at a time/],
    [['a.properties', '-o', 'x.tga', '-o', 'y.tga'], /given twice/],
    [['a.properties', '-o'], /-o needs a value/],
  ])('is 2 for bad usage: %j', async (args, message) => {
    const r = await exp(...args);
    expect(r.code).toBe(2);
    expect(r.stderr).toMatch(message);
  });

  it('is 2 for an unknown animation, skeleton or a frame out of range', async () => {
    const g = game();
    const out = join(g.dir, 'x.tga');
    expect((await exp(g.file, '-o', out, '--anim', 'ANIM_FLY', '--frame', '1')).stderr).toMatch(/no animation ANIM_FLY; the file has ANIM_RUN, ANIM_IDLE/);
    for (const frame of ['0', '4']) {
      const r = await exp(g.file, '-o', out, '--anim', 'ANIM_RUN', '--frame', frame);
      expect(r.code).toBe(2);
      expect(r.stderr).toMatch(/ANIM_RUN has frames 1 to 3/);
    }
    const s = await exp(g.file, '-o', out, '--skeleton', 'SKELETON_FLY');
    expect(s.code).toBe(2);
    expect(s.stderr).toMatch(/no skeleton SKELETON_FLY/);
    expect(existsSync(out)).toBe(false);
  });

  it('is 2 for I/O problems: unreadable FILE, missing assets folder, unwritable OUT', async () => {
    const g = game();
    expect((await exp(join(g.dir, 'nope.properties'), '-o', join(g.dir, 'x.tga'))).code).toBe(2);
    const noAssets = await exp(g.file, '--assets', join(g.dir, 'nowhere'), '-o', join(g.dir, 'x.tga'));
    expect(noAssets.code).toBe(2);
    expect(noAssets.stderr).toMatch(/assets folder .* does not exist/);
    const noDir = await exp(g.file, '-o', join(g.dir, 'no/such/dir/x.tga'));
    expect(noDir.code).toBe(2);
    expect(noDir.stderr).toMatch(/cannot write/);
    expect(existsSync(join(g.dir, 'x.tga'))).toBe(false);
  });
});

describe('the real CLI: node bin/adl.mjs export', () => {
  const bin = join(import.meta.dirname, '..', 'bin', 'adl.mjs');
  it('writes the sheet and exits 0; exits 1 for a refused file and 2 for bad usage', () => {
    const g = game();
    const out = join(g.dir, 'cli.png');
    const stdout = execFileSync(process.execPath, [bin, 'export', g.file, '-o', out], { encoding: 'utf8' });
    expect(stdout).toContain('sheet, 120 × 40, PNG');
    expect(pixel(image(out), 5, 19)).toEqual(RED);
    const bad = put(g.dir, 'bad.properties', 'SPRITESHEET=a\nEXTENSION=.tga\n');
    expect(spawnSync(process.execPath, [bin, 'export', bad, '-o', join(g.dir, 'bad.tga')]).status).toBe(1);
    expect(spawnSync(process.execPath, [bin, 'export', g.file]).status).toBe(2);
  });
});
