// What a press on the stage picks: a joint handle that is drawn (the selected joint's, or every
// joint's with the Joints overlay), else the topmost part whose image is not transparent at that
// frame pixel, using the very layout the frame was composed from (last in paint order is on top).
import type { PartImages } from '../../adl/index.ts';
import type { FrameLayout, PlacedJoint } from '../../adl/index.ts';
import { insideFrame, type DevicePoint, type FramePixel, type ViewTransform } from '../coords.ts';
import { jointHandle, onHandle } from './handle.ts';

/** The topmost drawn part with a non-transparent pixel at p (pixels clipped off the frame never count). */
export function partPixelAt(layout: FrameLayout, images: PartImages, p: FramePixel): PlacedJoint | null {
  if (!insideFrame(p, layout)) return null;
  for (let i = layout.joints.length - 1; i >= 0; i--) {
    const j = layout.joints[i]!;
    if (!j.part || j.heldItem) continue;
    const img = images.get(j.part.name);
    if (!img) continue;
    const x = p.col - j.left, y = p.row - j.top;
    if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
    if (img.data[(y * img.width + x) * 4 + 3]! > 0) return j;
  }
  return null;
}

export interface PickOptions {
  /** The selected joint: its handle is drawn and can be grabbed. */
  selected: string | null;
  /** The Joints overlay is on: every joint's handle can be grabbed. */
  handles: boolean;
}

/** The joint picked at a device point: a handle first (drawn on top), then a part's pixel. */
export function pickJoint(
  layout: FrameLayout, images: PartImages, t: ViewTransform, at: DevicePoint, p: FramePixel, o: PickOptions,
): string | null {
  // Later joints paint on top, and their handles too.
  for (let i = layout.joints.length - 1; i >= 0; i--) {
    const j = layout.joints[i]!;
    if (!o.handles && j.joint !== o.selected) continue;
    if (onHandle(jointHandle(j.col, j.row, t), at)) return j.joint;
  }
  return partPixelAt(layout, images, p)?.joint ?? null;
}
