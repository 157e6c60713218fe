// A joint's handle on the stage: the square marker the renderer draws and the area a press on it
// grabs. One definition for both, so what is drawn is what can be grabbed.
import { framePixel, frameToDevice, type DevicePoint, type ViewTransform } from '../coords.ts';

export interface HandleBox {
  /** Device pixel at the marker's centre. */
  cx: number;
  cy: number;
  /** Half the size of the coloured square (its outline adds one pixel each side). */
  k: number;
}

/** The handle of the joint on frame pixel (col, row). */
export function jointHandle(col: number, row: number, t: ViewTransform): HandleBox {
  const z = t.zoom;
  const p = frameToDevice(framePixel(col, row), t);
  return { cx: Math.floor(p.x + z / 2), cy: Math.floor(p.y + z / 2), k: Math.max(2, Math.min(5, Math.floor(z / 2))) };
}

/** True when a device point is on the handle, outline included. */
export function onHandle(h: HandleBox, p: DevicePoint): boolean {
  return Math.abs(Math.floor(p.x) - h.cx) <= h.k + 1 && Math.abs(Math.floor(p.y) - h.cy) <= h.k + 1;
}
