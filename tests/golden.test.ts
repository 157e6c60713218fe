// Golden tests: characters exported through `adl export` and compared with a second,
// deliberately naive implementation written from ADL-ENGINE.md §4–5 (per-pixel loops, no
// compose.ts, no sheet.ts), fed with part images of our own making.
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { decodeImage } from '../src/adl/index.ts';
import type { RgbaImage } from '../src/adl/index.ts';
import { loadAdl } from '../src/adl/index.ts';
import type { AdlModel } from '../src/adl/index.ts';
import { runExport } from '../src/cli/export.ts';
import { bigCharacter, partImage } from './fixtures/sheet/characters.ts';
import { encodePart, ENCODINGS, put } from './fixtures/sheet/files.ts';
import { character, characterNames } from './support/adl.ts';

type Px = [number, number, number, number];
type Picture = Px[][]; // rows of pixels, top row first

// ---- The naive reference, from the spec text ----------------------------------------------

/** §4: "if sa is 0 the destination is unchanged; otherwise da' = da - da*sa/255, …". */
function sourceOver(d: Px, s: Px): Px {
  const [dr, dg, db, da] = d;
  const [sr, sg, sb, sa] = s;
  if (sa === 0) return d;
  const daPrime = da - Math.trunc((da * sa) / 255);
  const a = daPrime + sa;
  return [Math.trunc((dr * daPrime + sr * sa) / a), Math.trunc((dg * daPrime + sg * sa) / a), Math.trunc((db * daPrime + sb * sa) / a), a];
}

function emptyPicture(w: number, h: number): Picture {
  return Array.from({ length: h }, () => Array.from({ length: w }, (): Px => [0, 0, 0, 0]));
}

function px(image: RgbaImage, x: number, y: number): Px {
  const o = (y * image.width + x) * 4;
  return [image.data[o]!, image.data[o + 1]!, image.data[o + 2]!, image.data[o + 3]!];
}

/** §4 steps 1–4 for one frame (or a rest pose when frame is null). */
function naiveFrame(model: AdlModel, skeletonName: string, moves: readonly { joint: string; dx: number; dy: number }[], images: Map<string, RgbaImage>): Picture {
  const w = model.frameWidth, h = model.frameHeight, originX = model.originX!;
  // 1. The skeleton's joints, reversed.
  const joints = model.skeletons.get(skeletonName)!.joints.map((j) => ({ name: j.name, x: j.x, y: j.y })).reverse();
  // 2. Moves left to right, cumulative.
  for (const m of moves) {
    for (const j of joints) {
      if (m.joint === 'ALL' || j.name === m.joint) {
        j.x += m.dx;
        j.y += m.dy;
        if (m.joint !== 'ALL') break;
      }
    }
  }
  // 3. Draw each joint with a BODYPARTS entry of exactly that name and an image.
  const frame = emptyPicture(w, h);
  for (const j of joints) {
    const part = [...model.parts].reverse().find((p) => p.name === j.name);
    const image = part ? images.get(part.name) : undefined;
    if (!part || !image) continue;
    const left = originX + j.x - part.anchorX;
    const top = h - 1 - j.y - part.anchorY;
    for (let iy = 0; iy < image.height; iy++) {
      for (let ix = 0; ix < image.width; ix++) {
        const fx = left + ix, fy = top + iy;
        if (fx < 0 || fy < 0 || fx >= w || fy >= h) continue; // 4. clipped to the frame
        frame[fy]![fx] = sourceOver(frame[fy]![fx]!, px(image, ix, iy));
      }
    }
  }
  return frame;
}

/** The sheet: frame n of ROW r at ((n-1)·w, (r-1)·h), each frame blended on in `order`. */
function naiveSheet(model: AdlModel, images: Map<string, RgbaImage>, order: string[]): Picture {
  const w = model.frameWidth, h = model.frameHeight;
  const sheet = emptyPicture(model.cols * w, model.rows * h);
  for (const key of order) {
    const cut = key.lastIndexOf('_');
    const anim = model.animations.get(key.slice(0, cut))!;
    const n = Number(key.slice(cut + 1));
    const frame = naiveFrame(model, anim.skeleton!, anim.frames.get(n)!.moves, images);
    for (let y = 0; y < h; y++) {
      for (let x = 0; x < w; x++) {
        const sx = (n - 1) * w + x, sy = (anim.row! - 1) * h + y;
        if (sy < 0 || sy >= sheet.length) continue;
        sheet[sy]![sx] = sourceOver(sheet[sy]![sx]!, frame[y]![x]!);
      }
    }
  }
  return sheet;
}

/** §5's TGA: header, B G R A bottom row first, 8 zero bytes, "TerrarumHappyTGA", 2E 00. */
function naiveTga(p: Picture): Uint8Array {
  const h = p.length, w = p[0]!.length;
  const bytes = [0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, w & 255, w >> 8, h & 255, h >> 8, 0x20, 0x08];
  for (let y = h - 1; y >= 0; y--) for (const [r, g, b, a] of p[y]!) bytes.push(b, g, r, a);
  bytes.push(0, 0, 0, 0, 0, 0, 0, 0, ...[...'TerrarumHappyTGA'].map((c) => c.charCodeAt(0)), 0x2e, 0x00);
  return new Uint8Array(bytes);
}

function toImage(p: Picture): RgbaImage {
  const h = p.length, w = p[0]!.length;
  const data = new Uint8Array(w * h * 4);
  p.forEach((row, y) => row.forEach((v, x) => data.set(v, (y * w + x) * 4)));
  return { width: w, height: h, data };
}

// ---- Running the exporter on a character ----------------------------------------------------

const tmp = mkdtempSync(join(tmpdir(), 'adl-golden-'));
afterAll(() => rmSync(tmp, { recursive: true, force: true }));
let caseNo = 0;

interface Character {
  dir: string;
  file: string;
  model: AdlModel;
  images: Map<string, RgbaImage>;
}

/** Writes the ADL and generated images for each part (in turn in every encoding); skips `missing`. */
function setUp(text: string, missing: string[] = []): Character {
  const dir = join(tmp, `c${++caseNo}`);
  const file = put(dir, 'character.properties', text);
  const model = loadAdl(text).model;
  const images = new Map<string, RgbaImage>();
  model.parts.forEach((part, i) => {
    if (missing.includes(part.name)) return;
    const image = partImage(caseNo * 100 + i, part.anchorX + 2 + (i % 4), part.anchorY + 2 + (i % 3), { translucent: 0.3, margin: i % 2 });
    images.set(part.name, image);
    put(join(dir, 'assets'), part.file, encodePart(image, ENCODINGS[i % ENCODINGS.length]!));
  });
  return { dir, file, model, images };
}

async function exportTo(c: Character, out: string, ...extra: string[]): Promise<{ code: number; stderr: string; bytes: Uint8Array | null }> {
  let stderr = '';
  const path = join(c.dir, out);
  const code = await runExport([c.file, '--assets', join(c.dir, 'assets'), '-o', path, ...extra], { stdout: () => {}, stderr: (s) => (stderr += s) });
  return { code, stderr, bytes: existsSync(path) ? new Uint8Array(readFileSync(path)) : null };
}

async function expectSheet(c: Character, order: string[]): Promise<void> {
  const expected = naiveSheet(c.model, c.images, order);
  const tga = await exportTo(c, 'sheet.tga');
  expect(tga.code, tga.stderr).toBe(0);
  expect(Buffer.from(tga.bytes!).equals(Buffer.from(naiveTga(expected)))).toBe(true);
  const png = await exportTo(c, 'sheet.png');
  expect(png.code).toBe(0);
  const decoded = decodeImage(png.bytes!);
  expect(decoded.ok && decoded.format).toBe('png');
  if (decoded.ok) expect(decoded.image).toEqual(toImage(expected));
}

/** Every frame in source order: enough wherever no two animations share a ROW. */
function plainOrder(model: AdlModel): string[] {
  return [...model.animations.values()].flatMap((a) => Array.from({ length: a.frameCount }, (_, i) => `${a.name}_${i + 1}`));
}

// ---- Test characters shaped like the game's (tests/fixtures/characters) --------------------------

describe('golden: the test characters with generated parts', () => {
  it.each(characterNames())('%s', async (name) => {
    const text = character(name);
    const doc = loadAdl(text);
    if (doc.refused) {
      expect(name).toBe('refused.properties'); // the only one the engine refuses
      const c = setUp(text);
      const r = await exportTo(c, 'sheet.tga');
      expect(r.code).toBe(1);
      expect(r.bytes).toBeNull();
      expect(r.stderr).toMatch(/error: .*\[missing-reserved-key\]/);
      return;
    }
    const rows = [...doc.model.animations.values()].map((a) => a.row);
    expect(new Set(rows).size).toBe(rows.length); // no shared ROW, so any frame order gives this sheet
    const c = setUp(text, ['HELD_ITEM']);
    await expectSheet(c, plainOrder(c.model));
    // Every frame alone, at frame size, and the rest pose.
    for (const anim of c.model.animations.values()) {
      for (let n = 1; n <= anim.frameCount; n++) {
        const r = await exportTo(c, `f.png`, '--anim', anim.name.toLowerCase(), '--frame', String(n));
        expect(r.code, r.stderr).toBe(0);
        const got = decodeImage(r.bytes!);
        expect(got.ok && got.image).toEqual(toImage(naiveFrame(c.model, anim.skeleton!, anim.frames.get(n)!.moves, c.images)));
      }
    }
    const rest = await exportTo(c, 'rest.tga', '--skeleton', 'skeleton_stand');
    expect(rest.code).toBe(0);
    expect(Buffer.from(rest.bytes!).equals(Buffer.from(naiveTga(naiveFrame(c.model, 'SKELETON_STAND', [], c.images))))).toBe(true);
    // Every frame goes through the exporter and the naive composer: tall's 96 x 114 frames take
    // a minute on a loaded two-core machine.
  }, 180000);
});

// ---- Characters of our own ----------------------------------------------------------------------

const DUO = `SPRITESHEET=sprites/mine/duo_
EXTENSION=.tga
CONFIG=SIZE 20,12;ORIGINX 14
BODYPARTS=BODY 4,6;HEAD 3,3;ARM 1,2;GLOW 2,2;HELD_ITEM 0,0;hat 1,1
SKELETON_STAND=HEAD 0,14;HAT 0,16;ARM -3,9;HELD_ITEM -4,6;BODY 0,6;GLOW 5,3
SKELETON_FLY=GLOW 0,20;BODY 0,10;ARM 4,10
# WALK and HOVER share ROW 1, RUN and IDLE ROW 2; SIT lies above the sheet; NOTE_5 widens it.
ANIM_WALK=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND
ANIM_WALK_0=ALL 5,5
ANIM_WALK_1=ALL 0,1;ARM 1,0
ANIM_WALK_2=ARM 0,-999
ANIM_WALK_3=ALL -20,0
ANIM_HOVER=DELAY 0.2;ROW 1;SKELETON SKELETON_FLY
ANIM_HOVER_1=ALL 3,0
ANIM_HOVER_2=GLOW 0,9
ANIM_RUN=DELAY 0.1;ROW 2;SKELETON SKELETON_FLY
ANIM_RUN_1=
ANIM_RUN_2=ALL 2,0;body 0,1
ANIM_RUN_3=BODY -1,-1;ALL 1,1;BODY 2,0
ANIM_RUN_4=GLOW 0,-999
ANIM_IDLE=DELAY 1;ROW 2;SKELETON SKELETON_STAND
ANIM_IDLE_1=ALL 1,0
ANIM_IDLE_2=HEAD 0,-1
ANIM_JUMP=DELAY 0.05;ROW 3;SKELETON SKELETON_STAND
ANIM_JUMP_1=
ANIM_JUMP_2=ALL 30,2
ANIM_SIT=DELAY 1;ROW 0;SKELETON SKELETON_STAND
ANIM_SIT_1=
NOTE_5=a stray key
`;
/** The engine's draw order for DUO, printed by a JVM (tests/jvm/HashOrder.java --sheet). */
const DUO_ORDER = ['ANIM_WALK_1', 'ANIM_IDLE_2', 'ANIM_WALK_3', 'ANIM_IDLE_1', 'ANIM_WALK_2', 'ANIM_SIT_1', 'ANIM_HOVER_2',
  'ANIM_HOVER_1', 'ANIM_RUN_2', 'ANIM_RUN_3', 'ANIM_RUN_4', 'ANIM_RUN_1', 'ANIM_JUMP_1', 'ANIM_JUMP_2'];

describe('golden: characters of our own', () => {
  it('shared rows, hidden and clipped parts, a stray key, a ROW above the sheet, translucent parts', async () => {
    const doc = loadAdl(DUO);
    expect(doc.refused).toBe(false);
    const c = setUp(DUO);
    expect([c.model.cols, c.model.rows, c.model.frameWidth, c.model.frameHeight]).toEqual([5, 3, 52, 28]);
    await expectSheet(c, DUO_ORDER);
    // Source order stacks rows 1 and 2 differently, so the order is really under test.
    expect(naiveSheet(c.model, c.images, plainOrder(c.model))).not.toEqual(naiveSheet(c.model, c.images, DUO_ORDER));
  });

  it('draws HELD_ITEM like other parts when it has an image', async () => {
    const c = setUp(DUO);
    expect(c.images.has('HELD_ITEM')).toBe(true);
    const r = await exportTo(c, 'walk1.tga', '--anim', 'ANIM_WALK', '--frame', '1');
    const walk = c.model.animations.get('ANIM_WALK')!;
    expect(Buffer.from(r.bytes!).equals(Buffer.from(naiveTga(naiveFrame(c.model, 'SKELETON_STAND', walk.frames.get(1)!.moves, c.images))))).toBe(true);
  });

  it('skips missing and unreadable images as the game does', async () => {
    const c = setUp(DUO, ['HEAD']);
    put(join(c.dir, 'assets'), 'sprites/mine/duo_glow.tga', new Uint8Array([0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 4, 0, 4, 0, 32, 8, 1, 2, 3]));
    c.images.delete('GLOW');
    const r = await exportTo(c, 'sheet.tga');
    expect(r.code).toBe(0);
    expect(r.stderr).toMatch(/warning: HEAD: no image at .*duo_head\.tga.*\[part-image-missing\]/);
    expect(r.stderr).toMatch(/warning: GLOW: the image .*duo_glow\.tga cannot be read \(truncated.*\[part-image-unreadable\]/);
    expect(Buffer.from(r.bytes!).equals(Buffer.from(naiveTga(naiveSheet(c.model, c.images, DUO_ORDER))))).toBe(true);
  });

  it('a larger generated character (6 rows × 7 frames × 9 parts)', async () => {
    const text = bigCharacter(6, 7, 9, 12);
    const c = setUp(text);
    await expectSheet(c, plainOrder(c.model));
  });
});
