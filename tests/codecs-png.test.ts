import { deflateSync } from 'node:zlib';
import { decode as fastPngDecode, encode as fastPngEncode } from 'fast-png';
import { describe, expect, it } from 'vitest';
import { decodePng, encodePng, ImageDecodeError } from '../src/adl/index.ts';
import type { RgbaImage } from '../src/adl/index.ts';
import { CHANNELS, pngChunk, writePng, type ColorType, type PngSpec } from './fixtures/codecs/png-writer.ts';

type Px = [number, number, number, number];

/** Deterministic samples in [0, 2^depth): plenty of variety, all extremes present. */
function sampleAt(i: number, k: number, depth: number): number {
  const max = 2 ** depth - 1;
  if (i === 0) return 0;
  if (i === 1) return max;
  return (((i * 2654435761 + k * 40503) >>> 7) ^ (i * 31 + k)) % (max + 1);
}

/** What stb_image turns one sample into, computed the long way. */
const to8 = (v: number, depth: number) => (depth === 16 ? Math.floor(v / 256) : Math.round((v * 255) / (2 ** depth - 1)));

const PALETTE: [number, number, number][] = Array.from({ length: 256 }, (_, i) => [i, (i * 7) & 255, 255 - i]);

function build(colorType: ColorType, depth: PngSpec['depth'], w: number, h: number, interlace: boolean): { spec: PngSpec; expected: Px[] } {
  const ch = CHANNELS[colorType];
  const samples: number[][] = [];
  for (let i = 0; i < w * h; i++) samples.push(Array.from({ length: ch }, (_, k) => sampleAt(i, k, depth)));
  if (colorType === 3) {
    const n = Math.min(2 ** depth, 20);
    const palette = PALETTE.slice(0, n);
    const trns = [0, 77, 255, 0].slice(0, Math.min(4, n)); // shorter than the palette: the rest opaque
    samples.forEach((s, i) => (s[0] = i % n));
    const expected = samples.map(([idx]): Px => [...palette[idx!]!, trns[idx!] ?? 255]);
    return { spec: { width: w, height: h, colorType, depth, interlace, samples, palette, trns, filter: 'cycle' }, expected };
  }
  const expected = samples.map((s): Px => {
    const c = s.map((v) => to8(v, depth));
    if (ch === 1) return [c[0]!, c[0]!, c[0]!, 255];
    if (ch === 2) return [c[0]!, c[0]!, c[0]!, c[1]!];
    return [c[0]!, c[1]!, c[2]!, ch === 4 ? c[3]! : 255];
  });
  return { spec: { width: w, height: h, colorType, depth, interlace, samples, filter: 'cycle' }, expected };
}

function pixels(img: RgbaImage): Px[] {
  return Array.from({ length: img.width * img.height }, (_, i) => [...img.data.subarray(i * 4, i * 4 + 4)] as Px);
}

const COMBOS: [ColorType, PngSpec['depth'][]][] = [
  [0, [1, 2, 4, 8, 16]], [2, [8, 16]], [3, [1, 2, 4, 8]], [4, [8, 16]], [6, [8, 16]],
];
const NAMES = { 0: 'grey', 2: 'RGB', 3: 'palette', 4: 'grey+alpha', 6: 'RGBA' };

describe('decodePng: every colour type and bit depth, plain and Adam7', () => {
  for (const [ct, depths] of COMBOS) {
    for (const depth of depths) {
      for (const interlace of [false, true]) {
        it(`${NAMES[ct]} ${depth}-bit${interlace ? ', interlaced' : ''}`, () => {
          for (const [w, h] of [[13, 11], [1, 1], [3, 2], [9, 17]]) {
            const { spec, expected } = build(ct, depth, w!, h!, interlace);
            const img = decodePng(writePng(spec));
            expect([img.width, img.height]).toEqual([w, h]);
            expect(pixels(img)).toEqual(expected);
          }
        });
      }
    }
  }
});

describe('encodePng: a large image in bands', () => {
  it('tells the rows done after each band, and the bands make the same pixels', () => {
    // 1024 × 1024 RGBA: 4 MB of filtered rows, compressed about 1 MB at a time.
    const w = 1024, h = 1024;
    const data = new Uint8Array(w * h * 4);
    for (let i = 0; i < data.length; i++) data[i] = (i & 3) === 3 ? (i >> 12) & 255 : (Math.imul(i, 2654435761) >>> 27) + ((i >> 14) & 63);
    const steps: [number, number][] = [];
    const png = encodePng({ width: w, height: h, data }, (done, total) => steps.push([done, total]));
    expect(steps.length).toBeGreaterThanOrEqual(4);
    expect(steps[steps.length - 1]).toEqual([h, h]);
    for (let i = 1; i < steps.length; i++) expect(steps[i]![0]).toBeGreaterThan(steps[i - 1]![0]);
    const back = decodePng(png);
    expect(back.width).toBe(w);
    expect(Buffer.from(back.data).equals(Buffer.from(data))).toBe(true);
    // As an independent decoder reads it.
    expect(Buffer.from(fastPngDecode(png).data as Uint8Array).equals(Buffer.from(data))).toBe(true);
  });

  it('tells one step for a small image, whose bytes are those of one deflate', () => {
    const steps: number[] = [];
    const small = { width: 3, height: 2, data: new Uint8Array(24).fill(7) };
    expect(encodePng(small, (done) => steps.push(done))).toEqual(encodePng(small));
    expect(steps).toEqual([2]);
  });
});

describe('decodePng: stb_image details', () => {
  it('turns 16-bit samples into 8 bits with >> 8 (0x12FF → 0x12, not rounded)', () => {
    const img = decodePng(writePng({ width: 1, height: 1, colorType: 6, depth: 16, samples: [[0x12ff, 0x0080, 0xffff, 0x00ff]] }));
    expect([...img.data]).toEqual([0x12, 0x00, 0xff, 0x00]);
  });
  it('keeps colour under alpha 0 (RGBA, grey+alpha, palette)', () => {
    expect([...decodePng(writePng({ width: 1, height: 1, colorType: 6, depth: 8, samples: [[30, 20, 10, 0]] })).data]).toEqual([30, 20, 10, 0]);
    expect([...decodePng(writePng({ width: 1, height: 1, colorType: 4, depth: 8, samples: [[99, 0]] })).data]).toEqual([99, 99, 99, 0]);
    const pal = writePng({ width: 1, height: 1, colorType: 3, depth: 8, samples: [[0]], palette: [[5, 6, 7]], trns: [0] });
    expect([...decodePng(pal).data]).toEqual([5, 6, 7, 0]);
  });
  it('applies a grey tRNS key at every depth, keeping the grey colour', () => {
    for (const depth of [1, 2, 4, 8, 16] as const) {
      const key = 2 ** depth - 1;
      const img = decodePng(writePng({ width: 2, height: 1, colorType: 0, depth, samples: [[key], [0]], trns: [key] }));
      expect([...img.data]).toEqual([255, 255, 255, 0, 0, 0, 0, 255]);
    }
  });
  it('applies an RGB tRNS key; at 16 bits it compares all 16 bits before reducing', () => {
    const rgb8 = writePng({ width: 2, height: 1, colorType: 2, depth: 8, samples: [[1, 2, 3], [1, 2, 4]], trns: [1, 2, 3] });
    expect([...decodePng(rgb8).data]).toEqual([1, 2, 3, 0, 1, 2, 4, 255]);
    const rgb16 = writePng({ width: 2, height: 1, colorType: 2, depth: 16, samples: [[0x1234, 0, 0xffff], [0x1235, 0, 0xffff]], trns: [0x1234, 0, 0xffff] });
    expect([...decodePng(rgb16).data]).toEqual([0x12, 0, 0xff, 0, 0x12, 0, 0xff, 255]);
  });
  it('shows an index past the palette as opaque black', () => {
    const img = decodePng(writePng({ width: 2, height: 1, colorType: 3, depth: 8, samples: [[0], [9]], palette: [[5, 6, 7]] }));
    expect([...img.data]).toEqual([5, 6, 7, 255, 0, 0, 0, 255]);
  });
  it('accepts data split over many IDAT chunks, unknown ancillary chunks, bad CRCs and extra data', () => {
    const { spec, expected } = build(6, 8, 13, 11, true);
    expect(pixels(decodePng(writePng({ ...spec, idatSize: 7 })))).toEqual(expected);
    expect(pixels(decodePng(writePng({ ...spec, extra: [{ type: 'teXt', data: new Uint8Array([1, 2]) }] })))).toEqual(expected);
    const bad = writePng(spec);
    for (let i = 29; i < 33; i++) bad[i]! ^= 0xff; // IHDR CRC: stb does not check CRCs either
    expect(pixels(decodePng(bad))).toEqual(expected);
    const extra = writePng({ ...spec, zlib: (raw) => deflateSync(Buffer.concat([raw, new Uint8Array(50)])) });
    expect(pixels(decodePng(extra))).toEqual(expected);
  });
  it('agrees with fast-png (an independent decoder) on noisy images, every filter', () => {
    for (const filter of [0, 1, 2, 3, 4, 'cycle'] as const) {
      const samples = Array.from({ length: 64 * 48 }, (_, i) => [0, 1, 2, 3].map((k) => (i * 7919 + k * 104729 + ((i * i) >> 3)) & 255));
      const png = writePng({ width: 64, height: 48, colorType: 6, depth: 8, samples, filter });
      expect([...decodePng(png).data]).toEqual([...fastPngDecode(png).data]);
    }
  });
  it('reads PNGs written by fast-png (an independent encoder)', () => {
    const rgba = new Uint8Array([1, 2, 3, 0, 250, 251, 252, 253, 9, 8, 7, 128, 0, 0, 0, 0, 40, 50, 60, 70, 90, 80, 70, 0]);
    for (const interlace of ['null', 'Adam7'] as const) {
      const img = decodePng(fastPngEncode({ width: 3, height: 2, data: rgba, channels: 4, depth: 8 }, { interlace }));
      expect([...img.data]).toEqual([...rgba]);
    }
    const ga16 = decodePng(fastPngEncode({ width: 2, height: 1, data: new Uint16Array([0xabcd, 0x0102, 0x00ff, 0xff00]), channels: 2, depth: 16 }));
    expect([...ga16.data]).toEqual([0xab, 0xab, 0xab, 0x01, 0x00, 0x00, 0x00, 0xff]);
  });
});

function decodeError(bytes: Uint8Array): string {
  try {
    decodePng(bytes);
  } catch (e) {
    expect(e).toBeInstanceOf(ImageDecodeError);
    return (e as Error).message;
  }
  throw new Error('expected decodePng to fail');
}

describe('decodePng: broken files', () => {
  const { spec } = build(6, 8, 13, 11, false);
  const good = writePng(spec);
  const ihdr = (w: number, h: number, depth = 8, ct = 6) => {
    const b = new Uint8Array(13);
    new DataView(b.buffer).setUint32(0, w);
    new DataView(b.buffer).setUint32(4, h);
    b.set([depth, ct, 0, 0, 0], 8);
    return b;
  };
  const sig = good.subarray(0, 8);
  const file = (...chunks: Uint8Array[]) => Uint8Array.from([...sig, ...chunks.flatMap((c) => [...c])]);

  it('refuses a file cut at any point before IEND, with a "truncated" message', () => {
    for (let cut = 8; cut < good.length - 12; cut++) {
      expect(decodeError(good.subarray(0, cut))).toMatch(/^truncated: /);
    }
    expect(decodeError(good.subarray(0, 20))).toBe("truncated: the file ends inside the PNG's IHDR chunk");
    expect(decodeError(good.subarray(0, 60))).toBe("truncated: the file ends inside the PNG's IDAT chunk");
    expect(decodeError(good.subarray(0, good.length - 12))).toBe("truncated: the file ends before the PNG's end marker (IEND)");
    expect(decodePng(good.subarray(0, good.length - 4)).width).toBe(13); // stb never reads IEND's CRC
  });
  it('refuses a cut-off compressed stream inside a well-formed IDAT (CRC not checked)', () => {
    const z = new Uint8Array(deflateSync(new Uint8Array(11 * (13 * 4 + 1))));
    expect(decodeError(writePng({ ...spec, zlib: () => z.subarray(0, z.length - 6) }))).toBe('truncated: the PNG image data ends early');
    const short = new Uint8Array(deflateSync(new Uint8Array(5 * (13 * 4 + 1))));
    expect(decodeError(writePng({ ...spec, zlib: () => short }))).toBe('truncated: the PNG image data holds 265 of 583 bytes');
    expect(decodeError(writePng({ ...spec, zlib: (raw) => { const d = new Uint8Array(deflateSync(raw)); d.fill(0xff, 2, 12); return d; } })))
      .toBe('corrupt PNG: the compressed image data is damaged');
  });
  it('refuses 60000 × 60000 from the header alone (a 30-byte file), and too many pixels', () => {
    const huge = file(pngChunk('IHDR', ihdr(60000, 60000))).subarray(0, 30);
    const t = performance.now();
    expect(decodeError(huge)).toBe('image is 60000 × 60000; the limit is 8192 × 8192');
    expect(performance.now() - t).toBeLessThan(50);
    expect(decodeError(file(pngChunk('IHDR', ihdr(8192, 4096))))).toBe('image is 8192 × 4096 (33554432 pixels); the limit is 16777216 pixels');
    const bomb = file(pngChunk('IHDR', ihdr(4096, 4096)), pngChunk('IDAT', deflateSync(new Uint8Array(1000))), pngChunk('IEND', []));
    expect(decodeError(bomb)).toBe('truncated: the PNG image data is far too short for the image size');
    expect(decodeError(file(pngChunk('IHDR', ihdr(0, 5))))).toBe('the PNG header says the image is 0 × 5 pixels; it must be at least 1 × 1');
  });
  it('explains structural problems the game also refuses', () => {
    const idat = pngChunk('IDAT', deflateSync(new Uint8Array(2)));
    const iend = pngChunk('IEND', []);
    expect(decodeError(new Uint8Array([0x89, 0x50, 0x4e, 0x47, 1, 2, 3, 4, 5]))).toBe('not a PNG image (the PNG signature is missing)');
    expect(decodeError(file(pngChunk('tEXt', [1]), pngChunk('IHDR', ihdr(1, 1))))).toBe('corrupt PNG: the first chunk is not IHDR');
    expect(decodeError(file(pngChunk('IHDR', ihdr(1, 1)), pngChunk('IHDR', ihdr(1, 1)), idat, iend))).toBe('corrupt PNG: more than one IHDR chunk');
    expect(decodeError(file(pngChunk('IHDR', ihdr(1, 1, 4, 2)), idat, iend))).toBe('corrupt PNG: a RGB image cannot have 4-bit samples');
    expect(decodeError(file(pngChunk('IHDR', ihdr(1, 1, 8, 5)), idat, iend))).toBe('corrupt PNG: colour type 5 does not exist');
    const noPalette = 'corrupt PNG: the palette (PLTE) is missing, empty or after the image data';
    expect(decodeError(file(pngChunk('IHDR', ihdr(1, 1, 8, 3)), idat, iend))).toBe(noPalette);
    expect(decodeError(file(pngChunk('IHDR', ihdr(1, 1, 8, 3)), pngChunk('PLTE', []), idat, iend))).toBe(noPalette);
    expect(decodeError(file(pngChunk('IHDR', ihdr(1, 1)), Uint8Array.from([0, 0, 0, 0, 1, 2, 3, 4])))).toBe('corrupt PNG: the chunk structure is damaged');
    expect(decodeError(file(pngChunk('IHDR', ihdr(1, 1)), pngChunk('tRNS', [0, 0]), idat, iend)))
      .toBe('corrupt PNG: a transparency (tRNS) chunk in an image that already has alpha');
    expect(decodeError(file(pngChunk('IHDR', ihdr(1, 1, 8, 3)), pngChunk('PLTE', [1, 2]), idat, iend))).toBe('corrupt PNG: the palette (PLTE) has a bad length');
    expect(decodeError(file(pngChunk('IHDR', ihdr(1, 1)), pngChunk('ZZZZ', []), idat, iend))).toBe('PNG chunk "ZZZZ" is not known; the game refuses the file');
    expect(decodeError(file(pngChunk('IHDR', ihdr(1, 1)), iend))).toBe('corrupt PNG: there is no image data (IDAT)');
    expect(decodeError(writePng({ ...spec, filter: 7 }))).toBe('corrupt PNG: unknown row filter 7');
    expect(decodeError(writePng({ ...spec, zlib: (raw) => new Uint8Array(deflateSync(raw, { level: 0 })).map((v, i) => (i === 0 ? 0x79 : v)) })))
      .toBe('corrupt PNG: the image data is not zlib-compressed');
  });
});

describe('encodePng', () => {
  it('round-trips exactly, colour under alpha 0 included', () => {
    for (const [w, h] of [[1, 1], [7, 3], [64, 33]] as const) {
      const data = new Uint8Array(w * h * 4);
      for (let i = 0; i < data.length; i++) data[i] = (i * 2654435761) >>> 24;
      for (let i = 3; i < data.length; i += 12) data[i] = 0;
      const back = decodePng(encodePng({ width: w, height: h, data }));
      expect([back.width, back.height]).toEqual([w, h]);
      expect(back.data).toEqual(data);
    }
  });
  it('writes a standard 8-bit RGBA PNG', () => {
    const png = encodePng({ width: 3, height: 2, data: new Uint8Array(24).fill(7) });
    expect([...png.subarray(0, 16)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 13, 0x49, 0x48, 0x44, 0x52]);
    expect([...png.subarray(16, 29)]).toEqual([0, 0, 0, 3, 0, 0, 0, 2, 8, 6, 0, 0, 0]);
  });
  it('refuses empty images and data of the wrong length', () => {
    expect(() => encodePng({ width: 0, height: 1, data: new Uint8Array(0) })).toThrow(RangeError);
    expect(() => encodePng({ width: 2, height: 2, data: new Uint8Array(3) })).toThrow(RangeError);
  });
});
