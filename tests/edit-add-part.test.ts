// Adding a part for an image that matches none: BODYPARTS and every skeleton, formatting kept.
import { describe, expect, it } from 'vitest';
import { loadAdl } from '../src/adl/index.ts';
import { addPart, applyChanges } from '../src/adl/index.ts';

const TEXT = [
  'SPRITESHEET=s/a_', 'EXTENSION=.tga', 'CONFIG=SIZE 8,8;ORIGINX 20',
  'BODYPARTS=HEAD 1,1;\\', '          TORSO 1,1',
  'SKELETON_STAND=HEAD 0,4;\\', '               TORSO 0,2',
  'SKELETON_SIT=TORSO 3,0',
  'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_RUN_1=',
  'ANIM_SIT=DELAY 0.1;ROW 2;SKELETON SKELETON_SIT', 'ANIM_SIT_1=',
].join('\n') + '\n';

describe('adding a part', () => {
  it('appends to BODYPARTS on its own line and puts the joint first in every skeleton, beside the body', () => {
    const r = addPart(loadAdl(TEXT), { name: 'tail', anchorX: 2, anchorY: 3 });
    expect(r.ok).toBe(true);
    const out = r.ok ? applyChanges(TEXT, r.changes) : '';
    expect(out).toBe(TEXT
      .replace('          TORSO 1,1\n', '          TORSO 1,1;\\\n          TAIL 2,3\n')
      .replace('SKELETON_STAND=HEAD 0,4;\\\n', 'SKELETON_STAND=TAIL 11,0;\\\n               HEAD 0,4;\\\n')
      .replace('SKELETON_SIT=TORSO 3,0', 'SKELETON_SIT=TAIL 11,0;TORSO 3,0'));
    const doc = loadAdl(out);
    expect(doc.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
    expect(doc.model.parts.map((p) => p.name)).toEqual(['HEAD', 'TORSO', 'TAIL']);
    for (const s of doc.model.skeletons.values()) expect(s.joints[0]).toMatchObject({ name: 'TAIL', x: 11, y: 0 });
  });
  it('takes a place when given, on one line when the entry is on one line', () => {
    const one = TEXT.replace('BODYPARTS=HEAD 1,1;\\\n          TORSO 1,1', 'BODYPARTS=HEAD 1,1;TORSO 1,1');
    const r = addPart(loadAdl(one), { name: 'WING', anchorX: 0, anchorY: 0, x: -5, y: 9 });
    const out = r.ok ? applyChanges(one, r.changes) : '';
    expect(out).toContain('BODYPARTS=HEAD 1,1;TORSO 1,1;WING 0,0\n');
    expect(out).toContain('SKELETON_SIT=WING -5,9;TORSO 3,0\n');
  });
  it('refuses a name already there, ALL and names the engine cannot match', () => {
    const doc = loadAdl(TEXT);
    expect(addPart(doc, { name: 'HEAD', anchorX: 0, anchorY: 0 }).ok).toBe(false);
    expect(addPart(doc, { name: 'ALL', anchorX: 0, anchorY: 0 }).ok).toBe(false);
    expect(addPart(doc, { name: 'my wing', anchorX: 0, anchorY: 0 }).ok).toBe(false);
  });
});
