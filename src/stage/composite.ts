// What the stage uploads: the core's composed frame blended, on the CPU with the game's own
// SourceOver, onto an opaque backdrop (and onion-skin ghosts). The GPU then only copies opaque
// pixels, so no premultiplied-alpha rounding can change what the artist sees.
import { blendOnto } from '../adl/index.ts';
import { blankImage, type RgbaImage } from '../adl/index.ts';

export type Rgb = readonly [number, number, number];

/** Backdrop colours: the SIZE area, and the headroom when the frame box is shown. */
export const BACKDROP = {
  plain: [35, 39, 48] as Rgb,
  headroom: [27, 29, 40] as Rgb,
  checkerLight: [62, 66, 77] as Rgb,
  checkerDark: [46, 50, 59] as Rgb,
  headroomLight: [52, 50, 70] as Rgb,
  headroomDark: [38, 37, 54] as Rgb,
};

/** Onion-skin tints: earlier frames warm (filled), later frames cool (outlined). */
export const GHOST_TINT = { before: [255, 110, 90] as Rgb, after: [80, 170, 255] as Rgb };

export interface BackdropOptions {
  checker: boolean;
  /** Shade the headroom (16 rows at the top, 16 columns each side) apart from the SIZE area. */
  headroom: boolean;
  /** Checker cell size in frame pixels. */
  cell: number;
}

/** An opaque frame-sized backdrop. */
export function makeBackdrop(width: number, height: number, options: BackdropOptions): RgbaImage {
  const img = blankImage(width, height);
  const d = img.data;
  const cell = Math.max(1, Math.round(options.cell));
  for (let row = 0; row < height; row++) {
    for (let col = 0; col < width; col++) {
      const head = options.headroom && isHeadroom(col, row, width);
      let c: Rgb;
      if (options.checker) {
        const light = ((Math.floor(col / cell) + Math.floor(row / cell)) & 1) === 0;
        c = head ? (light ? BACKDROP.headroomLight : BACKDROP.headroomDark) : light ? BACKDROP.checkerLight : BACKDROP.checkerDark;
      } else {
        c = head ? BACKDROP.headroom : BACKDROP.plain;
      }
      const i = (row * width + col) * 4;
      d[i] = c[0];
      d[i + 1] = c[1];
      d[i + 2] = c[2];
      d[i + 3] = 255;
    }
  }
  return img;
}

/** The engine adds 16 rows above and 16 columns each side of SIZE (frame = (w+32) × (h+16)). */
export function isHeadroom(col: number, row: number, frameWidth: number): boolean {
  return row < 16 || col < 16 || col >= frameWidth - 16;
}

/**
 * An outline ghost: the frame's silhouette edge (opaque pixels beside a clear one) in the flat
 * tint, at up to twice the opacity. Drawn over filled ghosts, a next frame identical to the
 * previous one still reads as its own colour instead of blending both tints to grey.
 */
export function outlineGhost(frame: RgbaImage, tint: Rgb, opacity: number): RgbaImage {
  const w = frame.width, h = frame.height;
  const out = blankImage(w, h);
  const s = frame.data, d = out.data;
  const alpha = Math.round(255 * Math.min(1, Math.max(0, opacity * 2)));
  const clear = (c: number, r: number) => c < 0 || r < 0 || c >= w || r >= h || s[(r * w + c) * 4 + 3] === 0;
  for (let r = 0; r < h; r++) {
    for (let c = 0; c < w; c++) {
      const i = (r * w + c) * 4;
      if (s[i + 3] === 0 || !(clear(c - 1, r) || clear(c + 1, r) || clear(c, r - 1) || clear(c, r + 1))) continue;
      d[i] = tint[0];
      d[i + 1] = tint[1];
      d[i + 2] = tint[2];
      d[i + 3] = alpha;
    }
  }
  return out;
}

/** A filled ghost: the frame's silhouette in the flat tint, alpha scaled by opacity (0–1). */
export function silhouette(frame: RgbaImage, tint: Rgb, opacity: number): RgbaImage {
  const out = blankImage(frame.width, frame.height);
  const s = frame.data, d = out.data;
  const k = Math.min(1, Math.max(0, opacity));
  for (let i = 0; i < s.length; i += 4) {
    const a = s[i + 3]!;
    if (a === 0) continue;
    d[i] = tint[0];
    d[i + 1] = tint[1];
    d[i + 2] = tint[2];
    d[i + 3] = Math.round(a * k);
  }
  return out;
}

/** A ghost of a frame: colours pulled toward a tint, alpha scaled by opacity (0–1). */
export function ghost(frame: RgbaImage, tint: Rgb, opacity: number): RgbaImage {
  const out = blankImage(frame.width, frame.height);
  const s = frame.data, d = out.data;
  const k = Math.min(1, Math.max(0, opacity));
  for (let i = 0; i < s.length; i += 4) {
    const a = s[i + 3]!;
    if (a === 0) continue;
    d[i] = (s[i]! + tint[0]) >> 1;
    d[i + 1] = (s[i + 1]! + tint[1]) >> 1;
    d[i + 2] = (s[i + 2]! + tint[2]) >> 1;
    d[i + 3] = Math.round(a * k);
  }
  return out;
}

/** Mirrors an image left to right. */
export function mirror(img: RgbaImage): RgbaImage {
  const out = blankImage(img.width, img.height);
  const w = img.width;
  for (let row = 0; row < img.height; row++) {
    for (let col = 0; col < w; col++) {
      const s = (row * w + col) * 4, t = (row * w + (w - 1 - col)) * 4;
      out.data[t] = img.data[s]!;
      out.data[t + 1] = img.data[s + 1]!;
      out.data[t + 2] = img.data[s + 2]!;
      out.data[t + 3] = img.data[s + 3]!;
    }
  }
  return out;
}

/** Backdrop, then ghosts (farthest first), then the frame itself on top, all with the game's blend. */
export function displayImage(frame: RgbaImage, backdrop: RgbaImage, ghosts: readonly RgbaImage[] = []): RgbaImage {
  const out: RgbaImage = { width: backdrop.width, height: backdrop.height, data: backdrop.data.slice() };
  for (const g of ghosts) blendOnto(out, g, 0, 0);
  blendOnto(out, frame, 0, 0);
  return out;
}
