// DELAY, deleting an animation, and a pose copied and pasted between frames, as text edits.
import { describe, expect, it } from 'vitest';
import { loadAdl } from '../src/adl/index.ts';
import {
  applyChanges, deleteAnimation, frameMoves, movesText, parseMoves, pasteMoves, secondsText, setDelay, type EditResult,
} from '../src/adl/index.ts';

const TEXT = [
  'SPRITESHEET=s/a_', 'EXTENSION=.tga', 'CONFIG=SIZE 8,8;ORIGINX 20', 'BODYPARTS=HEAD 1,1;TORSO 1,1;ARM 1,1',
  'SKELETON_STAND=HEAD 0,4;TORSO 0,2;ARM 1,2',
  '# idle', 'ANIM_IDLE=DELAY 0.3;ROW 1;SKELETON SKELETON_STAND', 'ANIM_IDLE_1=', 'ANIM_IDLE_2=HEAD 0,-1',
  '# run', 'ANIM_RUN = DELAY  0.08 ; ROW 2;SKELETON SKELETON_STAND',
  'ANIM_RUN_1=HEAD 1,-1;ARM -2,0;HEAD 0,1', 'ANIM_RUN_2=ALL 0,1;\\', '    TORSO 1,0', 'ANIM_RUN_3=ARM 0,0',
].join('\n') + '\n';
const doc = loadAdl(TEXT);
const apply = (r: EditResult) => {
  if (!r.ok) throw new Error(r.reason);
  return applyChanges(TEXT, r.changes);
};

describe('DELAY', () => {
  it('rewrites the number only, keeping the spacing around it', () => {
    expect(apply(setDelay(doc, 'ANIM_RUN', 0.05))).toBe(TEXT.replace('DELAY  0.08 ;', 'DELAY  0.05 ;'));
    expect(apply(setDelay(doc, 'anim_idle', 1))).toBe(TEXT.replace('DELAY 0.3;', 'DELAY 1.0;'));
  });
  it('writes seconds as the game reads them and refuses a negative or non-number', () => {
    expect(secondsText(0.1 + 0.2)).toBe('0.3');
    expect(secondsText(0.0625)).toBe('0.0625');
    expect(secondsText(2)).toBe('2.0');
    expect(setDelay(doc, 'ANIM_RUN', -1).ok).toBe(false);
    expect(setDelay(doc, 'ANIM_RUN', Number.NaN).ok).toBe(false);
    const r = setDelay(doc, 'ANIM_RUN', 0.08);
    expect(r.ok && r.changes).toEqual([]);
  });
  it('adds DELAY where it is missing', () => {
    const t = TEXT.replace('DELAY 0.3;', '');
    const r = setDelay(loadAdl(t), 'ANIM_IDLE', 0.2);
    expect(r.ok && applyChanges(t, r.changes)).toBe(t.replace('ROW 1;SKELETON SKELETON_STAND', 'ROW 1;SKELETON SKELETON_STAND;DELAY 0.2'));
  });
});

describe('deleting an animation', () => {
  it('removes its line and all its frame lines, continuations included, and nothing else', () => {
    const out = apply(deleteAnimation(doc, 'ANIM_RUN'));
    expect(out).toBe(TEXT.slice(0, TEXT.indexOf('ANIM_RUN =')));
    expect(loadAdl(out).model.animations.has('ANIM_RUN')).toBe(false);
    expect(apply(deleteAnimation(doc, 'ANIM_IDLE'))).toBe(TEXT.replace('ANIM_IDLE=DELAY 0.3;ROW 1;SKELETON SKELETON_STAND\nANIM_IDLE_1=\nANIM_IDLE_2=HEAD 0,-1\n', ''));
  });
  it('refuses to delete the only animation', () => {
    const once = loadAdl(apply(deleteAnimation(doc, 'ANIM_RUN')));
    const r = deleteAnimation(once, 'ANIM_IDLE');
    expect(r.ok).toBe(false);
    expect(!r.ok && r.reason).toContain('only animation');
  });
});

describe('copy and paste a pose', () => {
  const run = doc.model.animations.get('ANIM_RUN')!;
  it('copies a frame as its net moves per joint, 0,0 left out', () => {
    expect(movesText(frameMoves(run.frames.get(1)!))).toBe('HEAD 1,0;ARM -2,0');
    expect(movesText(frameMoves(run.frames.get(2)!))).toBe('ALL 0,1;TORSO 1,0');
    expect(frameMoves(run.frames.get(3)!)).toEqual([]);
    expect(parseMoves('HEAD 1,0;ARM -2,0')).toEqual([{ joint: 'HEAD', dx: 1, dy: 0 }, { joint: 'ARM', dx: -2, dy: 0 }]);
    expect(parseMoves('ANIM_RUN_1=head 1,0')).toEqual([{ joint: 'HEAD', dx: 1, dy: 0 }]);
    expect(parseMoves('hello world')).toBeNull();
  });
  it('a pose pasted makes the frame exactly that pose, as one change', () => {
    const r = pasteMoves(doc, 'ANIM_RUN', 3, parseMoves('HEAD 1,0;ARM -2,0')!, 'pose');
    expect(r.ok && r.changes.length).toBe(1);
    expect(apply(r)).toBe(TEXT.replace('ANIM_RUN_3=ARM 0,0', 'ANIM_RUN_3=ARM -2,0;HEAD 1,0'));
    // Into frame 1: the pasted joints set, the others (none here) back to 0,0.
    const onto2 = apply(pasteMoves(doc, 'ANIM_RUN', 2, parseMoves('HEAD 1,0')!, 'pose'));
    expect(onto2).toBe(TEXT.replace('ANIM_RUN_2=ALL 0,1;\\\n    TORSO 1,0', 'ANIM_RUN_2=HEAD 1,0'));
  });
  it('one part\'s move pasted sets that joint only', () => {
    expect(apply(pasteMoves(doc, 'ANIM_IDLE', 2, [{ joint: 'ARM', dx: 3, dy: 1 }], 'merge'))).toBe(TEXT.replace('ANIM_IDLE_2=HEAD 0,-1', 'ANIM_IDLE_2=HEAD 0,-1;ARM 3,1'));
  });
  it('refuses a joint the skeleton does not have, writing nothing', () => {
    const r = pasteMoves(doc, 'ANIM_RUN', 3, [{ joint: 'TAIL', dx: 1, dy: 1 }], 'merge');
    expect(r.ok).toBe(false);
  });
});
