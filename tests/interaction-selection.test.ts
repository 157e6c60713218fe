// The stage selection and the editor's cursor: which piece defines a joint in a view, which joint
// name the cursor is on, and which edit command a key press means.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { loadAdl } from '../src/adl/index.ts';
import { jointNames } from '../src/app/editing/commands.ts';
import { definingPiece, jointAtPosition } from '../src/editor/selection-sync.ts';

const DEMO = readFileSync(new URL('../public/demo/kit.properties', import.meta.url), 'utf8');
const doc = loadAdl(DEMO);
const run2 = DEMO.indexOf('ANIM_RUN_2=');

describe('the piece that defines a joint in a view', () => {
  it('is the frame\'s own piece for the joint if there is one, else the skeleton\'s', () => {
    const f2 = { kind: 'animation', animation: 'ANIM_RUN', frame: 2 } as const;
    expect(definingPiece(doc, f2, 'HEAD')!.span.from).toBe(DEMO.indexOf('HEAD 1,-1', run2));
    expect(definingPiece(doc, f2, 'ARM_FRONT')!.span.from).toBe(DEMO.indexOf('ARM_FRONT 2,15'));
    expect(definingPiece(doc, { kind: 'skeleton', skeleton: 'SKELETON_STAND' }, 'head')!.span.from).toBe(DEMO.indexOf('HEAD 0,17'));
    expect(definingPiece(doc, f2, 'NOSE')).toBeNull();
  });
  it('is the last copy of a twice-listed joint, the one the engine draws', () => {
    const t = DEMO.replace('SHADOW 0,0', 'SHADOW 0,0;HEAD 5,5');
    expect(definingPiece(loadAdl(t), { kind: 'skeleton', skeleton: 'SKELETON_STAND' }, 'HEAD')!.span.from).toBe(t.indexOf('HEAD 5,5'));
  });
});

describe('the joint under the cursor', () => {
  const at = (needle: string, plus = 0, from = 0) => DEMO.indexOf(needle, from) + plus;
  it('is a name in BODYPARTS (as written), a skeleton or a frame (upper-cased), its end included', () => {
    expect(jointAtPosition(doc, at('TORSO 4,9'))).toBe('TORSO');
    expect(jointAtPosition(doc, at('TAIL -3,8', 4))).toBe('TAIL');
    expect(jointAtPosition(doc, at('HEAD 1,-1', 2, run2))).toBe('HEAD');
    const lower = loadAdl(DEMO.replace('BODYPARTS=HEAD 6,13', 'BODYPARTS=head 6,13'));
    expect(jointAtPosition(lower, DEMO.indexOf('HEAD 6,13') + 1)).toBe('head');
  });
  it('is nothing on numbers, keys, ALL, DELAY/ROW/SKELETON, comments or CONFIG', () => {
    expect(jointAtPosition(doc, at('HEAD 1,-1', 6, run2))).toBeNull();
    expect(jointAtPosition(doc, at('ANIM_RUN_2=', 3))).toBeNull();
    expect(jointAtPosition(doc, at('ALL 0,1', 1, run2))).toBeNull();
    expect(jointAtPosition(doc, at('ROW 3', 1))).toBeNull();
    expect(jointAtPosition(doc, at('# Kit', 3))).toBeNull();
    expect(jointAtPosition(doc, at('SIZE 24,40', 1))).toBeNull();
  });
  it('lists joints to rename: BODYPARTS names, then skeleton joints, each once', () => {
    expect(jointNames(doc)).toEqual(['HEAD', 'TORSO', 'ARM_FRONT', 'ARM_BACK', 'LEG_FRONT', 'LEG_BACK', 'TAIL', 'SHADOW', 'WISP', 'HELD_ITEM']);
  });
});
