// Images that match no part (issue 17.2): kept in the session, listed with the reason, and matched
// again whenever SPRITESHEET, EXTENSION or a part's name changes. Pure: no DOM.
//
// The pool is the artist's part images (by part name) plus the unused ones. A part image whose
// part is no longer in the text (renamed, or undone) is listed as unused too, but stays under its
// part's name, so an undo that brings the name back brings the image back with it.
import type { RgbaImage } from '../adl/index.ts';
import type { AdlModel } from '../adl/index.ts';
import type { PartImageSet } from './importer.ts';
import { baseName, expectedImage, matchImages, splitExtension } from './match.ts';
import type { SessionImage, SessionUnused } from './session.ts';

export type MatchModel = Pick<AdlModel, 'parts' | 'spritesheet' | 'extension'>;

/** An image kept although it matches no part: its file name, bytes and decoded pixels. */
export interface UnusedImage extends SessionUnused {
  image: RgbaImage;
}

export interface ImagePool {
  parts: PartImageSet;
  unused: readonly UnusedImage[];
}

/** One row of the Unused images list. */
export interface UnusedItem {
  /** Stable while the row stands for the same image: `unused:NAME` or `part:PART`. */
  key: string;
  name: string;
  image: RgbaImage;
  bytes: Uint8Array;
  reason: string;
  /** Set for a part image whose part the text no longer has (it keeps that part's name). */
  part?: string;
}

/** SPRITESHEET's file-name prefix (`kit_` of `demo/kit/kit_`), lower case; '' when it ends at a folder. */
function fileStem(model: MatchModel): string {
  return baseName(model.spritesheet ?? '').toLowerCase();
}

/** Part images held under a name the text has no part of (the names matching knows: BODYPARTS and the portrait's). */
function orphans(model: MatchModel, parts: PartImageSet): SessionImage[] {
  const names = new Set(model.parts.map((p) => p.name));
  return parts.files.filter((f) => !names.has(f.part) && parts.images.has(f.part));
}

/**
 * Why an image is not used by the text, in the matching's words: the part its name asks for is
 * not in BODYPARTS, or the part it looks meant for expects another name, or another image has it.
 */
export function unusedReason(model: MatchModel, path: string): string {
  if (model.spritesheet === null || model.extension === null) return 'the ADL file has no SPRITESHEET or EXTENSION, so it names no image files';
  const first = model.parts[0];
  if (!first) return 'the ADL file has no BODYPARTS, so no image is used';
  const { matches } = matchImages(model, [{ path, size: 0 }]);
  if (matches.length) return `another image is used for ${matches.map((m) => m.part).join(', ')}`;
  const base = baseName(path);
  const stem = splitExtension(base)[0].toLowerCase();
  const prefix = fileStem(model);
  if (prefix && stem.startsWith(prefix) && stem.length > prefix.length) return `no part named ${stem.slice(prefix.length).toUpperCase()} in BODYPARTS`;
  // `bob_head.png` beside SPRITESHEET …/kit_: meant for HEAD, which the game looks up as kit_head.tga.
  let meant: AdlModel['parts'][number] | null = null;
  for (const p of model.parts) {
    const n = p.name.toLowerCase();
    if ((stem === n || stem.endsWith(`_${n}`)) && (!meant || n.length > meant.name.length)) meant = p;
  }
  if (meant) return `${meant.name} expects ${expectedImage(meant).base}`;
  if (!prefix) return `no part named ${stem.toUpperCase()} in BODYPARTS`;
  return `no body part uses this file name; the game looks for names such as ${expectedImage(first).base}`;
}

/** The Unused images list: the kept images, then part images whose part is gone, each with its reason. */
export function unusedItems(model: MatchModel, pool: ImagePool): UnusedItem[] {
  const out: UnusedItem[] = pool.unused.map((u) => ({ key: `unused:${u.name}`, name: u.name, image: u.image, bytes: u.bytes, reason: unusedReason(model, u.name) }));
  for (const f of orphans(model, pool.parts)) {
    out.push({ key: `part:${f.part}`, name: f.name, image: pool.parts.images.get(f.part)!, bytes: f.bytes, part: f.part, reason: unusedReason(model, f.name) });
  }
  return out;
}

/** What decides matching: SPRITESHEET, EXTENSION and every part's name and file. */
export function matchKey(model: MatchModel): string {
  return `${model.spritesheet}\n${model.extension}\n${model.parts.map((p) => `${p.name}=${p.file}`).join('\n')}`;
}

/** Adds images to the kept ones; one of the same name replaces the one kept before. */
export function keepUnused(unused: readonly UnusedImage[], added: readonly UnusedImage[]): UnusedImage[] {
  const names = new Set(added.map((a) => a.name));
  return [...unused.filter((u) => !names.has(u.name)), ...added];
}

interface Candidate {
  name: string;
  bytes: Uint8Array;
  image: RgbaImage;
  dropped?: boolean;
  from: { unused: UnusedImage } | { part: string };
}

/**
 * Matches the unused images (and part images whose part is gone) to the parts that have no image
 * of the artist's own, by the game's naming rule. Null when nothing changes.
 */
export function rematch(model: MatchModel, pool: ImagePool): ImagePool | null {
  const lost = orphans(model, pool.parts);
  if (pool.unused.length === 0 && lost.length === 0) return null;
  const open = model.parts.filter((p) => pool.parts.states.get(p.name)?.state !== 'loaded');
  if (open.length === 0) return null;
  const byPath = new Map<string, Candidate>();
  for (const u of pool.unused) if (!byPath.has(u.name)) byPath.set(u.name, { name: u.name, bytes: u.bytes, image: u.image, from: { unused: u } });
  for (const f of lost) {
    if (!byPath.has(f.name)) byPath.set(f.name, { name: f.name, bytes: f.bytes, image: pool.parts.images.get(f.part)!, ...(f.dropped ? { dropped: true } : {}), from: { part: f.part } });
  }
  const { matches } = matchImages({ parts: open, spritesheet: model.spritesheet, extension: model.extension }, [...byPath.values()].map((c) => ({ path: c.name, size: c.bytes.length })));
  if (matches.length === 0) return null;
  const images = new Map(pool.parts.images);
  const states = new Map(pool.parts.states);
  let files = [...pool.parts.files];
  const taken = new Set<UnusedImage>();
  const freed = new Set<string>();
  for (const m of matches) {
    const c = byPath.get(m.path)!;
    if ('unused' in c.from) taken.add(c.from.unused);
    else freed.add(c.from.part);
    images.set(m.part, c.image);
    states.set(m.part, m.warning ? { state: 'loaded', path: c.name, warning: m.warning } : { state: 'loaded', path: c.name });
    files = files.filter((f) => f.part !== m.part);
    files.push({ part: m.part, name: c.name, bytes: c.bytes, ...(m.warning ? { warning: m.warning } : {}), ...(c.dropped ? { dropped: true } : {}) });
  }
  for (const part of freed) {
    images.delete(part);
    states.delete(part);
    files = files.filter((f) => f.part !== part);
  }
  return { parts: { images, states, files }, unused: pool.unused.filter((u) => !taken.has(u)) };
}

/** The note a part carries when it uses an image the game would not find under that name. */
export function renameNote(expected: string, name: string): string | undefined {
  return baseName(name) === expected ? undefined : `the game looks for ${expected}; rename the file when you copy it to the game`;
}

/**
 * Gives an unused item to a part by hand ("Use for part …"): the part shows it in the session,
 * with a note when the game looks for another file name; an image of the artist's the part had
 * is kept under Unused images, never thrown away.
 */
export function assignUnused(pool: ImagePool, item: UnusedItem, part: string, expected: string): ImagePool {
  const images = new Map(pool.parts.images);
  const states = new Map(pool.parts.states);
  let files = [...pool.parts.files];
  let unused = pool.unused.filter((u) => item.part !== undefined || u.name !== item.name);
  if (item.part !== undefined) {
    images.delete(item.part);
    states.delete(item.part);
    files = files.filter((f) => f.part !== item.part);
  }
  const had = files.find((f) => f.part === part);
  const hadImage = images.get(part);
  if (had && hadImage && had.name !== item.name) unused = keepUnused(unused, [{ name: had.name, bytes: had.bytes, image: hadImage }]);
  const warning = renameNote(expected, item.name);
  images.set(part, item.image);
  states.set(part, warning ? { state: 'loaded', path: item.name, warning } : { state: 'loaded', path: item.name });
  files = files.filter((f) => f.part !== part);
  files.push({ part, name: item.name, bytes: item.bytes, ...(warning ? { warning } : {}), dropped: true });
  return { parts: { images, states, files }, unused };
}

/** Takes an item off the list: the kept image, or the part image whose part is gone. */
export function removeUnused(pool: ImagePool, item: UnusedItem): ImagePool {
  if (item.part === undefined) return { parts: pool.parts, unused: pool.unused.filter((u) => u.name !== item.name) };
  const images = new Map(pool.parts.images);
  const states = new Map(pool.parts.states);
  images.delete(item.part);
  states.delete(item.part);
  return { parts: { images, states, files: pool.parts.files.filter((f) => f.part !== item.part) }, unused: pool.unused };
}

/**
 * The part name "Add as a new part" proposes for a file: what follows SPRITESHEET's prefix
 * (`kit_wing.tga` → WING, which the game then finds by name), else the file's own stem, made
 * of letters, digits and _ and not already in BODYPARTS.
 */
export function newPartName(model: MatchModel, path: string): string {
  const stem = splitExtension(baseName(path))[0];
  const prefix = fileStem(model);
  const rest = prefix && stem.toLowerCase().startsWith(prefix) && stem.length > prefix.length ? stem.slice(prefix.length) : stem;
  const base = rest.toUpperCase().replace(/[^A-Z0-9_]+/g, '_').replace(/^_+|_+$/g, '') || 'PART';
  const taken = new Set(model.parts.map((p) => p.name.toUpperCase()));
  if (!taken.has(base) && base !== 'ALL') return base;
  for (let n = 2; ; n++) if (!taken.has(`${base}${n}`)) return `${base}${n}`;
}

/** The default anchor for a new part: bottom centre, the pixel that sits on its joint (y down from the top). */
export function defaultAnchor(image: Pick<RgbaImage, 'width' | 'height'>): { anchorX: number; anchorY: number } {
  return { anchorX: Math.floor(image.width / 2), anchorY: Math.max(0, image.height - 1) };
}
