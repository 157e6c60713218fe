import type { RgbaImage } from '../../render/image.ts';
import { ImageDecodeError } from './errors.ts';
import { decodePng, hasPngSignature, PNG_SIGNATURE } from './png.ts';
import { decodeTga, tgaHeaderProblem } from './tga.ts';

export type DecodeResult =
  | { ok: true; image: RgbaImage; format: 'tga' | 'png' }
  | { ok: false; error: string };

/** Formats stb_image would read but the editor does not, for a clearer message. */
const OTHER_FORMATS: [string, (b: Uint8Array) => boolean][] = [
  ['JPEG', (b) => b[0] === 0xff && b[1] === 0xd8 && b[2] === 0xff],
  ['GIF', (b) => ascii(b, 0, 4) === 'GIF8'],
  ['BMP', (b) => ascii(b, 0, 2) === 'BM'],
  ['WebP', (b) => ascii(b, 0, 4) === 'RIFF' && ascii(b, 8, 4) === 'WEBP'],
  ['Photoshop (PSD)', (b) => ascii(b, 0, 4) === '8BPS'],
];

function ascii(b: Uint8Array, at: number, n: number): string {
  return String.fromCharCode(...b.subarray(at, at + n));
}

/** A TGA 2.0 footer, the engine's own signature in its place, or a .tga name. */
function claimsTga(b: Uint8Array, fileName: string | undefined): boolean {
  const tail = ascii(b, Math.max(0, b.length - 18), 16);
  return tail === 'TRUEVISION-XFILE' || tail === 'TerrarumHappyTGA' || /\.tga$/i.test(fileName ?? '');
}

/**
 * Decodes a TGA or PNG, recognised by content as stb_image does (a PNG named .tga is a PNG);
 * the name only shapes the wording of a failure. Never throws.
 */
export function decodeImage(bytes: Uint8Array, fileName?: string): DecodeResult {
  try {
    if (bytes.length === 0) return { ok: false, error: 'the file is empty' };
    if (hasPngSignature(bytes)) return { ok: true, image: decodePng(bytes), format: 'png' };
    if (bytes.length < 8 && bytes.length >= 2 && PNG_SIGNATURE.slice(0, bytes.length).every((v, i) => bytes[i] === v)) {
      return { ok: false, error: 'truncated: the file ends inside the PNG signature' };
    }
    const problem = tgaHeaderProblem(bytes);
    if (problem === null) return { ok: true, image: decodeTga(bytes), format: 'tga' };
    const other = OTHER_FORMATS.find(([, test]) => test(bytes));
    if (other) return { ok: false, error: `this is a ${other[0]} image; only TGA and PNG are supported` };
    // No magic number: only report TGA details when the file looks like it was meant as one.
    if (claimsTga(bytes, fileName) || plausibleTgaStart(bytes)) return { ok: false, error: problem };
    return { ok: false, error: 'not a TGA or PNG image' };
  } catch (e) {
    if (e instanceof ImageDecodeError) return { ok: false, error: e.message };
    return { ok: false, error: `the image could not be read (${e instanceof Error ? e.message : String(e)})` };
  }
}

/** Colour-map type 0 or 1 and a known image type: very likely a TGA with a bad header. */
function plausibleTgaStart(b: Uint8Array): boolean {
  return b.length >= 3 && b[1]! <= 1 && [1, 2, 3, 9, 10, 11].includes(b[2]!);
}
