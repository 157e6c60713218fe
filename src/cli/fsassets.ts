// Finding and decoding a character's part images on disk, for the CLI.
import { readdir, stat } from 'node:fs/promises';
import { basename, dirname, join, resolve } from 'node:path';
import { baseName, partImageRefs, spritesheetFolder, type PartImageStatus } from '../adl/index.ts';
import { decodeImage } from '../adl/index.ts';
import type { RgbaImage } from '../adl/index.ts';
import type { AdlModel } from '../adl/index.ts';
import { DECODED_IMAGE_BUDGET, decodedBytes, formatBytes, imageHeaderSize, MAX_IMAGE_BYTES } from '../adl/index.ts';
import { ReadError, readRegularFile } from './read.ts';
import { PORTRAIT_PARTS, portraitFile, type PortraitPart } from '../adl/index.ts';

export interface LoadedParts {
  /** Decoded images by BODYPARTS name, for composeSheet / composeFrame. */
  images: Map<string, RgbaImage>;
  /** One entry per BODYPARTS part, in BODYPARTS order. */
  statuses: PartImageStatus[];
  /** Set when the images would pass the budget (DECODED_IMAGE_BUDGET): why nothing can be built. */
  overBudget?: string;
}

async function isDirectory(path: string): Promise<boolean> {
  try {
    return (await stat(path)).isDirectory();
  } catch {
    return false;
  }
}

/**
 * The assets folder for an ADL file given no --assets: the nearest folder at or above the file's
 * own under which SPRITESHEET's folder exists; the file's folder when there is none.
 */
export async function findAssetsDir(adlFile: string, model: AdlModel): Promise<string> {
  const own = dirname(resolve(adlFile));
  const folder = spritesheetFolder(model);
  if (folder === '') return own;
  for (let dir = own; ; dir = dirname(dir)) {
    if (await isDirectory(join(dir, folder))) return dir;
    if (dirname(dir) === dir) return own;
  }
}

type ReadResult = { kind: 'absent' } | { kind: 'read'; bytes: Uint8Array } | { kind: 'error'; error: string };

/** Reads a regular file of at most MAX_IMAGE_BYTES; anything else is absent or an error, never a throw. */
async function readPartFile(path: string): Promise<ReadResult> {
  try {
    return { kind: 'read', bytes: await readRegularFile(path, MAX_IMAGE_BYTES, 'an image') };
  } catch (e) {
    if (!(e instanceof ReadError)) throw e;
    if (e.code === 'ENOENT' || e.code === 'ENOTDIR') return { kind: 'absent' };
    return { kind: 'error', error: e.message };
  }
}

/**
 * Which names each folder holds, listed once per folder: a file its folder does not list is
 * absent without a look-up of its own (200,000 missing parts cost one listing, not 400,000
 * look-ups). Names are compared without case and Unicode form, so a file system that ignores
 * either still gets asked; a folder that cannot be listed is asked file by file.
 */
class FolderIndex {
  private readonly folders = new Map<string, Promise<Set<string> | null | 'unknown'>>();

  private static key(name: string): string {
    return name.normalize('NFC').toLowerCase();
  }

  /** False only when the file surely does not exist. */
  async mayExist(path: string): Promise<boolean> {
    const dir = dirname(path);
    let listing = this.folders.get(dir);
    if (!listing) {
      listing = readdir(dir).then(
        (names) => new Set(names.map(FolderIndex.key)),
        (e: NodeJS.ErrnoException) => (e.code === 'ENOENT' || e.code === 'ENOTDIR' ? null : 'unknown' as const),
      );
      this.folders.set(dir, listing);
    }
    const names = await listing;
    return names === 'unknown' || (names !== null && names.has(FolderIndex.key(basename(path))));
  }
}

/**
 * Loads every BODYPARTS image from assetsDir: SPRITESHEET + lower-case name + EXTENSION, or,
 * when that file is absent, the file of the same name directly in assetsDir. Missing and
 * undecodable images are reported in the statuses and left out, as the game skips them.
 */
export async function loadPartImages(model: AdlModel, assetsDir: string, budget = DECODED_IMAGE_BUDGET): Promise<LoadedParts> {
  const images = new Map<string, RgbaImage>();
  const statuses: PartImageStatus[] = [];
  const index = new FolderIndex();
  const lookUp = async (path: string): Promise<ReadResult> => ((await index.mayExist(path)) ? readPartFile(path) : { kind: 'absent' });
  // Each distinct file is looked up, read and decoded once (HEAD and head share it); only the
  // decoded image is kept, not the file's bytes.
  type Outcome = { path: string; status: 'loaded'; image: RgbaImage } | { path: string; status: 'missing' } | { path: string; status: 'unreadable'; error: string };
  const done = new Map<string, Outcome>();
  let held = 0;
  for (const ref of partImageRefs(model)) {
    let outcome = done.get(ref.path);
    if (!outcome) {
      const primary = join(assetsDir, ref.path);
      let path = primary;
      let result = await lookUp(primary);
      if (result.kind === 'absent' && ref.fallback !== ref.path) {
        const second = join(assetsDir, ref.fallback);
        const other = await lookUp(second);
        if (other.kind !== 'absent') [path, result] = [second, other];
      }
      if (result.kind === 'absent') outcome = { path, status: 'missing' };
      else if (result.kind === 'error') outcome = { path, status: 'unreadable', error: result.error };
      else {
        const size = imageHeaderSize(result.bytes);
        const need = size ? decodedBytes(size.width, size.height) : 0;
        if (held + need > budget) {
          return { images, statuses, overBudget: budgetMessage(ref.name, path, size!, held + need, budget) };
        }
        const decoded = decodeImage(result.bytes, path);
        if (decoded.ok) {
          held += decoded.image.data.length;
          outcome = { path, status: 'loaded', image: decoded.image };
        } else outcome = { path, status: 'unreadable', error: decoded.error };
      }
      done.set(ref.path, outcome);
    }
    if (outcome.status === 'loaded') {
      images.set(ref.name, outcome.image);
      statuses.push({ name: ref.name, path: outcome.path, status: 'loaded' });
    } else if (outcome.status === 'missing') statuses.push({ name: ref.name, path: outcome.path, status: 'missing' });
    else statuses.push({ name: ref.name, path: outcome.path, status: 'unreadable', error: outcome.error });
  }
  return { images, statuses };
}

function budgetMessage(part: string, path: string, size: { width: number; height: number }, total: number, budget: number): string {
  return `the part images take more memory decoded than the ${formatBytes(budget)} an export may use ` +
    `(${formatBytes(total)} with ${part}'s ${path}, ${size.width} × ${size.height})`;
}

/**
 * The HEAD, HAIR and HAIR_FORE images for the portrait, found as part images are (the same
 * path and fallback) whether or not BODYPARTS names them (ADL-ENGINE.md §8). An image that is
 * absent or fails to decode is left out, as the game's lookup finds nothing there.
 */
export async function loadPortraitImages(model: AdlModel, assetsDir: string): Promise<Map<PortraitPart, RgbaImage>> {
  const out = new Map<PortraitPart, RgbaImage>();
  for (const name of PORTRAIT_PARTS) {
    const rel = portraitFile(model, name);
    if (rel === null) continue;
    let found = await readPartFile(join(assetsDir, rel));
    if (found.kind === 'absent' && baseName(rel) !== rel) found = await readPartFile(join(assetsDir, baseName(rel)));
    if (found.kind !== 'read') continue;
    const decoded = decodeImage(found.bytes, rel);
    if (decoded.ok) out.set(name, decoded.image);
  }
  return out;
}
