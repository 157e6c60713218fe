// Unused images (issue 17.2): why an image is unused, and matching them again as the text changes.
import { describe, expect, it } from 'vitest';
import type { RgbaImage } from '../src/adl/index.ts';
import { loadAdl } from '../src/adl/index.ts';
import { emptyImageSet, type PartImageSet } from '../src/io/importer.ts';
import {
  assignUnused, defaultAnchor, keepUnused, matchKey, newPartName, rematch, removeUnused, unusedItems, unusedReason, type ImagePool, type UnusedImage,
} from '../src/io/unused.ts';

const TEXT = [
  'SPRITESHEET=sprites/bob/bob_',
  'EXTENSION=.tga',
  'CONFIG=SIZE 16,16;ORIGINX 8',
  'BODYPARTS=HEAD 2,2;TORSO 2,4',
  'SKELETON_STAND=HEAD 0,8;TORSO 0,4',
  'ANIM_IDLE=DELAY 1;ROW 1;SKELETON SKELETON_STAND',
  'ANIM_IDLE_1=',
].join('\n');

const model = (text = TEXT) => loadAdl(text).model;
const img = (w: number, h: number): RgbaImage => ({ width: w, height: h, data: new Uint8Array(w * h * 4) });
const unused = (name: string, image = img(4, 4)): UnusedImage => ({ name, bytes: new Uint8Array([name.length]), image });

function partsWith(entries: { part: string; name: string; image: RgbaImage; dropped?: boolean }[]): PartImageSet {
  const set = emptyImageSet();
  for (const e of entries) {
    set.images.set(e.part, e.image);
    set.states.set(e.part, { state: 'loaded', path: e.name });
    set.files.push({ part: e.part, name: e.name, bytes: new Uint8Array(1), ...(e.dropped ? { dropped: true } : {}) });
  }
  return set;
}

describe('unusedReason', () => {
  it('names the part the file asks for when BODYPARTS lacks it', () => {
    expect(unusedReason(model(), 'bob_arm_left2.tga')).toBe('no part named ARM_LEFT2 in BODYPARTS');
    expect(unusedReason(model(), 'some/folder/BOB_Wing.png')).toBe('no part named WING in BODYPARTS');
  });
  it('names the part a file of another prefix looks meant for, and the file the game expects', () => {
    expect(unusedReason(model(), 'kit_head.png')).toBe('HEAD expects bob_head.tga');
    expect(unusedReason(model(), 'torso.tga')).toBe('TORSO expects bob_torso.tga');
  });
  it('falls back to the matching\'s words, and says when another image has the part', () => {
    expect(unusedReason(model(), 'photo.png')).toBe('no body part uses this file name; the game looks for names such as bob_head.tga');
    expect(unusedReason(model(), 'bob_head.tga')).toBe('another image is used for HEAD');
    expect(unusedReason(model(TEXT.replace('SPRITESHEET=sprites/bob/bob_', 'SPRITESHEET=sprites/bob/')), 'wing.tga')).toBe('no part named WING in BODYPARTS');
    expect(unusedReason(model(TEXT.replace(/^EXTENSION=.*$/m, '')), 'bob_head.tga')).toBe('the ADL file has no SPRITESHEET or EXTENSION, so it names no image files');
  });
});

describe('rematch', () => {
  it('gives an unused image to the part its name now matches, and nothing else changes', () => {
    const wing = unused('bob_wing.tga');
    const pool: ImagePool = { parts: emptyImageSet(), unused: [unused('photo.png'), wing] };
    expect(rematch(model(), pool)).toBeNull();
    const renamed = model(TEXT.replace('TORSO 2,4', 'WING 2,4').replace('TORSO 0,4', 'WING 0,4'));
    const next = rematch(renamed, pool)!;
    expect(next.parts.images.get('WING')).toBe(wing.image);
    expect(next.parts.states.get('WING')).toEqual({ state: 'loaded', path: 'bob_wing.tga' });
    expect(next.unused.map((u) => u.name)).toEqual(['photo.png']);
  });

  it('follows SPRITESHEET and EXTENSION, with the matching\'s warning for the other extension', () => {
    const head = unused('kit_head.png');
    const pool: ImagePool = { parts: emptyImageSet(), unused: [head] };
    expect(rematch(model(), pool)).toBeNull();
    const next = rematch(model(TEXT.replace('sprites/bob/bob_', 'sprites/kit/kit_')), pool)!;
    expect(next.parts.images.get('HEAD')).toBe(head.image);
    expect(next.parts.files[0]!.warning).toContain('the game looks for kit_head.tga, not kit_head.png');
    expect(rematch(model(TEXT.replace('sprites/bob/bob_', 'sprites/kit/kit_').replace('EXTENSION=.tga', 'EXTENSION=.png')), pool)!.parts.files[0]!.warning).toBeUndefined();
  });

  it('never takes a part that has an image of the artist\'s own', () => {
    const mine = img(2, 2);
    const pool: ImagePool = { parts: partsWith([{ part: 'HEAD', name: 'x.png', image: mine }]), unused: [unused('bob_head.tga')] };
    expect(rematch(model(), pool)).toBeNull();
  });

  it('lists a part image whose part is gone, and gives it back by name when an undo brings the part back', () => {
    const wingImage = img(3, 5);
    // WING had the image; the text no longer has WING (an undo of a rename).
    const pool: ImagePool = { parts: partsWith([{ part: 'WING', name: 'bob_wing.tga', image: wingImage, dropped: true }]), unused: [] };
    const items = unusedItems(model(), pool);
    expect(items).toEqual([expect.objectContaining({ key: 'part:WING', name: 'bob_wing.tga', part: 'WING', reason: 'no part named WING in BODYPARTS' })]);
    expect(rematch(model(), pool)).toBeNull();
    // Renamed to FIN instead: no match; renamed to wing (lower case, same file): matched, the old name let go.
    expect(rematch(model(TEXT.replace(/TORSO/g, 'FIN')), pool)).toBeNull();
    const next = rematch(model(TEXT.replace(/TORSO/g, 'wing')), pool)!;
    expect(next.parts.images.get('wing')).toBe(wingImage);
    expect(next.parts.images.has('WING')).toBe(false);
    expect(next.parts.files).toEqual([{ part: 'wing', name: 'bob_wing.tga', bytes: new Uint8Array(1), dropped: true }]);
    expect(unusedItems(model(TEXT.replace(/TORSO/g, 'wing')), next)).toEqual([]);
  });

  it('keys matching on what decides it', () => {
    expect(matchKey(model())).toBe(matchKey(model(TEXT.replace('HEAD 0,8', 'HEAD 1,9'))));
    expect(matchKey(model())).not.toBe(matchKey(model(TEXT.replace('HEAD 2,2', 'SKULL 2,2'))));
    expect(matchKey(model())).not.toBe(matchKey(model(TEXT.replace('.tga', '.png'))));
  });
});

describe('the list\'s actions', () => {
  it('Use for part: the part shows it with a note, and the image it had is kept', () => {
    const had = img(2, 2);
    const pool: ImagePool = { parts: partsWith([{ part: 'HEAD', name: 'old.png', image: had }]), unused: [unused('kit_head.png')] };
    const item = unusedItems(model(), pool)[0]!;
    const next = assignUnused(pool, item, 'HEAD', 'bob_head.tga');
    expect(next.parts.images.get('HEAD')).toBe(item.image);
    expect(next.parts.states.get('HEAD')).toEqual({ state: 'loaded', path: 'kit_head.png', warning: 'the game looks for bob_head.tga; rename the file when you copy it to the game' });
    expect(next.parts.files.find((f) => f.part === 'HEAD')).toMatchObject({ name: 'kit_head.png', dropped: true });
    expect(next.unused.map((u) => [u.name, u.image])).toEqual([['old.png', had]]);
    // A file of the expected name needs no note.
    const exact = assignUnused({ parts: emptyImageSet(), unused: [unused('bob_head.tga')] }, { ...item, name: 'bob_head.tga', key: 'unused:bob_head.tga' }, 'HEAD', 'bob_head.tga');
    expect(exact.parts.states.get('HEAD')).toEqual({ state: 'loaded', path: 'bob_head.tga' });
  });

  it('Remove takes a kept image or a gone part\'s image out; keeping one of the same name replaces it', () => {
    const pool: ImagePool = { parts: partsWith([{ part: 'GONE', name: 'bob_gone.tga', image: img(1, 1) }]), unused: [unused('a.png'), unused('b.png')] };
    const items = unusedItems(model(), pool);
    expect(items.map((i) => i.key)).toEqual(['unused:a.png', 'unused:b.png', 'part:GONE']);
    expect(removeUnused(pool, items[0]!).unused.map((u) => u.name)).toEqual(['b.png']);
    expect(removeUnused(pool, items[2]!).parts.files).toEqual([]);
    const again = unused('a.png', img(9, 9));
    expect(keepUnused(pool.unused, [again]).map((u) => [u.name, u.image.width])).toEqual([['b.png', 4], ['a.png', 9]]);
  });

  it('Add as a new part: the name the game finds the file by, unique, and a bottom-centre anchor', () => {
    expect(newPartName(model(), 'bob_wing.tga')).toBe('WING');
    expect(newPartName(model(), 'kit-tail 2.png')).toBe('KIT_TAIL_2');
    expect(newPartName(model(), 'bob_head.tga')).toBe('HEAD2');
    expect(newPartName(model(), 'all.png')).toBe('ALL2');
    expect(defaultAnchor({ width: 7, height: 10 })).toEqual({ anchorX: 3, anchorY: 9 });
  });
});

describe('the session record', () => {
  it('keeps the unused images, and drops a malformed one', async () => {
    const { buildSessionRecord, parseSessionRecord } = await import('../src/io/session.ts');
    const r = buildSessionRecord({ fileName: null, text: 'A=1', images: [], history: null, view: { view: null, zoom: 1 }, lastSavedText: null, unused: [{ name: 'bob_wing.tga', bytes: new Uint8Array([1, 2]) }] }, 1);
    expect(parseSessionRecord(r)).toEqual({ ok: true, record: r });
    const bad = parseSessionRecord({ ...r, unused: [{ name: 'x.png', bytes: [1] }, { name: 'y.png', bytes: new Uint8Array(1) }, 'z'] });
    expect(bad.ok && bad.record.unused).toEqual([{ name: 'y.png', bytes: new Uint8Array(1) }]);
  });
});

describe('the decoded-image budget', () => {
  it('counts the kept images, each image once', async () => {
    const { heldImageBytes } = await import('../src/app/files/budget.ts');
    const { emptyHeld } = await import('../src/app/files/assets.ts');
    const a = unused('a.png', img(4, 4)), b = unused('b.png', img(2, 3));
    const held = { ...emptyHeld(), parts: partsWith([{ part: 'HEAD', name: 'a.png', image: a.image }]), unused: [a, b] };
    expect(heldImageBytes(held)).toBe(4 * 4 * 4 + 2 * 3 * 4);
  });
});
