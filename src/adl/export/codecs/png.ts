// PNG reading follows stb_image's rules (what the game uses): the same chunks are required or
// refused, CRCs are not checked, 16-bit samples keep their high byte, tRNS keys as stb applies them.
// Chunk parsing, unfiltering and de-interlacing are ours (fast-png mishandles interlaced images
// below 8 bits); only inflate comes from fflate, into a buffer sized from the header.
import { inflateSync } from 'fflate';
import type { RgbaImage } from '../../render/image.ts';
import { checkImageSize, fail } from './errors.ts';

export const PNG_SIGNATURE = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];

export function hasPngSignature(b: Uint8Array): boolean {
  return b.length >= 8 && PNG_SIGNATURE.every((v, i) => b[i] === v);
}

interface Header {
  width: number;
  height: number;
  depth: number;
  colorType: number;
  channels: number;
  interlaced: boolean;
}

const CHANNELS: Record<number, number> = { 0: 1, 2: 3, 3: 1, 4: 2, 6: 4 };
const TYPE_NAMES: Record<number, string> = { 0: 'grey', 2: 'RGB', 3: 'palette', 4: 'grey+alpha', 6: 'RGBA' };
const DEPTHS: Record<number, number[]> = { 0: [1, 2, 4, 8, 16], 2: [8, 16], 3: [1, 2, 4, 8], 4: [8, 16], 6: [8, 16] };
/** Scales a low-bit-depth grey sample up to 8 bits (stbi__depth_scale_table). */
const GREY_SCALE = [0, 0xff, 0x55, 0, 0x11, 0, 0, 0, 0x01];

const u32 = (b: Uint8Array, o: number) => ((b[o]! << 24) | (b[o + 1]! << 16) | (b[o + 2]! << 8) | b[o + 3]!) >>> 0;

function parseIhdr(b: Uint8Array, o: number): Header {
  const width = u32(b, o);
  const height = u32(b, o + 4);
  const depth = b[o + 8]!;
  const colorType = b[o + 9]!;
  const channels = CHANNELS[colorType];
  if (channels === undefined) fail(`corrupt PNG: colour type ${colorType} does not exist`);
  if (!DEPTHS[colorType]!.includes(depth)) {
    fail(`corrupt PNG: a ${TYPE_NAMES[colorType]} image cannot have ${depth}-bit samples`);
  }
  checkImageSize(width, height, 'PNG'); // before anything is inflated or allocated
  if (b[o + 10] !== 0) fail('corrupt PNG: unknown compression method');
  if (b[o + 11] !== 0) fail('corrupt PNG: unknown filter method');
  const interlace = b[o + 12]!;
  if (interlace > 1) fail(`corrupt PNG: unknown interlace method ${interlace}`);
  return { width, height, depth, colorType, channels, interlaced: interlace === 1 };
}

interface Chunks {
  header: Header;
  idat: Uint8Array;
  palette: Uint8Array | null; // RGBA entries
  paletteLength: number;
  /** Transparent colour key as stb compares it: 8-bit-expanded samples, or 16-bit ones. */
  key: number[] | null;
}

function readChunks(b: Uint8Array): Chunks {
  let pos = 8;
  let header: Header | null = null;
  const idats: Uint8Array[] = [];
  let palette: Uint8Array | null = null;
  let paletteLength = 0;
  let key: number[] | null = null;
  for (;;) {
    if (pos + 8 > b.length) fail("truncated: the file ends before the PNG's end marker (IEND)");
    const length = u32(b, pos);
    const type = String.fromCharCode(b[pos + 4]!, b[pos + 5]!, b[pos + 6]!, b[pos + 7]!);
    const start = pos + 8;
    if (!/^[A-Za-z]{4}$/.test(type)) fail('corrupt PNG: the chunk structure is damaged');
    if (length > 0x7fffffff) fail(`corrupt PNG: chunk ${type} claims ${length} bytes`);
    if (header === null && type !== 'IHDR') {
      if (type === 'CgBI') fail('Apple-optimised PNG (CgBI) is not supported; re-save it as a normal PNG');
      fail('corrupt PNG: the first chunk is not IHDR');
    }
    if (type === 'IHDR' && header === null && length === 13 && start + 13 <= b.length) {
      header = parseIhdr(b, start); // size limits apply even if the rest of the file is missing
    }
    if (start + length > b.length) fail(`truncated: the file ends inside the PNG's ${type} chunk`);
    if (type === 'IEND') break; // stb stops here; a missing IEND CRC does not matter
    if (start + length + 4 > b.length) fail(`truncated: the file ends inside the PNG's ${type} chunk`);
    const body = b.subarray(start, start + length);
    const h: Header = header!;
    switch (type) {
      case 'IHDR':
        if (length !== 13) fail('corrupt PNG: the IHDR chunk has the wrong length');
        if (start !== 16) fail('corrupt PNG: more than one IHDR chunk');
        break;
      case 'PLTE': {
        if (length > 256 * 3 || length % 3 !== 0) fail('corrupt PNG: the palette (PLTE) has a bad length');
        paletteLength = length / 3;
        palette = new Uint8Array(paletteLength * 4);
        for (let i = 0; i < paletteLength; i++) {
          palette.set(body.subarray(i * 3, i * 3 + 3), i * 4);
          palette[i * 4 + 3] = 255;
        }
        break;
      }
      case 'tRNS':
        if (idats.length > 0) fail('corrupt PNG: the transparency (tRNS) chunk comes after the image data');
        if (h.colorType === 3) {
          if (palette === null || paletteLength === 0) fail('corrupt PNG: the transparency (tRNS) chunk comes before the palette');
          if (length > paletteLength) fail('corrupt PNG: the transparency (tRNS) chunk is longer than the palette');
          for (let i = 0; i < length; i++) palette[i * 4 + 3] = body[i]!;
        } else {
          if (h.colorType === 4 || h.colorType === 6) {
            fail('corrupt PNG: a transparency (tRNS) chunk in an image that already has alpha');
          }
          if (length !== h.channels * 2) fail('corrupt PNG: the transparency (tRNS) chunk has a bad length');
          key = [];
          for (let i = 0; i < h.channels; i++) {
            const v = (body[i * 2]! << 8) | body[i * 2 + 1]!;
            key.push(h.depth === 16 ? v : ((v & 255) * GREY_SCALE[h.depth]!) & 255);
          }
        }
        break;
      case 'IDAT':
        if (h.colorType === 3 && paletteLength === 0) fail('corrupt PNG: the palette (PLTE) is missing, empty or after the image data');
        idats.push(body);
        break;
      default:
        // Bit 5 of the first letter clear (upper case) marks a chunk a reader must understand.
        if ((b[pos + 4]! & 0x20) === 0) fail(`PNG chunk "${type}" is not known; the game refuses the file`);
    }
    pos = start + length + 4;
  }
  if (idats.length === 0) fail('corrupt PNG: there is no image data (IDAT)');
  return { header: header!, idat: concat(idats), palette, paletteLength, key };
}

function concat(parts: Uint8Array[]): Uint8Array {
  if (parts.length === 1) return parts[0]!;
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let o = 0;
  for (const p of parts) { out.set(p, o); o += p.length; }
  return out;
}

/** Adam7 passes: x0, y0, dx, dy. A plain image is one pass of step 1. */
const ADAM7 = [[0, 0, 8, 8], [4, 0, 8, 8], [0, 4, 4, 8], [2, 0, 4, 4], [0, 2, 2, 4], [1, 0, 2, 2], [0, 1, 1, 2]];
const PLAIN = [[0, 0, 1, 1]];

interface Pass { x0: number; y0: number; dx: number; dy: number; w: number; h: number; rowBytes: number }

function passesOf(h: Header): Pass[] {
  const passes: Pass[] = [];
  for (const [x0, y0, dx, dy] of h.interlaced ? ADAM7 : PLAIN) {
    const w = Math.ceil((h.width - x0!) / dx!);
    const ph = Math.ceil((h.height - y0!) / dy!);
    if (w > 0 && ph > 0) {
      passes.push({ x0: x0!, y0: y0!, dx: dx!, dy: dy!, w, h: ph, rowBytes: Math.ceil((w * h.channels * h.depth) / 8) });
    }
  }
  return passes;
}

function inflate(idat: Uint8Array, expected: number): Uint8Array {
  if (idat.length < 2) fail('truncated: the PNG image data ends early');
  const cmf = idat[0]!;
  const flg = idat[1]!;
  if ((cmf * 256 + flg) % 31 !== 0 || (cmf & 15) !== 8) fail('corrupt PNG: the image data is not zlib-compressed');
  if (flg & 32) fail('corrupt PNG: the image data uses a preset dictionary');
  // Deflate expands at most ~1032:1, so far too little data is caught before allocating.
  if (expected > idat.length * 1040 + 1024) fail('truncated: the PNG image data is far too short for the image size');
  let raw: Uint8Array;
  try {
    // A buffer of exactly the needed size: excess output is dropped, so a zip bomb cannot grow it.
    raw = inflateSync(idat.subarray(2), { out: new Uint8Array(expected) });
  } catch (e) {
    if (e instanceof Error && e.message === 'unexpected EOF') fail('truncated: the PNG image data ends early');
    fail('corrupt PNG: the compressed image data is damaged');
  }
  // stb accepts extra data after the pixels but not too little.
  if (raw.length < expected) fail(`truncated: the PNG image data holds ${raw.length} of ${expected} bytes`);
  return raw;
}

/** Undoes one row's filter in place; prev is the unfiltered row above (zeros for the first). */
function unfilter(type: number, row: Uint8Array, prev: Uint8Array, bpp: number): void {
  const n = row.length;
  switch (type) {
    case 0: return;
    case 1: for (let i = bpp; i < n; i++) row[i] = (row[i]! + row[i - bpp]!) & 255; return;
    case 2: for (let i = 0; i < n; i++) row[i] = (row[i]! + prev[i]!) & 255; return;
    case 3:
      for (let i = 0; i < bpp; i++) row[i] = (row[i]! + (prev[i]! >> 1)) & 255;
      for (let i = bpp; i < n; i++) row[i] = (row[i]! + ((row[i - bpp]! + prev[i]!) >> 1)) & 255;
      return;
    case 4:
      for (let i = 0; i < bpp; i++) row[i] = (row[i]! + prev[i]!) & 255;
      for (let i = bpp; i < n; i++) {
        const a = row[i - bpp]!, b = prev[i]!, c = prev[i - bpp]!;
        const pa = Math.abs(b - c), pb = Math.abs(a - c), pc = Math.abs(a + b - 2 * c);
        row[i] = (row[i]! + (pa <= pb && pa <= pc ? a : pb <= pc ? b : c)) & 255;
      }
      return;
    default: fail(`corrupt PNG: unknown row filter ${type}`);
  }
}

/** Decodes a PNG the way stb_image would; throws ImageDecodeError with an artist-readable message. */
export function decodePng(bytes: Uint8Array): RgbaImage {
  if (!hasPngSignature(bytes)) fail('not a PNG image (the PNG signature is missing)');
  const c = readChunks(bytes);
  const h = c.header;
  const passes = passesOf(h);
  const raw = inflate(c.idat, passes.reduce((n, p) => n + p.h * (p.rowBytes + 1), 0));
  const out = new Uint8Array(h.width * h.height * 4);
  const bpp = Math.max(1, (h.channels * h.depth) >> 3);
  const toRgba = rowConverter(h, c);
  let pos = 0;
  for (const p of passes) {
    let prev: Uint8Array = new Uint8Array(p.rowBytes);
    for (let y = 0; y < p.h; y++) {
      const filter = raw[pos]!;
      const row = raw.subarray(pos + 1, pos + 1 + p.rowBytes);
      pos += p.rowBytes + 1;
      unfilter(filter, row, prev, bpp);
      toRgba(row, p.w, out, ((p.y0 + y * p.dy) * h.width + p.x0) * 4, p.dx * 4);
      prev = row;
    }
  }
  return { width: h.width, height: h.height, data: out };
}

type RowConverter = (row: Uint8Array, count: number, out: Uint8Array, o: number, step: number) => void;

/** Turns one unfiltered row of `count` pixels into RGBA at out[o], out[o + step], … */
function rowConverter(h: Header, c: Chunks): RowConverter {
  const { depth, colorType } = h;
  const key = c.key;
  if (colorType === 3) {
    const pal = c.palette!;
    const len = c.paletteLength;
    const mask = (1 << depth) - 1;
    return (row, count, out, o, step) => {
      for (let x = 0; x < count; x++, o += step) {
        const bit = x * depth;
        const idx = depth === 8 ? row[x]! : (row[bit >> 3]! >> (8 - depth - (bit & 7))) & mask;
        // An index past the palette is undefined in stb (uninitialised memory); we use opaque black.
        if (idx < len) out.set(pal.subarray(idx * 4, idx * 4 + 4), o);
        else { out[o] = 0; out[o + 1] = 0; out[o + 2] = 0; out[o + 3] = 255; }
      }
    };
  }
  if (depth === 8 && colorType === 6) {
    return (row, count, out, o, step) => {
      if (step === 4) { out.set(row, o); return; }
      for (let x = 0; x < count * 4; x += 4, o += step) out.set(row.subarray(x, x + 4), o);
    };
  }
  const ch = h.channels;
  const wide = depth === 16;
  // sample(k) is the k-th sample of the row, 8-bit-expanded, or full 16-bit when wide.
  const mask = (1 << depth) - 1;
  const scale = GREY_SCALE[depth] ?? 1;
  const sample = (row: Uint8Array, k: number): number => {
    if (depth === 8) return row[k]!;
    if (wide) return (row[k * 2]! << 8) | row[k * 2 + 1]!;
    const bit = k * depth;
    return ((row[bit >> 3]! >> (8 - depth - (bit & 7))) & mask) * scale;
  };
  const to8 = wide ? (v: number) => v >> 8 : (v: number) => v; // stb keeps the high byte
  return (row, count, out, o, step) => {
    for (let x = 0, k = 0; x < count; x++, o += step, k += ch) {
      if (ch <= 2) {
        const g = sample(row, k);
        out[o] = out[o + 1] = out[o + 2] = to8(g);
        out[o + 3] = ch === 2 ? to8(sample(row, k + 1)) : key !== null && g === key[0] ? 0 : 255;
      } else {
        const r = sample(row, k), g = sample(row, k + 1), b = sample(row, k + 2);
        out[o] = to8(r); out[o + 1] = to8(g); out[o + 2] = to8(b);
        out[o + 3] = ch === 4 ? to8(sample(row, k + 3)) : key !== null && r === key[0] && g === key[1] && b === key[2] ? 0 : 255;
      }
    }
  };
}
