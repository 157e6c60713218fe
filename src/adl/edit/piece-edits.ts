import type { Diagnostic } from '../model/diagnostics.ts';
import type { AdlDocument } from '../model/model.ts';
import type { Piece } from '../text/pieces.ts';
import type { PropEntry } from '../text/properties.ts';
import type { Span } from '../text/span.ts';
import type { TextChange } from './changes.ts';
import { afterBreak, continuationAt, intText, lineEnd, lineStart, onlyWs, valueCut } from './text.ts';

/** True when a diagnostic's range meets a span (an empty range meets what it touches). */
export function touches(d: { from: number; to: number }, s: Span): boolean {
  if (d.from === d.to || s.from === s.to) return d.from <= s.to && s.from <= d.to;
  return d.from < s.to && s.from < d.to;
}

/** Error diagnostics meeting any of the spans. */
export function errorsAt(doc: AdlDocument, spans: Span[]): Diagnostic[] {
  return doc.diagnostics.filter((d) => d.severity === 'error' && spans.some((s) => touches(d, s)));
}

/**
 * Why an edit of `entry` (at `spans`) is unsafe, or null. A malformed escape anywhere in the
 * entry refuses it (the decoded text is then a guess); other errors only when they meet the
 * text being changed, so a healthy piece stays editable while another one is broken.
 */
export function unsafeReason(doc: AdlDocument, entry: PropEntry, spans: Span[], what: string): string | null {
  const bad = doc.diagnostics.find((d) => d.code === 'bad-unicode-escape' && touches(d, entry.span));
  if (bad) return `Cannot edit ${what}: its line has a malformed \\u escape. Fix that first.`;
  // Errors about the key (a missing frame, a missing DELAY) do not concern the value's text.
  const inKey = (d: Diagnostic) => d.from >= entry.keySpan.from && d.to <= entry.keySpan.to;
  const err = errorsAt(doc, spans).find((d) => !inKey(d));
  if (err) return `Cannot edit ${what}: ${err.message}`;
  return null;
}

/** Decoded positions (into the value) of a piece's parts, as splitPieces cuts them. */
export interface PieceLayout {
  nameEnd: number;
  /** Input start and end; equal to nameEnd for a bare name. */
  inputStart: number;
  inputEnd: number;
  /** Just after the last character that is not a space. */
  contentEnd: number;
}

/** Where a piece's name, input and content lie in the decoded value. */
export function pieceLayout(p: Piece): PieceLayout {
  const t = p.text;
  const sp = t.indexOf(' ');
  let contentEnd = t.length;
  while (contentEnd > 0 && t.charCodeAt(contentEnd - 1) === 0x20) contentEnd--;
  if (sp < 0) return { nameEnd: p.to, inputStart: p.to, inputEnd: p.to, contentEnd: p.from + contentEnd };
  let s = sp;
  while (s < t.length && t.charCodeAt(s) === 0x20) s++;
  let e = t.indexOf(' ', s);
  if (e < 0) e = t.length;
  return { nameEnd: p.from + sp, inputStart: p.from + s, inputEnd: p.from + e, contentEnd: p.from + contentEnd };
}

/** The change rewriting one number of an ivec2 piece, or null when it already has that value. */
export function numberChange(p: Piece, axis: 'x' | 'y', value: number): TextChange | null {
  const span = axis === 'x' ? p.xSpan : p.ySpan;
  const old = axis === 'x' ? p.x : p.y;
  if (!span || old === value) return null;
  // The source span covers escapes such as \u0031, so the whole number is rewritten as digits.
  return { from: span.from, to: span.to, insert: intText(value) };
}

/** The changes setting an ivec2 piece to x,y: just the digits that differ. */
export function vectorChanges(p: Piece, x: number, y: number): TextChange[] {
  return [numberChange(p, 'x', x), numberChange(p, 'y', y)].filter((c): c is TextChange => c !== null);
}

/** The changes emptying an entry's value, keeping everything up to the value as written. */
export function clearValue(text: string, entry: PropEntry): TextChange[] {
  const from = valueCut(text, entry);
  return from < entry.valueSpan.to ? [{ from, to: entry.valueSpan.to, insert: '' }] : [];
}

/**
 * The changes removing some pieces of an entry with exactly one adjacent `;` each, keeping the
 * continuations around them. Removing every piece empties the value.
 */
export function removePieces(text: string, entry: PropEntry, pieces: readonly Piece[], remove: Set<number>): TextChange[] {
  if (remove.size === 0) return [];
  if (remove.size >= pieces.length) return clearValue(text, entry);
  const map = entry.valueMap;
  const changes: TextChange[] = [];
  const last = pieces.length - 1;
  for (let i = 0; i <= last; i++) {
    if (!remove.has(i)) continue;
    let j = i;
    while (j < last && remove.has(j + 1)) j++;
    const first = pieces[i]!;
    if (j === last) {
      // A run at the end goes with the `;` before it, from where the kept piece's text ends.
      const prev = pieces[i - 1]!;
      const from = prev.to > prev.from ? map.end(prev.to - 1) : map.start(prev.to);
      changes.push({ from, to: entry.valueSpan.to, insert: '' });
      break;
    }
    // Otherwise the run goes with the `;` after it.
    const semicolonEnd = map.end(pieces[j]!.to);
    let from = first.span.from;
    let to = semicolonEnd;
    const ls = lineStart(text, from);
    if (ls > entry.span.from && onlyWs(text, ls, from) && continuationAt(text, to)) {
      // The run fills whole continuation lines: drop those lines, the line above still continues.
      from = ls;
      to = afterBreak(text, lineEnd(text, to));
    }
    changes.push({ from, to, insert: '' });
    i = j;
  }
  return changes;
}

/**
 * The change appending `pieceText` as a new last piece: after the last piece's text, on its
 * physical line and before trailing spaces; into an empty value right after the separator.
 */
export function appendPiece(text: string, entry: PropEntry, pieces: readonly Piece[], pieceText: string): TextChange {
  const lastPiece = pieces[pieces.length - 1]!;
  if (entry.value === '') {
    const at = entry.valueSpan.from;
    // A bare key with nothing after it needs a separator before the value.
    return { from: at, to: at, insert: (at === entry.keySpan.to ? '=' : '') + pieceText };
  }
  const end = pieceLayout(lastPiece).contentEnd;
  const at = end > 0 ? entry.valueMap.end(end - 1) : entry.valueSpan.from;
  return { from: at, to: at, insert: ';' + pieceText };
}
