// Deleting a body part everywhere it is named: its BODYPARTS piece, its joint in every skeleton
// and its moves in every frame, as one transaction. The other pieces keep their text.
import type { AdlDocument } from '../model/model.ts';
import { done, fail, type EditResult, type TextChange } from './changes.ts';
import { removePieces, unsafeReason } from './piece-edits.ts';

export function deletePart(doc: AdlDocument, part: string): EditResult {
  const name = part.toUpperCase();
  const bp = doc.model.table.get('BODYPARTS');
  if (!bp || !bp.pieces.some((p) => p.name.toUpperCase() === name)) return fail(`There is no body part ${part} in BODYPARTS.`);
  const entries = [bp, ...[...doc.model.skeletons.values()].map((s) => doc.model.table.get(s.name)!),
    ...[...doc.model.animations.values()].flatMap((a) => [...a.frames.values()].map((f) => doc.model.table.get(f.key)!))];
  if (bp.pieces.every((p) => p.name.toUpperCase() === name)) return fail(`${name} is the only body part: BODYPARTS cannot be left empty.`);
  const changes: TextChange[] = [];
  for (const e of entries) {
    const idx = new Set(e.pieces.flatMap((p, i) => (p.name.toUpperCase() === name ? [i] : [])));
    if (idx.size === 0) continue;
    const unsafe = unsafeReason(doc, e.entry, [...idx].map((i) => e.pieces[i]!.span), `${name} in ${e.entry.key}`);
    if (unsafe) return fail(unsafe);
    changes.push(...removePieces(doc.text, e.entry, e.pieces, idx));
  }
  return done(changes, bp.entry.span.from);
}
