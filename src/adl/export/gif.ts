// An animated GIF writer: palette (exact, or median cut), LZW, and the game's frame timing.
import type { EncodeProgress } from './codecs/png-encode.ts';
import type { RgbaImage } from '../render/image.ts';

export interface GifOptions {
  /** true (default): repeat forever; false: play once; a number: the total number of plays, 0 for forever (as in APNG). */
  loop?: boolean | number;
}

/**
 * Frame delays in centiseconds, GIF's unit. Each frame ends at the rounded cumulative time, so
 * the rounding error never builds up: four frames of 0.0625 s get 6, 7, 6, 6 cs (25 cs, exactly
 * 0.25 s). Delays under 2 cs are raised to 2, because browsers show 0 and 1 as 10 cs.
 */
export function gifDelays(delaysSec: readonly number[]): number[] {
  let t = 0;
  let shown = 0;
  return delaysSec.map((d) => {
    t += d;
    const end = Math.round(t * 100);
    const cs = Math.min(65535, Math.max(2, end - shown));
    shown += cs;
    return cs;
  });
}

/** Index 0 is always the transparent colour: GIF has 1-bit alpha, and alpha 0 maps to it. */
const TRANSPARENT = 0;
const MAX_COLOURS = 255;

interface Palette {
  /** RGB triples; entry 0 is the transparent one. */
  colours: number[];
  /** 0xRRGGBB to palette index, for every opaque colour in the frames it serves. */
  index: Map<number, number>;
}

function opaqueColours(image: RgbaImage, into: Map<number, number>): void {
  const d = image.data;
  for (let i = 0; i < d.length; i += 4) {
    if (d[i + 3] === 0) continue;
    const c = (d[i]! << 16) | (d[i + 1]! << 8) | d[i + 2]!;
    into.set(c, (into.get(c) ?? 0) + 1);
  }
}

function exactPalette(histogram: Map<number, number>): Palette {
  const colours = [0];
  const index = new Map<number, number>();
  for (const c of [...histogram.keys()].sort((a, b) => a - b)) {
    index.set(c, colours.length);
    colours.push(c);
  }
  return { colours, index };
}

const channel = (c: number, ch: number): number => (c >> (16 - 8 * ch)) & 255;

/**
 * Median cut: split the box with the widest channel range at its pixel-weighted median until
 * there are 255 boxes; each box's colours map to its weighted mean. Deterministic.
 */
function medianCutPalette(histogram: Map<number, number>): Palette {
  type Box = { colours: number[]; ch: number; range: number };
  const measure = (colours: number[]): Box => {
    let best = 0, range = -1;
    for (let ch = 0; ch < 3; ch++) {
      let lo = 255, hi = 0;
      for (const c of colours) { const v = channel(c, ch); if (v < lo) lo = v; if (v > hi) hi = v; }
      if (hi - lo > range) { range = hi - lo; best = ch; }
    }
    return { colours, ch: best, range };
  };
  const boxes: Box[] = [measure([...histogram.keys()].sort((a, b) => a - b))];
  while (boxes.length < MAX_COLOURS) {
    let pick = -1;
    for (let i = 0; i < boxes.length; i++) if (boxes[i]!.colours.length > 1 && (pick < 0 || boxes[i]!.range > boxes[pick]!.range)) pick = i;
    if (pick < 0) break;
    const box = boxes[pick]!;
    const sorted = box.colours.slice().sort((a, b) => channel(a, box.ch) - channel(b, box.ch) || a - b);
    const total = sorted.reduce((n, c) => n + histogram.get(c)!, 0);
    let acc = 0, cut = 1;
    for (let i = 0; i < sorted.length - 1; i++) {
      acc += histogram.get(sorted[i]!)!;
      cut = i + 1;
      if (acc * 2 >= total) break;
    }
    boxes.splice(pick, 1, measure(sorted.slice(0, cut)), measure(sorted.slice(cut)));
  }
  const colours = [0];
  const index = new Map<number, number>();
  for (const box of boxes) {
    const sum = [0, 0, 0];
    let n = 0;
    for (const c of box.colours) {
      const w = histogram.get(c)!;
      for (let ch = 0; ch < 3; ch++) sum[ch]! += channel(c, ch) * w;
      n += w;
      index.set(c, colours.length);
    }
    colours.push((Math.round(sum[0]! / n) << 16) | (Math.round(sum[1]! / n) << 8) | Math.round(sum[2]! / n));
  }
  return { colours, index };
}

function paletteFor(histogram: Map<number, number>): Palette {
  return histogram.size <= MAX_COLOURS ? exactPalette(histogram) : medianCutPalette(histogram);
}

/** Bits per index for a table holding n entries (at least 1: GIF tables have 2 or more). */
function tableBits(n: number): number {
  let bits = 1;
  while (1 << bits < n) bits++;
  return bits;
}

class Bytes {
  private buf = new Uint8Array(1024);
  length = 0;
  push(...values: number[]): void {
    for (const v of values) {
      if (this.length === this.buf.length) {
        const next = new Uint8Array(this.buf.length * 2);
        next.set(this.buf);
        this.buf = next;
      }
      this.buf[this.length++] = v & 255;
    }
  }
  u16(v: number): void { this.push(v & 255, v >> 8); }
  ascii(s: string): void { for (let i = 0; i < s.length; i++) this.push(s.charCodeAt(i)); }
  bytes(): Uint8Array { return this.buf.slice(0, this.length); }
}

function writeTable(out: Bytes, colours: number[], bits: number): void {
  for (let i = 0; i < 1 << bits; i++) {
    const c = colours[i] ?? 0;
    out.push(c >> 16, c >> 8, c);
  }
}

/**
 * GIF's variable-width LZW, codes packed LSB first into sub-blocks of up to 255 bytes. The code
 * width grows when the next code to assign reaches 2^width, which is when a decoder (one entry
 * behind) grows it; a full table (4096 codes) is followed by a clear code.
 */
function lzwEncode(indices: Uint8Array, minCodeSize: number, out: Bytes): void {
  const clear = 1 << minCodeSize, eoi = clear + 1;
  let size = minCodeSize + 1, next = eoi + 1;
  const dict = new Map<number, number>();
  let acc = 0, nbits = 0;
  const block: number[] = [];
  const flushBlock = (): void => { out.push(block.length, ...block); block.length = 0; };
  const emit = (code: number): void => {
    acc |= code << nbits;
    nbits += size;
    while (nbits >= 8) {
      block.push(acc & 255);
      acc >>>= 8;
      nbits -= 8;
      if (block.length === 255) flushBlock();
    }
  };
  out.push(minCodeSize);
  emit(clear);
  let prefix = indices[0]!;
  for (let i = 1; i < indices.length; i++) {
    const k = indices[i]!;
    const key = (prefix << 8) | k;
    const code = dict.get(key);
    if (code !== undefined) { prefix = code; continue; }
    emit(prefix);
    if (next < 4096) {
      dict.set(key, next);
      if (next === 1 << size && size < 12) size++;
      next++;
    } else {
      emit(clear);
      dict.clear();
      size = minCodeSize + 1;
      next = eoi + 1;
    }
    prefix = k;
  }
  emit(prefix);
  // The decoder adds an entry for this last code too, and may widen before reading EOI.
  if (next === 1 << size && size < 12) size++;
  emit(eoi);
  if (nbits > 0) block.push(acc & 255);
  if (block.length > 0) flushBlock();
  out.push(0);
}

function indexFrame(image: RgbaImage, palette: Palette): Uint8Array {
  const d = image.data;
  const out = new Uint8Array(image.width * image.height);
  for (let p = 0, i = 0; p < out.length; p++, i += 4) {
    out[p] = d[i + 3] === 0 ? TRANSPARENT : palette.index.get((d[i]! << 16) | (d[i + 1]! << 8) | d[i + 2]!)!;
  }
  return out;
}

/**
 * An animated GIF89a of equally sized frames, each shown for its delay (see gifDelays). Pixels
 * with alpha 0 are transparent, all others opaque (GIF has no partial alpha). One global palette
 * when all frames together have at most 255 colours; else a local palette per frame, exact up to
 * 255 colours, median cut beyond. Every frame replaces the last (disposal: restore background).
 */
export function encodeGif(frames: readonly RgbaImage[], delaysSec: readonly number[], options: GifOptions = {}, progress?: EncodeProgress): Uint8Array {
  if (frames.length === 0) throw new RangeError('a GIF needs at least one frame');
  if (delaysSec.length !== frames.length) throw new RangeError(`${frames.length} frames but ${delaysSec.length} delays`);
  const { width, height } = frames[0]!;
  if (width < 1 || height < 1 || width > 65535 || height > 65535) throw new RangeError(`a GIF cannot be ${width} × ${height} pixels`);
  for (const f of frames) {
    if (f.width !== width || f.height !== height) throw new RangeError(`every frame must be ${width} × ${height}, not ${f.width} × ${f.height}`);
  }
  const histograms = frames.map((f) => { const h = new Map<number, number>(); opaqueColours(f, h); return h; });
  const all = new Map<number, number>();
  for (const h of histograms) for (const [c, n] of h) all.set(c, (all.get(c) ?? 0) + n);
  const global = all.size <= MAX_COLOURS ? exactPalette(all) : null;

  const out = new Bytes();
  out.ascii('GIF89a');
  out.u16(width);
  out.u16(height);
  const gBits = global ? tableBits(global.colours.length) : 0;
  out.push(global ? 0x80 | 0x70 | (gBits - 1) : 0x70, 0, 0);
  if (global) writeTable(out, global.colours, gBits);
  const loop = options.loop ?? true;
  // The NETSCAPE2.0 count is repeats after the first play (0: forever); without it, one play.
  const plays = loop === true ? 0 : loop === false ? 1 : Math.max(0, Math.round(loop));
  if (plays !== 1) {
    const repeats = plays === 0 ? 0 : Math.min(65535, plays - 1);
    out.push(0x21, 0xff, 11);
    out.ascii('NETSCAPE2.0');
    out.push(3, 1);
    out.u16(repeats);
    out.push(0);
  }
  const delays = gifDelays(delaysSec);
  frames.forEach((frame, n) => {
    const palette = global ?? paletteFor(histograms[n]!);
    // Graphic control: disposal 2 (restore to background), transparency on, index 0.
    out.push(0x21, 0xf9, 4, (2 << 2) | 1);
    out.u16(delays[n]!);
    out.push(TRANSPARENT, 0);
    out.push(0x2c);
    out.u16(0);
    out.u16(0);
    out.u16(width);
    out.u16(height);
    const lBits = global ? 0 : tableBits(palette.colours.length);
    out.push(global ? 0 : 0x80 | (lBits - 1));
    if (!global) writeTable(out, palette.colours, lBits);
    lzwEncode(indexFrame(frame, palette), Math.max(2, global ? gBits : lBits), out);
    progress?.(n + 1, frames.length);
  });
  out.push(0x3b);
  return out.bytes();
}
