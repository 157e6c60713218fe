// An animated PNG writer: full RGBA frames, exact alpha, delays as exact fractions of a second.
import { zlibSync } from 'fflate';
import { PNG_SIGNATURE } from './codecs/png.ts';
import { pngChunk as chunk, type EncodeProgress } from './codecs/png-encode.ts';
import type { RgbaImage } from '../render/image.ts';

export interface ApngOptions {
  /** true (default): repeat forever; false: play once; a number: the total number of plays, 0 for forever. */
  loop?: boolean | number;
}

/**
 * A delay as num/den seconds with both at most 65535: the simplest fraction within a millionth
 * of the value (continued fractions), so 0.0625 is 1/16, 0.15 (as a float) is 3/20 and 2 is 2/1.
 */
export function apngDelay(seconds: number): [number, number] {
  if (!(seconds > 0)) return [0, 1];
  if (seconds >= 65535) return [65535, 1];
  let [h0, h1, k0, k1] = [0, 1, 1, 0];
  let x = seconds;
  let best: [number, number] = seconds < 1 ? [1, Math.min(65535, Math.round(1 / seconds))] : [Math.round(seconds), 1];
  for (let i = 0; i < 32; i++) {
    const a = Math.floor(x);
    const [h, k] = [a * h1 + h0, a * k1 + k0];
    if (h > 65535 || k > 65535) break;
    if (h > 0) best = [h, k];
    if (Math.abs(h / k - seconds) <= seconds * 1e-6) break;
    [h0, h1, k0, k1] = [h1, h, k1, k];
    if (x - a < 1e-12) break;
    x = 1 / (x - a);
  }
  return best;
}

function fields(size: number, write: (v: DataView) => void): Uint8Array {
  const b = new Uint8Array(size);
  write(new DataView(b.buffer));
  return b;
}

/** Filter type 0 on every row: frames are small, and deflate does the work on flat sprite colours. */
function imageData(image: RgbaImage): Uint8Array {
  const stride = image.width * 4;
  const raw = new Uint8Array(image.height * (stride + 1));
  for (let y = 0; y < image.height; y++) raw.set(image.data.subarray(y * stride, (y + 1) * stride), y * (stride + 1) + 1);
  return zlibSync(raw, { level: 6 });
}

/**
 * An APNG of equally sized frames, each shown for its delay as an exact fraction (apngDelay).
 * Frame 1 is also the default image (IDAT), so viewers without APNG show it. Every frame covers
 * the canvas with dispose op NONE and blend op SOURCE: it replaces the last one, alpha included.
 */
export function encodeApng(frames: readonly RgbaImage[], delaysSec: readonly number[], options: ApngOptions = {}, progress?: EncodeProgress): Uint8Array {
  if (frames.length === 0) throw new RangeError('an APNG needs at least one frame');
  if (delaysSec.length !== frames.length) throw new RangeError(`${frames.length} frames but ${delaysSec.length} delays`);
  const { width, height } = frames[0]!;
  if (!Number.isInteger(width) || !Number.isInteger(height) || width < 1 || height < 1) throw new RangeError(`a PNG cannot be ${width} × ${height} pixels`);
  for (const f of frames) {
    if (f.width !== width || f.height !== height) throw new RangeError(`every frame must be ${width} × ${height}, not ${f.width} × ${f.height}`);
    if (f.data.length !== width * height * 4) throw new RangeError(`frame data is ${f.data.length} bytes; ${width} × ${height} RGBA needs ${width * height * 4}`);
  }
  const loop = options.loop ?? true;
  const plays = loop === true ? 0 : loop === false ? 1 : Math.max(0, Math.min(0x7fffffff, Math.round(loop)));
  const parts: Uint8Array[] = [
    new Uint8Array(PNG_SIGNATURE),
    chunk('IHDR', fields(13, (v) => { v.setUint32(0, width); v.setUint32(4, height); v.setUint8(8, 8); v.setUint8(9, 6); })),
    chunk('acTL', fields(8, (v) => { v.setUint32(0, frames.length); v.setUint32(4, plays); })),
  ];
  let seq = 0;
  frames.forEach((frame, n) => {
    const [num, den] = apngDelay(delaysSec[n]!);
    parts.push(chunk('fcTL', fields(26, (v) => {
      v.setUint32(0, seq++);
      v.setUint32(4, width);
      v.setUint32(8, height);
      v.setUint32(12, 0);
      v.setUint32(16, 0);
      v.setUint16(20, num);
      v.setUint16(22, den);
      v.setUint8(24, 0); // dispose op NONE
      v.setUint8(25, 0); // blend op SOURCE
    })));
    const data = imageData(frame);
    if (n === 0) {
      parts.push(chunk('IDAT', data));
    } else {
      const body = new Uint8Array(data.length + 4);
      new DataView(body.buffer).setUint32(0, seq++);
      body.set(data, 4);
      parts.push(chunk('fdAT', body));
    }
    progress?.(n + 1, frames.length);
  });
  parts.push(chunk('IEND', new Uint8Array(0)));
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let o = 0;
  for (const p of parts) { out.set(p, o); o += p.length; }
  return out;
}
