// The three coordinate spaces of the stage, kept apart by type so a y-up ADL offset can never be
// passed where a y-down frame pixel or a screen position is expected. All conversions live here.

declare const space: unique symbol;
type In<S extends string> = { readonly [space]: S };

/** ADL space: pixels from the origin (originX, bottom row), x right, y UP (SKELETON, frames). */
export type AdlPoint = { readonly x: number; readonly y: number } & In<'adl'>;
/** Frame-pixel space: column from the frame's left edge, row from its top edge (y down). */
export type FramePixel = { readonly col: number; readonly row: number } & In<'frame'>;
/** Device pixels from the canvas's top-left corner (what the GPU draws). */
export type DevicePoint = { readonly x: number; readonly y: number } & In<'device'>;
/** CSS pixels from the canvas's top-left corner (what pointer events report). */
export type CssPoint = { readonly x: number; readonly y: number } & In<'css'>;

export const adlPoint = (x: number, y: number) => ({ x, y }) as AdlPoint;
export const framePixel = (col: number, row: number) => ({ col, row }) as FramePixel;
export const devicePoint = (x: number, y: number) => ({ x, y }) as DevicePoint;
export const cssPoint = (x: number, y: number) => ({ x, y }) as CssPoint;

/** What a frame needs for conversions: its size and the origin column. */
export interface FrameGeometry {
  frameWidth: number;
  frameHeight: number;
  originX: number;
}

/** Frame pixel to ADL offset: x = col - originX, y = frameHeight - 1 - row. */
export function frameToAdl(p: FramePixel, g: FrameGeometry): AdlPoint {
  return adlPoint(p.col - g.originX, g.frameHeight - 1 - p.row);
}

export function cssToDevice(p: CssPoint, dpr: number): DevicePoint {
  return devicePoint(p.x * dpr, p.y * dpr);
}

/** How the frame is placed on the canvas, in device pixels (whole numbers, so pixels stay crisp). */
export interface ViewTransform {
  /** Device pixels per frame pixel, a whole number of at least 1. */
  zoom: number;
  /** Device position of the top-left corner of frame pixel (0, 0) as it is drawn unflipped. */
  offsetX: number;
  offsetY: number;
  /** Mirrored about the origin column, as the game draws a character facing the other way. */
  flip: boolean;
  originX: number;
}

/** The displayed column of a frame column: flipping maps column c to 2 * originX - c. */
export function displayColumn(col: number, t: ViewTransform): number {
  return t.flip ? 2 * t.originX - col : col;
}

/** Device position of the top-left corner of a frame pixel's square on the canvas. */
export function frameToDevice(p: FramePixel, t: ViewTransform): DevicePoint {
  return devicePoint(t.offsetX + displayColumn(p.col, t) * t.zoom, t.offsetY + p.row * t.zoom);
}

/** The frame pixel under a device position (it may lie outside the frame). */
export function deviceToFrame(p: DevicePoint, t: ViewTransform): FramePixel {
  const shown = Math.floor((p.x - t.offsetX) / t.zoom);
  const col = t.flip ? 2 * t.originX - shown : shown;
  return framePixel(col, Math.floor((p.y - t.offsetY) / t.zoom));
}

export function insideFrame(p: FramePixel, g: FrameGeometry): boolean {
  return p.col >= 0 && p.row >= 0 && p.col < g.frameWidth && p.row < g.frameHeight;
}
