import { describe, expect, it } from 'vitest';
import { composeFrame } from '../src/adl/index.ts';
import type { RgbaImage } from '../src/adl/index.ts';
import { loadAdl } from '../src/adl/index.ts';
import { composePreview, isEmptyPreview, slotsInModel } from '../src/io/preview.ts';

function solid(width: number, height: number, rgba: number[]): RgbaImage {
  const data = new Uint8Array(width * height * 4);
  for (let i = 0; i < data.length; i += 4) data.set(rgba, i);
  return { width, height, data };
}

const px = (img: RgbaImage, x: number, y: number) => Array.from(img.data.subarray((y * img.width + x) * 4, (y * img.width + x) * 4 + 4));

// 40 × 24 frames, origin column 10; HEADGEAR is listed first, so it ends on top.
const TEXT = (parts: string) => `SPRITESHEET=s/k_
EXTENSION=.tga
CONFIG=SIZE 8,8;ORIGINX 10
BODYPARTS=${parts}
SKELETON_S=HEADGEAR 0,12;HELD_ITEM 4,3;BODY 0,0
ANIM_A=DELAY 1;ROW 1;SKELETON SKELETON_S
ANIM_A_1=
ANIM_A_2=ALL 1,1
`;
const RED = [255, 0, 0, 255], GREEN = [0, 255, 0, 255], BLUE = [0, 0, 255, 255];
const view = { kind: 'animation', animation: 'ANIM_A', frame: 2 } as const;

describe('composePreview', () => {
  const model = loadAdl(TEXT('BODY 1,1;HELD_ITEM 0,0')).model;
  const images = new Map([['BODY', solid(3, 3, RED)], ['HELD_ITEM', solid(2, 2, GREEN)]]);

  it('is composeFrame itself without extras', () => {
    expect(isEmptyPreview({ heldItem: null, headgear: null, layers: [] })).toBe(true);
    expect(composePreview(model, view, images, null)).toEqual(composeFrame(model, view, images));
    expect(composePreview(model, view, images, { layers: [] })).toEqual(composeFrame(model, view, images));
  });

  it('draws the held item bottom-left on the joint, as composeFrame with heldItem does', () => {
    const item = solid(2, 5, BLUE);
    const frame = composePreview(model, view, images, { heldItem: item })!;
    expect(frame).toEqual(composeFrame(model, view, images, { heldItem: item }));
    // HELD_ITEM at 4,3 moved by ALL 1,1: column 10 + 5, bottom row 24 - 1 - 4 - 1.
    const col = 15, bottom = 24 - 1 - 4 - 1;
    expect(px(frame, col, bottom)).toEqual(BLUE);
    expect(px(frame, col + 1, bottom - 4)).toEqual(BLUE);
    expect(px(frame, col, bottom + 1)).not.toEqual(BLUE);
  });

  it('centres the headgear on its joint without a HEADGEAR part', () => {
    const hat = solid(5, 3, GREEN);
    const frame = composePreview(model, view, images, { headgear: hat })!;
    const col = 10 + 1, row = 24 - 1 - 13;
    expect(px(frame, col - 2, row - 1)).toEqual(GREEN);
    expect(px(frame, col + 2, row + 1)).toEqual(GREEN);
    expect(px(frame, col - 3, row)).toEqual([0, 0, 0, 0]);
    expect(px(frame, col + 3, row)).toEqual([0, 0, 0, 0]);
  });

  it('places the headgear by the HEADGEAR part anchor when BODYPARTS has one, over the part\'s own image', () => {
    const withPart = loadAdl(TEXT('BODY 1,1;HEADGEAR 0,2')).model;
    const own = new Map([['BODY', solid(3, 3, RED)], ['HEADGEAR', solid(1, 1, RED)]]);
    const hat = solid(4, 3, BLUE);
    const frame = composePreview(withPart, view, own, { headgear: hat })!;
    const col = 11, row = 24 - 1 - 13;
    expect(px(frame, col, row - 2)).toEqual(BLUE);
    expect(px(frame, col + 3, row)).toEqual(BLUE);
    expect(px(frame, col - 1, row)).toEqual([0, 0, 0, 0]);
  });

  it('draws in paint order: a joint listed earlier covers the equipment', () => {
    const over = loadAdl(TEXT('BODY 0,0').replace('SKELETON_S=HEADGEAR 0,12;HELD_ITEM 4,3;BODY 0,0', 'SKELETON_S=BODY 5,3;HELD_ITEM 5,3')).model;
    const frame = composePreview(over, { kind: 'animation', animation: 'ANIM_A', frame: 1 }, new Map([['BODY', solid(1, 1, RED)]]), { heldItem: solid(1, 1, BLUE) })!;
    // BODY's pixel at (15, 20); the item's bottom-left one row higher, so both show.
    expect(px(frame, 15, 20)).toEqual(RED);
    expect(px(frame, 15, 19)).toEqual(BLUE);
  });

  it('blends sibling layers over the main frame', () => {
    const glowModel = loadAdl(TEXT('BODY 1,1')).model;
    const glow = new Map([['BODY', solid(1, 1, [0, 0, 255, 128])]]);
    const main = composeFrame(model, view, images)!;
    const frame = composePreview(model, view, images, { layers: [{ kind: 'glow', model: glowModel, images: glow }] })!;
    const col = 11 - 1, row = 24 - 1 - 1 - 1;
    expect(px(main, col, row)).toEqual(RED);
    expect(px(frame, col, row)).toEqual([127, 0, 128, 255]);
    expect(px(frame, col + 1, row + 1)).toEqual(RED);
  });

  it('names the equipment slots the skeletons have', () => {
    expect([...slotsInModel(model)].sort()).toEqual(['HEADGEAR', 'HELD_ITEM']);
    expect(slotsInModel(loadAdl(TEXT('BODY 0,0').replace('HEADGEAR 0,12;HELD_ITEM 4,3;', '')).model).size).toBe(0);
  });
});
