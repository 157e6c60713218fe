// java.util.Properties' reading of one logical line after another (its LineReader.readLine, with
// load0's split into key and value and loadConvert's escapes), over a string, keeping the source
// offset of every character so that each key and value maps back to the text.
import { EntryCore, type PropError } from './entry.ts';
import { TextMap, type Span } from './span.ts';

const SPACE = 0x20, TAB = 0x09, FF = 0x0c, LF = 0x0a, CR = 0x0d;
const BACKSLASH = 0x5c, HASH = 0x23, BANG = 0x21, EQ = 0x3d, COLON = 0x3a;

const isWs = (c: number) => c === SPACE || c === TAB || c === FF;

/** A string from UTF-16 code units, in chunks small enough for fromCharCode's argument list. */
function fromCodes(codes: Uint16Array, n: number): string {
  let s = '';
  for (let i = 0; i < n; i += 8192) s += String.fromCharCode.apply(null, codes.subarray(i, Math.min(n, i + 8192)) as unknown as number[]);
  return s;
}

/** A copy of s that does not keep the text it was sliced from alive (V8 slices long strings by reference). */
function own(s: string): string {
  return s.length < 13 ? s : (s + ' ').slice(0, -1);
}

/** A key or value after loadConvert: its text, its source range and a map back (null: a plain slice). */
interface Converted {
  s: string;
  map: TextMap | null;
  from: number;
  to: number;
}

export class LineReader {
  /** Where reading goes on: the start of the next logical line, once a line is read. */
  off: number;
  private readonly n: number;
  /** Source offset of each char of the current logical line (Java's lineBuf). */
  private src = new Int32Array(256);
  /** Source range of the logical line from its first kept char; a dropped final `\` included. */
  private lineFrom = 0;
  private lineTo = 0;
  /** The line's length, and the offset just after its last char. */
  private limit = 0;
  private lineEnd = 0;
  /** The next LF, CR and backslash at or after some offset, so that finding them is linear over the text (-1: none left; -2: not looked for). */
  private nextLf = -2;
  private nextCr = -2;
  private nextBs = -2;
  private errors: PropError[] | null = null;

  /**
   * Reads `text` from offset `start`, where a logical line begins, adding the comment lines it
   * passes to `comments`. With `detach`, keys and values are copies that do not keep `text` alive.
   */
  constructor(readonly text: string, start: number, private readonly comments: Span[], private readonly detach: boolean) {
    this.n = text.length;
    this.off = start;
  }

  /** The next entry (load0: the line split into key and value, both converted); null at the end. */
  readEntry(): EntryCore | null {
    const readFrom = this.off;
    const limit = this.readLine();
    if (limit < 0) return null;
    this.limit = limit;
    // A line of just a continuation backslash is an entry with an empty key, as in Java.
    this.lineEnd = limit > 0 ? this.src[limit - 1]! + 1 : this.lineFrom;
    let keyLen = 0;
    let valueStart = limit;
    let hasSep = false;
    let precedingBackslash = false;
    while (keyLen < limit) {
      const c = this.charAt(keyLen);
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
      const c = this.charAt(valueStart);
      if (!isWs(c)) {
        if (!hasSep && (c === EQ || c === COLON)) hasSep = true;
        else break;
      }
      valueStart++;
    }
    const key = this.convert(0, keyLen);
    const value = this.convert(valueStart, limit);
    const core = new EntryCore(key.s, value.s, key.map, value.map, key.from, key.to, value.from, value.to, this.lineFrom, this.lineTo, readFrom, this.off, this.errors);
    this.errors = null;
    return core;
  }

  private charAt(i: number): number {
    return this.text.charCodeAt(this.src[i]!);
  }

  private lineEndFrom(i: number): number {
    const text = this.text;
    if (this.nextLf !== -1 && this.nextLf < i) this.nextLf = text.indexOf('\n', i);
    if (this.nextCr !== -1 && this.nextCr < i) this.nextCr = text.indexOf('\r', i);
    const e = this.nextLf < 0 ? this.n : this.nextLf;
    return this.nextCr >= 0 && this.nextCr < e ? this.nextCr : e;
  }

  private backslashIn(i: number, e: number): boolean {
    if (this.nextBs !== -1 && this.nextBs < i) this.nextBs = this.text.indexOf('\\', i);
    return this.nextBs >= 0 && this.nextBs < e;
  }

  /** LineReader.readLine: the next logical line into lineBuf; its length, or -1 at the end of input. */
  private readLine(): number {
    const text = this.text, n = this.n;
    let off = this.off;
    let src = this.src;
    let len = 0;
    let skipWhiteSpace = true;
    let appendedLineBegin = false;
    let precedingBackslash = false;
    let continued = false;
    for (;;) {
      if (off >= n) {
        this.off = off;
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
        const e = this.lineEndFrom(off);
        this.comments.push({ from: at, to: e });
        if (e >= n) {
          this.off = n;
          return -1;
        }
        off = e + 1;
        skipWhiteSpace = true;
        continue;
      }
      if (c !== LF && c !== CR) {
        if (len === 0 && !continued) {
          // Fast path: a fresh line with no backslash is exactly its physical line.
          const e = this.lineEndFrom(at);
          if (!this.backslashIn(at, e)) {
            len = e - at;
            if (len > src.length) this.src = src = new Int32Array(Math.max(len, src.length * 2));
            for (let k = 0; k < len; k++) src[k] = at + k;
            this.lineFrom = at;
            this.lineTo = e;
            this.off = e < n ? e + 1 : n;
            return len;
          }
        }
        if (len === src.length) {
          const bigger = new Int32Array(len * 2);
          bigger.set(src);
          this.src = src = bigger;
        }
        if (len === 0) this.lineFrom = at;
        src[len++] = at;
        this.lineTo = at + 1;
        precedingBackslash = c === BACKSLASH ? !precedingBackslash : false;
        continue;
      }
      // End of a physical line.
      if (len === 0) {
        skipWhiteSpace = true;
        continue;
      }
      if (off >= n) {
        this.off = off;
        return precedingBackslash ? len - 1 : len;
      }
      if (!precedingBackslash) {
        this.off = off;
        return len;
      }
      // A continuation: the backslash is dropped, the next line's leading whitespace skipped.
      len -= 1;
      continued = true;
      skipWhiteSpace = true;
      appendedLineBegin = true;
      precedingBackslash = false;
      if (c === CR && text.charCodeAt(off) === LF) off++;
    }
  }

  /** loadConvert over lineBuf[from, to), with its source range and a map back to the source. */
  private convert(from: number, to: number): Converted {
    const src = this.src, text = this.text;
    const len = to - from;
    if (len <= 0) {
      const at = from < this.limit ? src[from]! : this.lineEnd;
      return { s: '', map: null, from: at, to: at };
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
      const s = text.slice(first, first + len);
      return { s: this.detach ? own(s) : s, map: null, from: first, to: first + len };
    }
    // Typed buffers: a multi-megabyte escaped line must not become millions of small strings.
    const codes = new Uint16Array(len);
    const starts = new Int32Array(len);
    const ends = new Int32Array(len);
    let k = 0;
    const emit = (code: number, start: number, end: number) => {
      codes[k] = code;
      starts[k] = start;
      ends[k++] = end;
    };
    let i = from;
    while (i < to) {
      const at = src[i]!;
      let c = this.charAt(i++);
      if (c !== BACKSLASH) {
        emit(c, at, at + 1);
        continue;
      }
      if (i >= to) {
        // Cannot happen in Java (readLine drops an unpaired trailing backslash); keep it literal.
        emit(BACKSLASH, at, at + 1);
        continue;
      }
      c = this.charAt(i++);
      if (c === 0x75 /* u */) {
        let value = 0;
        let ok = i + 4 <= to;
        for (let d = 0; ok && d < 4; d++) {
          const h = this.charAt(i + d);
          const v = h >= 48 && h <= 57 ? h - 48 : h >= 97 && h <= 102 ? h - 87 : h >= 65 && h <= 70 ? h - 55 : -1;
          if (v < 0) ok = false;
          else value = (value << 4) + v;
        }
        if (!ok) {
          const end = Math.min(to, i + 4);
          (this.errors ??= []).push({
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
    const map = new TextMap(first, k, starts.slice(0, k), ends.slice(0, k), src[to - 1]! + 1);
    return { s: fromCodes(codes, k), map, from: map.start(0), to: map.end(k - 1) };
  }
}
