// Adding a body part from an image that matches none (issue 17.2 "Add as a new part"): its
// BODYPARTS piece at the end, and its joint in every skeleton, listed first so it is painted on
// top, at a place beside the body where it can be seen and moved. One transaction.
import type { AdlDocument } from '../model/model.ts';
import type { Piece } from '../text/pieces.ts';
import type { PropEntry } from '../text/properties.ts';
import { done, fail, type EditResult, type TextChange } from './changes.ts';
import { appendPiece, unsafeReason } from './piece-edits.ts';
import { lineStart } from './text.ts';

/** The break and indentation between two pieces written on separate lines, or null. */
function lineGap(text: string, a: Piece, b: Piece): string | null {
  const gap = text.slice(a.span.to, b.span.from);
  const m = /;\s*\\(\r\n|\r|\n)/.exec(gap);
  if (!m) return null;
  const ls = lineStart(text, b.span.from);
  return '\\' + m[1] + text.slice(ls, b.span.from);
}

export interface NewPart {
  name: string;
  anchorX: number;
  anchorY: number;
  /** Where the joint goes in every skeleton; by default 8 px right of the right-most joint, on the ground. */
  x?: number;
  y?: number;
}

export function addPart(doc: AdlDocument, part: NewPart): EditResult {
  const name = part.name.toUpperCase();
  if (!/^[A-Z0-9_]+$/.test(name)) return fail(`${part.name} cannot be a part name: use letters, digits and _ only.`);
  if (name === 'ALL') return fail('ALL moves the whole body in a frame: it cannot be a part name.');
  const bp = doc.model.table.get('BODYPARTS');
  if (!bp) return fail('This file has no BODYPARTS to add a part to.');
  if (bp.pieces.some((p) => p.name.toUpperCase() === name)) return fail(`${name} is already in BODYPARTS.`);
  const changes: TextChange[] = [];
  const unsafeBp = unsafeReason(doc, bp.entry, [{ from: bp.entry.valueSpan.to, to: bp.entry.valueSpan.to }], 'BODYPARTS');
  if (unsafeBp) return fail(unsafeBp);
  changes.push(appendOnOwnLine(doc.text, bp.entry, bp.pieces, `${name} ${part.anchorX},${part.anchorY}`));
  const skeletons = [...doc.model.skeletons.values()];
  const maxX = Math.max(0, ...skeletons.flatMap((s) => s.joints.map((j) => j.x)));
  const x = part.x ?? maxX + 8;
  const y = part.y ?? 0;
  for (const s of skeletons) {
    if (s.joints.some((j) => j.name === name)) continue;
    const keyed = doc.model.table.get(s.name)!;
    const first = keyed.pieces[0];
    const piece = `${name} ${x},${y}`;
    if (!first || keyed.entry.value === '') {
      changes.push(appendPiece(doc.text, keyed.entry, keyed.pieces, piece));
      continue;
    }
    const unsafe = unsafeReason(doc, keyed.entry, [{ from: first.span.from, to: first.span.from }], s.name);
    if (unsafe) return fail(unsafe);
    const second = keyed.pieces[1];
    const gap = second ? lineGap(doc.text, first, second) : null;
    changes.push({ from: first.span.from, to: first.span.from, insert: piece + ';' + (gap ?? '') });
  }
  return done(changes);
}

/** appendPiece, but on a line of its own when the entry lists one piece a line. */
function appendOnOwnLine(text: string, entry: PropEntry, pieces: readonly Piece[], pieceText: string): TextChange {
  const n = pieces.length;
  const gap = n >= 2 ? lineGap(text, pieces[n - 2]!, pieces[n - 1]!) : null;
  const c = appendPiece(text, entry, pieces, pieceText);
  return gap && c.insert.startsWith(';') ? { ...c, insert: ';' + gap + pieceText } : c;
}
