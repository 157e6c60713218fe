// Frame layout (ADL-ENGINE.md §4): where each joint and part image lands, to the pixel.
import { describe, expect, it } from 'vitest';
import { blankImage, composeFrame, layoutFrame, listViews, loadAdl, type FrameLayout, type PlacedJoint } from '../src/adl/index.ts';
import { character, variant } from './support/adl.ts';

// Our test character (tests/fixtures/characters/hero.properties): SIZE 40,60;ORIGINX 25.
const hero = loadAdl(character('hero.properties')).model;

const byJoint = (layout: FrameLayout | null, joint: string): PlacedJoint => {
  const j = layout!.joints.find((p) => p.joint === joint);
  if (!j) throw new Error(`no joint ${joint}`);
  return j;
};

describe('hero, worked as the example of §4 works fofu', () => {
  const layout = layoutFrame(hero, { kind: 'animation', animation: 'ANIM_RUN', frame: 2 });

  it('has a 72 × 76 frame (40 + 32, 60 + 16) with the origin at column 25', () => {
    expect([layout!.frameWidth, layout!.frameHeight, layout!.originX]).toEqual([72, 76, 25]);
  });

  // LEG_FRONT -3,8 + ALL 0,2 + 0,-2 = -3,8: column 25 - 3 = 22, row 76 - 1 - 8 = 67; its anchor
  // 3,8 puts the image's top-left at 22 - 3 = 19, 67 - 8 = 59.
  it('ANIM_RUN_2 (ALL 0,2; LEG_FRONT 0,-2) leaves LEG_FRONT at -3,8 with its image at 19,59', () => {
    const leg = byJoint(layout, 'LEG_FRONT');
    expect(leg).toMatchObject({ x: -3, y: 8, col: 22, row: 67, left: 19, top: 59, heldItem: false });
    expect([leg.part!.anchorX, leg.part!.anchorY]).toEqual([3, 8]);
  });

  it('puts the leg image\'s anchor pixel 8 rows above the bottom, 3 columns left of the origin', () => {
    const leg = blankImage(7, 12);
    const i = (8 * 7 + 3) * 4; // the anchor pixel 3,8
    leg.data.set([255, 0, 0, 255], i);
    const frame = composeFrame(hero, { kind: 'animation', animation: 'ANIM_RUN', frame: 2 }, new Map([['LEG_FRONT', leg]]))!;
    const lit: [number, number][] = [];
    for (let y = 0; y < frame.height; y++) {
      for (let x = 0; x < frame.width; x++) if (frame.data[(y * frame.width + x) * 4 + 3] !== 0) lit.push([x, y]);
    }
    expect(lit).toEqual([[25 - 3, 76 - 1 - 8]]);
  });

  it('applies ALL and per-joint moves cumulatively', () => {
    expect(byJoint(layout, 'LEG_BACK')).toMatchObject({ x: 3, y: 11 }); // 3,8 + 0,2 + 0,1
    // HEAD 0,36 + 0,2: column 25, row 75 - 38 = 37; anchor 9,10 gives 16, 27.
    expect(byJoint(layout, 'HEAD')).toMatchObject({ x: 0, y: 38, col: 25, row: 37, left: 16, top: 27 });
    // TAIL_0 0,15 + 0,2: row 75 - 17 = 58; anchor 15,2 gives 10, 56.
    expect(byJoint(layout, 'TAIL_0')).toMatchObject({ x: 0, y: 17, left: 10, top: 56 });
  });

  it('paints in the reverse order of the skeleton list', () => {
    expect(layout!.joints.map((j) => j.joint)).toEqual([
      'TAIL_0', 'ARM_BACK', 'LEG_BACK', 'LEG_FRONT', 'TORSO', 'HEAD', 'HAIR', 'HELD_ITEM',
      'ARM_FRONT', 'HAIR_FORE', 'HEADGEAR',
    ]);
  });

  it('places joints without a part on their pixel, with no part', () => {
    expect(byJoint(layout, 'HAIR')).toMatchObject({ x: 0, y: 38, col: 25, row: 37, part: null, left: 25, top: 37 });
  });
});

describe('HELD_ITEM', () => {
  const view = { kind: 'animation', animation: 'ANIM_RUN', frame: 2 } as const;

  // HELD_ITEM -5,13 + ALL 0,2 = -5,15: column 25 - 5 = 20, row 75 - 15 = 60.
  it('without an item it is drawn like a part (anchor 0,0)', () => {
    expect(byJoint(layoutFrame(hero, view), 'HELD_ITEM')).toMatchObject({ x: -5, y: 15, left: 20, top: 60, heldItem: false });
  });

  it('with an item, the item\'s bottom-left goes to the joint and the anchor is ignored', () => {
    const held = byJoint(layoutFrame(hero, view, { heldItem: { width: 10, height: 8 } }), 'HELD_ITEM');
    expect(held).toMatchObject({ x: -5, y: 15, col: 20, row: 60, left: 20, top: 76 - 1 - 15 - 8, heldItem: true });
  });

  it('the item is composed bottom-left anchored', () => {
    const item = blankImage(3, 2);
    item.data.fill(255);
    const frame = composeFrame(hero, view, new Map(), { heldItem: item })!;
    const alpha = (x: number, y: number) => frame.data[(y * frame.width + x) * 4 + 3];
    // Rows 58 and 59, columns 20..22: the bottom row sits just above the joint's row 60.
    expect([alpha(20, 58), alpha(22, 59), alpha(20, 60), alpha(23, 59), alpha(20, 57)]).toEqual([255, 255, 0, 0, 0]);
  });
});

describe('other views', () => {
  it('a skeleton in its rest pose has no moves', () => {
    const rest = layoutFrame(hero, { kind: 'skeleton', skeleton: 'SKELETON_STAND' });
    expect(byJoint(rest, 'LEG_FRONT')).toMatchObject({ x: -3, y: 8, left: 19, top: 59 });
    // HEAD 0,36: row 75 - 36 = 39, anchor 9,10: 16, 29.
    expect(byJoint(rest, 'HEAD')).toMatchObject({ x: 0, y: 36, left: 16, top: 29 });
  });

  it('an empty frame is the rest pose', () => {
    const idle1 = layoutFrame(hero, { kind: 'animation', animation: 'ANIM_IDLE', frame: 1 });
    expect(idle1!.joints).toEqual(layoutFrame(hero, { kind: 'skeleton', skeleton: 'SKELETON_STAND' })!.joints);
  });

  it('a joint listed twice: the move goes to the copy listed last (first in paint order)', () => {
    const m = loadAdl(variant({ 4: 'SKELETON_STAND=HEAD 0,32;TORSO 0,22;HEAD 0,30', 7: 'ANIM_IDLE_2=HEAD 5,0' })).model;
    const heads = layoutFrame(m, { kind: 'animation', animation: 'ANIM_IDLE', frame: 2 })!.joints.filter((j) => j.joint === 'HEAD');
    expect(heads.map((j) => [j.x, j.y])).toEqual([[5, 30], [0, 32]]);
  });

  it('a large offset moves a part out of the frame (the hiding idiom)', () => {
    const m = loadAdl(variant({ 7: 'ANIM_IDLE_2=HEAD 0,-999' })).model;
    const head = byJoint(layoutFrame(m, { kind: 'animation', animation: 'ANIM_IDLE', frame: 2 }), 'HEAD');
    expect(head.top).toBeGreaterThan(72);
  });

  it('returns null for what cannot be built', () => {
    expect(layoutFrame(hero, { kind: 'animation', animation: 'ANIM_NOPE', frame: 1 })).toBeNull();
    expect(layoutFrame(hero, { kind: 'skeleton', skeleton: 'SKELETON_NOPE' })).toBeNull();
    const broken = loadAdl(variant({ 2: 'CONFIG=ORIGINX 29' })).model;
    expect(layoutFrame(broken, { kind: 'animation', animation: 'ANIM_IDLE', frame: 1 })).toBeNull();
    const noSkeleton = loadAdl(variant({ 5: 'ANIM_IDLE=DELAY 2;ROW 1;SKELETON SKELETON_RUN' })).model;
    expect(layoutFrame(noSkeleton, { kind: 'animation', animation: 'ANIM_IDLE', frame: 1 })).toBeNull();
  });

  it('listViews gives every frame, then every skeleton', () => {
    expect(listViews(hero)).toEqual([
      ...[1, 2, 3, 4].map((frame) => ({ kind: 'animation', animation: 'ANIM_RUN', frame })),
      ...[1, 2].map((frame) => ({ kind: 'animation', animation: 'ANIM_IDLE', frame })),
      { kind: 'skeleton', skeleton: 'SKELETON_STAND' },
    ]);
  });
});
