// TGA reading mirrors stb_image's stbi__tga_test / stbi__tga_load (what the game uses), so the
// editor shows a body part exactly as the engine will; writing matches the engine's sheet exporter.
import type { RgbaImage } from '../../render/image.ts';
import type { EncodeProgress } from './png-encode.ts';
import { checkImageSize, fail, truncatedPixels } from './errors.ts';

const HEADER_SIZE = 18;

interface TgaHeader {
  idLength: number;
  colorMapType: number;
  imageType: number;
  mapFirst: number;
  mapLength: number;
  mapBits: number;
  width: number;
  height: number;
  bitsPerPixel: number;
  descriptor: number;
}

function readHeader(b: Uint8Array): TgaHeader {
  const u16 = (o: number) => (b[o] ?? 0) | ((b[o + 1] ?? 0) << 8);
  return {
    idLength: b[0] ?? 0,
    colorMapType: b[1] ?? 0,
    imageType: b[2] ?? 0,
    mapFirst: u16(3),
    mapLength: u16(5),
    mapBits: b[7] ?? 0,
    width: u16(12),
    height: u16(14),
    bitsPerPixel: b[16] ?? 0,
    descriptor: b[17] ?? 0,
  };
}

const DEPTHS = [8, 15, 16, 24, 32];

/**
 * Why stb_image would refuse this header (the same checks as stbi__tga_test), or null if it
 * accepts it. TGA has no magic number, so this doubles as the format sniffer.
 */
export function tgaHeaderProblem(b: Uint8Array): string | null {
  if (b.length < HEADER_SIZE) {
    return `truncated: the file is ${b.length} bytes, shorter than a TGA header (${HEADER_SIZE} bytes)`;
  }
  const h = readHeader(b);
  if (h.colorMapType > 1) return `not a TGA image (colour-map type ${h.colorMapType} is not 0 or 1)`;
  if (h.colorMapType === 1) {
    if (h.imageType !== 1 && h.imageType !== 9) {
      return `TGA image type ${h.imageType} with a colour map is not supported by the game (only types 1 and 9 may have one)`;
    }
    if (!DEPTHS.includes(h.mapBits)) {
      return `TGA colour-map entries of ${h.mapBits} bits are not supported (8, 15, 16, 24 or 32)`;
    }
  } else if (h.imageType === 1 || h.imageType === 9) {
    return `TGA image type ${h.imageType} is colour-mapped but the file has no colour map`;
  } else if (![2, 3, 10, 11].includes(h.imageType)) {
    return `TGA image type ${h.imageType} is not supported (the game reads types 1, 2, 3, 9, 10 and 11)`;
  }
  if (h.width < 1 || h.height < 1) {
    return `the TGA header says the image is ${h.width} × ${h.height} pixels; it must be at least 1 × 1`;
  }
  if (h.colorMapType === 1 && h.bitsPerPixel !== 8 && h.bitsPerPixel !== 16) {
    return `colour-mapped TGA with ${h.bitsPerPixel}-bit indices is not supported (8 or 16)`;
  }
  if (!DEPTHS.includes(h.bitsPerPixel)) {
    return `TGA with ${h.bitsPerPixel} bits per pixel is not supported (8, 15, 16, 24 or 32)`;
  }
  return null;
}

/** How one stored value becomes RGBA; stb's channel count decides, not the image type. */
type PixelKind = 'grey' | 'greyAlpha' | 'rgb16' | 'bgr' | 'bgra';

function pixelKind(bits: number, isGrey: boolean): PixelKind {
  if (bits === 8) return 'grey';
  if (bits === 16 && isGrey) return 'greyAlpha';
  if (bits === 15 || bits === 16) return 'rgb16';
  return bits === 24 ? 'bgr' : 'bgra';
}

const KIND_BYTES: Record<PixelKind, number> = { grey: 1, greyAlpha: 2, rgb16: 2, bgr: 3, bgra: 4 };

/** Writes one stored value as straight RGBA at out[o]. Colour is kept whatever the alpha. */
function putPixel(kind: PixelKind, s: Uint8Array, i: number, out: Uint8Array, o: number): void {
  switch (kind) {
    case 'grey': { const g = s[i]!; out[o] = g; out[o + 1] = g; out[o + 2] = g; out[o + 3] = 255; return; }
    case 'greyAlpha': { const g = s[i]!; out[o] = g; out[o + 1] = g; out[o + 2] = g; out[o + 3] = s[i + 1]!; return; }
    case 'rgb16': {
      // 5-5-5 like stb: the top (attribute/alpha) bit is ignored, so these are always opaque.
      const px = s[i]! | (s[i + 1]! << 8);
      out[o] = (((px >> 10) & 31) * 255 / 31) | 0;
      out[o + 1] = (((px >> 5) & 31) * 255 / 31) | 0;
      out[o + 2] = ((px & 31) * 255 / 31) | 0;
      out[o + 3] = 255;
      return;
    }
    case 'bgr': out[o] = s[i + 2]!; out[o + 1] = s[i + 1]!; out[o + 2] = s[i]!; out[o + 3] = 255; return;
    case 'bgra': out[o] = s[i + 2]!; out[o + 1] = s[i + 1]!; out[o + 2] = s[i]!; out[o + 3] = s[i + 3]!; return;
  }
}

/** Decodes a TGA as stb_image does; throws ImageDecodeError with an artist-readable message. */
export function decodeTga(bytes: Uint8Array): RgbaImage {
  const problem = tgaHeaderProblem(bytes);
  if (problem !== null) fail(problem);
  const h = readHeader(bytes);
  checkImageSize(h.width, h.height, 'TGA'); // before reading on or allocating anything

  const { width, height } = h;
  const total = width * height;
  const isRle = h.imageType >= 8;
  const indexed = h.colorMapType === 1;
  const kind = pixelKind(indexed ? h.mapBits : h.bitsPerPixel, (h.imageType & 7) === 3);
  let pos = HEADER_SIZE + h.idLength;

  // Colour map, converted to RGBA once. stb skips `mapFirst` *bytes* before it and indexes it
  // from 0 (not from mapFirst); we do the same so an odd file looks as it does in the game.
  let palette = new Uint8Array(0);
  if (indexed) {
    if (h.mapLength === 0) fail('the TGA colour map is empty');
    pos += h.mapFirst;
    const entry = KIND_BYTES[kind];
    if (pos + h.mapLength * entry > bytes.length) fail('truncated: the file ends inside the TGA colour map');
    palette = new Uint8Array(h.mapLength * 4);
    for (let k = 0; k < h.mapLength; k++) putPixel(kind, bytes, pos + k * entry, palette, k * 4);
    pos += h.mapLength * entry;
  }

  const stored = indexed ? h.bitsPerPixel >> 3 : KIND_BYTES[kind];
  // stb reads zeros past the end of the file (or leaves memory unset); we refuse instead, so a
  // cut-off file is reported rather than shown with a black or garbage tail.
  const avail = Math.floor((bytes.length - pos) / stored);
  if (!isRle && avail < total) truncatedPixels(Math.max(avail, 0), total);
  const out = new Uint8Array(total * 4);
  // Origin bit 5 clear = bottom row first (the usual case); stb ignores the right-to-left bit.
  const bottomUp = (h.descriptor & 0x20) === 0;
  const rowStride = width * 4;
  const put = (at: number, i: number): void => {
    const x = i % width;
    const y = (i - x) / width;
    const o = (bottomUp ? height - 1 - y : y) * rowStride + x * 4;
    if (!indexed) { putPixel(kind, bytes, at, out, o); return; }
    let idx = stored === 1 ? bytes[at]! : bytes[at]! | (bytes[at + 1]! << 8);
    if (idx >= h.mapLength) idx = 0; // stb's rule for an index past the colour map
    out.set(palette.subarray(idx * 4, idx * 4 + 4), o);
  };

  if (!isRle) {
    if (kind === 'bgra' && !indexed) copyBgraRows(bytes, pos, out, width, height, bottomUp);
    else for (let i = 0; i < total; i++) put(pos + i * stored, i);
    return { width, height, data: out };
  }

  let i = 0;
  while (i < total) {
    if (pos >= bytes.length) truncatedPixels(i, total);
    const cmd = bytes[pos++]!;
    const count = Math.min(1 + (cmd & 127), total - i); // a packet running past the end is cut, as in stb
    if (cmd & 128) {
      if (pos + stored > bytes.length) truncatedPixels(i, total);
      for (let k = 0; k < count; k++) put(pos, i + k);
      pos += stored;
    } else {
      const fit = Math.floor((bytes.length - pos) / stored);
      for (let k = 0; k < Math.min(count, fit); k++) put(pos + k * stored, i + k);
      if (fit < count) truncatedPixels(i + fit, total);
      pos += count * stored;
    }
    i += count;
  }
  return { width, height, data: out };
}

/** Fast path for the common uncompressed 32-bit file (every sheet the engine writes). */
function copyBgraRows(s: Uint8Array, pos: number, out: Uint8Array, w: number, h: number, bottomUp: boolean): void {
  for (let y = 0; y < h; y++) {
    let i = pos + y * w * 4;
    let o = (bottomUp ? h - 1 - y : y) * w * 4;
    for (let x = 0; x < w; x++, i += 4, o += 4) {
      out[o] = s[i + 2]!;
      out[o + 1] = s[i + 1]!;
      out[o + 2] = s[i]!;
      out[o + 3] = s[i + 3]!;
    }
  }
}

const SIGNATURE = 'TerrarumHappyTGA';

/**
 * The engine's sheet TGA, byte for byte: uncompressed 32-bit BGRA, bottom row first, descriptor
 * 0x08 (8 alpha bits), then the TGA 2.0 footer slot holding the engine's own signature.
 */
export function encodeTga(image: RgbaImage, progress?: EncodeProgress): Uint8Array {
  const { width, height, data } = image;
  if (!Number.isInteger(width) || !Number.isInteger(height) || width < 1 || height < 1 || width > 0xffff || height > 0xffff) {
    throw new RangeError(`a TGA must be 1 to 65535 pixels on each side, not ${width} × ${height}`);
  }
  if (data.length !== width * height * 4) {
    throw new RangeError(`image data is ${data.length} bytes; ${width} × ${height} RGBA needs ${width * height * 4}`);
  }
  const pixelBytes = width * height * 4;
  const out = new Uint8Array(HEADER_SIZE + pixelBytes + 8 + SIGNATURE.length + 2);
  out[2] = 2;
  out[12] = width & 0xff; out[13] = width >> 8;
  out[14] = height & 0xff; out[15] = height >> 8;
  out[16] = 0x20;
  out[17] = 0x08;
  for (let y = 0; y < height; y++) {
    let i = (height - 1 - y) * width * 4;
    let o = HEADER_SIZE + y * width * 4;
    for (let x = 0; x < width; x++, i += 4, o += 4) {
      out[o] = data[i + 2]!;
      out[o + 1] = data[i + 1]!;
      out[o + 2] = data[i]!;
      out[o + 3] = data[i + 3]!;
    }
    // Every 256 rows: telling more often would cost more than the rows.
    if (progress && ((y & 255) === 255 || y === height - 1)) progress(y + 1, height);
  }
  let f = HEADER_SIZE + pixelBytes + 8;
  for (let k = 0; k < SIGNATURE.length; k++) out[f++] = SIGNATURE.charCodeAt(k);
  out[f] = 0x2e;
  return out;
}
