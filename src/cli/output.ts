// Everything the `adl` command prints passes through here: control and bidi characters from
// file names and file contents are escaped, so a file cannot drive the terminal (colours, cursor
// moves, a title) or reorder the line it appears on.
import type { PositionedDiagnostic } from '../adl/index.ts';

/**
 * C0 controls but tab and line feed, DEL, C1 controls (U+0080–U+009F, CSI U+009B among them),
 * the bidi marks, embeddings, overrides and isolates, the line and paragraph separators.
 */
function unsafe(c: number, inLine: boolean): boolean {
  if (c < 0x20) return c !== 0x09 && (inLine || c !== 0x0a);
  if (c < 0x7f) return false;
  if (c <= 0x9f) return true;
  return c === 0x061c || c === 0x200e || c === 0x200f || (c >= 0x2028 && c <= 0x202e) || (c >= 0x2066 && c <= 0x2069);
}

/**
 * The text with every unsafe character written as \uXXXX (valid inside a JSON string too, so
 * JSON output stays JSON). `inLine` escapes line feeds as well, for a name or message that must
 * stay on its one line.
 */
export function escapeControls(text: string, inLine = false): string {
  let out = '', from = 0;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (!unsafe(c, inLine)) continue;
    out += text.slice(from, i) + `\\u${c.toString(16).padStart(4, '0')}`;
    from = i + 1;
  }
  return from === 0 ? text : out + text.slice(from);
}

/** A diagnostic as one line: FILE:LINE:COL: severity: message [code]. */
export function diagnosticLine(file: string, d: PositionedDiagnostic): string {
  return `${escapeControls(file, true)}:${d.line}:${d.column}: ${d.severity}: ${escapeControls(d.message, true)} [${d.code}]\n`;
}

/** Printed per code before the rest are summed up in one line. */
export const REPEATS_SHOWN = 20;

/**
 * The diagnostics' lines, at most REPEATS_SHOWN of each code, then one line saying how many more
 * of that code there are (a file with 200,000 missing images prints 21 lines, not 200,000).
 */
export function summarisedLines(file: string, list: readonly PositionedDiagnostic[]): string {
  const counts = new Map<string, number>();
  let out = '';
  for (const d of list) {
    const n = (counts.get(d.code) ?? 0) + 1;
    counts.set(d.code, n);
    if (n <= REPEATS_SHOWN) out += diagnosticLine(file, d);
  }
  for (const [code, n] of counts) {
    if (n > REPEATS_SHOWN) out += `${escapeControls(file, true)}: ... and ${n - REPEATS_SHOWN} more like this [${code}]\n`;
  }
  return out;
}
