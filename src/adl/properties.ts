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

/**
 * Reads a .properties text exactly as `java.util.Properties.load(Reader)` does
 * (the logic of its LineReader.readLine and load0), keeping source spans. Never throws.
 */
export function parseProperties(text: string): PropertiesResult {
  const entries: PropEntry[] = [];
  const map = new Map<string, PropEntry>();
  const comments: Span[] = [];
  const errors: PropError[] = [];
  const n = text.length;
  // Source offset of each char of the current logical line (Java's lineBuf).
  let src = new Int32Array(256);
  let off = 0;
  // Source range of the logical line from its first kept char; a dropped final `\` included.
  let lineFrom = 0;
  let lineTo = 0;

  // Returns the logical line's length, or -1 at the end of input.
  const readLine = (): number => {
    let len = 0;
    let skipWhiteSpace = true;
    let appendedLineBegin = false;
    let precedingBackslash = false;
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
        let e = off;
        while (e < n) {
          const d = text.charCodeAt(e);
          if (d === CR || d === LF) break;
          e++;
        }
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
      skipWhiteSpace = true;
      appendedLineBegin = true;
      precedingBackslash = false;
      if (c === CR && text.charCodeAt(off) === LF) off++;
    }
  };

  const charAt = (i: number) => text.charCodeAt(src[i]!);

  // Java's loadConvert over lineBuf[from, to), with a map back to the source.
  const convert = (from: number, to: number): { s: string; map: TextMap } => {
    const len = to - from;
    if (len <= 0) {
      const at = from < lineLimit ? src[from]! : lineEnd;
      return { s: '', map: TextMap.linear(at, 0) };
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
    if (plain) return { s: text.slice(first, first + len), map: TextMap.linear(first, len) };
    const out: string[] = [];
    const starts: number[] = [];
    const ends: number[] = [];
    let i = from;
    while (i < to) {
      const at = src[i]!;
      let c = charAt(i++);
      if (c !== BACKSLASH) {
        out.push(String.fromCharCode(c));
        starts.push(at);
        ends.push(at + 1);
        continue;
      }
      if (i >= to) {
        // Cannot happen in Java (readLine drops an unpaired trailing backslash); keep it literal.
        out.push('\\');
        starts.push(at);
        ends.push(at + 1);
        continue;
      }
      c = charAt(i++);
      if (c === 0x75 /* u */) {
        let value = 0;
        let ok = i + 4 <= to;
        let k = 0;
        for (; ok && k < 4; k++) {
          const h = charAt(i + k);
          const d = h >= 48 && h <= 57 ? h - 48 : h >= 97 && h <= 102 ? h - 87 : h >= 65 && h <= 70 ? h - 55 : -1;
          if (d < 0) ok = false;
          else value = (value << 4) + d;
        }
        if (!ok) {
          const end = Math.min(to, i + 4);
          errors.push({
            code: 'bad-unicode-escape',
            message:
              'Malformed \\u escape: \\u must be followed by exactly four hex digits (0-9, A-F). ' +
              'Java refuses to load the whole file. Write \\\\u for a literal backslash and u.',
            span: { from: at, to: src[end - 1]! + 1 },
          });
          // Keep the text literally so the rest can still be previewed.
          out.push('u');
          starts.push(at);
          ends.push(src[i - 1]! + 1);
          continue;
        }
        out.push(String.fromCharCode(value));
        starts.push(at);
        ends.push(src[i + 3]! + 1);
        i += 4;
        continue;
      }
      const ch = c === 0x74 ? '\t' : c === 0x72 ? '\r' : c === 0x6e ? '\n' : c === 0x66 ? '\f' : String.fromCharCode(c);
      out.push(ch);
      starts.push(at);
      ends.push(src[i - 1]! + 1);
    }
    const s = out.join('');
    return { s, map: new TextMap(first, s.length, Int32Array.from(starts), Int32Array.from(ends), src[to - 1]! + 1) };
  };

  let lineEnd = 0;
  let lineLimit = 0;
  for (;;) {
    const limit = readLine();
    if (limit < 0) break;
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
    const key = convert(0, keyLen);
    const value = convert(valueStart, limit);
    const entry: PropEntry = {
      key: key.s,
      value: value.s,
      keyMap: key.map,
      valueMap: value.map,
      keySpan: key.map.span(0, key.s.length),
      valueSpan: value.map.span(0, value.s.length),
      span: { from: lineFrom, to: lineTo },
      index: entries.length,
    };
    entries.push(entry);
    map.set(entry.key, entry);
  }
  return { entries, map, comments, errors };
}
