// Composing what the stage and the thumbnails show, from the model, the images and the UI state.
import { composeFrame, type PartImages } from '../adl/index.ts';
import type { RgbaImage } from '../adl/index.ts';
import { layoutFrame, type FrameLayout, type View } from '../adl/index.ts';
import type { AdlModel } from '../adl/index.ts';
import { displayImage, GHOST_TINT, makeBackdrop, mirror, outlineGhost, silhouette, type BackdropOptions } from '../stage/composite.ts';
import { stepFrame } from '../stage/playback.ts';
import { composePreview, type PreviewExtras } from '../io/preview.ts';

export interface FrameGeometryFull {
  frameWidth: number;
  frameHeight: number;
  originX: number;
  sizeW: number;
  sizeH: number;
}

export function geometryOf(model: AdlModel): FrameGeometryFull | null {
  if (model.frameWidth <= 0 || model.frameHeight <= 0) return null;
  return {
    frameWidth: model.frameWidth, frameHeight: model.frameHeight, originX: model.originX ?? 0,
    sizeW: model.sizeW ?? model.frameWidth - 32, sizeH: model.sizeH ?? model.frameHeight - 16,
  };
}

const backdrops = new Map<string, RgbaImage>();

/** Backdrops are reused: they only depend on size and options. */
export function backdropFor(w: number, h: number, o: BackdropOptions): RgbaImage {
  const key = `${w}x${h}:${o.checker ? 1 : 0}${o.headroom ? 1 : 0}:${o.cell}`;
  let b = backdrops.get(key);
  if (!b) {
    if (backdrops.size > 32) backdrops.clear();
    b = makeBackdrop(w, h, o);
    backdrops.set(key, b);
  }
  return b;
}

export interface OnionOptions {
  range: number;
  opacity: number;
  loop: boolean;
}

export interface Composed {
  /** The game's frame, straight RGBA, exactly as composeFrame builds it. */
  frame: RgbaImage;
  /** What is uploaded: opaque, ghosts included, mirrored when flipped. */
  display: RgbaImage;
  layout: FrameLayout | null;
}

/**
 * The ghost frames around frame n of an animation: earlier frames as filled warm ghosts, then
 * later ones as cool outlines over them (farthest first in each), so the two stay apart even
 * where they are the same frame.
 */
function ghosts(model: AdlModel, view: View, images: PartImages, count: number, onion: OnionOptions): RgbaImage[] {
  if (view.kind !== 'animation' || count < 2) return [];
  const fills: RgbaImage[] = [], outlines: RgbaImage[] = [];
  for (let k = Math.min(onion.range, count - 1); k >= 1; k--) {
    const fade = onion.opacity * (1 - (k - 1) / (onion.range + 1));
    for (const dir of [-1, 1] as const) {
      const raw = view.frame + dir * k;
      if (!onion.loop && (raw < 1 || raw > count)) continue;
      const n = stepFrame(view.frame, dir * k, count);
      if (n === view.frame) continue;
      const f = composeFrame(model, { ...view, frame: n }, images);
      if (!f) continue;
      if (dir < 0) fills.push(silhouette(f, GHOST_TINT.before, fade));
      else outlines.push(outlineGhost(f, GHOST_TINT.after, fade));
    }
  }
  return [...fills, ...outlines];
}

const imageIds = new WeakMap<RgbaImage, number>();
let nextImageId = 0;

/**
 * What composeFrame's picture of a view depends on: the frame's size and each part's image and
 * place in paint order. Equal keys give equal pictures, so a drag in one frame repaints one thumbnail.
 */
export function pictureKey(model: AdlModel, view: View, images: PartImages): string {
  const layout = layoutFrame(model, view);
  if (!layout) return 'none';
  let key = `${layout.frameWidth}x${layout.frameHeight}`;
  for (const j of layout.joints) {
    const image = j.part ? images.get(j.part.name) : undefined;
    if (!image) continue;
    let id = imageIds.get(image);
    if (id === undefined) imageIds.set(image, (id = nextImageId++));
    key += `;${id}@${j.left},${j.top}`;
  }
  return key;
}

/** Composes a view for display; null when the model cannot build it. */
export function composeForDisplay(
  model: AdlModel, view: View, images: PartImages, backdrop: BackdropOptions,
  options: { flip: boolean; onion: OnionOptions | null; count: number; extras?: PreviewExtras | null },
): Composed | null {
  // Equipment and sibling layers are drawn on stage only; without them this is composeFrame.
  const frame = composePreview(model, view, images, options.extras);
  if (!frame) return null;
  const bd = backdropFor(frame.width, frame.height, backdrop);
  const gh = options.onion ? ghosts(model, view, images, options.count, options.onion) : [];
  let display = displayImage(frame, bd, gh);
  if (options.flip) display = mirror(display);
  return { frame, display, layout: layoutFrame(model, view) };
}
