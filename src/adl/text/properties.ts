import { Entry, EntryCore } from './entry.ts';
import { TextMap, type Span } from './span.ts';

/** One `key=value` entry of a .properties text, as java.util.Properties.load reads it. */
export interface PropEntry {
  /** Key after escapes are resolved (case kept). */
  key: string;
  /** Value after escapes and continuations are resolved. */
  value: string;
  keyMap: TextMap;
  valueMap: TextMap;
  keySpan: Span;
  valueSpan: Span;
  /** The whole logical line: its first character to its last (a final continuation `\` included). */
  span: Span;
  /** Position among all entries, in source order. */
  index: number;
}

/** A defect of the properties layer itself (the JVM's load throws on it). */
export interface PropError {
  code: 'bad-unicode-escape';
  message: string;
  span: Span;
}

export interface PropertiesResult {
  /** Every entry in source order, duplicates included. */
  entries: PropEntry[];
  /** Key to entry, the last one winning as in Java. */
  map: Map<string, PropEntry>;
  /** Comment lines (`#` or `!` first), for highlighting. */
  comments: Span[];
  /** Malformed `\u` escapes: Properties.load throws on the first of them. */
  errors: PropError[];
}

const SPACE = 0x20, TAB = 0x09, FF = 0x0c, LF = 0x0a, CR = 0x0d;
const BACKSLASH = 0x5c, HASH = 0x23, BANG = 0x21, EQ = 0x3d, COLON = 0x3a;

const isWs = (c: number) => c === SPACE || c === TAB || c === FF;

/** A string from UTF-16 code units, in chunks small enough for fromCharCode's argument list. */
function fromCodes(codes: Uint16Array, n: number): string {
  let s = '';
  for (let i = 0; i < n; i += 8192) s += String.fromCharCode.apply(null, codes.subarray(i, Math.min(n, i + 8192)) as unknown as number[]);
  return s;
}

/**
 * Reads a .properties text exactly as `java.util.Properties.load(Reader)` does
 * (the logic of its LineReader.readLine and load0), keeping source spans. Never throws.
 */
export function parseProperties(text: string): PropertiesResult {
  const entries: Entry[] = [];
  const comments: Span[] = [];
  lex(text, 0, entries, comments, null, false);
  return finish(entries, comments);
}

/** A copy of s that does not keep the text it was sliced from alive (V8 slices long strings by reference). */
function own(s: string): string {
  return s.length < 13 ? s : (s + ' ').slice(0, -1);
}

/** A lexer's result; the key map is built when first read (loading a document rarely needs it). */
class Result implements PropertiesResult {
  private built: Map<string, PropEntry> | null = null;

  constructor(readonly entries: Entry[], readonly comments: Span[], readonly errors: PropError[]) {}

  get map(): Map<string, PropEntry> {
    if (!this.built) {
      this.built = new Map();
      for (const e of this.entries) this.built.set(e.key, e);
    }
    return this.built;
  }
}

/** The result for these entries and comments (the error list follows from the entries). */
export function finish(entries: Entry[], comments: Span[]): PropertiesResult {
  const errors: PropError[] = [];
  for (const e of entries) {
    const errs = e.core.errors;
    if (!errs) continue;
    for (const x of errs) errors.push(e.shift ? { ...x, span: { from: x.span.from + e.shift, to: x.span.to + e.shift } } : x);
  }
  return new Result(entries, comments, errors);
}

/**
 * Reads entries from offset `start` (where the reader begins a logical line) into `entries` and
 * `comments`. After each entry, `stop(offset)` may end the reading where it begins the next one;
 * returns that offset, or -1 when the text ran out. With `detach`, keys and values are copied:
 * entries read after an edit outlive their text, which must not stay in memory for them. The
 * entries are numbered from `first` on (the number of entries before them), and placed `shift`
 * further on (the offset of `text` in a longer one it was sliced from).
 */
export function lex(
  text: string, start: number, entries: Entry[], comments: Span[], stop: ((offset: number) => boolean) | null, detach: boolean, first = 0, shift = 0,
): number {
  let errors: PropError[] | null = null;
  const n = text.length;
  // Source offset of each char of the current logical line (Java's lineBuf).
  let src = new Int32Array(256);
  let off = start;
  // Source range of the logical line from its first kept char; a dropped final `\` included.
  let lineFrom = 0;
  let lineTo = 0;

  // The next LF, CR and backslash at or after some offset, cached so that finding them is linear
  // over the whole text (-1: none left; -2: not looked for yet).
  let nextLf = -2, nextCr = -2, nextBs = -2;
  const lineEndFrom = (i: number): number => {
    if (nextLf !== -1 && nextLf < i) nextLf = text.indexOf('\n', i);
    if (nextCr !== -1 && nextCr < i) nextCr = text.indexOf('\r', i);
    const e = nextLf < 0 ? n : nextLf;
    return nextCr >= 0 && nextCr < e ? nextCr : e;
  };
  const backslashIn = (i: number, e: number): boolean => {
    if (nextBs !== -1 && nextBs < i) nextBs = text.indexOf('\\', i);
    return nextBs >= 0 && nextBs < e;
  };

  // Returns the logical line's length, or -1 at the end of input.
  const readLine = (): number => {
    let len = 0;
    let skipWhiteSpace = true;
    let appendedLineBegin = false;
    let precedingBackslash = false;
    let continued = false;
    for (;;) {
      if (off >= n) {
        if (len === 0) return -1;
        return precedingBackslash ? len - 1 : len;
      }
      const at = off;
      const c = text.charCodeAt(off++);
      if (skipWhiteSpace) {
        if (isWs(c)) continue;
        if (!appendedLineBegin && (c === CR || c === LF)) continue;
        skipWhiteSpace = false;
        appendedLineBegin = false;
      }
      if (len === 0 && (c === HASH || c === BANG)) {
        // A comment: consume through the end of the physical line.
        const e = lineEndFrom(off);
        comments.push({ from: at, to: e });
        if (e >= n) {
          off = n;
          return -1;
        }
        off = e + 1;
        skipWhiteSpace = true;
        continue;
      }
      if (c !== LF && c !== CR) {
        if (len === 0 && !continued) {
          // Fast path: a fresh line with no backslash is exactly its physical line.
          const e = lineEndFrom(at);
          if (!backslashIn(at, e)) {
            len = e - at;
            if (len > src.length) src = new Int32Array(Math.max(len, src.length * 2));
            for (let k = 0; k < len; k++) src[k] = at + k;
            lineFrom = at;
            lineTo = e;
            off = e < n ? e + 1 : n;
            return len;
          }
        }
        if (len === src.length) {
          const bigger = new Int32Array(len * 2);
          bigger.set(src);
          src = bigger;
        }
        if (len === 0) lineFrom = at;
        src[len++] = at;
        lineTo = at + 1;
        precedingBackslash = c === BACKSLASH ? !precedingBackslash : false;
        continue;
      }
      // End of a physical line.
      if (len === 0) {
        skipWhiteSpace = true;
        continue;
      }
      if (off >= n) return precedingBackslash ? len - 1 : len;
      if (!precedingBackslash) return len;
      // A continuation: the backslash is dropped, the next line's leading whitespace skipped.
      len -= 1;
      continued = true;
      skipWhiteSpace = true;
      appendedLineBegin = true;
      precedingBackslash = false;
      if (c === CR && text.charCodeAt(off) === LF) off++;
    }
  };

  const charAt = (i: number) => text.charCodeAt(src[i]!);

  // Java's loadConvert over lineBuf[from, to), into convS with its source range and a map back
  // to the source (null when the text is a plain slice of it, as nearly all are).
  let convS = '';
  let convMap: TextMap | null = null;
  let convFrom = 0, convTo = 0;
  const convert = (from: number, to: number): void => {
    const len = to - from;
    convMap = null;
    if (len <= 0) {
      convS = '';
      convFrom = convTo = from < lineLimit ? src[from]! : lineEnd;
      return;
    }
    const first = src[from]!;
    let plain = src[to - 1]! - first === len - 1;
    if (plain) {
      for (let i = from; i < to; i++) {
        if (text.charCodeAt(first + i - from) === BACKSLASH) {
          plain = false;
          break;
        }
      }
    }
    if (plain) {
      convS = detach ? own(text.slice(first, first + len)) : text.slice(first, first + len);
      convFrom = first;
      convTo = first + len;
      return;
    }
    // Typed buffers: a multi-megabyte escaped line must not become millions of small strings.
    const codes = new Uint16Array(len);
    const starts = new Int32Array(len);
    const ends = new Int32Array(len);
    let k = 0;
    const emit = (code: number, from: number, end: number) => {
      codes[k] = code;
      starts[k] = from;
      ends[k++] = end;
    };
    let i = from;
    while (i < to) {
      const at = src[i]!;
      let c = charAt(i++);
      if (c !== BACKSLASH) {
        emit(c, at, at + 1);
        continue;
      }
      if (i >= to) {
        // Cannot happen in Java (readLine drops an unpaired trailing backslash); keep it literal.
        emit(BACKSLASH, at, at + 1);
        continue;
      }
      c = charAt(i++);
      if (c === 0x75 /* u */) {
        let value = 0;
        let ok = i + 4 <= to;
        for (let d = 0; ok && d < 4; d++) {
          const h = charAt(i + d);
          const v = h >= 48 && h <= 57 ? h - 48 : h >= 97 && h <= 102 ? h - 87 : h >= 65 && h <= 70 ? h - 55 : -1;
          if (v < 0) ok = false;
          else value = (value << 4) + v;
        }
        if (!ok) {
          const end = Math.min(to, i + 4);
          (errors ??= []).push({
            code: 'bad-unicode-escape',
            message:
              'Malformed \\u escape: \\u must be followed by exactly four hex digits (0-9, A-F). ' +
              'Java refuses to load the whole file. Write \\\\u for a literal backslash and u.',
            span: { from: at, to: src[end - 1]! + 1 },
          });
          // Keep the text literally so the rest can still be previewed.
          emit(0x75, at, src[i - 1]! + 1);
          continue;
        }
        emit(value, at, src[i + 3]! + 1);
        i += 4;
        continue;
      }
      emit(c === 0x74 ? TAB : c === 0x72 ? CR : c === 0x6e ? LF : c === 0x66 ? FF : c, at, src[i - 1]! + 1);
    }
    convS = fromCodes(codes, k);
    convMap = new TextMap(first, k, starts.slice(0, k), ends.slice(0, k), src[to - 1]! + 1);
    convFrom = convMap.start(0);
    convTo = convMap.end(k - 1);
  };

  let lineEnd = 0;
  let lineLimit = 0;
  for (;;) {
    const readFrom = off;
    const limit = readLine();
    if (limit < 0) return -1;
    lineLimit = limit;
    // A line of just a continuation backslash is an entry with an empty key, as in Java.
    lineEnd = limit > 0 ? src[limit - 1]! + 1 : lineFrom;
    let keyLen = 0;
    let valueStart = limit;
    let hasSep = false;
    let precedingBackslash = false;
    while (keyLen < limit) {
      const c = charAt(keyLen);
      if ((c === EQ || c === COLON) && !precedingBackslash) {
        valueStart = keyLen + 1;
        hasSep = true;
        break;
      } else if (isWs(c) && !precedingBackslash) {
        valueStart = keyLen + 1;
        break;
      }
      precedingBackslash = c === BACKSLASH ? !precedingBackslash : false;
      keyLen++;
    }
    while (valueStart < limit) {
      const c = charAt(valueStart);
      if (!isWs(c)) {
        if (!hasSep && (c === EQ || c === COLON)) hasSep = true;
        else break;
      }
      valueStart++;
    }
    convert(0, keyLen);
    const key = convS, keyMap = convMap, keyFrom = convFrom, keyTo = convTo;
    convert(valueStart, limit);
    const core = new EntryCore(key, convS, keyMap, convMap, keyFrom, keyTo, convFrom, convTo, lineFrom, lineTo, readFrom, off, errors);
    errors = null;
    entries.push(new Entry(core, shift, first + entries.length));
    if (stop && stop(off)) return off;
  }
}
