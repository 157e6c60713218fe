// What decoded part images cost in memory, and the one budget the editor and the CLI hold them
// to: each image takes width × height × 4 bytes once decoded, so 30 images of 4096 × 4096 take
// gigabytes. The size is read from the file's header, so an image is refused before it is decoded.

/** Most bytes of decoded RGBA held at once for one character's images (parts, layers, previews). */
export const DECODED_IMAGE_BUDGET = 512 * 1024 * 1024;

export const decodedBytes = (width: number, height: number): number => width * height * 4;

/** Width and height from a PNG's IHDR or a TGA's header, without decoding; null if neither. */
export function imageHeaderSize(b: Uint8Array): { width: number; height: number } | null {
  if (b.length >= 24 && b[0] === 0x89 && b[1] === 0x50 && b[2] === 0x4e && b[3] === 0x47) {
    const v = new DataView(b.buffer, b.byteOffset, b.byteLength);
    return { width: v.getUint32(16), height: v.getUint32(20) };
  }
  if (b.length >= 18) return { width: b[12]! | (b[13]! << 8), height: b[14]! | (b[15]! << 8) };
  return null;
}
