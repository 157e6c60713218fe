// Reordering the draw order from the Parts panel. The engine paints a skeleton's joints in
// REVERSED order (ADL-ENGINE.md §4): the first joint listed ends on top. The panel lists the
// top-most part first, so "put P above Q" moves P's joint to just before Q's in the SKELETON.
import type { AdlDocument, AdlModel, Skeleton } from '../model/model.ts';
import type { Piece } from '../text/pieces.ts';
import { done, fail, type EditResult, type TextChange } from './changes.ts';
import { unsafeReason } from './piece-edits.ts';

export type DropPlace = 'above' | 'below';

/** The raw source text of a piece, trailing spaces left in their slot; null when it spans lines. */
function pieceSource(text: string, p: Piece): string | null {
  const raw = text.slice(p.span.from, p.span.to);
  return /[\r\n]/.test(raw) ? null : raw;
}

/**
 * The changes moving `part`'s joint above (painted over) or below `target`'s in every skeleton
 * that has both. Each piece's text moves as written; the slots (line breaks, indentation,
 * separators) stay where they are, so a one-joint-per-line skeleton stays one per line.
 */
export function reorderPart(doc: AdlDocument, part: string, target: string, place: DropPlace): EditResult {
  const p = part.toUpperCase();
  const t = target.toUpperCase();
  if (p === t) return fail(`${part} cannot be moved next to itself.`);
  const changes: TextChange[] = [];
  let touched = 0;
  for (const s of doc.model.skeletons.values()) {
    const r = reorderIn(doc, s, p, t, place);
    if (typeof r === 'string') return fail(r);
    if (r === null) continue;
    touched++;
    changes.push(...r);
  }
  if (touched === 0) return fail(`No skeleton has both ${p} and ${t}: their draw order is not written anywhere.`);
  // Already in that order everywhere: an empty edit, nothing to dispatch.
  return done(changes);
}

function reorderIn(doc: AdlDocument, s: Skeleton, p: string, t: string, place: DropPlace): TextChange[] | string | null {
  const pieces = s.joints.map((j) => j.piece);
  const from = s.joints.findIndex((j) => j.name === p);
  const at = s.joints.findIndex((j) => j.name === t);
  if (from < 0 || at < 0) return null;
  const order = pieces.slice();
  const [moved] = order.splice(from, 1);
  const to = order.indexOf(pieces[at]!) + (place === 'above' ? 0 : 1);
  order.splice(to, 0, moved!);
  const changes: TextChange[] = [];
  for (let i = 0; i < pieces.length; i++) {
    if (order[i] === pieces[i]) continue;
    const slot = pieces[i]!;
    const src = pieceSource(doc.text, order[i]!);
    if (src === null || pieceSource(doc.text, slot) === null) return `Cannot reorder ${s.name}: a joint there is split over two lines.`;
    changes.push({ from: slot.span.from, to: slot.span.to, insert: src });
  }
  if (changes.length === 0) return [];
  const unsafe = unsafeReason(doc, doc.model.table.get(s.name)!.entry, pieces.map((x) => x.span), `the order of ${s.name}`);
  return unsafe ?? changes;
}

/**
 * Part names top-most first, as the stage paints them with `skeleton` (its joints in listed
 * order), then the parts that skeleton does not have, in BODYPARTS order.
 */
export function drawOrder(names: readonly string[], skeleton: Skeleton | undefined): string[] {
  if (!skeleton) return names.slice();
  const rank = new Map<string, number>();
  skeleton.joints.forEach((j, i) => { if (!rank.has(j.name)) rank.set(j.name, i); });
  const big = skeleton.joints.length;
  return names.map((n, i) => ({ n, i, r: rank.get(n) ?? big })).sort((a, b) => a.r - b.r || a.i - b.i).map((x) => x.n);
}

/** The skeleton whose order the Parts panel shows: the first one an animation uses, else the first. */
export function paintingSkeleton(model: AdlModel): Skeleton | undefined {
  const all = [...model.skeletons.values()];
  return all.find((s) => s.used) ?? all[0];
}
