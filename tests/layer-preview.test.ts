// The editor's layer preview in step as the game plays it (ADL-ENGINE.md §8): each layer counts
// its own frames with its own DELAY while the body plays the same animation.
import { describe, expect, it } from 'vitest';
import { composeFrame } from '../src/adl/index.ts';
import { loadAdl } from '../src/adl/index.ts';
import { composePreview, layerView } from '../src/io/preview.ts';
import { solid } from './fixtures/sheet/characters.ts';

/** A one-part character whose BODY moves right one pixel per frame of ANIM_RUN. */
const character = (frames: number, delay: string) => loadAdl([
  'SPRITESHEET=s/a_', 'EXTENSION=.tga', 'CONFIG=SIZE 8,8;ORIGINX 10', 'BODYPARTS=BODY 0,0', 'SKELETON_S=BODY 0,4',
  `ANIM_RUN=DELAY ${delay};ROW 1;SKELETON SKELETON_S`, ...Array.from({ length: frames }, (_, i) => `ANIM_RUN_${i + 1}=BODY ${i},0`),
  'ANIM_IDLE=DELAY 1;ROW 2;SKELETON SKELETON_S', 'ANIM_IDLE_1=',
].join('\n')).model;

const run = (frame: number) => ({ kind: 'animation' as const, animation: 'ANIM_RUN', frame });
const frameOf = (v: ReturnType<typeof layerView>) => (v && v.kind === 'animation' ? v.frame : null);

describe('layerView', () => {
  const body = character(6, '0.1');
  it('a layer in step shows the body\'s frame', () => {
    for (let n = 1; n <= 6; n++) expect(frameOf(layerView(body, run(n), character(6, '0.1')))).toBe(n);
  });
  it('4 frames against 6: the glow starts over while the body plays 5 and 6', () => {
    expect([1, 2, 3, 4, 5, 6].map((n) => frameOf(layerView(body, run(n), character(4, '0.1'))))).toEqual([1, 2, 3, 4, 1, 2]);
  });
  it('DELAY 0.2 against 0.1: the layer changes every other body frame', () => {
    expect([1, 2, 3, 4, 5, 6].map((n) => frameOf(layerView(body, run(n), character(6, '0.2'))))).toEqual([1, 1, 2, 2, 3, 3]);
  });
  it('DELAYs under 1/16 s are held 1/16 s in both', () => {
    expect([1, 2, 3].map((n) => frameOf(layerView(character(6, '0.01'), run(n), character(6, '0.05'))))).toEqual([1, 2, 3]);
  });
  it('a layer without the animation is not drawn; a rest pose shows when the layer has the skeleton', () => {
    const noRun = loadAdl(['SPRITESHEET=s/a_', 'EXTENSION=.tga', 'CONFIG=SIZE 8,8;ORIGINX 10', 'BODYPARTS=BODY 0,0', 'SKELETON_S=BODY 0,4',
      'ANIM_IDLE=DELAY 1;ROW 1;SKELETON SKELETON_S', 'ANIM_IDLE_1='].join('\n')).model;
    expect(layerView(body, run(2), noRun)).toBeNull();
    expect(layerView(body, { kind: 'skeleton', skeleton: 'SKELETON_S' }, noRun)).toEqual({ kind: 'skeleton', skeleton: 'SKELETON_S' });
    expect(layerView(body, { kind: 'skeleton', skeleton: 'SKELETON_X' }, noRun)).toBeNull();
  });
});

describe('composePreview draws each layer at its own frame', () => {
  it('body frame 5 with a 4-frame glow: the glow is drawn where its frame 1 puts it', () => {
    const body = character(6, '0.1'), glow = character(4, '0.1');
    const images = new Map([['BODY', solid(1, 1, [200, 0, 0, 255])]]);
    const glowImages = new Map([['BODY', solid(1, 1, [0, 0, 200, 255])]]);
    const frame = composePreview(body, run(5), images, { layers: [{ kind: 'glow', model: glow, images: glowImages }] })!;
    const own = composeFrame(glow, run(1), glowImages)!;
    const bodyOnly = composeFrame(body, run(5), images)!;
    const at = (img: typeof frame, x: number, y: number) => [...img.data.subarray((y * img.width + x) * 4, (y * img.width + x) * 4 + 4)];
    // BODY at column 10 + (n - 1), row 24 - 1 - 4.
    expect(at(own, 10, 19)).toEqual([0, 0, 200, 255]);
    expect(at(bodyOnly, 14, 19)).toEqual([200, 0, 0, 255]);
    expect(at(frame, 10, 19)).toEqual([0, 0, 200, 255]);
    expect(at(frame, 14, 19)).toEqual([200, 0, 0, 255]);
  });
});
