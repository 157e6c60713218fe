// From dropped or walked files to a document and decoded part images. Nothing here changes the
// editor: each step returns what it found, and the UI applies it only when it is usable.
import { spendBudget, type BudgetLedger } from './budget.ts';
import { decodeImage } from '../adl/index.ts';
import type { RgbaImage } from '../adl/index.ts';
import type { AdlModel } from '../adl/index.ts';
import {
  classifyDrop, dropCountProblem, formatBytes, MAX_ADL_BYTES, MAX_IMAGE_BYTES, pickAdlFiles, readAdlText, sizeProblem,
  type AdlGroup, type Unmatched,
} from './files.ts';
import { matchImages } from './match.ts';
import type { PartImageState } from './parts.ts';
import type { SessionImage } from './session.ts';

/** A file not yet read: its path from the drop, its size, and how to read it. */
export interface SourceFile {
  path: string;
  size: number;
  read(): Promise<Uint8Array>;
}

/** A browser File (or any Blob) as a source, at the given path. */
export function sourceOf(path: string, file: Blob): SourceFile {
  return { path, size: file.size, read: async () => new Uint8Array(await file.arrayBuffer()) };
}

export interface DropPlan {
  /** Set when nothing should be done with this drop (too many files, nothing usable). */
  error: string | null;
  /** Characters offered: none, one (open it), or several (ask which). */
  groups: AdlGroup[];
  images: SourceFile[];
  /** Files of no use here, each with the reason. */
  other: Unmatched[];
}

/** Sorts a drop into ADL characters, images and the rest, reading nothing. */
export function planDrop(files: readonly SourceFile[]): DropPlan {
  const tooMany = dropCountProblem(files.length);
  if (tooMany) return { error: tooMany, groups: [], images: [], other: [] };
  const byPath = new Map(files.map((f) => [f.path, f]));
  const classes = classifyDrop(files.map((f) => f.path));
  const groups = pickAdlFiles(classes.adl);
  const offered = new Set(groups.flatMap((g) => [g.main, ...g.layers.map((l) => l.path)]));
  const other = [...classes.other];
  for (const path of classes.adl) {
    if (!offered.has(path)) other.push({ path, reason: 'a .txt file beside .properties files; taken for notes, not offered as ADL' });
  }
  const images = classes.images.map((p) => byPath.get(p)!);
  const error = groups.length === 0 && images.length === 0
    ? files.length === 0 ? 'Nothing to open: the drop held no files.' : 'Nothing to open: no ADL file (.properties, .adl, .txt) and no TGA or PNG image.'
    : null;
  return { error, groups, images, other };
}

function readFailure(e: unknown): string {
  const name = e && typeof e === 'object' && 'name' in e ? String((e as { name: unknown }).name) : '';
  return `the file could not be read${name ? ` (${name})` : ''}; it may have been moved or deleted`;
}

/** Reads and checks a file meant as the document: its text, or why not (size checked before reading). */
export async function readAdlSource(src: SourceFile): Promise<{ ok: true; text: string } | { ok: false; error: string }> {
  const tooBig = sizeProblem(src.size, MAX_ADL_BYTES, 'an ADL file');
  if (tooBig) return { ok: false, error: tooBig };
  let bytes: Uint8Array;
  try {
    bytes = await src.read();
  } catch (e) {
    return { ok: false, error: readFailure(e) };
  }
  return readAdlText(bytes);
}

export type ImageRead = { ok: true; image: RgbaImage; bytes: Uint8Array } | { ok: false; error: string };

/** Reads and decodes one image (size checked before reading); for part replacement and equipment too. */
export async function readImageSource(src: SourceFile, ledger?: BudgetLedger): Promise<ImageRead> {
  const tooBig = sizeProblem(src.size, MAX_IMAGE_BYTES, 'an image');
  if (tooBig) return { ok: false, error: tooBig };
  let bytes: Uint8Array;
  try {
    bytes = await src.read();
  } catch (e) {
    return { ok: false, error: readFailure(e) };
  }
  return decodeBytes(bytes, src.path, ledger);
}

function decodeBytes(bytes: Uint8Array, path: string, ledger?: BudgetLedger): ImageRead {
  // The file may have grown since its size was checked.
  if (bytes.length > MAX_IMAGE_BYTES) return { ok: false, error: `too large: ${formatBytes(bytes.length)}` };
  // Before decoding: the image that would pass the total budget is refused, not decoded.
  const over = spendBudget(ledger, bytes);
  if (over) return { ok: false, error: over };
  const r = decodeImage(bytes, path);
  return r.ok ? { ok: true, image: r.image, bytes } : { ok: false, error: r.error };
}

/** Part images found for a model: decoded ones, every part's state, and the raw bytes for the session. */
export interface LoadedImages {
  images: Map<string, RgbaImage>;
  states: Map<string, PartImageState>;
  files: SessionImage[];
  unmatched: Unmatched[];
}

/** Matches image files to the model's parts, then reads and decodes each matched file once. */
export async function loadImages(model: Pick<AdlModel, 'parts' | 'spritesheet' | 'extension'>, sources: readonly SourceFile[], ledger?: BudgetLedger): Promise<LoadedImages> {
  const { matches, unmatched } = matchImages(model, sources);
  const byPath = new Map(sources.map((s) => [s.path, s]));
  const reads = new Map<string, Promise<ImageRead>>();
  const out: LoadedImages = { images: new Map(), states: new Map(), files: [], unmatched };
  for (const m of matches) {
    let read = reads.get(m.path);
    if (!read) reads.set(m.path, (read = readImageSource(byPath.get(m.path)!, ledger)));
    const r = await read;
    if (r.ok) {
      out.images.set(m.part, r.image);
      out.states.set(m.part, m.warning ? { state: 'loaded', path: m.path, warning: m.warning } : { state: 'loaded', path: m.path });
      out.files.push(m.warning ? { part: m.part, name: m.path, bytes: r.bytes, warning: m.warning } : { part: m.part, name: m.path, bytes: r.bytes });
    } else {
      out.states.set(m.part, { state: 'unreadable', path: m.path, error: r.error });
    }
  }
  return out;
}

/** The editor's current part images, in the shape loadImages returns. */
export type PartImageSet = Omit<LoadedImages, 'unmatched'>;

/** An empty set. */
export function emptyImageSet(): PartImageSet {
  return { images: new Map(), states: new Map(), files: [] };
}

/**
 * Newly loaded images over the current ones: a loaded file replaces, but a file that failed
 * to decode does not take away a good image the part already has (bad input changes nothing).
 */
export function mergeImages(current: PartImageSet, next: PartImageSet): PartImageSet {
  const out: PartImageSet = { images: new Map(current.images), states: new Map(current.states), files: [...current.files] };
  for (const [part, state] of next.states) {
    if (state.state === 'unreadable') {
      if (out.states.get(part)?.state !== 'loaded') out.states.set(part, state);
      continue;
    }
    out.images.set(part, next.images.get(part)!);
    out.states.set(part, state);
    out.files = out.files.filter((f) => f.part !== part);
    out.files.push(...next.files.filter((f) => f.part === part));
  }
  return out;
}

/** The images of parts the (new) model still has, for keeping images when the text is replaced. */
export function retainImages(current: PartImageSet, model: Pick<AdlModel, 'partByName'>): PartImageSet {
  const keep = (part: string): boolean => model.partByName.has(part);
  return {
    images: new Map([...current.images].filter(([p]) => keep(p))),
    states: new Map([...current.states].filter(([p]) => keep(p))),
    files: current.files.filter((f) => keep(f.part)),
  };
}

/** Decodes the images a restored session holds, as loadImages would have. */
export function decodeSessionImages(files: readonly SessionImage[], ledger?: BudgetLedger): PartImageSet {
  const out = emptyImageSet();
  for (const f of files) {
    const r = decodeBytes(f.bytes, f.name, ledger);
    if (r.ok) {
      out.images.set(f.part, r.image);
      out.states.set(f.part, f.warning ? { state: 'loaded', path: f.name, warning: f.warning } : { state: 'loaded', path: f.name });
      out.files.push(f);
    } else {
      out.states.set(f.part, { state: 'unreadable', path: f.name, error: r.error });
    }
  }
  return out;
}
