// An anchor outside its image: the game still loads the file, but draws the part away from its
// joint (the image's top-left is the joint minus the anchor), which reads as a part floating off.
// Needs the images' sizes, so like the missing-image warnings it is found where images are known.
import { DIAGNOSTIC_CODES, type Diagnostic } from '../model/diagnostics.ts';
import type { AdlModel, Part } from '../model/model.ts';

export interface ImageSize {
  width: number;
  height: number;
}

/** True when the anchor is one of the image's pixels (from its top-left, y down). */
function anchorInside(part: Part, size: ImageSize): boolean {
  return part.anchorX >= 0 && part.anchorY >= 0 && part.anchorX < size.width && part.anchorY < size.height;
}

/** The nearest pixel inside the image to the part's anchor. */
export function nearestInside(part: Part, size: ImageSize): { anchorX: number; anchorY: number } {
  const clamp = (v: number, n: number) => Math.min(Math.max(v, 0), Math.max(0, n - 1));
  return { anchorX: clamp(part.anchorX, size.width), anchorY: clamp(part.anchorY, size.height) };
}

/** A warning at each anchor outside its part's image; `sizeOf` gives the image a part is drawn with. */
export function anchorDiagnostics(model: AdlModel, sizeOf: (part: Part) => ImageSize | undefined): Diagnostic[] {
  const out: Diagnostic[] = [];
  for (const part of model.parts) {
    const size = sizeOf(part);
    if (!size || anchorInside(part, size)) continue;
    const p = part.piece;
    const from = p.xSpan?.from ?? p.span.from, to = p.ySpan?.to ?? p.span.to;
    out.push({
      severity: DIAGNOSTIC_CODES['anchor-outside-image'], code: 'anchor-outside-image', subject: part.name, from, to,
      message: `${part.name}: the anchor ${part.anchorX},${part.anchorY} is outside its ${size.width} × ${size.height} image, so the game draws the part away from its joint.`,
    });
  }
  return out;
}
