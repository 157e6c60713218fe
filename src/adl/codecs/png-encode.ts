import { zlibSync } from 'fflate';
import type { RgbaImage } from '../image.ts';
import { PNG_SIGNATURE } from './png.ts';

let crcTable: Uint32Array | null = null;

function crc32(b: Uint8Array, start: number, end: number): number {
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

function chunk(type: string, body: Uint8Array): Uint8Array {
  const out = new Uint8Array(body.length + 12);
  const v = new DataView(out.buffer);
  v.setUint32(0, body.length);
  for (let i = 0; i < 4; i++) out[4 + i] = type.charCodeAt(i);
  out.set(body, 8);
  v.setUint32(8 + body.length, crc32(out, 4, 8 + body.length));
  return out;
}

/** Filters one RGBA row into t with PNG filter f; returns the sum of absolute signed bytes. */
function filterRow(f: number, row: Uint8Array, prev: Uint8Array, t: Uint8Array): number {
  const n = row.length;
  let score = 0;
  const put = (i: number, v: number): void => {
    v &= 255;
    t[i] = v;
    score += v < 128 ? v : 256 - v;
  };
  switch (f) {
    case 0: for (let i = 0; i < n; i++) put(i, row[i]!); break;
    case 1:
      for (let i = 0; i < 4; i++) put(i, row[i]!);
      for (let i = 4; i < n; i++) put(i, row[i]! - row[i - 4]!);
      break;
    case 2: for (let i = 0; i < n; i++) put(i, row[i]! - prev[i]!); break;
    case 3:
      for (let i = 0; i < 4; i++) put(i, row[i]! - (prev[i]! >> 1));
      for (let i = 4; i < n; i++) put(i, row[i]! - ((row[i - 4]! + prev[i]!) >> 1));
      break;
    default:
      for (let i = 0; i < 4; i++) put(i, row[i]! - prev[i]!);
      for (let i = 4; i < n; i++) {
        const a = row[i - 4]!, b = prev[i]!, c = prev[i - 4]!;
        const pa = Math.abs(b - c), pb = Math.abs(a - c), pc = Math.abs(a + b - 2 * c);
        put(i, row[i]! - (pa <= pb && pa <= pc ? a : pb <= pc ? b : c));
      }
  }
  return score;
}

/**
 * Each row gets the filter with the smallest sum of absolute bytes (libpng's heuristic); on
 * sprite sheets this compresses far better than no filtering.
 */
function filterRows(data: Uint8Array, width: number, height: number): Uint8Array {
  const stride = width * 4;
  const out = new Uint8Array(height * (stride + 1));
  const zero = new Uint8Array(stride);
  const trial = [0, 1, 2, 3, 4].map(() => new Uint8Array(stride));
  for (let y = 0; y < height; y++) {
    const row = data.subarray(y * stride, (y + 1) * stride);
    const prev = y === 0 ? zero : data.subarray((y - 1) * stride, y * stride);
    let best = 0;
    let bestScore = Infinity;
    for (let f = 0; f < 5; f++) {
      const score = filterRow(f, row, prev, trial[f]!);
      if (score < bestScore) { bestScore = score; best = f; }
    }
    out[y * (stride + 1)] = best;
    out.set(trial[best]!, y * (stride + 1) + 1);
  }
  return out;
}

/** An 8-bit RGBA PNG holding exactly these pixels (colour under alpha 0 included). */
export function encodePng(image: RgbaImage): Uint8Array {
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
    chunk('IHDR', ihdr),
    chunk('IDAT', zlibSync(filterRows(data, width, height), { level: 6 })),
    chunk('IEND', new Uint8Array(0)),
  ];
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let o = 0;
  for (const p of parts) { out.set(p, o); o += p.length; }
  return out;
}
