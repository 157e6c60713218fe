// Sorting, checking and naming the files an artist drops or opens. Pure: no DOM.
import type { View } from '../adl/layout.ts';

/** More files than this in one drop or folder is refused before anything is read. */
export const MAX_DROP_FILES = 5000;
/** A body-part image larger than this is refused unread (the decoder's pixel cap comes after). */
export const MAX_IMAGE_BYTES = 32 * 1024 * 1024;
/** An ADL text larger than this is refused unread; real ones are a few kilobytes. */
export const MAX_ADL_BYTES = 8 * 1024 * 1024;

/** Extensions read as ADL text. */
export const ADL_EXTENSIONS = ['.properties', '.adl', '.txt'];
/** Extensions the editor decodes as images. */
export const IMAGE_EXTENSIONS = ['.tga', '.png'];
/** Images stb_image reads but the editor does not; named in the reason. */
const OTHER_IMAGE_EXTENSIONS = ['.bmp', '.jpg', '.jpeg', '.gif', '.psd', '.webp', '.hdr', '.pic', '.pnm', '.ppm', '.pgm'];
/** Files operating systems scatter in folders; never worth a line in the report. */
const SYSTEM_FILES = ['thumbs.db', 'desktop.ini', 'ehthumbs.db'];

/** A file that was not used, and why (shown to the artist). */
export interface Unmatched {
  path: string;
  reason: string;
}

/** Forward slashes, no leading `./` or `/`, no doubled slashes. */
export function normalisePath(path: string): string {
  return path.replace(/\\/g, '/').replace(/\/{2,}/g, '/').replace(/^(\.\/)+/, '').replace(/^\//, '');
}

/** The last path segment. */
export function baseName(path: string): string {
  const p = normalisePath(path);
  return p.slice(p.lastIndexOf('/') + 1);
}

/** Everything before the last segment, without the trailing slash ('' for a bare name). */
export function dirName(path: string): string {
  const p = normalisePath(path);
  const i = p.lastIndexOf('/');
  return i < 0 ? '' : p.slice(0, i);
}

/** [stem, extension with its dot]; the extension is '' when there is none. */
export function splitExtension(name: string): [string, string] {
  const i = name.lastIndexOf('.');
  return i <= 0 ? [name, ''] : [name.slice(0, i), name.slice(i)];
}

function extOf(path: string): string {
  return splitExtension(baseName(path))[1].toLowerCase();
}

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

/** A message when a drop or folder holds too many files, else null. */
export function dropCountProblem(count: number, limit = MAX_DROP_FILES): string | null {
  if (count <= limit) return null;
  return `This holds more than ${limit} files, which is more than one character needs. Open the character's own folder instead.`;
}

export interface DropClasses {
  adl: string[];
  images: string[];
  /** Files of no use here, each with the reason. */
  other: Unmatched[];
  /** System files and dot-files (`.DS_Store`, `._fofu_head.tga`, `Thumbs.db`), skipped silently. */
  ignored: string[];
}

/** Sorts dropped paths into ADL texts, images and the rest, by extension (case-insensitive). */
export function classifyDrop(paths: readonly string[]): DropClasses {
  const out: DropClasses = { adl: [], images: [], other: [], ignored: [] };
  for (const path of paths) {
    const base = baseName(path);
    const ext = extOf(path);
    if (base.startsWith('.') || SYSTEM_FILES.includes(base.toLowerCase())) out.ignored.push(path);
    else if (ADL_EXTENSIONS.includes(ext)) out.adl.push(path);
    else if (IMAGE_EXTENSIONS.includes(ext)) out.images.push(path);
    else if (OTHER_IMAGE_EXTENSIONS.includes(ext)) out.other.push({ path, reason: 'only TGA and PNG images can be read; save it as .tga or .png' });
    else out.other.push({ path, reason: 'not an ADL or image file' });
  }
  return out;
}

export type LayerKind = 'glow' | 'emsv';

/** A character's ADL file and its glow/emissive siblings (`fofu`, `fofu_glow`, `fofu_emsv`). */
export interface AdlGroup {
  /** Stem of the main file (`fofu`). */
  name: string;
  main: string;
  layers: { kind: LayerKind; path: string }[];
}

const LAYER_SUFFIX = /^(.*)_(glow|emsv)$/i;
const EXT_RANK = (path: string): number => ADL_EXTENSIONS.indexOf(extOf(path));

/**
 * Groups ADL paths into characters: `X_glow`/`X_emsv` beside `X` in the same folder become its
 * layers; a layer without its main file is a group of its own. In a folder with any
 * `.properties` or `.adl` file, `.txt` files are not offered (they are usually notes). Layers are
 * glow then emsv; groups are sorted by path, so the UI can offer them in a stable order and take the only one directly.
 */
export function pickAdlFiles(paths: readonly string[]): AdlGroup[] {
  let list = paths.filter((p) => EXT_RANK(p) >= 0);
  if (list.some((p) => extOf(p) !== '.txt')) list = list.filter((p) => extOf(p) !== '.txt');
  // Prefer .properties over .adl over .txt when two files share a stem.
  list = [...list].sort((a, b) => cmp(dirName(a), dirName(b)) || cmp(stemOf(a), stemOf(b)) || EXT_RANK(a) - EXT_RANK(b) || cmp(a, b));
  const groups = new Map<string, AdlGroup>();
  const layers: { key: string; kind: LayerKind; path: string }[] = [];
  for (const path of list) {
    const stem = stemOf(path);
    const m = LAYER_SUFFIX.exec(stem);
    if (m) {
      layers.push({ key: `${dirName(path)}/${m[1]!.toLowerCase()}`, kind: m[2]!.toLowerCase() as LayerKind, path });
      continue;
    }
    const key = `${dirName(path)}/${stem.toLowerCase()}`;
    if (!groups.has(key)) groups.set(key, { name: stem, main: path, layers: [] });
    else groups.set(`${key}\u0000${path}`, { name: stem, main: path, layers: [] });
  }
  for (const l of layers) {
    const g = groups.get(l.key);
    if (g && !g.layers.some((x) => x.kind === l.kind)) g.layers.push({ kind: l.kind, path: l.path });
    else groups.set(`${l.key}\u0000${l.path}`, { name: stemOf(l.path), main: l.path, layers: [] });
  }
  for (const g of groups.values()) g.layers.sort((a, b) => (a.kind === 'glow' ? 0 : 1) - (b.kind === 'glow' ? 0 : 1));
  return [...groups.values()].sort((a, b) => cmp(a.main, b.main));
}

function stemOf(path: string): string {
  return splitExtension(baseName(path))[0];
}

function cmp(a: string, b: string): number {
  return a < b ? -1 : a > b ? 1 : 0;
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

/**
 * The bytes to write for the editor's text (which keeps every line break as `\n`): UTF-8, each
 * break written as the opened file's own line ending, so a CRLF file stays CRLF; a leading
 * U+FEFF (a kept BOM) is written back as the BOM.
 */
export function encodeAdlText(text: string, lineEnding = '\n'): Uint8Array {
  const eol = lineEnding === '\r\n' || lineEnding === '\r' ? lineEnding : '\n';
  return new TextEncoder().encode(eol === '\n' ? text : text.replace(/\r\n|\r|\n/g, eol));
}

/** Checks and decodes a file meant as the document: its text, or why it was refused. */
export function readAdlText(bytes: Uint8Array): { ok: true; text: string } | { ok: false; error: string } {
  const problem = adlBytesProblem(bytes);
  return problem === null ? { ok: true, text: decodeAdlBytes(bytes) } : { ok: false, error: problem };
}

/** What an export produces; APNG files are named `.png`, as the APNG spec asks and viewers expect. */
export type ExportKind = 'sheet-tga' | 'sheet-png' | 'frame-png' | 'animation-gif' | 'animation-apng';

/** Characters that are not allowed in file names on some system, and controls. */
function safeName(s: string): string {
  let out = '';
  for (const ch of s) out += ch.charCodeAt(0) < 0x20 || ch === '\u007f' || '\\/:*?"<>|'.includes(ch) ? '_' : ch;
  return out;
}

/**
 * The download name for an export, after the ADL file: `fofu.tga`, `fofu.png`,
 * `fofu_ANIM_RUN_2.png` (a frame), `fofu_SKELETON_STAND.png` (a rest pose), `fofu_ANIM_RUN.gif`,
 * `fofu_ANIM_RUN.png` (APNG). An unnamed document is `untitled`.
 */
export function exportFileName(adlFileName: string | null, kind: ExportKind, view?: View): string {
  const base = adlFileName ? baseName(adlFileName) : '';
  const [stem, ext] = splitExtension(base);
  const name = safeName((ADL_EXTENSIONS.includes(ext.toLowerCase()) ? stem : base) || 'untitled');
  const viewName = !view ? 'frame' : view.kind === 'animation' ? view.animation : view.skeleton;
  switch (kind) {
    case 'sheet-tga': return `${name}.tga`;
    case 'sheet-png': return `${name}.png`;
    case 'frame-png':
      return view?.kind === 'animation' ? `${name}_${safeName(view.animation)}_${view.frame}.png` : `${name}_${safeName(viewName)}.png`;
    case 'animation-gif': return `${name}_${safeName(viewName)}.gif`;
    case 'animation-apng': return `${name}_${safeName(viewName)}.png`;
  }
}
