// Draw order from the Parts panel: the first joint of a SKELETON is painted last (on top).
import { describe, expect, it } from 'vitest';
import { composeFrame, loadAdl } from '../src/adl/index.ts';
import { applyChanges, drawOrder, reorderPart } from '../src/adl/index.ts';

const TEXT = [
  'SPRITESHEET=s/a_', 'EXTENSION=.tga', 'CONFIG=SIZE 8,8;ORIGINX 4',
  'BODYPARTS=HEAD 0,0;TAIL 0,0;TORSO 0,0',
  '# one joint a line',
  'SKELETON_STAND=HEAD 0,4;\\', '               HELD_ITEM 1,1;\\', '               TAIL -3,2;\\', '               TORSO 0,2',
  'SKELETON_SIT=TORSO 0,0;HEAD 1,1',
  'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_RUN_1=TAIL 1,1',
  'ANIM_SIT=DELAY 0.1;ROW 2;SKELETON SKELETON_SIT', 'ANIM_SIT_1=',
].join('\n') + '\n';

function run(text: string, part: string, target: string, place: 'above' | 'below'): string {
  const r = reorderPart(loadAdl(text), part, target, place);
  if (!r.ok) throw new Error(r.reason);
  return applyChanges(text, r.changes);
}

describe('reordering the draw order', () => {
  it('moves the joint just before the target (above it) in every skeleton, lines and spacing kept', () => {
    const out = run(TEXT, 'TORSO', 'HEAD', 'above');
    expect(out).toBe(TEXT
      .replace('SKELETON_STAND=HEAD 0,4;\\\n               HELD_ITEM 1,1;\\\n               TAIL -3,2;\\\n               TORSO 0,2',
        'SKELETON_STAND=TORSO 0,2;\\\n               HEAD 0,4;\\\n               HELD_ITEM 1,1;\\\n               TAIL -3,2')
      // SIT already has TORSO above HEAD: untouched.
    );
    expect(loadAdl(out).diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
  });
  it('moves below the target, in every skeleton', () => {
    const out = run(TEXT, 'TORSO', 'HEAD', 'below');
    expect(out).toContain('SKELETON_SIT=HEAD 1,1;TORSO 0,0\n');
    expect(out).toContain('SKELETON_STAND=HEAD 0,4;\\\n               TORSO 0,2;\\\n               HELD_ITEM 1,1;\\\n               TAIL -3,2\n');
  });
  it('changes what is painted on top', () => {
    // Two overlapping 1x1 pixels on the same joint place: red HEAD, blue TORSO.
    const t = 'SPRITESHEET=a_\nEXTENSION=.tga\nCONFIG=SIZE 2,2;ORIGINX 0\nBODYPARTS=HEAD 0,0;TORSO 0,0\nSKELETON_STAND=HEAD 0,0;TORSO 0,0\nANIM_RUN=DELAY 1;ROW 1;SKELETON SKELETON_STAND\nANIM_RUN_1=\n';
    const px = (r: number, b: number) => ({ width: 1, height: 1, data: new Uint8Array([r, 0, b, 255]) });
    const images = new Map([['HEAD', px(255, 0)], ['TORSO', px(0, 255)]]);
    const top = (text: string) => {
      const f = composeFrame(loadAdl(text).model, { kind: 'animation', animation: 'ANIM_RUN', frame: 1 }, images)!;
      const i = ((f.height - 1) * f.width) * 4;
      return f.data[i] === 255 ? 'HEAD' : 'TORSO';
    };
    expect(top(t)).toBe('HEAD');
    expect(top(run(t, 'TORSO', 'HEAD', 'above'))).toBe('TORSO');
  });
  it('is refused without a skeleton that has both, or for a malformed skeleton', () => {
    expect(reorderPart(loadAdl(TEXT), 'TAIL', 'TAIL', 'above').ok).toBe(false);
    const r = reorderPart(loadAdl(TEXT.replace('SKELETON_SIT=TORSO 0,0;HEAD 1,1', 'SKELETON_SIT=TORSO 0,0')), 'HEAD', 'WING', 'above');
    expect(!r.ok && r.reason).toContain('No skeleton has both');
  });
  it('lists parts top-most first from a skeleton, the others after in BODYPARTS order', () => {
    const m = loadAdl(TEXT).model;
    expect(drawOrder(['HEAD', 'TAIL', 'TORSO', 'WING'], m.skeletons.get('SKELETON_SIT'))).toEqual(['TORSO', 'HEAD', 'TAIL', 'WING']);
    expect(drawOrder(['TORSO', 'TAIL', 'HEAD'], m.skeletons.get('SKELETON_STAND'))).toEqual(['HEAD', 'TAIL', 'TORSO']);
  });
});
