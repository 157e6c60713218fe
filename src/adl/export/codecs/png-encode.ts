import { Zlib, zlibSync } from 'fflate';
import type { RgbaImage } from '../../render/image.ts';
import { PNG_SIGNATURE } from './png.ts';

let crcTable: Uint32Array | null = null;

/** The PNG chunk CRC (ISO 3309) of b[start, end). */
export function crc32(b: Uint8Array, start: number, end: number): number {
  if (crcTable === null) {
    crcTable = new Uint32Array(256);
    for (let n = 0; n < 256; n++) {
      let c = n;
      for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
      crcTable[n] = c >>> 0;
    }
  }
  let c = 0xffffffff;
  for (let i = start; i < end; i++) c = crcTable[(c ^ b[i]!) & 255]! ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

/** One PNG chunk: length, type, body, CRC. */
export function pngChunk(type: string, body: Uint8Array): Uint8Array {
  const out = new Uint8Array(body.length + 12);
  const v = new DataView(out.buffer);
  v.setUint32(0, body.length);
  for (let i = 0; i < 4; i++) out[4 + i] = type.charCodeAt(i);
  out.set(body, 8);
  v.setUint32(8 + body.length, crc32(out, 4, 8 + body.length));
  return out;
}

const absByte = (v: number): number => { v &= 255; return v < 128 ? v : 256 - v; };

function paeth(a: number, b: number, c: number): number {
  const pa = Math.abs(b - c), pb = Math.abs(a - c), pc = Math.abs(a + b - 2 * c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

/**
 * Each row gets the filter with the smallest sum of absolute bytes (libpng's heuristic); on
 * sprite sheets this compresses far better than no filtering. One pass scores all five.
 * Rows [y0, y1) are written to `out` from its start.
 */
function filterRows(data: Uint8Array, width: number, y0: number, y1: number, out: Uint8Array): void {
  const stride = width * 4;
  const zero = new Uint8Array(stride);
  for (let y = y0; y < y1; y++) {
    const r = y * stride;
    const prev = y === 0 ? zero : data.subarray(r - stride, r);
    let s0 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0;
    for (let i = 0; i < stride; i++) {
      const x = data[r + i]!, b = prev[i]!;
      const a = i >= 4 ? data[r + i - 4]! : 0, c = i >= 4 ? prev[i - 4]! : 0;
      s0 += x < 128 ? x : 256 - x;
      s1 += absByte(x - a);
      s2 += absByte(x - b);
      s3 += absByte(x - ((a + b) >> 1));
      s4 += absByte(x - paeth(a, b, c));
    }
    const scores = [s0, s1, s2, s3, s4];
    const f = scores.indexOf(Math.min(...scores));
    const o = (y - y0) * (stride + 1);
    out[o] = f;
    for (let i = 0; i < stride; i++) {
      const x = data[r + i]!, b = prev[i]!;
      const a = i >= 4 ? data[r + i - 4]! : 0;
      const p = f === 0 ? 0 : f === 1 ? a : f === 2 ? b : f === 3 ? (a + b) >> 1 : paeth(a, b, i >= 4 ? prev[i - 4]! : 0);
      out[o + 1 + i] = x - p;
    }
  }
}

/** Told how far a long encoding is: `done` of `total` steps (rows or frames). */
export type EncodeProgress = (done: number, total: number) => void;

/** Filtered bytes compressed at a time: an image of up to this many goes through deflate at once. */
const BAND_BYTES = 1 << 20;

/**
 * The zlib stream of the filtered rows. A larger image is filtered and compressed a band of rows
 * at a time (one stream), telling `progress` the rows done after each band.
 */
function compressRows(data: Uint8Array, width: number, height: number, progress?: EncodeProgress): Uint8Array {
  const stride = width * 4 + 1;
  if (stride * height <= BAND_BYTES) {
    const out = new Uint8Array(stride * height);
    filterRows(data, width, 0, height, out);
    progress?.(height, height);
    return zlibSync(out, { level: 6 });
  }
  const rows = Math.max(1, Math.floor(BAND_BYTES / stride));
  const chunks: Uint8Array[] = [];
  const z = new Zlib({ level: 6 }, (chunk) => chunks.push(chunk));
  const band = new Uint8Array(rows * stride);
  for (let y = 0; y < height; y += rows) {
    const end = Math.min(height, y + rows);
    filterRows(data, width, y, end, band);
    // The stream may keep a view of what it is given: each band is its own copy.
    z.push(band.slice(0, (end - y) * stride), end === height);
    progress?.(end, height);
  }
  const out = new Uint8Array(chunks.reduce((n, c) => n + c.length, 0));
  let o = 0;
  for (const c of chunks) { out.set(c, o); o += c.length; }
  return out;
}

/** An 8-bit RGBA PNG holding exactly these pixels (colour under alpha 0 included); `progress` hears of the rows done. */
export function encodePng(image: RgbaImage, progress?: EncodeProgress): Uint8Array {
  const { width, height, data } = image;
  if (!Number.isInteger(width) || !Number.isInteger(height) || width < 1 || height < 1 || width > 0x7fffffff || height > 0x7fffffff) {
    throw new RangeError(`a PNG must be at least 1 × 1 pixels, not ${width} × ${height}`);
  }
  if (data.length !== width * height * 4) {
    throw new RangeError(`image data is ${data.length} bytes; ${width} × ${height} RGBA needs ${width * height * 4}`);
  }
  const ihdr = new Uint8Array(13);
  const v = new DataView(ihdr.buffer);
  v.setUint32(0, width);
  v.setUint32(4, height);
  ihdr[8] = 8; // bit depth
  ihdr[9] = 6; // RGBA
  const parts = [
    new Uint8Array(PNG_SIGNATURE),
    pngChunk('IHDR', ihdr),
    pngChunk('IDAT', compressRows(data, width, height, progress)),
    pngChunk('IEND', new Uint8Array(0)),
  ];
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let o = 0;
  for (const p of parts) { out.set(p, o); o += p.length; }
  return out;
}
