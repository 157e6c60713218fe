// The quick fix for an anchor outside its image: the anchor moves to the nearest pixel inside the
// image, so the part sits on its joint again (only the anchor's numbers change).
import { nearestInside } from '../render/anchors.ts';
import type { Diagnostic } from '../model/diagnostics.ts';
import type { AdlDocument } from '../model/model.ts';
import type { ImageSizes, QuickFix } from './bodyparts.ts';
import { setPartAnchor } from './drag.ts';

/** `sizes`: the image each part is drawn with, by BODYPARTS name. */
export function anchorInsideFix(doc: AdlDocument, d: Diagnostic, sizes: ImageSizes | undefined): QuickFix[] {
  const part = d.subject ? doc.model.partByName.get(d.subject) : undefined;
  const size = part && sizes?.get(part.name);
  if (!part || !size) return [];
  const to = nearestInside(part, size);
  const r = setPartAnchor(doc, part.name, to.anchorX, to.anchorY);
  return r.ok ? [{ title: `Move the anchor inside the image (to ${to.anchorX},${to.anchorY})`, changes: r.changes }] : [];
}
