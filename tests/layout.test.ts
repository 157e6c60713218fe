// Frame layout (ADL-ENGINE.md §4): where each joint and part image lands, to the pixel.
import { describe, expect, it } from 'vitest';
import { blankImage, composeFrame, layoutFrame, listViews, loadAdl, type FrameLayout, type PlacedJoint } from '../src/adl/index.ts';
import { sample, variant } from './support/adl.ts';

const fofu = loadAdl(sample('fofu.properties')).model;

const byJoint = (layout: FrameLayout | null, joint: string): PlacedJoint => {
  const j = layout!.joints.find((p) => p.joint === joint);
  if (!j) throw new Error(`no joint ${joint}`);
  return j;
};

describe('the worked fofu example of §4', () => {
  const layout = layoutFrame(fofu, { kind: 'animation', animation: 'ANIM_RUN', frame: 2 });

  it('has an 80 × 72 frame with the origin at column 29', () => {
    expect([layout!.frameWidth, layout!.frameHeight, layout!.originX]).toEqual([80, 72, 29]);
  });

  it('ANIM_RUN_2 (ALL 0,1; LEG_REST_RIGHT 0,-1) leaves LEG_REST_RIGHT at -2,7 with its image at 23,57', () => {
    const leg = byJoint(layout, 'LEG_REST_RIGHT');
    expect(leg).toMatchObject({ x: -2, y: 7, col: 27, row: 64, left: 23, top: 57, heldItem: false });
    expect([leg.part!.anchorX, leg.part!.anchorY]).toEqual([4, 7]);
  });

  it('puts the leg image\'s anchor pixel 7 rows above the bottom, 2 columns left of the origin', () => {
    const leg = blankImage(9, 12);
    const i = (7 * 9 + 4) * 4; // the anchor pixel 4,7
    leg.data.set([255, 0, 0, 255], i);
    const frame = composeFrame(fofu, { kind: 'animation', animation: 'ANIM_RUN', frame: 2 }, new Map([['LEG_REST_RIGHT', leg]]))!;
    const lit: [number, number][] = [];
    for (let y = 0; y < frame.height; y++) {
      for (let x = 0; x < frame.width; x++) if (frame.data[(y * frame.width + x) * 4 + 3] !== 0) lit.push([x, y]);
    }
    expect(lit).toEqual([[29 - 2, 72 - 1 - 7]]);
  });

  it('applies ALL and per-joint moves cumulatively', () => {
    expect(byJoint(layout, 'LEG_REST_LEFT')).toMatchObject({ x: 2, y: 9 }); // 2,7 + 0,1 + 0,1
    expect(byJoint(layout, 'HEAD')).toMatchObject({ x: 0, y: 33, col: 29, row: 38, left: 18, top: 27 });
    expect(byJoint(layout, 'TAIL_0')).toMatchObject({ x: 0, y: 14, left: 9, top: 56 });
  });

  it('paints in the reverse order of the skeleton list', () => {
    expect(layout!.joints.map((j) => j.joint)).toEqual([
      'TAIL_0', 'ARM_REST_LEFT', 'LEG_REST_LEFT', 'LEG_REST_RIGHT', 'TORSO', 'HEAD', 'HAIR', 'HELD_ITEM',
      'ARM_REST_RIGHT', 'HAIR_FORE', 'HEADGEAR',
    ]);
  });

  it('places joints without a part on their pixel, with no part', () => {
    expect(byJoint(layout, 'HAIR')).toMatchObject({ x: 0, y: 33, col: 29, row: 38, part: null, left: 29, top: 38 });
  });
});

describe('HELD_ITEM', () => {
  const view = { kind: 'animation', animation: 'ANIM_RUN', frame: 2 } as const;

  it('without an item it is drawn like a part (anchor 0,0)', () => {
    expect(byJoint(layoutFrame(fofu, view), 'HELD_ITEM')).toMatchObject({ x: -6, y: 12, left: 23, top: 59, heldItem: false });
  });

  it('with an item, the item\'s bottom-left goes to the joint and the anchor is ignored', () => {
    const held = byJoint(layoutFrame(fofu, view, { heldItem: { width: 10, height: 8 } }), 'HELD_ITEM');
    expect(held).toMatchObject({ x: -6, y: 12, col: 23, row: 59, left: 23, top: 72 - 1 - 12 - 8, heldItem: true });
  });

  it('the item is composed bottom-left anchored', () => {
    const item = blankImage(3, 2);
    item.data.fill(255);
    const frame = composeFrame(fofu, view, new Map(), { heldItem: item })!;
    const alpha = (x: number, y: number) => frame.data[(y * frame.width + x) * 4 + 3];
    // Rows 57 and 58, columns 23..25: the bottom row sits just above the joint's row 59.
    expect([alpha(23, 57), alpha(25, 58), alpha(23, 59), alpha(26, 58), alpha(23, 56)]).toEqual([255, 255, 0, 0, 0]);
  });
});

describe('other views', () => {
  it('a skeleton in its rest pose has no moves', () => {
    const rest = layoutFrame(fofu, { kind: 'skeleton', skeleton: 'SKELETON_STAND' });
    expect(byJoint(rest, 'LEG_REST_RIGHT')).toMatchObject({ x: -2, y: 7, left: 23, top: 57 });
    expect(byJoint(rest, 'HEAD')).toMatchObject({ x: 0, y: 32, left: 18, top: 28 });
  });

  it('an empty frame is the rest pose', () => {
    const idle1 = layoutFrame(fofu, { kind: 'animation', animation: 'ANIM_IDLE', frame: 1 });
    expect(idle1!.joints).toEqual(layoutFrame(fofu, { kind: 'skeleton', skeleton: 'SKELETON_STAND' })!.joints);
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
    expect(layoutFrame(fofu, { kind: 'animation', animation: 'ANIM_NOPE', frame: 1 })).toBeNull();
    expect(layoutFrame(fofu, { kind: 'skeleton', skeleton: 'SKELETON_NOPE' })).toBeNull();
    const broken = loadAdl(variant({ 2: 'CONFIG=ORIGINX 29' })).model;
    expect(layoutFrame(broken, { kind: 'animation', animation: 'ANIM_IDLE', frame: 1 })).toBeNull();
    const noSkeleton = loadAdl(variant({ 5: 'ANIM_IDLE=DELAY 2;ROW 1;SKELETON SKELETON_RUN' })).model;
    expect(layoutFrame(noSkeleton, { kind: 'animation', animation: 'ANIM_IDLE', frame: 1 })).toBeNull();
  });

  it('listViews gives every frame, then every skeleton', () => {
    expect(listViews(fofu)).toEqual([
      ...[1, 2, 3, 4].map((frame) => ({ kind: 'animation', animation: 'ANIM_RUN', frame })),
      ...[1, 2].map((frame) => ({ kind: 'animation', animation: 'ANIM_IDLE', frame })),
      { kind: 'skeleton', skeleton: 'SKELETON_STAND' },
    ]);
  });
});
