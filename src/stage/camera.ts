// Pan and zoom as pure functions of a small camera record, computed in device pixels so every
// frame pixel covers a whole number of device pixels at any devicePixelRatio.
import { type DevicePoint, type FrameGeometry, type ViewTransform } from './coords.ts';

export const MIN_ZOOM = 1;
export const MAX_ZOOM = 12;

/** What the user controls: a zoom level (1–12×) and how far the frame is panned from centre. */
export interface Camera {
  level: number;
  /** Device pixels from the viewport's centre to the frame's centre; whole numbers. */
  panX: number;
  panY: number;
}

/** The canvas in device pixels. */
export interface Viewport {
  width: number;
  height: number;
  dpr: number;
}

export const clampLevel = (level: number) => Math.min(MAX_ZOOM, Math.max(MIN_ZOOM, Math.round(level)));

/**
 * Device pixels per frame pixel for a zoom level: the level in CSS pixels, rounded to whole device
 * pixels (at dpr 1.25, 3× is 4 device pixels), never less than one.
 */
export function deviceZoom(level: number, dpr: number): number {
  return Math.max(1, Math.round(clampLevel(level) * dpr));
}

/** Where the frame goes on the canvas for this camera. */
export function viewTransform(camera: Camera, viewport: Viewport, g: FrameGeometry, flip: boolean): ViewTransform {
  const zoom = deviceZoom(camera.level, viewport.dpr);
  const offsetX = Math.round((viewport.width - g.frameWidth * zoom) / 2 + camera.panX);
  const offsetY = Math.round((viewport.height - g.frameHeight * zoom) / 2 + camera.panY);
  return { zoom, offsetX, offsetY, flip, originX: g.originX };
}

/** The largest level at which the whole frame fits in the viewport with a margin. */
export function fitLevel(viewport: Viewport, g: FrameGeometry): number {
  if (g.frameWidth <= 0 || g.frameHeight <= 0) return MIN_ZOOM;
  for (let level = MAX_ZOOM; level > MIN_ZOOM; level--) {
    const z = deviceZoom(level, viewport.dpr);
    if (g.frameWidth * z <= viewport.width * 0.92 && g.frameHeight * z <= viewport.height * 0.92) return level;
  }
  return MIN_ZOOM;
}

/** Fit and centre. */
export function fitCamera(viewport: Viewport, g: FrameGeometry): Camera {
  return { level: fitLevel(viewport, g), panX: 0, panY: 0 };
}

/** Changes the level keeping the frame point under `at` (device pixels) where it is. */
export function zoomAt(camera: Camera, level: number, at: DevicePoint, viewport: Viewport): Camera {
  const next = clampLevel(level);
  if (next === camera.level) return camera;
  const z0 = deviceZoom(camera.level, viewport.dpr), z1 = deviceZoom(next, viewport.dpr);
  // The frame centre sits at viewport centre + pan; scale its distance from `at` by z1 / z0.
  const cx = viewport.width / 2 + camera.panX, cy = viewport.height / 2 + camera.panY;
  const nx = at.x + (cx - at.x) * (z1 / z0), ny = at.y + (cy - at.y) * (z1 / z0);
  return { level: next, panX: Math.round(nx - viewport.width / 2), panY: Math.round(ny - viewport.height / 2) };
}

export function panBy(camera: Camera, dx: number, dy: number): Camera {
  return { ...camera, panX: Math.round(camera.panX + dx), panY: Math.round(camera.panY + dy) };
}

/**
 * The largest whole number of device pixels that fits in a CSS length and whose CSS length
 * (device / dpr) the browser can hold exactly: layout keeps lengths in 1/64 CSS px, so a canvas
 * of 534.4 CSS px would be laid out 0.008 px off and scaled (blurred) by the compositor.
 */
export function deviceLength(css: number, dpr: number): number {
  const most = Math.max(1, Math.floor(css * dpr + 1e-6));
  for (let d = most; d > Math.max(0, most - 256); d--) {
    const units = (d / dpr) * 64;
    if (Math.abs(units - Math.round(units)) < 1e-6) return d;
  }
  return most;
}

/**
 * The first CSS position at or after `css` that lies on a whole device pixel and that layout can
 * hold exactly (a multiple of 1/64 px). Placing the canvas there keeps the compositor from
 * filtering it by a fraction of a pixel (at dpr 1.25 these are the multiples of 4 CSS px).
 */
export function devicePixelStart(css: number, dpr: number): number {
  const first = Math.ceil(css * dpr - 1e-6);
  for (let k = first; k < first + 256; k++) {
    const c = k / dpr;
    if (Math.abs(c * 64 - Math.round(c * 64)) < 1e-6) return Math.round(c * 64) / 64;
  }
  return first / dpr;
}

/** Device size of a CSS box, and the CSS size that maps back to exactly that many device pixels. */
export function deviceBox(cssWidth: number, cssHeight: number, dpr: number): Viewport & { cssWidth: number; cssHeight: number } {
  const width = deviceLength(cssWidth, dpr);
  const height = deviceLength(cssHeight, dpr);
  return { width, height, dpr, cssWidth: width / dpr, cssHeight: height / dpr };
}
