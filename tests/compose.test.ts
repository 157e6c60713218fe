import { describe, expect, it } from 'vitest';
import { blendOnto, composeFrame, visibleSpans } from '../src/adl/index.ts';
import { blankImage, type RgbaImage } from '../src/adl/index.ts';
import { loadAdl } from '../src/adl/index.ts';
import type { AdlModel } from '../src/adl/index.ts';
import { partImage, pixel, solid } from './fixtures/sheet/characters.ts';

type Rgba = [number, number, number, number];
const RED: Rgba = [255, 0, 0, 255];
const GREEN: Rgba = [0, 255, 0, 255];
const BLUE: Rgba = [0, 0, 255, 255];

/** A loaded model from ADL lines; SIZE 8,4 gives a 40 × 20 frame, ORIGINX 5. */
function model(...lines: string[]): AdlModel {
  const text = ['SPRITESHEET=t/t_', 'EXTENSION=.tga', 'CONFIG=SIZE 8,4;ORIGINX 5', ...lines].join('\n');
  const doc = loadAdl(text);
  const errors = doc.diagnostics.filter((d) => d.severity === 'error');
  expect(errors, JSON.stringify(errors)).toEqual([]);
  return doc.model;
}

const frame1 = { kind: 'animation', animation: 'ANIM_A', frame: 1 } as const;
const anim = (skeleton: string, frame = '') => [`SKELETON_S=${skeleton}`, 'ANIM_A=DELAY 1;ROW 1;SKELETON SKELETON_S', `ANIM_A_1=${frame}`];

/** Every pixel that is not transparent black, as "x,y". */
function painted(image: RgbaImage): string[] {
  const out: string[] = [];
  for (let y = 0; y < image.height; y++) {
    for (let x = 0; x < image.width; x++) if (pixel(image, x, y).some((v) => v !== 0)) out.push(`${x},${y}`);
  }
  return out;
}

describe('composeFrame geometry (ADL-ENGINE.md §4)', () => {
  it('puts a 1 × 1 part with anchor 0,0 at column originX + x, row frameHeight - 1 - y', () => {
    const m = model('BODYPARTS=P 0,0', ...anim('P 2,3'));
    const f = composeFrame(m, frame1, new Map([['P', solid(1, 1, RED)]]))!;
    expect([f.width, f.height]).toEqual([40, 20]);
    expect(painted(f)).toEqual(['7,16']); // 5 + 2, 20 - 1 - 3
    expect(pixel(f, 7, 16)).toEqual(RED);
  });

  it('puts the anchor pixel on the joint; y = 0 is the bottom row', () => {
    const img = solid(3, 2, GREEN);
    img.data.set(RED, (1 * 3 + 2) * 4); // the anchor pixel (2,1)
    const m = model('BODYPARTS=P 2,1', ...anim('P -4,0'));
    const f = composeFrame(m, frame1, new Map([['P', img]]))!;
    expect(pixel(f, 1, 19)).toEqual(RED); // 5 - 4, 20 - 1 - 0
    // Top-left at (1 - 2, 19 - 1): the image's left column falls outside the frame.
    expect(painted(f)).toEqual(['0,18', '1,18', '0,19', '1,19']);
  });

  it('reproduces the worked example: fofu LEG_REST_RIGHT in ANIM_RUN_2 goes to 23,57', () => {
    const m = model('BODYPARTS=LEG_REST_RIGHT 4,7', 'SKELETON_S=LEG_REST_RIGHT -2,7', 'ANIM_A=DELAY 1;ROW 1;SKELETON SKELETON_S',
      'ANIM_A_1=ALL 0,1;LEG_REST_RIGHT 0,-1');
    const fofu = { ...m, originX: 29, frameWidth: 80, frameHeight: 72 };
    const f = composeFrame(fofu, frame1, new Map([['LEG_REST_RIGHT', solid(1, 1, RED)]]))!;
    expect(painted(f)).toEqual(['23,57']);
  });

  it('paints the reversed skeleton: the first joint listed ends on top; BODYPARTS order is irrelevant', () => {
    const m = model('BODYPARTS=A 0,0;B 0,0;C 0,0', ...anim('B 0,0;C 0,0;A 0,0'));
    const images = new Map([['A', solid(1, 1, RED)], ['B', solid(1, 1, GREEN)], ['C', solid(1, 1, BLUE)]]);
    expect(pixel(composeFrame(m, frame1, images)!, 5, 19)).toEqual(GREEN);
    const m2 = model('BODYPARTS=C 0,0;B 0,0;A 0,0', ...anim('A 0,0;B 0,0;C 0,0'));
    expect(pixel(composeFrame(m2, frame1, images)!, 5, 19)).toEqual(RED);
  });

  it('adds ALL and per-joint moves cumulatively, in any order', () => {
    const m = model('BODYPARTS=P 0,0;Q 0,0', ...anim('P 0,0;Q 0,0', 'ALL 1,2;P 3,-1;ALL 0,1;P 1,1'));
    const f = composeFrame(m, frame1, new Map([['P', solid(1, 1, RED)], ['Q', solid(1, 1, GREEN)]]))!;
    expect(pixel(f, 5 + 5, 19 - 3)).toEqual(RED); // P: 1+3+0+1, 2-1+1+1
    expect(pixel(f, 5 + 1, 19 - 3)).toEqual(GREEN); // Q: ALL only
    expect(painted(f)).toHaveLength(2);
  });

  it('matches frame moves to joints in any case', () => {
    const m = model('BODYPARTS=P 0,0', ...anim('p 0,0', 'p 2,0'));
    expect(painted(composeFrame(m, frame1, new Map([['P', solid(1, 1, RED)]]))!)).toEqual(['7,19']);
  });

  it('hides a part moved by 0,-999', () => {
    const m = model('BODYPARTS=P 0,0;Q 0,0', ...anim('P 0,0;Q 1,0', 'P 0,-999'));
    const f = composeFrame(m, frame1, new Map([['P', solid(4, 4, RED)], ['Q', solid(1, 1, GREEN)]]))!;
    expect(painted(f)).toEqual(['6,19']);
  });

  it('clips a part at every frame edge', () => {
    // 3 × 3 parts centred on the four corners of the 40 × 20 frame.
    const m2 = model('BODYPARTS=P 1,1;Q 1,1;R 1,1;S 1,1', ...anim('P -5,19;Q 34,19;R -5,0;S 34,0'));
    const img = solid(3, 3, RED);
    const f = composeFrame(m2, frame1, new Map([['P', img], ['Q', img], ['R', img], ['S', img]]))!;
    expect(painted(f).sort()).toEqual(['0,0', '1,0', '0,1', '1,1', '38,0', '39,0', '38,1', '39,1',
      '0,18', '1,18', '0,19', '1,19', '38,18', '39,18', '38,19', '39,19'].sort());
  });

  it('draws nothing for a part wholly outside the frame, and for joints without BODYPARTS or image', () => {
    const m = model('BODYPARTS=P 0,0;Q 0,0;hat 0,0', ...anim('P 100,0;Q 0,0;HAT 1,1;HAIR 2,2'));
    const f = composeFrame(m, frame1, new Map([['P', solid(2, 2, RED)], ['hat', solid(1, 1, BLUE)]]))!;
    expect(painted(f)).toEqual([]);
  });

  it('anchors HELD_ITEM bottom-left with an item, ignoring the part anchor', () => {
    const m = model('BODYPARTS=HELD_ITEM 1,1', ...anim('HELD_ITEM 2,3'));
    const item = solid(2, 3, BLUE);
    const f = composeFrame(m, frame1, new Map(), { heldItem: item })!;
    // x = originX + px = 7, y = frameHeight - 1 - py - itemHeight = 20 - 1 - 3 - 3 = 13
    expect(painted(f)).toEqual(['7,13', '8,13', '7,14', '8,14', '7,15', '8,15']);
  });

  it('draws HELD_ITEM like any other part without an item', () => {
    const m = model('BODYPARTS=HELD_ITEM 1,1', ...anim('HELD_ITEM 2,3'));
    const f = composeFrame(m, frame1, new Map([['HELD_ITEM', solid(2, 2, GREEN)]]))!;
    expect(painted(f)).toEqual(['6,15', '7,15', '6,16', '7,16']); // anchor 1,1 on 7,16
    expect(painted(composeFrame(m, frame1, new Map())!)).toEqual([]);
  });

  it('composes a skeleton rest pose, and returns null for what cannot be built', () => {
    const m = model('BODYPARTS=P 0,0', ...anim('P 1,1', 'P 5,5'));
    expect(painted(composeFrame(m, { kind: 'skeleton', skeleton: 'SKELETON_S' }, new Map([['P', solid(1, 1, RED)]]))!)).toEqual(['6,18']);
    expect(composeFrame(m, { kind: 'skeleton', skeleton: 'SKELETON_X' }, new Map())).toBeNull();
    expect(composeFrame(m, { kind: 'animation', animation: 'ANIM_B', frame: 1 }, new Map())).toBeNull();
  });
});

describe('blendOnto: libGDX SourceOver, straight alpha, truncating division', () => {
  const blend = (dst: Rgba, src: Rgba): Rgba => {
    const d = solid(1, 1, dst);
    blendOnto(d, solid(1, 1, src), 0, 0);
    return pixel(d, 0, 0);
  };

  it('leaves the destination alone where the source alpha is 0, colour under it included', () => {
    expect(blend([10, 20, 30, 40], [200, 100, 50, 0])).toEqual([10, 20, 30, 40]);
    expect(blend([0, 0, 0, 0], [200, 100, 50, 0])).toEqual([0, 0, 0, 0]);
  });

  it('copies opaque pixels and anything onto a transparent pixel', () => {
    expect(blend([10, 20, 30, 128], [1, 2, 3, 255])).toEqual([1, 2, 3, 255]);
    expect(blend([50, 60, 70, 0], [200, 100, 50, 128])).toEqual([200, 100, 50, 128]);
  });

  it('blends translucent over opaque', () => {
    // da' = 255 - 255·100/255 = 155; a = 255; r = 255·155/255 = 155; b = 255·100/255 = 100
    expect(blend([255, 0, 0, 255], [0, 0, 255, 100])).toEqual([155, 0, 100, 255]);
  });

  it('blends translucent over translucent with truncation', () => {
    // da = 128, sa = 64: da·sa/255 = 32.1 → 32; da' = 96; a = 160
    // r = (200·96 + 11·64)/160 = 19904/160 = 124.4 → 124; g = (100·96 + 21·64)/160 = 68.4 → 68;
    // b = (50·96 + 31·64)/160 = 42.4 → 42
    expect(blend([200, 100, 50, 128], [11, 21, 31, 64])).toEqual([124, 68, 42, 160]);
    // da = 1, sa = 1: da·sa/255 → 0; da' = 1; a = 2; r = (255 + 0)/2 = 127.5 → 127
    expect(blend([255, 0, 9, 1], [0, 255, 0, 1])).toEqual([127, 127, 4, 2]);
    // da = 254, sa = 254: 254·254/255 = 253.0 → 253; da' = 1; a = 255; r = (10 + 20·254)/255 = 19.96 → 19
    expect(blend([10, 10, 10, 254], [20, 20, 20, 254])).toEqual([19, 19, 19, 255]);
  });

  it('blends a translucent part over a translucent part inside a frame', () => {
    const m = model('BODYPARTS=A 0,0;B 0,0', ...anim('A 0,0;B 0,0'));
    const f = composeFrame(m, frame1, new Map([['B', solid(1, 1, [200, 100, 50, 128])], ['A', solid(1, 1, [11, 21, 31, 64])]]))!;
    expect(pixel(f, 5, 19)).toEqual([124, 68, 42, 160]); // B first onto transparent (a copy), then A
  });

  it('clips at negative offsets and past the far edges', () => {
    const d = blankImage(3, 3);
    blendOnto(d, solid(2, 2, RED), -1, -1);
    blendOnto(d, solid(2, 2, GREEN), 2, 2);
    blendOnto(d, solid(2, 2, BLUE), 5, 0);
    expect(painted(d)).toEqual(['0,0', '2,2']);
  });

  it('gives the same result with or without spans, aligned or not, as a per-pixel reference', () => {
    for (let seed = 1; seed <= 40; seed++) {
      const src = partImage(seed, 3 + (seed % 7), 2 + (seed % 5), { translucent: 0.5, margin: seed % 3 });
      const base = partImage(seed + 100, 9, 8, { translucent: 0.6, margin: 0 });
      const x = (seed % 11) - 4, y = (seed % 9) - 3;
      const expected = { ...base, data: base.data.slice() };
      reference(expected, src, x, y);
      const plain = { ...base, data: base.data.slice() };
      blendOnto(plain, src, x, y);
      const fast = { ...base, data: base.data.slice() };
      blendOnto(fast, src, x, y, visibleSpans(src));
      // Byte offsets that are not multiples of 4 take the byte path.
      const buf = new Uint8Array(base.data.length + 1);
      buf.set(base.data, 1);
      const odd = { ...base, data: buf.subarray(1) };
      blendOnto(odd, src, x, y);
      expect(plain.data).toEqual(expected.data);
      expect(fast.data).toEqual(expected.data);
      expect(Array.from(odd.data)).toEqual(Array.from(expected.data));
    }
  });
});

describe('visibleSpans', () => {
  it('finds the first and last non-transparent column of each row', () => {
    const img = blankImage(5, 3);
    img.data[(0 * 5 + 1) * 4 + 3] = 9;
    img.data[(0 * 5 + 3) * 4 + 3] = 255;
    img.data[(2 * 5 + 4) * 4] = 200; // colour under alpha 0 does not count
    expect(Array.from(visibleSpans(img))).toEqual([1, 4, 5, 5, 5, 5]); // an empty row is [width, width)
  });
});

/** §4 blending, one pixel at a time, written from the text. */
function reference(dst: RgbaImage, src: RgbaImage, x: number, y: number): void {
  for (let sy = 0; sy < src.height; sy++) {
    for (let sx = 0; sx < src.width; sx++) {
      const dx = x + sx, dy = y + sy;
      if (dx < 0 || dy < 0 || dx >= dst.width || dy >= dst.height) continue;
      const [sr, sg, sb, sa] = pixel(src, sx, sy);
      if (sa === 0) continue;
      const [dr, dg, db, da] = pixel(dst, dx, dy);
      const daPrime = da - Math.floor((da * sa) / 255);
      const a = daPrime + sa;
      const c = (d: number, s: number) => Math.floor((d * daPrime + s * sa) / a);
      dst.data.set([c(dr, sr), c(dg, sg), c(db, sb), a], (dy * dst.width + dx) * 4);
    }
  }
}
