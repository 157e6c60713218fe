// Deleting a part: its BODYPARTS piece, its joint in every skeleton, its moves in every frame.
import { describe, expect, it } from 'vitest';
import { loadAdl } from '../src/adl/index.ts';
import { applyChanges, deletePart } from '../src/adl/index.ts';

const TEXT = [
  'SPRITESHEET=s/a_', 'EXTENSION=.tga', 'CONFIG=SIZE 8,8;ORIGINX 20',
  '# parts', 'BODYPARTS=HEAD 1,1;\\', '          TAIL 2,2;\\', '          TORSO 1,1',
  'SKELETON_STAND=HEAD 0,4;TAIL -3,2;TORSO 0,2', 'SKELETON_SIT=TAIL 0,0',
  'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_RUN_1=TAIL 1,1', 'ANIM_RUN_2=HEAD 0,1;TAIL 1,1;TORSO 0,1',
  'ANIM_SIT=DELAY 0.1;ROW 2;SKELETON SKELETON_SIT', 'ANIM_SIT_1=',
].join('\n') + '\n';

describe('deleting a part', () => {
  const doc = loadAdl(TEXT);
  it('removes it from BODYPARTS, every skeleton and every frame, keeping the rest as written', () => {
    const r = deletePart(doc, 'TAIL');
    expect(r.ok).toBe(true);
    const out = r.ok ? applyChanges(TEXT, r.changes) : '';
    expect(out).toBe(TEXT
      .replace('          TAIL 2,2;\\\n', '')
      .replace('HEAD 0,4;TAIL -3,2;TORSO 0,2', 'HEAD 0,4;TORSO 0,2')
      .replace('SKELETON_SIT=TAIL 0,0', 'SKELETON_SIT=')
      .replace('ANIM_RUN_1=TAIL 1,1', 'ANIM_RUN_1=')
      .replace('HEAD 0,1;TAIL 1,1;TORSO 0,1', 'HEAD 0,1;TORSO 0,1'));
    expect(loadAdl(out).model.parts.map((p) => p.name)).toEqual(['HEAD', 'TORSO']);
  });
  it('refuses an unknown part and the last one', () => {
    expect(deletePart(doc, 'WING').ok).toBe(false);
    const one = loadAdl(TEXT.replace('BODYPARTS=HEAD 1,1;\\\n          TAIL 2,2;\\\n          TORSO 1,1', 'BODYPARTS=HEAD 1,1'));
    const r = deletePart(one, 'HEAD');
    expect(!r.ok && r.reason).toContain('only body part');
  });
});
