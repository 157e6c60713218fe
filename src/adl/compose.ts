import { blankImage, type RgbaImage } from './image.ts';
import { layoutFrame, type LayoutOptions, type View } from './layout.ts';
import type { AdlModel } from './model.ts';

/** Decoded part images, keyed by BODYPARTS name as written. */
export type PartImages = ReadonlyMap<string, RgbaImage>;

export interface ComposeOptions {
  /** An item previewed in the hand: drawn at HELD_ITEM, bottom-left anchored (§4.5). */
  heldItem?: RgbaImage | null;
}

/**
 * Draws src onto dst with its top-left at (x, y), clipped to dst, using libGDX's SourceOver on
 * straight RGBA8888 with integer arithmetic and truncating division (ADL-ENGINE.md §4).
 */
export function blendOnto(dst: RgbaImage, src: RgbaImage, x: number, y: number): void {
  const x0 = Math.max(0, x), y0 = Math.max(0, y);
  const x1 = Math.min(dst.width, x + src.width), y1 = Math.min(dst.height, y + src.height);
  if (x0 >= x1 || y0 >= y1) return;
  const d = dst.data, s = src.data;
  for (let row = y0; row < y1; row++) {
    let di = (row * dst.width + x0) * 4;
    let si = ((row - y) * src.width + (x0 - x)) * 4;
    for (let col = x0; col < x1; col++, di += 4, si += 4) {
      const sa = s[si + 3]!;
      if (sa === 0) continue;
      if (sa === 255) {
        d[di] = s[si]!;
        d[di + 1] = s[si + 1]!;
        d[di + 2] = s[si + 2]!;
        d[di + 3] = 255;
        continue;
      }
      const da = d[di + 3]!;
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
