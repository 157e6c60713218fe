// Finding and decoding a character's part images on disk, for the CLI.
import { readFile, stat } from 'node:fs/promises';
import { dirname, join, resolve } from 'node:path';
import { baseName, partImageRefs, spritesheetFolder, type PartImageStatus } from '../adl/assets.ts';
import { decodeImage } from '../adl/codecs/index.ts';
import type { RgbaImage } from '../adl/image.ts';
import type { AdlModel } from '../adl/model.ts';
import { PORTRAIT_PARTS, portraitFile, type PortraitPart } from '../adl/portrait.ts';

/** Larger files are not body-part images; refusing them keeps a stray video from filling memory. */
export const MAX_PART_FILE_BYTES = 64 * 1024 * 1024;

export interface LoadedParts {
  /** Decoded images by BODYPARTS name, for composeSheet / composeFrame. */
  images: Map<string, RgbaImage>;
  /** One entry per BODYPARTS part, in BODYPARTS order. */
  statuses: PartImageStatus[];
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

/** Reads a regular file of sane size; anything else is absent or an error, never a throw. */
async function readPartFile(path: string): Promise<ReadResult> {
  try {
    // stat before open: opening a FIFO would wait for a writer forever.
    const info = await stat(path);
    if (info.isDirectory()) return { kind: 'error', error: 'it is a folder, not an image file' };
    if (!info.isFile()) return { kind: 'error', error: 'it is not a regular file' };
    if (info.size > MAX_PART_FILE_BYTES) {
      return { kind: 'error', error: `the file is ${info.size} bytes, more than the ${MAX_PART_FILE_BYTES} a body-part image may have` };
    }
    return { kind: 'read', bytes: new Uint8Array(await readFile(path)) };
  } catch (e) {
    const code = (e as NodeJS.ErrnoException).code;
    if (code === 'ENOENT' || code === 'ENOTDIR') return { kind: 'absent' };
    return { kind: 'error', error: code === 'EACCES' ? 'permission denied' : (e as Error).message };
  }
}

/**
 * Loads every BODYPARTS image from assetsDir: SPRITESHEET + lower-case name + EXTENSION, or,
 * when that file is absent, the file of the same name directly in assetsDir. Missing and
 * undecodable images are reported in the statuses and left out, as the game skips them.
 */
export async function loadPartImages(model: AdlModel, assetsDir: string): Promise<LoadedParts> {
  const images = new Map<string, RgbaImage>();
  const statuses: PartImageStatus[] = [];
  // HEAD and head open the same file: read it once.
  const cache = new Map<string, Promise<{ path: string; result: ReadResult }>>();
  const find = async (rel: string, fallback: string) => {
    const primary = join(assetsDir, rel);
    const first = await readPartFile(primary);
    if (first.kind !== 'absent' || fallback === rel) return { path: primary, result: first };
    const second = join(assetsDir, fallback);
    const other = await readPartFile(second);
    return other.kind === 'absent' ? { path: primary, result: first } : { path: second, result: other };
  };
  for (const ref of partImageRefs(model)) {
    let pending = cache.get(ref.path);
    if (!pending) {
      pending = find(ref.path, ref.fallback);
      cache.set(ref.path, pending);
    }
    const { path, result } = await pending;
    if (result.kind === 'absent') {
      statuses.push({ name: ref.name, path, status: 'missing' });
    } else if (result.kind === 'error') {
      statuses.push({ name: ref.name, path, status: 'unreadable', error: result.error });
    } else {
      const decoded = decodeImage(result.bytes, path);
      if (decoded.ok) {
        images.set(ref.name, decoded.image);
        statuses.push({ name: ref.name, path, status: 'loaded' });
      } else {
        statuses.push({ name: ref.name, path, status: 'unreadable', error: decoded.error });
      }
    }
  }
  return { images, statuses };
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
