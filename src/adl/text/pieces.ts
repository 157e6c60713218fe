import type { Span, TextMap } from './span.ts';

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
export function splitPieces(entry: { readonly value: string; readonly valueMap: TextMap }): Piece[] {
  const v = entry.value;
  const map = entry.valueMap;
  const pieces: Piece[] = [];
  let start = 0;
  for (;;) {
    let end = v.indexOf(';', start);
    if (end < 0) end = v.length;
    pieces.push(makePiece(v, start, end, map));
    if (end >= v.length) break;
    start = end + 1;
  }
  return pieces;
}

const isDigit = (c: number) => c >= 48 && c <= 57;

/** Index past an optional `-` and one or more digits from i (before end), or -1. */
function digitsEnd(s: string, i: number, end: number): number {
  if (i < end && s.charCodeAt(i) === 45 /* - */) i++;
  const start = i;
  while (i < end && isDigit(s.charCodeAt(i))) i++;
  return i > start ? i : -1;
}

/** The comma's offset from `from` when s[from, to) is `-?[0-9]+,-?[0-9]+` completely, or -1 (no regex: this is hot). */
function ivec2Comma(s: string, from: number, to: number): number {
  const comma = digitsEnd(s, from, to);
  if (comma < 0 || comma >= to || s.charCodeAt(comma) !== 44 /* , */) return -1;
  return digitsEnd(s, comma + 1, to) === to ? comma - from : -1;
}

/** Whether s[from, to) is `-?[0-9]+(\.[0-9]*)?` completely. */
function isFloat(s: string, from: number, to: number): boolean {
  let i = digitsEnd(s, from, to);
  if (i < 0) return false;
  if (i < to && s.charCodeAt(i) === 46 /* . */) {
    i++;
    while (i < to && isDigit(s.charCodeAt(i))) i++;
  }
  return i === to;
}

/** Integer.parseInt of `-?[0-9]+` in s[from, to); NaN outside the int range (the engine throws). */
function parseInt32(s: string, from: number, to: number): number {
  const neg = s.charCodeAt(from) === 45;
  let v = 0;
  for (let i = neg ? from + 1 : from; i < to; i++) {
    v = v * 10 + (s.charCodeAt(i) - 48);
    if (v > 2147483648) return NaN;
  }
  if (neg) return v === 0 ? 0 : -v; // a Java int has no -0
  return v > 2147483647 ? NaN : v;
}

/** Index past `-?[0-9]+` from i (before end) when that number is in the int range, else -1. */
function int32End(s: string, i: number, end: number): number {
  const neg = i < end && s.charCodeAt(i) === 45; /* - */
  if (neg) i++;
  const start = i;
  let v = 0;
  for (; i < end && isDigit(s.charCodeAt(i)); i++) {
    v = v * 10 + (s.charCodeAt(i) - 48);
    if (v > 2147483648) return -1;
  }
  return i === start || (!neg && v > 2147483647) ? -1 : i;
}

/**
 * A piece that keeps only its text and a few offsets and computes its parts when asked: objects
 * per part and span made large files slow to load (bench/NOTES.md). A span read is a fresh object.
 */
class ParsedPiece implements Piece {
  readonly kind: InputKind;
  /** ivec2 components (0 unless ivec2); `bad` has bit 1 for x, 2 for y out of the int range. */
  private readonly ix: number;
  private readonly iy: number;
  private readonly bad: number;

  constructor(
    /** The whole decoded value, shared by its pieces (the piece is value[from, to)). */
    private readonly value: string,
    readonly from: number,
    readonly to: number,
    private readonly map: TextMap,
    /** The first space, from `from` (-1 for a bare name). */
    private readonly sp: number,
    /** The input's comma, from the input's start (-1 unless ivec2). */
    private readonly comma: number,
    inStart: number,
    inEnd: number,
  ) {
    let ix = 0, iy = 0, bad = 0;
    if (sp < 0) this.kind = 'none';
    else if (comma >= 0) {
      this.kind = 'ivec2';
      ix = parseInt32(value, inStart, inStart + comma);
      iy = parseInt32(value, inStart + comma + 1, inEnd);
      if (Number.isNaN(ix)) {
        ix = 0;
        bad |= 1;
      }
      if (Number.isNaN(iy)) {
        iy = 0;
        bad |= 2;
      }
    } else this.kind = isFloat(value, inStart, inEnd) ? 'float' : 'string';
    this.ix = ix;
    this.iy = iy;
    this.bad = bad;
  }

  /** Where the input starts and ends in the value (recomputed: fewer fields, less memory). */
  private inStart(): number {
    let i = this.from + this.sp;
    while (i < this.to && this.value.charCodeAt(i) === 0x20) i++;
    return i;
  }

  private inEnd(start: number): number {
    let i = start;
    while (i < this.to && this.value.charCodeAt(i) !== 0x20) i++;
    return i;
  }

  get text(): string {
    return this.value.slice(this.from, this.to);
  }

  get name(): string {
    return this.value.slice(this.from, this.sp < 0 ? this.to : this.from + this.sp);
  }

  get input(): string | null {
    if (this.sp < 0) return null;
    const a = this.inStart();
    return this.value.slice(a, this.inEnd(a));
  }

  get x(): number {
    return this.kind !== 'ivec2' || this.bad & 1 ? NaN : this.ix;
  }

  get y(): number {
    return this.kind !== 'ivec2' || this.bad & 2 ? NaN : this.iy;
  }

  get num(): number {
    return this.kind === 'float' ? toFloat32(this.input!) : NaN;
  }

  get span(): Span {
    return this.map.span(this.from, this.to);
  }

  /** Where to mark a problem: for an empty piece of a non-empty value, the `;` next to it. */
  get mark(): Span {
    if (this.from < this.to || this.value.length === 0) return this.span;
    return this.from > 0 ? this.map.span(this.from - 1, this.from) : this.map.span(0, 1);
  }

  get nameSpan(): Span {
    return this.sp < 0 ? this.span : this.map.span(this.from, this.from + this.sp);
  }

  get inputSpan(): Span | null {
    if (this.sp < 0) return null;
    const a = this.inStart();
    return this.map.span(a, this.inEnd(a));
  }

  get xSpan(): Span | null {
    if (this.comma < 0) return null;
    const a = this.inStart();
    return this.map.span(a, a + this.comma);
  }

  get ySpan(): Span | null {
    if (this.comma < 0) return null;
    const a = this.inStart();
    return this.map.span(a + this.comma + 1, this.inEnd(a));
  }

  get restSpan(): Span | null {
    if (this.sp < 0) return null;
    let r = this.inEnd(this.inStart());
    while (r < this.to && this.value.charCodeAt(r) === 0x20) r++;
    return r < this.to ? this.map.span(r, this.to) : null;
  }
}

/**
 * The upper-cased name of the piece v[from, to) when it is a `NAME x,y` that checkVectorPiece
 * accepts without a word (both numbers in the int range, no blank in the name, nothing after),
 * else null. Checking frames this way makes no Piece; any other piece takes the full check.
 */
export function plainVectorName(v: string, from: number, to: number): string | null {
  let sp = from;
  let ownUpper = true; // ASCII without a lower-case letter is its own upper case
  for (; sp < to; sp++) {
    const c = v.charCodeAt(sp);
    if (c === 0x20) break;
    if (c < 0x20 || c > 0x7e) return null; // may be a blank to /\s/: the full check decides
    if (c >= 0x61 && c <= 0x7a) ownUpper = false;
  }
  if (sp === to) return null;
  let i = sp;
  while (i < to && v.charCodeAt(i) === 0x20) i++;
  // `-?[0-9]+,-?[0-9]+` in one pass, each number in the int range, then only blanks to the end.
  i = int32End(v, i, to);
  if (i < 0 || i >= to || v.charCodeAt(i) !== 44 /* , */) return null;
  i = int32End(v, i + 1, to);
  if (i < 0) return null;
  while (i < to && v.charCodeAt(i) === 0x20) i++;
  if (i < to) return null;
  const name = v.slice(from, sp);
  return ownUpper ? name : name.toUpperCase();
}

function makePiece(v: string, from: number, to: number, map: TextMap): Piece {
  // Scan by hand within the piece: indexOf could run on through every later piece.
  let sp = from;
  while (sp < to && v.charCodeAt(sp) !== 0x20) sp++;
  if (sp === to) return new ParsedPiece(v, from, to, map, -1, -1, to, to);
  // Kotlin's split(Regex(" +")) keeps empty parts; only the first two count.
  let inStart = sp;
  while (inStart < to && v.charCodeAt(inStart) === 0x20) inStart++;
  let inEnd = inStart;
  while (inEnd < to && v.charCodeAt(inEnd) !== 0x20) inEnd++;
  return new ParsedPiece(v, from, to, map, sp - from, ivec2Comma(v, inStart, inEnd), inStart, inEnd);
}
