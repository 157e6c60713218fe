import { decode as fastPngDecode } from 'fast-png';
import { describe, expect, it } from 'vitest';
import { apngDelay, encodeAnimation, encodeApng, exportAnimation } from '../src/adl/index.ts';
import { composeFrame, loadAdl } from '../src/adl/index.ts';
import type { RgbaImage } from '../src/adl/index.ts';

const SIGNATURE = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];

function crc32(b: Uint8Array): number {
  let c = ~0;
  for (const v of b) {
    c ^= v;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  }
  return ~c >>> 0;
}

interface Chunk { type: string; data: Uint8Array }

/** Splits a PNG into chunks, checking the signature, every length and every CRC. */
function chunks(b: Uint8Array): Chunk[] {
  expect([...b.subarray(0, 8)]).toEqual(SIGNATURE);
  const v = new DataView(b.buffer, b.byteOffset, b.byteLength);
  const out: Chunk[] = [];
  for (let p = 8; p < b.length;) {
    const len = v.getUint32(p);
    const type = String.fromCharCode(...b.subarray(p + 4, p + 8));
    expect(crc32(b.subarray(p + 4, p + 8 + len)), `CRC of ${type}`).toBe(v.getUint32(p + 8 + len));
    out.push({ type, data: b.slice(p + 8, p + 8 + len) });
    p += 12 + len;
  }
  return out;
}

function chunk(type: string, data: Uint8Array): Uint8Array {
  const out = new Uint8Array(data.length + 12);
  const v = new DataView(out.buffer);
  v.setUint32(0, data.length);
  for (let i = 0; i < 4; i++) out[4 + i] = type.charCodeAt(i);
  out.set(data, 8);
  v.setUint32(8 + data.length, crc32(out.subarray(4, 8 + data.length)));
  return out;
}

interface ApngFrame { seq: number; width: number; height: number; x: number; y: number; num: number; den: number; dispose: number; blend: number; rgba: Uint8Array }

/** Reads an APNG: its acTL, and each frame's fcTL with its pixels decoded by fast-png from a rebuilt PNG. */
function readApng(b: Uint8Array): { frames: number; plays: number; list: ApngFrame[]; order: string[] } {
  const cs = chunks(b);
  const order = cs.map((c) => c.type);
  const ihdr = cs.find((c) => c.type === 'IHDR')!;
  const ac = new DataView(cs.find((c) => c.type === 'acTL')!.data.buffer);
  const list: ApngFrame[] = [];
  const seqs: number[] = [];
  for (let i = 0; i < cs.length; i++) {
    const c = cs[i]!;
    if (c.type === 'fdAT') seqs.push(new DataView(c.data.buffer).getUint32(0));
    if (c.type !== 'fcTL') continue;
    const v = new DataView(c.data.buffer);
    seqs.push(v.getUint32(0));
    const data = cs[i + 1]!.type === 'IDAT' ? cs[i + 1]!.data : cs[i + 1]!.data.subarray(4);
    const header = ihdr.data.slice();
    header.set(c.data.subarray(4, 12), 0);
    const png = new Uint8Array([...SIGNATURE, ...chunk('IHDR', header), ...chunk('IDAT', data), ...chunk('IEND', new Uint8Array(0))]);
    const img = fastPngDecode(png);
    expect([img.channels, img.depth]).toEqual([4, 8]);
    list.push({
      seq: v.getUint32(0), width: v.getUint32(4), height: v.getUint32(8), x: v.getUint32(12), y: v.getUint32(16),
      num: v.getUint16(20), den: v.getUint16(22), dispose: v.getUint8(24), blend: v.getUint8(25), rgba: Uint8Array.from(img.data),
    });
  }
  expect(seqs).toEqual(seqs.map((_, i) => i));
  return { frames: ac.getUint32(0), plays: ac.getUint32(4), list, order };
}

function picture(w: number, h: number, seed: number): RgbaImage {
  const data = new Uint8Array(w * h * 4);
  for (let i = 0; i < data.length; i++) data[i] = (Math.imul(i + 1, 2654435761 + seed) >>> 11) & 255;
  return { width: w, height: h, data };
}

describe('apngDelay', () => {
  it('writes the game\'s timings as exact fractions', () => {
    expect(apngDelay(0.0625)).toEqual([1, 16]);
    expect(apngDelay(Math.fround(0.15))).toEqual([3, 20]);
    expect(apngDelay(Math.fround(0.1))).toEqual([1, 10]);
    expect(apngDelay(2)).toEqual([2, 1]);
    expect(apngDelay(Math.fround(1 / 3))).toEqual([1, 3]);
    expect(apngDelay(Math.fround(0.123456))).toSatisfy(([n, d]: number[]) => Math.abs(n! / d! - 0.123456) < 1e-6);
    expect(apngDelay(1e-6)).toEqual([1, 65535]);
    expect(apngDelay(70000)).toEqual([65535, 1]);
    expect(apngDelay(0)).toEqual([0, 1]);
  });
});

describe('encodeApng', () => {
  it('writes well-formed chunks in order, with one sequence and exact pixels, alpha included', () => {
    const frames = [picture(9, 5, 1), picture(9, 5, 2), picture(9, 5, 3)];
    const bytes = encodeApng(frames, [0.0625, Math.fround(0.15), 2]);
    const apng = readApng(bytes);
    expect(apng.order).toEqual(['IHDR', 'acTL', 'fcTL', 'IDAT', 'fcTL', 'fdAT', 'fcTL', 'fdAT', 'IEND']);
    expect([apng.frames, apng.plays]).toEqual([3, 0]);
    expect(apng.list.map((f) => [f.width, f.height, f.x, f.y, f.num, f.den, f.dispose, f.blend])).toEqual([
      [9, 5, 0, 0, 1, 16, 0, 0], [9, 5, 0, 0, 3, 20, 0, 0], [9, 5, 0, 0, 2, 1, 0, 0],
    ]);
    apng.list.forEach((f, i) => expect(f.rgba).toEqual(frames[i]!.data));
    // A viewer without APNG shows frame 1.
    expect(Uint8Array.from(fastPngDecode(bytes).data)).toEqual(frames[0]!.data);
  });

  it('writes the number of plays', () => {
    const f = [picture(1, 1, 0)];
    expect(readApng(encodeApng(f, [1], { loop: false })).plays).toBe(1);
    expect(readApng(encodeApng(f, [1], { loop: 4 })).plays).toBe(4);
  });

  it('refuses frames it cannot write', () => {
    expect(() => encodeApng([], [])).toThrow(RangeError);
    expect(() => encodeApng([picture(2, 2, 0)], [1, 1])).toThrow(/1 frames but 2 delays/);
    expect(() => encodeApng([picture(2, 2, 0), picture(2, 3, 0)], [1, 1])).toThrow(/every frame must be 2 × 2/);
    expect(() => encodeApng([{ width: 2, height: 2, data: new Uint8Array(3) }], [1])).toThrow(/needs 16/);
  });
});

const ADL = [
  'SPRITESHEET=s/kit_', 'EXTENSION=.tga', 'CONFIG=SIZE 4,4;ORIGINX 18',
  'BODYPARTS=HEAD 1,1;TORSO 0,0',
  'SKELETON_STAND=HEAD 0,6;TORSO 0,3',
  'ANIM_RUN=DELAY 0.15;ROW 1;SKELETON SKELETON_STAND',
  'ANIM_RUN_1=', 'ANIM_RUN_2=HEAD 1,1', 'ANIM_RUN_3=ALL 0,-2',
  'ANIM_FAST=DELAY 0.01;ROW 2;SKELETON SKELETON_STAND', 'ANIM_FAST_1=', 'ANIM_FAST_2=TORSO 2,0',
].join('\n');

function solid(w: number, h: number, rgba: number[]): RgbaImage {
  const data = new Uint8Array(w * h * 4);
  for (let i = 0; i < w * h; i++) data.set(rgba, i * 4);
  return { width: w, height: h, data };
}

describe('exportAnimation', () => {
  const model = loadAdl(ADL).model;
  const images = new Map([['HEAD', solid(3, 3, [200, 10, 10, 255])], ['TORSO', solid(2, 4, [10, 200, 10, 128])]]);

  it('composes every frame with the one compositor, held as the game holds them', () => {
    const r = exportAnimation(model, 'ANIM_RUN', images);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.frames).toHaveLength(3);
    expect(r.frames[0]!.data.some((v, i) => i % 4 === 3 && v === 255)).toBe(true);
    expect(r.frames[1]!.data).not.toEqual(r.frames[0]!.data);
    r.frames.forEach((f, i) => expect(f).toEqual(composeFrame(model, { kind: 'animation', animation: 'ANIM_RUN', frame: i + 1 }, images)));
    expect(r.delaysSec).toEqual([Math.fround(0.15), Math.fround(0.15), Math.fround(0.15)]);
    const fast = exportAnimation(model, 'ANIM_FAST', images);
    expect(fast.ok && fast.delaysSec).toEqual([0.0625, 0.0625]);
  });

  it('says why an animation cannot be exported', () => {
    expect(exportAnimation(model, 'ANIM_WALK', images)).toEqual({ ok: false, error: 'there is no animation named ANIM_WALK' });
    const broken = loadAdl(ADL.replace('SKELETON SKELETON_STAND', 'SKELETON NOPE')).model;
    expect(exportAnimation(broken, 'ANIM_RUN', images)).toEqual({ ok: false, error: 'ANIM_RUN has no usable SKELETON' });
  });

  it('encodes as APNG and GIF from the same frames', () => {
    const frames = exportAnimation(model, 'ANIM_RUN', images);
    const apng = encodeAnimation(model, 'ANIM_RUN', images, 'apng');
    expect(apng.ok).toBe(true);
    if (!apng.ok || !frames.ok) return;
    const read = readApng(apng.bytes);
    read.list.forEach((f, i) => expect(f.rgba).toEqual(frames.frames[i]!.data));
    expect(read.list.map((f) => [f.num, f.den])).toEqual([[3, 20], [3, 20], [3, 20]]);
    const gif = encodeAnimation(model, 'ANIM_RUN', images, 'gif', { loop: false });
    expect(gif.ok && String.fromCharCode(...gif.bytes.subarray(0, 6))).toBe('GIF89a');
    expect(encodeAnimation(model, 'NOPE', images, 'gif')).toEqual({ ok: false, error: 'there is no animation named NOPE' });
  });
});
