// Walking a dropped or opened folder into a flat file list. Written against the few members of
// the FileSystemEntry and File System Access APIs it uses, so Node tests can pass fakes.
import { dropCountProblem, MAX_DROP_FILES, type Unmatched } from './files.ts';

/** What walking needs of a File. */
export interface NamedFile {
  name: string;
}

/** A `FileSystemEntry` (from `DataTransferItem.webkitGetAsEntry()`), as far as it is used here. */
export interface EntryLike {
  name: string;
  isFile: boolean;
  isDirectory: boolean;
}
export interface FileEntryLike<F> extends EntryLike {
  file(success: (file: F) => void, failure?: (error: unknown) => void): void;
}
export interface DirectoryEntryLike extends EntryLike {
  createReader(): { readEntries(success: (entries: EntryLike[]) => void, failure?: (error: unknown) => void): void };
}

/** A File System Access handle (`showDirectoryPicker()`), as far as it is used here. */
export type HandleLike<F> = FileHandleLike<F> | DirectoryHandleLike<F>;
export interface FileHandleLike<F> {
  kind: 'file';
  name: string;
  getFile(): Promise<F>;
}
export interface DirectoryHandleLike<F> {
  kind: 'directory';
  name: string;
  values(): AsyncIterable<HandleLike<F>>;
}

/** A found file with its path from the dropped item (the folder's own name first: `fofu/fofu_head.tga`). */
export interface WalkedFile<F> {
  path: string;
  file: F;
}

export interface WalkOptions {
  /** More files than this stops the walk with an error and no files. */
  maxFiles?: number;
  /** Folders nested deeper than this below the dropped one are not read (and are reported). */
  maxDepth?: number;
}

export interface WalkResult<F> {
  files: WalkedFile<F>[];
  /** Folders and files that could not be read, or were not read, with the reason. */
  problems: Unmatched[];
  /** Set when the walk produced nothing usable: too many files, or nothing at all. */
  error: string | null;
}

export const MAX_WALK_DEPTH = 12;

/** Thrown inside a walk to stop it; never escapes the API. */
class TooMany extends Error {}

function message(e: unknown): string {
  if (e instanceof Error && e.message) return e.message;
  if (e && typeof e === 'object' && 'name' in e) return String((e as { name: unknown }).name);
  return String(e);
}

/** Dot-files and dot-folders (`.git`, `.DS_Store`, `._x.tga`) are skipped without a word. */
function hidden(name: string): boolean {
  return name.startsWith('.');
}

class Walker<F> {
  readonly files: WalkedFile<F>[] = [];
  readonly problems: Unmatched[] = [];
  private folders = 0;
  constructor(readonly maxFiles: number, readonly maxDepth: number) {}

  addFile(path: string, file: F): void {
    if (this.files.length >= this.maxFiles) throw new TooMany();
    this.files.push({ path, file });
  }

  /** Counts a folder about to be read; false (and a problem) when it is too deep. */
  enter(path: string, depth: number): boolean {
    if (depth > this.maxDepth) {
      this.problems.push({ path: `${path}/`, reason: `folder nested more than ${this.maxDepth} levels deep; not read` });
      return false;
    }
    // Thousands of empty folders cost as much time as thousands of files.
    if (++this.folders > this.maxFiles) throw new TooMany();
    return true;
  }

  result(): WalkResult<F> {
    const error = this.files.length === 0
      ? this.problems.length > 0 ? 'No file could be read from what was dropped.' : 'Nothing to open: the folder is empty.'
      : null;
    return { files: this.files, problems: this.problems, error };
  }
}

async function run<F>(options: WalkOptions, body: (w: Walker<F>) => Promise<void>): Promise<WalkResult<F>> {
  const maxFiles = options.maxFiles ?? MAX_DROP_FILES;
  const w = new Walker<F>(maxFiles, options.maxDepth ?? MAX_WALK_DEPTH);
  try {
    await body(w);
  } catch (e) {
    if (!(e instanceof TooMany)) throw e;
    return { files: [], problems: [], error: dropCountProblem(maxFiles + 1, maxFiles) };
  }
  return w.result();
}

function readBatch(reader: ReturnType<DirectoryEntryLike['createReader']>): Promise<EntryLike[]> {
  return new Promise((resolve, reject) => reader.readEntries(resolve, reject));
}

function fileOf<F>(entry: FileEntryLike<F>): Promise<F> {
  return new Promise((resolve, reject) => entry.file(resolve, reject));
}

const byName = (a: { name: string }, b: { name: string }): number => (a.name < b.name ? -1 : a.name > b.name ? 1 : 0);

async function walkEntry<F>(w: Walker<F>, entry: EntryLike, path: string, depth: number): Promise<void> {
  if (entry.isFile) {
    try {
      w.addFile(path, await fileOf(entry as FileEntryLike<F>));
    } catch (e) {
      if (e instanceof TooMany) throw e;
      w.problems.push({ path, reason: `could not be read (${message(e)})` });
    }
    return;
  }
  if (!entry.isDirectory || !w.enter(path, depth)) return;
  const children: EntryLike[] = [];
  try {
    // readEntries hands out a folder in batches (100 in Chrome) until it returns an empty one.
    const reader = (entry as DirectoryEntryLike).createReader();
    for (let batch = await readBatch(reader); batch.length > 0; batch = await readBatch(reader)) {
      children.push(...batch);
      if (children.length > w.maxFiles) throw new TooMany();
    }
  } catch (e) {
    if (e instanceof TooMany) throw e;
    w.problems.push({ path: `${path}/`, reason: `folder could not be read (${message(e)})` });
    return;
  }
  for (const child of children.sort(byName)) {
    if (!hidden(child.name)) await walkEntry(w, child, `${path}/${child.name}`, depth + 1);
  }
}

/** What a drop carries, taken synchronously: the DataTransfer is emptied once the handler returns. */
export interface DropSource<F> {
  entries: EntryLike[];
  files: F[];
}

/** What `DataTransferItem` offers, as far as it is used here. */
export interface DropItemLike<F> {
  kind: string;
  webkitGetAsEntry?: () => EntryLike | null;
  getAsFile(): F | null;
}

/** Takes a drop's entries (folders included) where the browser offers them, else its plain files; call it inside the drop handler. */
export function collectDrop<F>(items: ArrayLike<DropItemLike<F>> | null | undefined, files?: ArrayLike<F> | null): DropSource<F> {
  const out: DropSource<F> = { entries: [], files: [] };
  if (!items || items.length === 0) {
    if (files) out.files.push(...Array.from(files));
    return out;
  }
  for (const item of Array.from(items)) {
    if (item.kind !== 'file') continue;
    const entry = typeof item.webkitGetAsEntry === 'function' ? item.webkitGetAsEntry() : null;
    if (entry) {
      out.entries.push(entry);
      continue;
    }
    const file = item.getAsFile();
    if (file) out.files.push(file);
  }
  return out;
}

/** Walks what was dropped into one file list: folders recursively, loose files by name. Never throws. */
export function walkDrop<F extends NamedFile>(source: DropSource<F>, options: WalkOptions = {}): Promise<WalkResult<F>> {
  return safe(run<F>(options, async (w) => {
    for (const f of source.files) if (!hidden(f.name)) w.addFile(f.name, f);
    for (const entry of [...source.entries].sort(byName)) {
      if (!hidden(entry.name)) await walkEntry(w, entry, entry.name, 0);
    }
  }));
}

async function walkHandleInto<F>(w: Walker<F>, handle: HandleLike<F>, path: string, depth: number): Promise<void> {
  if (handle.kind === 'file') {
    try {
      w.addFile(path, await handle.getFile());
    } catch (e) {
      if (e instanceof TooMany) throw e;
      w.problems.push({ path, reason: `could not be read (${message(e)})` });
    }
    return;
  }
  if (!w.enter(path, depth)) return;
  const children: HandleLike<F>[] = [];
  try {
    for await (const child of handle.values()) {
      children.push(child);
      if (children.length > w.maxFiles) throw new TooMany();
    }
  } catch (e) {
    if (e instanceof TooMany) throw e;
    w.problems.push({ path: `${path}/`, reason: `folder could not be read (${message(e)})` });
    return;
  }
  for (const child of children.sort(byName)) {
    if (!hidden(child.name)) await walkHandleInto(w, child, `${path}/${child.name}`, depth + 1);
  }
}

/** Walks a folder opened with the File System Access API; paths start with the folder's name. Never throws. */
export function walkHandle<F>(root: DirectoryHandleLike<F>, options: WalkOptions = {}): Promise<WalkResult<F>> {
  return safe(run<F>(options, (w) => walkHandleInto(w, root, root.name, 0)));
}

async function safe<F>(p: Promise<WalkResult<F>>): Promise<WalkResult<F>> {
  try {
    return await p;
  } catch (e) {
    return { files: [], problems: [], error: `The folder could not be read (${message(e)}).` };
  }
}

/** What `window` offers for folder picking, as far as it is used here. */
export interface PickerHost<F> {
  showDirectoryPicker?: (options?: { mode?: 'read' | 'readwrite'; id?: string }) => Promise<DirectoryHandleLike<F>>;
}

/** True when the browser has `showDirectoryPicker` (Chromium); elsewhere the UI offers a folder drop. */
export function canPickFolder(host: object = globalThis): boolean {
  return typeof (host as PickerHost<unknown>).showDirectoryPicker === 'function';
}

/** Asks for a folder and walks it; null when the artist cancels or the browser cannot. */
export async function pickAndWalkFolder<F = File>(host: object = globalThis, options: WalkOptions = {}): Promise<WalkResult<F> | null> {
  const pick = (host as PickerHost<F>).showDirectoryPicker;
  if (typeof pick !== 'function') return null;
  let root: DirectoryHandleLike<F>;
  try {
    root = await pick.call(host, { mode: 'read', id: 'adl-studio' });
  } catch (e) {
    if (e && typeof e === 'object' && (e as { name?: unknown }).name === 'AbortError') return null;
    return { files: [], problems: [], error: `The folder could not be opened (${message(e)}).` };
  }
  return walkHandle(root, options);
}

/** A File from a directory input (`<input webkitdirectory>`), as far as it is used here. */
export interface RelativeFile extends NamedFile {
  /** The path from the chosen folder, its own name first (`fofu/fofu_head.tga`). */
  webkitRelativePath?: string;
}

/** True when the browser has a directory input (Firefox, Safari and Chromium alike). */
export function canInputFolder(input: object = globalThis.HTMLInputElement?.prototype ?? {}): boolean {
  return 'webkitdirectory' in input;
}

/**
 * Walks the files a directory input gives (a flat list with their paths): the same result as a
 * walk of the folder, hidden files and folders skipped and folders too deep reported. Never throws.
 */
export function walkInputFiles<F extends RelativeFile>(files: ArrayLike<F>, options: WalkOptions = {}): Promise<WalkResult<F>> {
  return safe(run<F>(options, async (w) => {
    const found = Array.from(files, (file) => ({ file, parts: (file.webkitRelativePath || file.name).split('/') }));
    found.sort((a, b) => byName({ name: a.parts.join('/') }, { name: b.parts.join('/') }));
    const tooDeep = new Set<string>();
    for (const { file, parts } of found) {
      if (parts.some(hidden)) continue;
      // parts: the chosen folder, the folders below it, the file.
      if (parts.length - 2 > w.maxDepth) {
        const folder = parts.slice(0, w.maxDepth + 2).join('/');
        if (!tooDeep.has(folder)) {
          tooDeep.add(folder);
          w.problems.push({ path: `${folder}/`, reason: `folder nested more than ${w.maxDepth} levels deep; not read` });
        }
        continue;
      }
      w.addFile(parts.join('/'), file);
    }
  }));
}
