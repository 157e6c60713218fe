import type { PropEntry, PropertiesResult } from '../text/properties.ts';
import type { Span } from '../text/span.ts';

const isBreak = (c: number) => c === 10 || c === 13;
const isWs = (c: number) => c === 32 || c === 9 || c === 12;

/** The file's line ending (its first line break), so new lines match: CRLF files stay CRLF. */
export function lineEnding(text: string): string {
  const i = text.search(/[\r\n]/);
  if (i < 0) return '\n';
  return text[i] === '\r' ? (text[i + 1] === '\n' ? '\r\n' : '\r') : '\n';
}

/** Offset of the start of the physical line holding `pos`. */
export function lineStart(text: string, pos: number): number {
  let i = pos;
  while (i > 0 && !isBreak(text.charCodeAt(i - 1))) i--;
  return i;
}

/** Offset of the line break ending the physical line holding `pos` (text.length at the end). */
export function lineEnd(text: string, pos: number): number {
  let i = pos;
  while (i < text.length && !isBreak(text.charCodeAt(i))) i++;
  return i;
}

/** Offset just after the line break at `pos` (pos itself when there is none). */
export function afterBreak(text: string, pos: number): number {
  if (text.charCodeAt(pos) === 13) return text.charCodeAt(pos + 1) === 10 ? pos + 2 : pos + 1;
  return text.charCodeAt(pos) === 10 ? pos + 1 : pos;
}

/** True when text[from, to) holds only spaces, tabs and form feeds. */
export function onlyWs(text: string, from: number, to: number): boolean {
  for (let i = from; i < to; i++) if (!isWs(text.charCodeAt(i))) return false;
  return true;
}

/** True when `pos` starts a continuation: a backslash directly followed by a line break. */
export function continuationAt(text: string, pos: number): boolean {
  return text.charCodeAt(pos) === 0x5c && isBreak(text.charCodeAt(pos + 1));
}

/** The whole physical lines of an entry, line break included (for deleting or copying it). */
export function entryLines(text: string, entry: PropEntry): Span {
  return { from: lineStart(text, entry.span.from), to: afterBreak(text, lineEnd(text, entry.span.to)) };
}

/** The indentation before an entry's key. */
export function indentOf(text: string, entry: PropEntry): string {
  return text.slice(lineStart(text, entry.span.from), entry.span.from);
}

/**
 * The text between key and value on the key's line (`=`, ` = `, `: `); '=' when that gap runs
 * through a continuation, which a new line should not copy.
 */
export function separatorOf(text: string, entry: PropEntry): string {
  const gap = text.slice(entry.keySpan.to, entry.valueSpan.from);
  return /[\r\n\\]/.test(gap) ? '=' : gap;
}

/** A separator for a new empty entry: the file's style without trailing spaces, `=` at least. */
export function emptySeparator(sep: string): string {
  const s = sep.trimEnd();
  return /[=:]/.test(s) ? s : '=';
}

/**
 * Where a value's text really starts for deleting it: a continuation between the separator and
 * the value must go too, or the next line would join the emptied entry.
 */
export function valueCut(text: string, entry: PropEntry): number {
  for (let i = entry.keySpan.to; i < entry.valueSpan.from; i++) if (continuationAt(text, i)) return i;
  return entry.valueSpan.from;
}

/**
 * True when appending a line at the end of the text would join the last line through a
 * continuation (a last line ending in an odd number of backslashes that is not a comment).
 */
export function endsInContinuation(text: string, props: PropertiesResult): boolean {
  let end = text.length;
  if (end > 0 && isBreak(text.charCodeAt(end - 1))) {
    end -= text.endsWith('\r\n') ? 2 : 1;
    // Only a line break ending a backslash line is at stake; a blank last line ends everything.
  }
  const start = lineStart(text, end);
  let n = 0;
  while (end - n > start && text.charCodeAt(end - n - 1) === 0x5c) n++;
  if (n % 2 === 0) return false;
  return !props.commentsIn(start, end).some((c) => c.from >= start && c.to === end);
}

/** Escapes text for a value (not its first character): backslashes and control characters. */
export function escapeValueText(s: string): string {
  return s.replace(/[\\\t\n\r\f]/g, (c) => (c === '\\' ? '\\\\' : c === '\t' ? '\\t' : c === '\n' ? '\\n' : c === '\r' ? '\\r' : '\\f'));
}

/** Writes an integer for a piece: plain digits, never `-0`. */
export function intText(n: number): string {
  return String(n === 0 ? 0 : n);
}

/** Integer.parseInt's range: a number outside it would make the engine throw. */
export function isJavaInt(n: number): boolean {
  return Number.isInteger(n) && n >= -2147483648 && n <= 2147483647;
}
