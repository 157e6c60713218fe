// A folder chosen with a directory input (<input webkitdirectory>, Firefox's way to open one):
// its flat file list walks to the same result as the folder would.
import { describe, expect, it } from 'vitest';
import { canInputFolder, walkInputFiles, type RelativeFile } from '../src/io/walk.ts';

// The real File fits (checked by tsc, never run).
export const _typeCheck = (file: File): RelativeFile => file;

const file = (webkitRelativePath: string) => ({ name: webkitRelativePath.split('/').pop()!, webkitRelativePath });

describe('walkInputFiles', () => {
  it('keeps each file with its path from the chosen folder, in name order, hidden files and folders skipped', async () => {
    const walk = await walkInputFiles([
      file('fofu/sprites/fofu_head.tga'), file('fofu/fofu.properties'), file('fofu/.DS_Store'),
      file('fofu/.git/HEAD'), file('fofu/sprites/fofu_arm.tga'),
    ]);
    expect(walk.files.map((f) => f.path)).toEqual(['fofu/fofu.properties', 'fofu/sprites/fofu_arm.tga', 'fofu/sprites/fofu_head.tga']);
    expect(walk.files[0]!.file.name).toBe('fofu.properties');
    expect(walk.problems).toEqual([]);
    expect(walk.error).toBeNull();
  });

  it('reports a folder nested too deep once, and reads the rest', async () => {
    const walk = await walkInputFiles([file('a/b/c/deep.tga'), file('a/b/c/deeper.tga'), file('a/b/ok.tga'), file('a/top.properties')], { maxDepth: 1 });
    expect(walk.files.map((f) => f.path)).toEqual(['a/b/ok.tga', 'a/top.properties']);
    expect(walk.problems).toEqual([{ path: 'a/b/c/', reason: 'folder nested more than 1 levels deep; not read' }]);
  });

  it('stops with the too-many-files error past the limit, and says so for an empty folder', async () => {
    const many = await walkInputFiles([file('x/1.tga'), file('x/2.tga'), file('x/3.tga')], { maxFiles: 2 });
    expect(many.files).toEqual([]);
    expect(many.error).toMatch(/more than 2 files/);
    expect((await walkInputFiles([])).error).toBe('Nothing to open: the folder is empty.');
  });

  it('takes a file without a relative path by its name', async () => {
    expect((await walkInputFiles([{ name: 'kit.properties' }])).files.map((f) => f.path)).toEqual(['kit.properties']);
  });

  it('knows a directory input where the input has webkitdirectory', () => {
    expect(canInputFolder({ webkitdirectory: false })).toBe(true);
    expect(canInputFolder({})).toBe(false);
  });
});
