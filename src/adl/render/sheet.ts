import { blendOnto, visibleSpans, type PartImages } from './compose.ts';
import { blankImage, type RgbaImage } from './image.ts';
import { hashMapOrder } from './javaorder.ts';
import { frameNumbers, layoutFrame } from './layout.ts';
import type { AdlModel } from '../model/model.ts';

/** Largest sheet side the exporter builds (a TGA stores 16-bit sizes). */
export const MAX_SHEET_SIDE = 32768;
/** Largest sheet pixel count the exporter builds (256 MB of RGBA). */
export const MAX_SHEET_PIXELS = 64 * 1024 * 1024;

/** One frame as the sheet assembler visits it. */
export interface SheetFrame {
  /** The engine's key for it, e.g. `ANIM_RUN_2`. */
  key: string;
  animation: string;
  frame: number;
  /** Where the frame's top-left goes on the sheet (y may be negative for a ROW below 1). */
  x: number;
  y: number;
}

/** The sheet's size in pixels: cols × frameWidth by rows × frameHeight (not checked). */
export function sheetSize(model: AdlModel): { width: number; height: number } {
  return { width: model.cols * model.frameWidth, height: model.rows * model.frameHeight };
}

/** Why no sheet can be built from this model, or null if one can. */
export function sheetProblem(model: AdlModel): string | null {
  if (model.frameWidth <= 0 || model.frameHeight <= 0) return 'the frame size is unknown (CONFIG SIZE is missing or invalid)';
  if (model.animations.size === 0) return 'there is no animation';
  if (model.rows < 1) return 'every ROW is below 1, so the sheet has no rows';
  if (model.cols < 1) return 'no animation has a frame numbered 1 or more';
  const { width, height } = sheetSize(model);
  if (width > MAX_SHEET_SIDE || height > MAX_SHEET_SIDE || width * height > MAX_SHEET_PIXELS) {
    return `the sheet would be ${width} × ${height} pixels (${model.cols} frames wide, ${model.rows} rows), ` +
      `beyond the limit of ${MAX_SHEET_SIDE} per side and ${MAX_SHEET_PIXELS} pixels`;
  }
  return null;
}

/**
 * Frames in the order the engine draws them onto the sheet: its `transforms` HashMap, filled
 * with frames 1..count of each animation taken in the `animations` HashMap's order, which is
 * filled in propTable order (approximated by source order, as model.animations keeps it).
 */
export function sheetFrameOrder(model: AdlModel): SheetFrame[] {
  const byKey = new Map<string, SheetFrame>();
  for (const name of hashMapOrder(model.animations.keys())) {
    const anim = model.animations.get(name)!;
    if (anim.row === null || anim.skeleton === null) continue;
    for (const n of frameNumbers(anim)) {
      const key = `${name}_${n}`;
      byKey.set(key, { key, animation: name, frame: n, x: (n - 1) * model.frameWidth, y: (anim.row - 1) * model.frameHeight });
    }
  }
  return hashMapOrder(byKey.keys()).map((k) => byKey.get(k)!);
}

/**
 * Builds the whole sheet as the engine's AssembleSheetPixmap does: each frame composed into a
 * fresh transparent frame, then SourceOver-blended onto the sheet, in the engine's frame order.
 * Parts without an image are skipped. Returns null when no sheet can be built (see sheetProblem).
 */
export function composeSheet(model: AdlModel, images: PartImages): RgbaImage | null {
  if (sheetProblem(model) !== null) return null;
  const { width, height } = sheetSize(model);
  const sheet = blankImage(width, height);
  const frame = blankImage(model.frameWidth, model.frameHeight);
  // A cell nothing was drawn on yet is transparent black, where SourceOver is an exact copy.
  const drawn = new Uint8Array(model.rows * model.cols);
  const spans = new Map<RgbaImage, Int32Array>();
  for (const image of images.values()) spans.set(image, visibleSpans(image));
  for (const f of sheetFrameOrder(model)) {
    if (f.y < 0) continue; // a ROW below 1 lies wholly above the sheet
    const layout = layoutFrame(model, { kind: 'animation', animation: f.animation, frame: f.frame });
    if (!layout) continue;
    frame.data.fill(0);
    for (const j of layout.joints) {
      const image = j.part ? images.get(j.part.name) : undefined;
      if (image) blendOnto(frame, image, j.left, j.top, spans.get(image));
    }
    const cell = (f.y / model.frameHeight) * model.cols + f.x / model.frameWidth;
    if (drawn[cell]) blendOnto(sheet, frame, f.x, f.y);
    else copyInto(sheet, frame, f.x, f.y);
    drawn[cell] = 1;
  }
  return sheet;
}

/** Copies src wholly inside dst at (x, y). */
function copyInto(dst: RgbaImage, src: RgbaImage, x: number, y: number): void {
  const rowBytes = src.width * 4;
  for (let r = 0; r < src.height; r++) {
    const from = r * rowBytes;
    dst.data.set(src.data.subarray(from, from + rowBytes), ((y + r) * dst.width + x) * 4);
  }
}
