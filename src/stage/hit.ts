// Which part is under a frame pixel: the topmost drawn part whose image is not transparent there.
import type { FrameLayout, PlacedJoint } from '../adl/index.ts';
import type { PartImages } from '../adl/index.ts';
import type { FramePixel } from './coords.ts';

export function partAt(layout: FrameLayout, images: PartImages, p: FramePixel): PlacedJoint | null {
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
