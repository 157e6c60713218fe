import { describe, expect, it } from 'vitest';
import {
  canPickFolder, collectDrop, pickAndWalkFolder, walkDrop, walkHandle,
  type DirectoryEntryLike, type DirectoryHandleLike, type DropItemLike, type EntryLike, type FileEntryLike, type HandleLike,
} from '../src/io/walk.ts';

// The real DOM objects fit the structural interfaces (checked by tsc, never run).
export const _typeChecks = (item: DataTransferItem, entry: FileSystemDirectoryEntry, file: FileSystemFileEntry): unknown[] => {
  const a: DropItemLike<File> = item;
  const b: DirectoryEntryLike = entry;
  const c: FileEntryLike<File> = file;
  return [a, b, c];
};

interface FakeFile { name: string; size: number }
/** A tree: a string is a file's content size marker; an object is a folder; 'ERR' cannot be read. */
type Tree = { [name: string]: Tree | number | 'ERR' };

/** FileSystemEntry fakes handing out folders in batches of 2, as Chrome does in batches of 100. */
function entry(name: string, node: Tree | number | 'ERR'): EntryLike {
  if (typeof node === 'number' || node === 'ERR') {
    const e: FileEntryLike<FakeFile> = {
      name, isFile: true, isDirectory: false,
      file: (ok, fail) => queueMicrotask(() => (node === 'ERR' ? fail?.(new Error('NotReadableError')) : ok({ name, size: node }))),
    };
    return e;
  }
  const d: DirectoryEntryLike = {
    name, isFile: false, isDirectory: true,
    createReader() {
      const all = Object.entries(node).map(([n, c]) => entry(n, c)).reverse();
      let at = 0;
      return {
        readEntries: (ok, fail) => queueMicrotask(() => {
          if ('UNREADABLE' in node) return fail?.(new Error('SecurityError'));
          ok(all.slice(at, at + 2));
          at += 2;
        }),
      };
    },
  };
  return d;
}

function handle(name: string, node: Tree | number | 'ERR'): HandleLike<FakeFile> {
  if (typeof node === 'number' || node === 'ERR') {
    return { kind: 'file', name, getFile: async () => { if (node === 'ERR') throw new Error('NotReadableError'); return { name, size: node }; } };
  }
  const dir: DirectoryHandleLike<FakeFile> = {
    kind: 'directory', name,
    async *values() {
      if ('UNREADABLE' in node) throw new Error('SecurityError');
      for (const [n, c] of Object.entries(node)) yield handle(n, c);
    },
  };
  return dir;
}

const TREE: Tree = {
  'fofu.properties': 1, 'fofu_glow.properties': 2, '.DS_Store': 3, '.git': { HEAD: 4 },
  sprites: { 'fofu_head.tga': 5, 'fofu_torso.tga': 6, broken: 'ERR', locked: { UNREADABLE: 0 } },
  empty: {},
};
const EXPECTED = [
  'fofu/fofu.properties', 'fofu/fofu_glow.properties', 'fofu/sprites/fofu_head.tga', 'fofu/sprites/fofu_torso.tga',
];
const PROBLEMS = [
  { path: 'fofu/sprites/broken', reason: 'could not be read (NotReadableError)' },
  { path: 'fofu/sprites/locked/', reason: 'folder could not be read (SecurityError)' },
];

function deep(levels: number): Tree {
  let t: Tree = { 'deep.tga': 1 };
  for (let i = 0; i < levels; i++) t = { [`d${i}`]: t };
  return t;
}

function wide(n: number): Tree {
  return Object.fromEntries(Array.from({ length: n }, (_, i) => [`f${i}.tga`, i]));
}

describe('walkDrop (FileSystemEntry)', () => {
  it('walks folders in every batch, sorted, skipping dot-files, reporting unreadable items', async () => {
    const r = await walkDrop<FakeFile>({ entries: [entry('fofu', TREE)], files: [] });
    expect(r.files.map((f) => f.path)).toEqual(EXPECTED);
    expect(r.files[2]!.file).toEqual({ name: 'fofu_head.tga', size: 5 });
    expect(r.problems).toEqual(PROBLEMS);
    expect(r.error).toBeNull();
  });

  it('takes loose files and several dropped items together', async () => {
    const r = await walkDrop<FakeFile>({ entries: [entry('b', { 'x.tga': 1 }), entry('a.tga', 2)], files: [{ name: 'c.png', size: 3 }] });
    expect(r.files.map((f) => f.path)).toEqual(['c.png', 'a.tga', 'b/x.tga']);
  });

  it('says so for an empty folder, and for a drop where nothing could be read', async () => {
    expect((await walkDrop<FakeFile>({ entries: [entry('e', {})], files: [] })).error).toBe('Nothing to open: the folder is empty.');
    const r = await walkDrop<FakeFile>({ entries: [entry('x.tga', 'ERR')], files: [] });
    expect(r.error).toBe('No file could be read from what was dropped.');
    expect(r.problems).toHaveLength(1);
  });

  it('refuses too many files with a clear error and no files', async () => {
    const r = await walkDrop<FakeFile>({ entries: [entry('big', { a: wide(30), b: wide(30) })], files: [] }, { maxFiles: 50 });
    expect(r.files).toEqual([]);
    expect(r.error).toMatch(/more than 50 files.*own folder/);
    const one = await walkDrop<FakeFile>({ entries: [entry('big', wide(51))], files: [] }, { maxFiles: 50 });
    expect(one.error).toMatch(/more than 50 files/);
    expect((await walkDrop<FakeFile>({ entries: [entry('ok', wide(50))], files: [] }, { maxFiles: 50 })).files).toHaveLength(50);
  });

  it('does not read below the depth cap and says where it stopped', async () => {
    const r = await walkDrop<FakeFile>({ entries: [entry('r', deep(4))], files: [] }, { maxDepth: 3 });
    expect(r.files).toEqual([]);
    expect(r.problems).toEqual([{ path: 'r/d3/d2/d1/d0/', reason: 'folder nested more than 3 levels deep; not read' }]);
    expect((await walkDrop<FakeFile>({ entries: [entry('r', deep(3))], files: [] }, { maxDepth: 3 })).files[0]!.path).toBe('r/d2/d1/d0/deep.tga');
  });
});

describe('walkHandle (File System Access)', () => {
  it('gives the same list as the entry walk', async () => {
    const r = await walkHandle(handle('fofu', TREE) as DirectoryHandleLike<FakeFile>);
    expect(r.files.map((f) => f.path)).toEqual(EXPECTED);
    expect(r.problems).toEqual(PROBLEMS);
  });

  it('stops at the file cap', async () => {
    const r = await walkHandle(handle('big', { a: wide(40), b: wide(40) }) as DirectoryHandleLike<FakeFile>, { maxFiles: 60 });
    expect(r.files).toEqual([]);
    expect(r.error).toMatch(/more than 60 files/);
  });

  it('picks a folder where the browser can, and treats a cancel as nothing', async () => {
    expect(canPickFolder({})).toBe(false);
    expect(await pickAndWalkFolder({})).toBeNull();
    const host = { showDirectoryPicker: async () => handle('fofu', TREE) as DirectoryHandleLike<FakeFile> };
    expect(canPickFolder(host)).toBe(true);
    expect((await pickAndWalkFolder<FakeFile>(host))!.files).toHaveLength(4);
    const cancel = { showDirectoryPicker: async () => { throw new DOMException('The user aborted a request.', 'AbortError'); } };
    expect(await pickAndWalkFolder(cancel)).toBeNull();
    const denied = { showDirectoryPicker: async () => { throw new DOMException('denied', 'SecurityError'); } };
    expect((await pickAndWalkFolder(denied))!.error).toBe('The folder could not be opened (denied).');
  });
});

describe('collectDrop', () => {
  it('prefers entries, falls back to files, and skips strings', () => {
    const e = entry('fofu', {});
    const file = { name: 'a.tga', size: 1 };
    const items: DropItemLike<FakeFile>[] = [
      { kind: 'file', webkitGetAsEntry: () => e, getAsFile: () => file },
      { kind: 'file', getAsFile: () => file },
      { kind: 'string', getAsFile: () => null },
    ];
    expect(collectDrop(items)).toEqual({ entries: [e], files: [file] });
    expect(collectDrop(null, [file])).toEqual({ entries: [], files: [file] });
  });
});
