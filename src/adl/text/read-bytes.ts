// The one reader for ADL bytes and the size limits on what is read, shared by the editor (files
// dropped or opened) and the `adl` command (files and standard input), so both accept the same
// files and refuse the rest with the same words.

/**
 * A body-part image file larger than this is refused unread (the decoder's pixel cap comes
 * after). Real parts are a few kilobytes; 32 MiB still holds an uncompressed 4096 × 2048 TGA. The
 * browser, where every decoded image stays in the tab's memory, is the tighter of the two hosts,
 * so its limit serves the CLI too.
 */
export const MAX_IMAGE_BYTES = 32 * 1024 * 1024;
/** An ADL text larger than this is refused unread; real ones are a few kilobytes. */
export const MAX_ADL_BYTES = 8 * 1024 * 1024;

/** MiB with one decimal rounded up (so a size over a limit never prints as the limit), or KiB. */
export function formatBytes(n: number): string {
  if (n < 1024 * 1024) return `${Math.ceil(n / 1024)} KiB`;
  const mib = Math.ceil((n / (1024 * 1024)) * 10) / 10;
  return `${Number.isInteger(mib) ? mib : mib.toFixed(1)} MiB`;
}

/** A message when size exceeds limit ("too large: 50.1 MiB; an image may be at most 32 MiB"), else null. */
export function sizeProblem(size: number, limit: number, what: string): string | null {
  if (size <= limit) return null;
  return `too large: ${formatBytes(size)}; ${what} may be at most ${formatBytes(limit)}`;
}

/** Counts NUL bytes and bytes that are neither valid UTF-8 nor ordinary text controls. */
function scanText(b: Uint8Array): { nul: number; bad: number } {
  let nul = 0, bad = 0, i = 0;
  const n = b.length;
  const cont = (k: number, lo = 0x80, hi = 0xbf): boolean => k < n && b[k]! >= lo && b[k]! <= hi;
  while (i < n) {
    const c = b[i]!;
    if (c < 0x80) {
      if (c === 0) nul++;
      // Tab, LF, VT, FF, CR and ESC occur in real text files; other C0 controls do not.
      else if (c < 0x20 && c !== 9 && c !== 10 && c !== 11 && c !== 12 && c !== 13 && c !== 27) bad++;
      i++;
      continue;
    }
    let len = 0;
    if (c >= 0xc2 && c <= 0xdf) len = cont(i + 1) ? 2 : 0;
    else if (c >= 0xe0 && c <= 0xef) {
      const lo = c === 0xe0 ? 0xa0 : 0x80, hi = c === 0xed ? 0x9f : 0xbf;
      len = cont(i + 1, lo, hi) && cont(i + 2) ? 3 : 0;
    } else if (c >= 0xf0 && c <= 0xf4) {
      const lo = c === 0xf0 ? 0x90 : 0x80, hi = c === 0xf4 ? 0x8f : 0xbf;
      len = cont(i + 1, lo, hi) && cont(i + 2) && cont(i + 3) ? 4 : 0;
    }
    if (len === 0) { bad++; i++; } else i += len;
  }
  return { nul, bad };
}

/**
 * True when bytes look like a text file: no NUL byte, and at most 10% of bytes that are invalid
 * UTF-8 or stray control characters (a few Latin-1 accents pass; the game reads them as U+FFFD).
 */
export function looksLikeText(bytes: Uint8Array): boolean {
  const { nul, bad } = scanText(bytes);
  return nul === 0 && bad * 10 <= bytes.length;
}

const SIGNATURES: [string, number[]][] = [
  ['a PNG image', [0x89, 0x50, 0x4e, 0x47]],
  ['a GIF image', [0x47, 0x49, 0x46, 0x38]],
  ['a JPEG image', [0xff, 0xd8, 0xff]],
  ['a ZIP archive', [0x50, 0x4b, 0x03, 0x04]],
  ['a PDF document', [0x25, 0x50, 0x44, 0x46]],
];

/** Why these bytes cannot be an ADL text, or null when they can; the message names no file. */
export function adlBytesProblem(bytes: Uint8Array): string | null {
  const tooBig = sizeProblem(bytes.length, MAX_ADL_BYTES, 'an ADL file');
  if (tooBig) return tooBig;
  if (bytes.length === 0) return 'the file is empty';
  if ((bytes[0] === 0xff && bytes[1] === 0xfe) || (bytes[0] === 0xfe && bytes[1] === 0xff)) {
    return 'the file is saved as UTF-16; the game reads ADL files as UTF-8, so save it as UTF-8';
  }
  if (looksLikeText(bytes)) return null;
  const known = SIGNATURES.find(([, sig]) => sig.every((v, i) => bytes[i] === v));
  if (known) return `this is ${known[0]}, not an ADL text file`;
  return 'this is not a text file (it holds binary data), so it cannot be an ADL file';
}

/** Decodes an ADL file as the game does: UTF-8, bad bytes as U+FFFD, a BOM kept as U+FEFF. */
export function decodeAdlBytes(bytes: Uint8Array): string {
  return new TextDecoder('utf-8', { ignoreBOM: true }).decode(bytes);
}

/** Checks and decodes a file meant as the document: its text, or why it was refused. */
export function readAdlText(bytes: Uint8Array): { ok: true; text: string } | { ok: false; error: string } {
  const problem = adlBytesProblem(bytes);
  return problem === null ? { ok: true, text: decodeAdlBytes(bytes) } : { ok: false, error: problem };
}
