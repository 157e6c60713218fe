/** Largest width or height the editor decodes; checked from the header before allocating. */
export const MAX_IMAGE_SIDE = 8192;
/** Largest pixel count (width × height) the editor decodes. */
export const MAX_IMAGE_PIXELS = 16 * 1024 * 1024;

/** A decode failure, with a message meant for the artist who made the file. */
export class ImageDecodeError extends Error {
  override name = 'ImageDecodeError';
}

export function fail(message: string): never {
  throw new ImageDecodeError(message);
}

/** Refuses sizes that are empty or too large, before any pixel memory is allocated. */
export function checkImageSize(width: number, height: number, format: string): void {
  if (width < 1 || height < 1) {
    fail(`the ${format} header says the image is ${width} × ${height} pixels; it must be at least 1 × 1`);
  }
  if (width > MAX_IMAGE_SIDE || height > MAX_IMAGE_SIDE) {
    fail(`image is ${width} × ${height}; the limit is ${MAX_IMAGE_SIDE} × ${MAX_IMAGE_SIDE}`);
  }
  if (width * height > MAX_IMAGE_PIXELS) {
    fail(`image is ${width} × ${height} (${width * height} pixels); the limit is ${MAX_IMAGE_PIXELS} pixels`);
  }
}

export function truncatedPixels(done: number, total: number): never {
  fail(`truncated: the file ends after ${done} of ${total} pixels`);
}
