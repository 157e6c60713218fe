/** A picture in straight (not premultiplied) RGBA8888, rows top to bottom. */
export interface RgbaImage {
  width: number;
  height: number;
  /** width * height * 4 bytes: R, G, B, A per pixel, top row first. */
  data: Uint8Array;
}

/** A transparent black image of the given size. */
export function blankImage(width: number, height: number): RgbaImage {
  return { width, height, data: new Uint8Array(width * height * 4) };
}
