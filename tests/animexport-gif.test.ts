import fc from 'fast-check';
import { decompressFrames, parseGIF } from 'gifuct-js';
import { describe, expect, it } from 'vitest';
import { encodeGif, gifDelays } from '../src/adl/index.ts';
import type { RgbaImage } from '../src/adl/index.ts';

// A small GIF decoder written for the test: strict about code widths and block structure, so an
// encoder that drifts from what decoders expect fails here.
interface GifFrame { delayCs: number; disposal: number; transparent: number | null; local: boolean; indices: Uint8Array; rgba: Uint8Array }
interface Gif { width: number; height: number; globalTable: number[][] | null; loop: number | null; frames: GifFrame[] }

function lzwDecode(data: Uint8Array, minCodeSize: number, pixels: number): Uint8Array {
  const clear = 1 << minCodeSize, eoi = clear + 1;
  // Entry c is entry prefix[c] followed by byte suffix[c]; first[c] is its first byte.
  const prefix = new Int32Array(4096), suffix = new Uint8Array(4096), first = new Uint8Array(4096), length = new Int32Array(4096);
  for (let i = 0; i < clear; i++) { prefix[i] = -1; suffix[i] = i; first[i] = i; length[i] = 1; }
  let size = minCodeSize + 1, avail = eoi + 1, old = -1;
  const out = new Uint8Array(pixels);
  let n = 0, bit = 0;
  const read = (): number => {
    let v = 0;
    for (let i = 0; i < size; i++, bit++) {
      if (bit >> 3 >= data.length) throw new Error('LZW data ends before EOI');
      v |= ((data[bit >> 3]! >> (bit & 7)) & 1) << i;
    }
    return v;
  };
  const write = (code: number): void => {
    const len = length[code]!;
    if (n + len > pixels) throw new Error('more pixels than the frame holds');
    for (let c = code, i = n + len - 1; c >= 0; c = prefix[c]!, i--) out[i] = suffix[c]!;
    n += len;
  };
  for (;;) {
    const code = read();
    if (code === clear) { size = minCodeSize + 1; avail = eoi + 1; old = -1; continue; }
    if (code === eoi) break;
    if (old < 0) {
      if (code >= clear) throw new Error(`first code ${code} is not a literal`);
      write(code); old = code; continue;
    }
    if (code > avail || (code === avail && avail >= 4096)) throw new Error(`code ${code} beyond table (${avail})`);
    const known = code < avail;
    if (avail < 4096) {
      prefix[avail] = old;
      suffix[avail] = known ? first[code]! : first[old]!;
      first[avail] = first[old]!;
      length[avail] = length[old]! + 1;
      avail++;
      if (avail === 1 << size && size < 12) size++;
    }
    write(code);
    old = code;
  }
  if ((bit + 7) >> 3 !== data.length) throw new Error(`${data.length - ((bit + 7) >> 3)} bytes after EOI`);
  if (n !== pixels) throw new Error(`${n} pixels decoded, ${pixels} expected`);
  return out;
}

function decodeGif(b: Uint8Array): Gif {
  let p = 0;
  const u8 = () => b[p++]!;
  const u16 = () => { const v = b[p]! | (b[p + 1]! << 8); p += 2; return v; };
  const table = (bits: number) => Array.from({ length: 1 << bits }, () => [u8(), u8(), u8()]);
  const subBlocks = (): Uint8Array => {
    const parts: Uint8Array[] = [];
    for (let n = u8(); n > 0; n = u8()) { parts.push(b.subarray(p, p + n)); p += n; }
    const out = new Uint8Array(parts.reduce((k, x) => k + x.length, 0));
    let o = 0;
    for (const x of parts) { out.set(x, o); o += x.length; }
    return out;
  };
  expect(String.fromCharCode(...b.subarray(0, 6))).toBe('GIF89a');
  p = 6;
  const width = u16(), height = u16(), flags = u8();
  p += 2;
  const globalTable = flags & 0x80 ? table((flags & 7) + 1) : null;
  const gif: Gif = { width, height, globalTable, loop: null, frames: [] };
  const canvas = new Uint8Array(width * height * 4);
  let gce = { delayCs: 0, disposal: 0, transparent: null as number | null };
  for (;;) {
    const block = u8();
    if (block === 0x3b) break;
    if (block === 0x21) {
      const label = u8();
      const body = subBlocks();
      if (label === 0xf9) gce = { delayCs: body[1]! | (body[2]! << 8), disposal: (body[0]! >> 2) & 7, transparent: body[0]! & 1 ? body[3]! : null };
      if (label === 0xff && String.fromCharCode(...body.subarray(0, 11)) === 'NETSCAPE2.0') gif.loop = body[12]! | (body[13]! << 8);
      continue;
    }
    expect(block).toBe(0x2c);
    const [left, top, w, h, f] = [u16(), u16(), u16(), u16(), u8()];
    expect([left, top, w, h]).toEqual([0, 0, width, height]);
    const colours = f & 0x80 ? table((f & 7) + 1) : globalTable!;
    const min = u8();
    const indices = lzwDecode(subBlocks(), min, w * h);
    const prev = gif.frames.at(-1);
    if (prev?.disposal === 2) canvas.fill(0);
    for (let i = 0; i < indices.length; i++) {
      if (indices[i] === gce.transparent) continue;
      const c = colours[indices[i]!]!;
      canvas[i * 4] = c[0]!; canvas[i * 4 + 1] = c[1]!; canvas[i * 4 + 2] = c[2]!; canvas[i * 4 + 3] = 255;
    }
    gif.frames.push({ ...gce, local: (f & 0x80) !== 0, indices, rgba: canvas.slice() });
  }
  expect(p).toBe(b.length);
  return gif;
}

/** What a GIF can hold of a pixel: alpha 0 is transparent (black here), all else opaque. */
function gifView(img: RgbaImage): Uint8Array {
  const out = new Uint8Array(img.data.length);
  for (let i = 0; i < out.length; i += 4) if (img.data[i + 3] !== 0) out.set([img.data[i]!, img.data[i + 1]!, img.data[i + 2]!, 255], i);
  return out;
}

function range(from: number, to: number, step: number): number[] {
  const out: number[] = [];
  for (let i = from; i < to; i += step) out.push(i);
  return out;
}

function same(a: Uint8Array, b: Uint8Array): boolean {
  return a.length === b.length && a.every((v, i) => v === b[i]);
}

function rng(seed: number): () => number {
  let s = seed >>> 0;
  return () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
}

/** A w × h image drawing colours from a palette of n, with about a fifth of pixels transparent. */
function image(w: number, h: number, n: number, seed: number, palette = (k: number) => [k * 37 & 255, k * 91 & 255, k * 13 & 255]): RgbaImage {
  const r = rng(seed);
  const data = new Uint8Array(w * h * 4);
  for (let i = 0; i < w * h; i++) {
    const k = Math.floor(r() * n);
    data.set(r() < 0.2 ? [k, 2, 3, 0] : [...palette(k), 1 + Math.floor(r() * 255)], i * 4);
  }
  return { width: w, height: h, data };
}

function crossCheck(bytes: Uint8Array, gif: Gif): void {
  const frames = decompressFrames(parseGIF(bytes.slice().buffer), false);
  expect(frames.map((f) => f.delay)).toEqual(gif.frames.map((f) => f.delayCs * 10));
  frames.forEach((f, i) => expect(same(Uint8Array.from(f.pixels), gif.frames[i]!.indices)).toBe(true));
}

describe('gifDelays', () => {
  it('rounds cumulative time, so the loop keeps its length', () => {
    expect(gifDelays([0.0625, 0.0625, 0.0625, 0.0625])).toEqual([6, 7, 6, 6]);
    expect(gifDelays(Array(16).fill(0.0625)).reduce((a, b) => a + b)).toBe(100);
    expect(gifDelays(Array(4).fill(Math.fround(0.15)))).toEqual([15, 15, 15, 15]);
    expect(gifDelays([2, 2])).toEqual([200, 200]);
    expect(gifDelays([0.001, 1000])).toEqual([2, 65535]);
    fc.assert(fc.property(fc.array(fc.double({ min: 0.0625, max: 10, noNaN: true }), { minLength: 1, maxLength: 40 }), (d) => {
      const total = gifDelays(d).reduce((a, b) => a + b);
      expect(Math.abs(total - d.reduce((a, b) => a + b) * 100)).toBeLessThanOrEqual(0.5 + 1e-9);
    }));
  });
});

describe('encodeGif', () => {
  it('round-trips frames with one exact global palette, transparency and delays', () => {
    const frames = [image(13, 7, 12, 1), image(13, 7, 12, 2), image(13, 7, 12, 3)];
    const bytes = encodeGif(frames, [0.0625, 0.0625, 0.0625]);
    const gif = decodeGif(bytes);
    expect([gif.width, gif.height, gif.loop]).toEqual([13, 7, 0]);
    expect(gif.globalTable).not.toBeNull();
    expect(gif.frames.map((f) => [f.delayCs, f.disposal, f.transparent, f.local])).toEqual([[6, 2, 0, false], [7, 2, 0, false], [6, 2, 0, false]]);
    gif.frames.forEach((f, i) => expect(f.rgba).toEqual(gifView(frames[i]!)));
    crossCheck(bytes, gif);
  });

  it('uses exact local palettes when the frames together have more than 255 colours', () => {
    const frames = [0, 1, 2].map((s) => image(20, 20, 200, s, (k) => [k, s * 80, 255 - k]));
    const gif = decodeGif(encodeGif(frames, [0.1, 0.1, 0.1]));
    expect(gif.globalTable).toBeNull();
    expect(gif.frames.every((f) => f.local)).toBe(true);
    gif.frames.forEach((f, i) => expect(f.rgba).toEqual(gifView(frames[i]!)));
  });

  it('quantises a frame of thousands of colours by median cut, keeping transparency exact', () => {
    const w = 64, h = 64;
    const data = new Uint8Array(w * h * 4);
    for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) data.set([x * 4, y * 4, (x * y) & 255, x === y ? 0 : 255], (y * w + x) * 4);
    const frame = { width: w, height: h, data };
    const gif = decodeGif(encodeGif([frame], [1]));
    const out = gif.frames[0]!.rgba;
    let worst = 0;
    for (let i = 0; i < data.length; i += 4) {
      expect(out[i + 3]).toBe(data[i + 3] === 0 ? 0 : 255);
      if (data[i + 3] !== 0) for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(out[i + c]! - data[i + c]!));
    }
    expect(worst).toBeLessThanOrEqual(48);
    expect(new Set(gif.frames[0]!.indices).size).toBeLessThanOrEqual(256);
  });

  it('survives LZW table resets on large noisy frames', () => {
    const frames = [image(300, 200, 255, 7), image(300, 200, 255, 8)];
    const bytes = encodeGif(frames, [0.5, 0.5]);
    const gif = decodeGif(bytes);
    gif.frames.forEach((f, i) => expect(same(f.rgba, gifView(frames[i]!))).toBe(true));
    crossCheck(bytes, gif);
  });

  it('widens codes in step with the decoder at every length, up to a table reset', () => {
    // Noise of 255 colours spends about one code per pixel: widths grow near 254, 766 and 1790
    // pixels and the table fills near 3838; with 2 and 5 colours codes grow slower, so lengths stride.
    const lengths: [number, number[]][] = [
      [255, [...range(1, 800, 1), ...range(1700, 1900, 1), ...range(3700, 4600, 2)]],
      [5, [...range(1, 300, 1), ...range(300, 60000, 1499)]],
      [2, [...range(1, 300, 1), ...range(300, 65000, 1999)]],
    ];
    for (const [n, list] of lengths) {
      for (const len of list) {
        const frame = image(len, 1, n, len);
        const got = decodeGif(encodeGif([frame], [1])).frames[0]!.rgba;
        if (!same(got, gifView(frame))) expect.fail(`${n} colours, ${len} pixels`);
      }
    }
  });

  it('round-trips any small animation exactly (property)', () => {
    const arb = fc.record({ w: fc.integer({ min: 1, max: 24 }), h: fc.integer({ min: 1, max: 24 }), n: fc.integer({ min: 1, max: 255 }), count: fc.integer({ min: 1, max: 3 }), seed: fc.nat() });
    fc.assert(fc.property(arb, ({ w, h, n, count, seed }) => {
      const frames = Array.from({ length: count }, (_, i) => image(w, h, n, seed + i));
      const bytes = encodeGif(frames, frames.map(() => 0.0625));
      const gif = decodeGif(bytes);
      gif.frames.forEach((f, i) => expect(f.rgba).toEqual(gifView(frames[i]!)));
      crossCheck(bytes, gif);
    }), { numRuns: 150 });
  });

  it('handles a single-colour and a fully transparent frame', () => {
    const one = { width: 3, height: 2, data: new Uint8Array(24).fill(255) };
    const none = { width: 3, height: 2, data: new Uint8Array(24) };
    const gif = decodeGif(encodeGif([one, none], [0.2, 0.2]));
    expect(gif.frames[0]!.rgba).toEqual(gifView(one));
    expect(gif.frames[1]!.rgba).toEqual(new Uint8Array(24));
  });

  it('writes the loop count', () => {
    const f = [image(2, 2, 2, 1)];
    expect(decodeGif(encodeGif(f, [1])).loop).toBe(0);
    expect(decodeGif(encodeGif(f, [1], { loop: false })).loop).toBeNull();
    expect(decodeGif(encodeGif(f, [1], { loop: 1 })).loop).toBeNull();
    expect(decodeGif(encodeGif(f, [1], { loop: 3 })).loop).toBe(2);
    expect(decodeGif(encodeGif(f, [1], { loop: 0 })).loop).toBe(0);
  });

  it('refuses frames it cannot write', () => {
    expect(() => encodeGif([], [])).toThrow(RangeError);
    expect(() => encodeGif([image(2, 2, 2, 1)], [])).toThrow(/1 frames but 0 delays/);
    expect(() => encodeGif([image(2, 2, 2, 1), image(3, 2, 2, 1)], [1, 1])).toThrow(/every frame must be 2 × 2/);
  });
});
