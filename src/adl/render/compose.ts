import { blankImage, type RgbaImage } from './image.ts';
import { layoutFrame, type LayoutOptions, type View } from './layout.ts';
import type { AdlModel } from '../model/model.ts';

/** Decoded part images, keyed by BODYPARTS name as written. */
export type PartImages = ReadonlyMap<string, RgbaImage>;

export interface ComposeOptions {
  /** An item previewed in the hand: drawn at HELD_ITEM, bottom-left anchored (§4.5). */
  heldItem?: RgbaImage | null;
}

/** A 32-bit view of an image's pixels when its buffer allows one; copying words is byte-order neutral. */
function words(image: RgbaImage): Uint32Array | null {
  const d = image.data;
  return d.byteOffset % 4 === 0 && d.length === image.width * image.height * 4
    ? new Uint32Array(d.buffer, d.byteOffset, d.length >> 2)
    : null;
}

/**
 * For each row of an image, the columns [start, end) outside which every pixel has alpha 0:
 * blendOnto may skip the rest, which is most of a typical body-part picture.
 */
export function visibleSpans(image: RgbaImage): Int32Array {
  const { width, height, data } = image;
  const spans = new Int32Array(height * 2);
  for (let r = 0; r < height; r++) {
    const base = r * width * 4 + 3;
    let start = 0, end = width;
    while (start < width && data[base + start * 4] === 0) start++;
    while (end > start && data[base + (end - 1) * 4] === 0) end--;
    spans[r * 2] = start;
    spans[r * 2 + 1] = end > start ? end : start;
  }
  return spans;
}

/**
 * Draws src onto dst with its top-left at (x, y), clipped to dst, using libGDX's SourceOver on
 * straight RGBA8888 with integer arithmetic and truncating division (ADL-ENGINE.md §4).
 * `spans` (from visibleSpans(src)) only speeds it up.
 */
export function blendOnto(dst: RgbaImage, src: RgbaImage, x: number, y: number, spans?: Int32Array): void {
  const x0 = Math.max(0, x), y0 = Math.max(0, y);
  const x1 = Math.min(dst.width, x + src.width), y1 = Math.min(dst.height, y + src.height);
  if (x0 >= x1 || y0 >= y1) return;
  const d = dst.data, s = src.data;
  const d32 = words(dst), s32 = d32 ? words(src) : null;
  for (let row = y0; row < y1; row++) {
    const sr = row - y;
    const c0 = spans ? Math.max(x0, x + spans[sr * 2]!) : x0;
    const c1 = spans ? Math.min(x1, x + spans[sr * 2 + 1]!) : x1;
    let di = (row * dst.width + c0) * 4;
    let si = (sr * src.width + (c0 - x)) * 4;
    for (let col = c0; col < c1; col++, di += 4, si += 4) {
      const sa = s[si + 3]!;
      if (sa === 0) continue;
      const da = d[di + 3]!;
      // An opaque source, or any source over a transparent pixel, comes out as the source itself.
      if (sa === 255 || da === 0) {
        if (s32) d32![di >> 2] = s32[si >> 2]!;
        else {
          d[di] = s[si]!;
          d[di + 1] = s[si + 1]!;
          d[di + 2] = s[si + 2]!;
          d[di + 3] = sa;
        }
        continue;
      }
      const daPrime = da - ((da * sa) / 255 | 0);
      const a = daPrime + sa;
      d[di] = ((d[di]! * daPrime + s[si]! * sa) / a) | 0;
      d[di + 1] = ((d[di + 1]! * daPrime + s[si + 1]! * sa) / a) | 0;
      d[di + 2] = ((d[di + 2]! * daPrime + s[si + 2]! * sa) / a) | 0;
      d[di + 3] = a;
    }
  }
}

/** Composes one frame (frameWidth × frameHeight) as the game does; null if it cannot be built. */
export function composeFrame(model: AdlModel, view: View, images: PartImages, options: ComposeOptions = {}): RgbaImage | null {
  const item = options.heldItem ?? null;
  const layoutOptions: LayoutOptions = { heldItem: item ? { width: item.width, height: item.height } : null };
  const layout = layoutFrame(model, view, layoutOptions);
  if (!layout) return null;
  const frame = blankImage(layout.frameWidth, layout.frameHeight);
  for (const j of layout.joints) {
    if (j.heldItem && item) {
      blendOnto(frame, item, j.left, j.top);
      continue;
    }
    if (!j.part) continue;
    const image = images.get(j.part.name);
    if (image) blendOnto(frame, image, j.left, j.top);
  }
  return frame;
}
