import type { PropEntry } from './properties.ts';
import type { Span } from './span.ts';

/** How the engine types a piece's input (ADPropertyObject). */
export type InputKind = 'none' | 'ivec2' | 'float' | 'string';

/** One `;`-separated piece of a value: `NAME input`, or a bare name. */
export interface Piece {
  /** The piece's text, and its range in the decoded value. */
  text: string;
  from: number;
  to: number;
  span: Span;
  /** Where to mark a problem: the span, or for an empty piece the `;` next to it. */
  mark: Span;
  /** Text before the first run of spaces (the whole piece for a bare name). */
  name: string;
  nameSpan: Span;
  kind: InputKind;
  /** Text between the first and second run of spaces; null for a bare name. */
  input: string | null;
  inputSpan: Span | null;
  /** ivec2 components; NaN when a component does not fit a 32-bit int (the engine throws). */
  x: number;
  y: number;
  xSpan: Span | null;
  ySpan: Span | null;
  /** float input, rounded to 32 bits as the engine stores it. */
  num: number;
  /** Anything after a second run of spaces: the engine ignores it. */
  restSpan: Span | null;
}

const IVEC2 = /^(-?[0-9]+),(-?[0-9]+)$/;
const FLOAT = /^-?[0-9]+(\.[0-9]*)?$/;

/** Integer.parseInt's range; anything outside it makes the engine throw. */
function toInt(s: string): number {
  const v = Number(s);
  // `| 0` because a Java int has no -0 ("-0" is 0).
  return v >= -2147483648 && v <= 2147483647 ? v | 0 : NaN;
}

/** Java Float.parseFloat on text the float regex accepted, rounded to 32 bits. */
export function toFloat32(s: string): number {
  return Math.fround(Number(s));
}

/** Kotlin's Float.toInt(): truncation, NaN to 0, clamped to the int range. */
export function floatToInt(f: number): number {
  if (Number.isNaN(f)) return 0;
  // `+ 0` turns -0 into 0: an int has no sign of zero.
  return Math.max(-2147483648, Math.min(2147483647, Math.trunc(f))) + 0;
}

/** Splits an entry's value into pieces on every `;`, as the engine does. */
export function splitPieces(entry: PropEntry): Piece[] {
  const v = entry.value;
  const map = entry.valueMap;
  const pieces: Piece[] = [];
  let start = 0;
  for (;;) {
    let end = v.indexOf(';', start);
    if (end < 0) end = v.length;
    pieces.push(makePiece(v, start, end, (a, b) => map.span(a, b)));
    if (end >= v.length) break;
    start = end + 1;
  }
  return pieces;
}

function makePiece(v: string, from: number, to: number, span: (a: number, b: number) => Span): Piece {
  const text = v.slice(from, to);
  const sp = text.indexOf(' ');
  const piece: Piece = {
    text, from, to, span: span(from, to), mark: span(from, to),
    name: text, nameSpan: span(from, to),
    kind: 'none', input: null, inputSpan: null,
    x: NaN, y: NaN, xSpan: null, ySpan: null, num: NaN, restSpan: null,
  };
  if (text === '' && v.length > 0) piece.mark = from > 0 ? span(from - 1, from) : span(0, 1);
  if (sp < 0) return piece;
  // Kotlin's split(Regex(" +")) keeps empty parts; only the first two count.
  let inStart = sp;
  while (inStart < text.length && text.charCodeAt(inStart) === 0x20) inStart++;
  let inEnd = text.indexOf(' ', inStart);
  if (inEnd < 0) inEnd = text.length;
  piece.name = text.slice(0, sp);
  piece.nameSpan = span(from, from + sp);
  const input = text.slice(inStart, inEnd);
  piece.input = input;
  piece.inputSpan = span(from + inStart, from + inEnd);
  if (inEnd < text.length) {
    let restStart = inEnd;
    while (restStart < text.length && text.charCodeAt(restStart) === 0x20) restStart++;
    if (restStart < text.length) piece.restSpan = span(from + restStart, to);
  }
  const m = IVEC2.exec(input);
  if (m) {
    piece.kind = 'ivec2';
    piece.x = toInt(m[1]!);
    piece.y = toInt(m[2]!);
    const comma = input.indexOf(',');
    piece.xSpan = span(from + inStart, from + inStart + comma);
    piece.ySpan = span(from + inStart + comma + 1, from + inEnd);
  } else if (FLOAT.test(input)) {
    piece.kind = 'float';
    piece.num = toFloat32(input);
  } else {
    piece.kind = 'string';
  }
  return piece;
}
