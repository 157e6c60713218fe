// Sorting, checking and naming the files an artist drops or opens. Pure: no DOM.
import { baseName, type View } from '../adl/index.ts';

/** More files than this in one drop or folder is refused before anything is read. */
export const MAX_DROP_FILES = 5000;
// The size limits and the ADL byte reader live in the core, shared with the CLI.
export {
  adlBytesProblem, decodeAdlBytes, formatBytes, looksLikeText, MAX_ADL_BYTES, MAX_IMAGE_BYTES, readAdlText, sizeProblem,
} from '../adl/index.ts';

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

/** The last path segment: the core's, which the CLI uses too (here for the app's callers). */
export { baseName };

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

/**
 * The bytes to write for the editor's text (which keeps every line break as `\n`): UTF-8, each
 * break written as the opened file's own line ending, so a CRLF file stays CRLF; a leading
 * U+FEFF (a kept BOM) is written back as the BOM.
 */
export function encodeAdlText(text: string, lineEnding = '\n'): Uint8Array {
  const eol = lineEnding === '\r\n' || lineEnding === '\r' ? lineEnding : '\n';
  return new TextEncoder().encode(eol === '\n' ? text : text.replace(/\r\n|\r|\n/g, eol));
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
