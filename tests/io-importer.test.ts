import { describe, expect, it, vi } from 'vitest';
import { encodePng, encodeTga } from '../src/adl/index.ts';
import { loadAdl } from '../src/adl/index.ts';
import type { RgbaImage } from '../src/adl/index.ts';
import {
  decodeSessionImages, emptyImageSet, loadImages, mergeImages, planDrop, readAdlSource, readImageSource, retainImages,
  sourceOf, type SourceFile,
} from '../src/io/importer.ts';
import { MAX_DROP_FILES } from '../src/io/match.ts';

const FOFU = [
  'SPRITESHEET=mods/basegame/sprites/fofu/fofu_', 'EXTENSION=.tga', 'CONFIG=SIZE 48,56;ORIGINX 29',
  'BODYPARTS=HEAD 11,11;head 0,0;TORSO 10,4;TAIL_0 20,1',
  'SKELETON_STAND=HEAD 0,32;TORSO 0,22', 'ANIM_IDLE=DELAY 2;ROW 1;SKELETON SKELETON_STAND', 'ANIM_IDLE_1=',
].join('\n');
const model = loadAdl(FOFU).model;

function solid(w: number, h: number, rgba: number[]): RgbaImage {
  const data = new Uint8Array(w * h * 4);
  for (let i = 0; i < w * h; i++) data.set(rgba, i * 4);
  return { width: w, height: h, data };
}

/** A source whose reads are counted; size defaults to the bytes' length. */
function src(path: string, bytes: Uint8Array | string, size?: number): SourceFile & { reads: () => number } {
  const b = typeof bytes === 'string' ? new TextEncoder().encode(bytes) : bytes;
  const read = vi.fn(async () => b);
  return { path, size: size ?? b.length, read, reads: () => read.mock.calls.length };
}

const RED = encodeTga(solid(2, 2, [255, 0, 0, 255]));
const GREEN = encodePng(solid(3, 1, [0, 255, 0, 255]));
const CORRUPT_TGA = Uint8Array.of(0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 4, 0, 4, 0, 32, 8, 1, 2, 3);

describe('planDrop', () => {
  it('offers the characters, lists images, and gives every other file a reason', () => {
    const plan = planDrop([
      src('fofu/fofu.properties', 'A'), src('fofu/fofu_glow.properties', 'A'), src('fofu/notes.txt', 'x'),
      src('fofu/fofu_head.tga', RED), src('fofu/readme.md', 'x'), src('fofu/.DS_Store', 'x'),
    ]);
    expect(plan.error).toBeNull();
    expect(plan.groups).toEqual([{ name: 'fofu', main: 'fofu/fofu.properties', layers: [{ kind: 'glow', path: 'fofu/fofu_glow.properties' }] }]);
    expect(plan.images.map((i) => i.path)).toEqual(['fofu/fofu_head.tga']);
    expect(plan.other).toEqual([
      { path: 'fofu/readme.md', reason: 'not an ADL or image file' },
      { path: 'fofu/notes.txt', reason: 'a .txt file beside .properties files; taken for notes, not offered as ADL' },
    ]);
  });

  it('refuses a drop of too many files, nothing, or nothing usable', () => {
    const many = Array.from({ length: MAX_DROP_FILES + 1 }, (_, i) => src(`x/${i}.tga`, ''));
    expect(planDrop(many).error).toMatch(/more than 5000 files/);
    expect(planDrop([]).error).toBe('Nothing to open: the drop held no files.');
    expect(planDrop([src('a.md', 'x')]).error).toMatch(/no ADL file .* and no TGA or PNG image/);
  });
});

describe('reading', () => {
  it('reads a good ADL file, and refuses big, unreadable or binary ones with a message', async () => {
    expect(await readAdlSource(src('a.properties', 'A=1'))).toEqual({ ok: true, text: 'A=1' });
    const big = src('a.properties', 'A=1', 9 * 1024 * 1024);
    expect(await readAdlSource(big)).toEqual({ ok: false, error: 'too large: 9 MiB; an ADL file may be at most 8 MiB' });
    expect(big.reads()).toBe(0);
    const gone: SourceFile = { path: 'a.properties', size: 3, read: () => Promise.reject(new DOMException('gone', 'NotFoundError')) };
    expect(await readAdlSource(gone)).toEqual({ ok: false, error: 'the file could not be read (NotFoundError); it may have been moved or deleted' });
    expect(await readAdlSource(src('a.properties', RED))).toEqual({ ok: false, error: 'this is not a text file (it holds binary data), so it cannot be an ADL file' });
  });

  it('decodes an image, and refuses a huge or corrupt one without reading too much', async () => {
    const ok = await readImageSource(src('h.tga', RED));
    expect(ok.ok && [ok.image.width, ok.image.height]).toEqual([2, 2]);
    const huge = src('h.tga', RED, 50 * 1024 * 1024);
    expect(await readImageSource(huge)).toEqual({ ok: false, error: 'too large: 50 MiB; an image may be at most 32 MiB' });
    expect(huge.reads()).toBe(0);
    const bad = await readImageSource(src('h.tga', CORRUPT_TGA));
    expect(bad.ok).toBe(false);
    expect(!bad.ok && bad.error).toMatch(/truncated/);
  });

  it('reads Blobs', async () => {
    const s = sourceOf('a/b.tga', new Blob([RED as BlobPart]));
    expect([s.path, s.size]).toEqual(['a/b.tga', RED.length]);
    expect(await s.read()).toEqual(RED);
  });
});

describe('loadImages', () => {
  it('decodes matched files once each, and reports unreadable and unmatched ones', async () => {
    const head = src('fofu/fofu_head.tga', RED);
    const r = await loadImages(model, [head, src('FOFU_TORSO.tga', GREEN), src('fofu_tail_0.tga', CORRUPT_TGA), src('x.tga', RED)]);
    expect(head.reads()).toBe(1);
    expect([...r.images.keys()]).toEqual(['HEAD', 'head', 'TORSO']);
    expect(r.images.get('TORSO')!.width).toBe(3);
    expect(r.states.get('HEAD')).toEqual({ state: 'loaded', path: 'fofu/fofu_head.tga' });
    expect(r.states.get('TORSO')).toMatchObject({ state: 'loaded', warning: expect.stringMatching(/case/) });
    expect(r.states.get('TAIL_0')).toMatchObject({ state: 'unreadable', path: 'fofu_tail_0.tga' });
    expect(r.files.map((f) => [f.part, f.name])).toEqual([['HEAD', 'fofu/fofu_head.tga'], ['head', 'fofu/fofu_head.tga'], ['TORSO', 'FOFU_TORSO.tga']]);
    expect(r.files[2]!.warning).toMatch(/case/);
    expect(r.unmatched.map((u) => u.path)).toEqual(['x.tga']);
  });

  it('keeps good images when bad ones arrive, replaces them with good ones', async () => {
    const first = await loadImages(model, [src('fofu_head.tga', RED)]);
    const bad = await loadImages(model, [src('fofu_head.tga', CORRUPT_TGA), src('fofu_torso.tga', CORRUPT_TGA)]);
    const merged = mergeImages(first, bad);
    expect(merged.images.get('HEAD')).toBe(first.images.get('HEAD'));
    expect(merged.states.get('HEAD')!.state).toBe('loaded');
    expect(merged.states.get('TORSO')!.state).toBe('unreadable');
    const better = mergeImages(merged, await loadImages(model, [src('fofu_head.png', GREEN)]));
    expect(better.images.get('HEAD')!.width).toBe(3);
    expect(better.files.filter((f) => f.part === 'HEAD').map((f) => f.name)).toEqual(['fofu_head.png']);
    expect(first.images.get('HEAD')!.width).toBe(2); // the inputs are not changed
  });

  it('keeps only images of parts a new text still has', async () => {
    const all = await loadImages(model, [src('fofu_head.tga', RED), src('fofu_torso.tga', RED)]);
    const kept = retainImages(all, loadAdl(FOFU.replace('TORSO 10,4;', '')).model);
    expect([...kept.images.keys()]).toEqual(['HEAD', 'head']);
    expect(kept.files.map((f) => f.part)).toEqual(['HEAD', 'head']);
    expect(retainImages(emptyImageSet(), model).files).toEqual([]);
  });

  it('decodes a restored session\'s images the same way', async () => {
    const loaded = await loadImages(model, [src('Fofu_head.tga', RED)]);
    const again = decodeSessionImages([...loaded.files, { part: 'TORSO', name: 't.tga', bytes: CORRUPT_TGA }]);
    expect(again.images.get('HEAD')).toEqual(loaded.images.get('HEAD'));
    expect(again.states.get('HEAD')).toEqual(loaded.states.get('HEAD'));
    expect(again.states.get('TORSO')!.state).toBe('unreadable');
    expect(again.files).toHaveLength(2);
  });
});
