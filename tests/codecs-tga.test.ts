import { describe, expect, it } from 'vitest';
import { decodeTga, encodeTga, ImageDecodeError } from '../src/adl/index.ts';
import type { RgbaImage } from '../src/adl/index.ts';
import { fileOrder, writeTga, type TgaSpec } from './fixtures/codecs/tga-writer.ts';

type Px = [number, number, number, number];
const W = 5;
const H = 3;

/** A 5 × 3 test picture, top row first: distinct colours, a run crossing rows 0→1, alpha 0 with colour. */
function picture(): Px[] {
  const px: Px[] = [];
  for (let i = 0; i < W * H; i++) {
    px.push([(i * 37 + 11) & 255, (i * 53 + 7) & 255, (i * 91 + 3) & 255, [255, 0, 128, 1, 254][i % 5]!]);
  }
  for (let i = 5; i < 10; i++) px[i] = [...px[4]!];
  px[12] = [30, 20, 10, 0];
  return px;
}

const e5 = (v: number) => Math.floor((v * 255) / 31);
const le16 = (v: number) => [v & 255, v >> 8];

type Kind = 'bgra' | 'bgr' | 'rgb16' | 'grey' | 'greyAlpha';
const BITS: Record<Kind, number> = { bgra: 32, bgr: 24, rgb16: 16, grey: 8, greyAlpha: 16 };

/** The stored bytes of a logical pixel and what stb decodes them to. */
function store(kind: Kind, [r, g, b, a]: Px): { stored: number[]; rgba: Px } {
  switch (kind) {
    case 'bgra': return { stored: [b, g, r, a], rgba: [r, g, b, a] };
    case 'bgr': return { stored: [b, g, r], rgba: [r, g, b, 255] };
    case 'rgb16': {
      // The attribute bit varies with the pixel: stb ignores it, so everything is opaque.
      const v = ((a & 1) << 15) | ((r >> 3) << 10) | ((g >> 3) << 5) | (b >> 3);
      return { stored: le16(v), rgba: [e5(r >> 3), e5(g >> 3), e5(b >> 3), 255] };
    }
    case 'grey': return { stored: [r], rgba: [r, r, r, 255] };
    case 'greyAlpha': return { stored: [r, a], rgba: [r, r, r, a] };
  }
}

interface Built { spec: TgaSpec; expected: Px[] }

function trueColour(kind: Kind, rle: boolean, topLeft: boolean, id: boolean, bits = BITS[kind]): Built {
  const pic = picture();
  const grey = kind === 'grey' || kind === 'greyAlpha';
  const stored = pic.map((p) => store(kind, p));
  return {
    spec: {
      imageType: ((grey ? 3 : 2) + (rle ? 8 : 0)) as TgaSpec['imageType'],
      width: W, height: H, bpp: bits,
      descriptor: (topLeft ? 0x20 : 0) | (kind === 'bgra' ? 8 : 0),
      id: id ? new Uint8Array([1, 2, 3, 4, 5, 6, 7]) : undefined,
      pixels: fileOrder(stored.map((s) => s.stored), W, H, topLeft),
    },
    expected: stored.map((s) => s.rgba),
  };
}

function colourMapped(mapKind: Kind, indexBits: 8 | 16, rle: boolean, topLeft: boolean, id: boolean): Built {
  const pic = picture();
  const keys = [...new Set(pic.map((p) => p.join()))];
  const entries = keys.map((k) => store(mapKind, k.split(',').map(Number) as Px));
  const index = pic.map((p) => keys.indexOf(p.join()));
  return {
    spec: {
      imageType: rle ? 9 : 1,
      width: W, height: H, bpp: indexBits,
      descriptor: topLeft ? 0x20 : 0,
      id: id ? new Uint8Array([9, 9, 9]) : undefined,
      map: { bits: mapKind === 'rgb16' ? 16 : BITS[mapKind], entries: entries.map((e) => e.stored) },
      pixels: fileOrder(index.map((i) => (indexBits === 8 ? [i] : le16(i))), W, H, topLeft),
    },
    expected: index.map((i) => entries[i]!.rgba),
  };
}

function pixels(img: RgbaImage): Px[] {
  const out: Px[] = [];
  for (let i = 0; i < img.width * img.height; i++) out.push([...img.data.subarray(i * 4, i * 4 + 4)] as Px);
  return out;
}

function expectDecodes({ spec, expected }: Built): void {
  const img = decodeTga(writeTga(spec));
  expect([img.width, img.height]).toEqual([spec.width, spec.height]);
  expect(pixels(img)).toEqual(expected);
}

const layouts = [false, true].flatMap((rle) => [false, true].flatMap((topLeft) => [false, true].map((id) => ({ rle, topLeft, id }))));
const name = (l: { rle: boolean; topLeft: boolean; id: boolean }) =>
  `${l.rle ? 'RLE' : 'plain'}, ${l.topLeft ? 'top-left' : 'bottom-left'} origin${l.id ? ', with image ID' : ''}`;

describe('encodeTga: progress', () => {
  it('tells the rows done every 256 rows and at the end, and writes the same bytes', () => {
    const image = { width: 5, height: 600, data: new Uint8Array(5 * 600 * 4).map((_, k) => k & 255) };
    const steps: [number, number][] = [];
    expect(encodeTga(image, (done, total) => steps.push([done, total]))).toEqual(encodeTga(image));
    expect(steps).toEqual([[256, 600], [512, 600], [600, 600]]);
  });
});

describe('decodeTga: true-colour and grey (types 2, 3, 10, 11)', () => {
  for (const kind of ['bgra', 'bgr', 'rgb16', 'grey', 'greyAlpha'] as Kind[]) {
    for (const l of layouts) {
      it(`${kind} ${BITS[kind]}-bit, ${name(l)}`, () => expectDecodes(trueColour(kind, l.rle, l.topLeft, l.id)));
    }
  }
  it('15-bit pixels decode like 16-bit ones (5-5-5)', () => {
    expectDecodes(trueColour('rgb16', false, false, false, 15));
    expectDecodes(trueColour('rgb16', true, true, false, 15));
  });
});

describe('decodeTga: colour-mapped (types 1, 9)', () => {
  for (const mapKind of ['bgra', 'bgr', 'rgb16', 'grey'] as Kind[]) {
    for (const indexBits of [8, 16] as const) {
      for (const l of layouts) {
        it(`${BITS[mapKind]}-bit map entries (${mapKind}), ${indexBits}-bit indices, ${name(l)}`, () =>
          expectDecodes(colourMapped(mapKind, indexBits, l.rle, l.topLeft, l.id)));
      }
    }
  }
  it('15-bit map entries', () => {
    const b = colourMapped('rgb16', 8, false, false, false);
    b.spec.map!.bits = 15;
    expectDecodes(b);
  });
});

const one = (spec: Partial<TgaSpec> & Pick<TgaSpec, 'pixels'>) =>
  decodeTga(writeTga({ imageType: 2, width: spec.pixels.length, height: 1, bpp: 32, descriptor: 8, ...spec }));

describe('decodeTga: stb_image details', () => {
  it('keeps colour under alpha 0 (B,G,R,A 10,20,30,0 → R,G,B,A 30,20,10,0)', () => {
    expect([...one({ pixels: [[10, 20, 30, 0]] }).data]).toEqual([30, 20, 10, 0]);
    expect([...one({ imageType: 10, pixels: [[10, 20, 30, 0], [10, 20, 30, 0]] }).data]).toEqual([30, 20, 10, 0, 30, 20, 10, 0]);
  });
  it('ignores the right-to-left bit, as stb does', () => {
    expect([...one({ descriptor: 0x18, pixels: [[1, 2, 3, 4], [5, 6, 7, 8]] }).data]).toEqual([3, 2, 1, 4, 7, 6, 5, 8]);
  });
  it('expands 5-bit channels as (v * 255) / 31 and ignores the 16-bit attribute bit', () => {
    const img = one({ bpp: 16, pixels: [le16(0x8000 | (31 << 10) | (16 << 5) | 1), le16(0)] });
    expect([...img.data]).toEqual([255, 131, 8, 255, 0, 0, 0, 255]);
  });
  it('reads the stored bit depth, not the image type (type 2 with 8 bits is grey, type 3 with 24 is RGB)', () => {
    expect([...one({ bpp: 8, pixels: [[77]] }).data]).toEqual([77, 77, 77, 255]);
    expect([...one({ imageType: 3, bpp: 24, pixels: [[1, 2, 3]] }).data]).toEqual([3, 2, 1, 255]);
  });
  it('uses entry 0 for an index past the end of the colour map', () => {
    const img = one({ imageType: 1, bpp: 8, map: { bits: 24, entries: [[1, 2, 3], [4, 5, 6]] }, pixels: [[1], [2], [200]] });
    expect([...img.data]).toEqual([6, 5, 4, 255, 3, 2, 1, 255, 3, 2, 1, 255]);
  });
  it('skips "first entry" bytes before the colour map and indexes it from 0, as stb does', () => {
    const img = one({ imageType: 1, bpp: 8, map: { bits: 24, entries: [[1, 2, 3], [4, 5, 6]], first: 3 }, pixels: [[0], [1]] });
    expect([...img.data]).toEqual([3, 2, 1, 255, 6, 5, 4, 255]);
  });
  it('cuts an RLE packet that runs past the last pixel and ignores trailing bytes', () => {
    const head = writeTga({ imageType: 10, width: 2, height: 1, bpp: 24, pixels: [] });
    const bytes = new Uint8Array([...head, 0x85, 9, 8, 7, 0x00, 1, 1, 1, 0xff]);
    expect([...decodeTga(bytes).data]).toEqual([7, 8, 9, 255, 7, 8, 9, 255]);
  });
  it('lets RLE packets cross rows', () => {
    const head = writeTga({ imageType: 10, width: 2, height: 2, bpp: 24, descriptor: 0x20, pixels: [] });
    const bytes = new Uint8Array([...head, 0x00, 1, 2, 3, 0x81, 4, 5, 6, 0x00, 7, 8, 9]);
    expect([...decodeTga(bytes).data]).toEqual([3, 2, 1, 255, 6, 5, 4, 255, 6, 5, 4, 255, 9, 8, 7, 255]);
  });
});

function decodeError(bytes: Uint8Array): string {
  try {
    decodeTga(bytes);
  } catch (e) {
    expect(e).toBeInstanceOf(ImageDecodeError);
    return (e as Error).message;
  }
  throw new Error('expected decodeTga to fail');
}

describe('decodeTga: broken files', () => {
  const sheet = writeTga(trueColour('bgra', false, false, false).spec);
  const rle = writeTga(trueColour('bgra', true, false, false).spec);

  it('refuses truncated pixel data, saying how far it got', () => {
    expect(decodeError(sheet.subarray(0, 18 + 4 * 7 + 2))).toBe('truncated: the file ends after 7 of 15 pixels');
    expect(decodeError(sheet.subarray(0, 18))).toBe('truncated: the file ends after 0 of 15 pixels');
    expect(decodeError(sheet.subarray(0, sheet.length - 1))).toBe('truncated: the file ends after 14 of 15 pixels');
  });
  it('refuses truncated RLE data at every cut point', () => {
    for (let cut = 18; cut < rle.length; cut++) {
      expect(decodeError(rle.subarray(0, cut))).toMatch(/^truncated: the file ends after \d+ of 15 pixels$/);
    }
    expect(decodeError(rle.subarray(0, 18))).toBe('truncated: the file ends after 0 of 15 pixels');
  });
  it('refuses a truncated header or colour map', () => {
    expect(decodeError(sheet.subarray(0, 10))).toBe('truncated: the file is 10 bytes, shorter than a TGA header (18 bytes)');
    const mapped = writeTga(colourMapped('bgra', 8, false, false, false).spec);
    expect(decodeError(mapped.subarray(0, 25))).toBe('truncated: the file ends inside the TGA colour map');
  });
  it('refuses a 60000 × 60000 header from the header alone (a 30-byte file)', () => {
    const bytes = new Uint8Array(30);
    bytes.set(writeTga({ imageType: 2, width: 60000, height: 60000, bpp: 32, pixels: [] }));
    const t = performance.now();
    expect(decodeError(bytes)).toBe('image is 60000 × 60000; the limit is 8192 × 8192');
    expect(performance.now() - t).toBeLessThan(50);
    expect(decodeError(writeTga({ imageType: 2, width: 5000, height: 5000, bpp: 32, pixels: [] })))
      .toBe('image is 5000 × 5000 (25000000 pixels); the limit is 16777216 pixels');
  });
  it('explains headers the game refuses', () => {
    const bad = (patch: Record<number, number>) => {
      const b = sheet.slice();
      for (const [k, v] of Object.entries(patch)) b[Number(k)] = v;
      return decodeError(b);
    };
    expect(bad({ 2: 4 })).toBe('TGA image type 4 is not supported (the game reads types 1, 2, 3, 9, 10 and 11)');
    expect(bad({ 1: 2 })).toBe('not a TGA image (colour-map type 2 is not 0 or 1)');
    expect(bad({ 2: 1 })).toBe('TGA image type 1 is colour-mapped but the file has no colour map');
    expect(bad({ 1: 1, 7: 24 })).toBe('TGA image type 2 with a colour map is not supported by the game (only types 1 and 9 may have one)');
    expect(bad({ 16: 12 })).toBe('TGA with 12 bits per pixel is not supported (8, 15, 16, 24 or 32)');
    expect(bad({ 12: 0, 13: 0 })).toBe('the TGA header says the image is 0 × 3 pixels; it must be at least 1 × 1');
    expect(bad({ 1: 1, 2: 1, 7: 24, 16: 24 })).toBe('colour-mapped TGA with 24-bit indices is not supported (8 or 16)');
    expect(bad({ 1: 1, 2: 1, 7: 12, 16: 8 })).toBe('TGA colour-map entries of 12 bits are not supported (8, 15, 16, 24 or 32)');
    expect(bad({ 1: 1, 2: 1, 7: 24, 16: 8 })).toBe('the TGA colour map is empty');
  });
});

describe('encodeTga', () => {
  it('writes the engine sheet bytes exactly (2 × 2)', () => {
    const img = { width: 2, height: 2, data: new Uint8Array([1, 2, 3, 4, 5, 6, 7, 0, 9, 10, 11, 12, 13, 14, 15, 255]) };
    expect([...encodeTga(img)]).toEqual([
      0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x00, 0x00, 0, 0, 0, 0, 2, 0, 2, 0, 0x20, 0x08,
      11, 10, 9, 12, 15, 14, 13, 255, // bottom row first, B G R A
      3, 2, 1, 4, 7, 6, 5, 0, // colour kept under alpha 0
      0, 0, 0, 0, 0, 0, 0, 0, ...[...'TerrarumHappyTGA'].map((c) => c.charCodeAt(0)), 0x2e, 0x00,
    ]);
  });
  it('round-trips through decodeTga exactly, colour under alpha 0 included', () => {
    for (const [w, h] of [[1, 1], [7, 3], [64, 33]] as const) {
      const data = new Uint8Array(w * h * 4);
      for (let i = 0; i < data.length; i++) data[i] = (i * 2654435761) >>> 24;
      for (let i = 3; i < data.length; i += 12) data[i] = 0;
      const back = decodeTga(encodeTga({ width: w, height: h, data }));
      expect(back.width).toBe(w);
      expect(back.height).toBe(h);
      expect(back.data).toEqual(data);
    }
  });
  it('refuses sizes a TGA cannot hold and data of the wrong length', () => {
    expect(() => encodeTga({ width: 0, height: 0, data: new Uint8Array(0) })).toThrow(RangeError);
    expect(() => encodeTga({ width: 70000, height: 1, data: new Uint8Array(280000) })).toThrow(RangeError);
    expect(() => encodeTga({ width: 2, height: 2, data: new Uint8Array(15) })).toThrow(RangeError);
  });
});
