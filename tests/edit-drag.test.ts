import { describe, expect, it } from 'vitest';
import { layoutFrame, loadAdl, type AdlDocument } from '../src/adl/index.ts';
import {
  anchorForImageMove, applyChanges, dragEdit, moveSkeleton, nudgeStep, setFrameMove,
  setJointPosition, setPartAnchor, type EditResult,
} from '../src/adl/index.ts';

const HEADER = [
  '# test sprite',
  'SPRITESHEET=mods/test/t_',
  'EXTENSION=.tga',
  'CONFIG=SIZE 20,20;ORIGINX 10',
  'BODYPARTS=HEAD 4,4;\\',
  '          TORSO 5,6;\\',
  '          LEG 2,3',
];

/** A file from lines, joined with `eol` and ending with one. */
const file = (lines: string[], eol = '\n') => lines.join(eol) + eol;

/** A full file: the header, a skeleton, an animation and the given frame lines. */
function sprite(frames: string[], skeleton = 'SKELETON_STAND=HEAD 0,12;TORSO 0,6;LEG 1,2'): string {
  return file([...HEADER, skeleton, '! frames', 'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', ...frames]);
}

function edit(text: string, f: (doc: AdlDocument) => EditResult): string {
  const r = f(loadAdl(text));
  if (!r.ok) throw new Error(r.reason);
  return applyChanges(text, r.changes);
}

function refusal(text: string, f: (doc: AdlDocument) => EditResult): string {
  const r = f(loadAdl(text));
  if (r.ok) throw new Error('expected a refusal');
  return r.reason;
}

/** `from` with `a` replaced by `b` exactly once. */
function swap(from: string, a: string, b: string): string {
  expect(from.split(a)).toHaveLength(2);
  return from.replace(a, b);
}

describe('setJointPosition (rest-pose drag)', () => {
  const text = sprite(['ANIM_RUN_1='], 'SKELETON_STAND=HEAD 0,12;\\\n               TORSO 0,6;LEG 1,2');

  it('rewrites only the digits of the joint in the skeleton entry', () => {
    expect(edit(text, (d) => setJointPosition(d, 'SKELETON_STAND', 'TORSO', -3, 16))).toBe(swap(text, 'TORSO 0,6', 'TORSO -3,16'));
    const r = setJointPosition(loadAdl(text), 'skeleton_stand', 'torso', 0, 7);
    expect(r.ok && r.changes).toEqual([{ from: text.indexOf('TORSO 0,6') + 8, to: text.indexOf('TORSO 0,6') + 9, insert: '7' }]);
  });

  it('returns no change when the joint is already there', () => {
    expect(setJointPosition(loadAdl(text), 'SKELETON_STAND', 'HEAD', 0, 12)).toEqual({ ok: true, changes: [], selection: text.indexOf('HEAD 0,12') });
  });

  it('moves the last copy of a twice-listed joint, the one the engine finds', () => {
    const t = sprite(['ANIM_RUN_1='], 'SKELETON_STAND=HEAD 0,12;TORSO 0,6;HEAD 0,13;LEG 1,2');
    expect(edit(t, (d) => setJointPosition(d, 'SKELETON_STAND', 'HEAD', 2, 2))).toBe(swap(t, 'HEAD 0,13', 'HEAD 2,2'));
  });

  it('rewrites an escaped number whole and keeps CRLF, comments and odd spacing', () => {
    const t = sprite(['ANIM_RUN_1='], 'skeleton_stand = head  \\u0030,1\\u0032;TORSO 0,6;LEG 1,2').replace(/\n/g, '\r\n');
    expect(edit(t, (d) => setJointPosition(d, 'SKELETON_STAND', 'HEAD', 5, 12))).toBe(swap(t, 'head  \\u0030,1\\u0032', 'head  5,1\\u0032'));
    expect(edit(t, (d) => setJointPosition(d, 'SKELETON_STAND', 'HEAD', 0, -4))).toBe(swap(t, 'head  \\u0030,1\\u0032', 'head  \\u0030,-4'));
  });

  it('refuses unknown joints, bad numbers and a broken copy of the joint', () => {
    expect(refusal(text, (d) => setJointPosition(d, 'SKELETON_STAND', 'TAIL', 0, 0))).toBe('TAIL is not a joint of SKELETON_STAND.');
    expect(refusal(text, (d) => setJointPosition(d, 'SKELETON_X', 'HEAD', 0, 0))).toBe('There is no skeleton SKELETON_X.');
    expect(refusal(text, (d) => setJointPosition(d, 'SKELETON_STAND', 'HEAD', 0.5, 0))).toMatch(/whole numbers/);
    expect(refusal(text, (d) => setJointPosition(d, 'SKELETON_STAND', 'HEAD', 2 ** 31, 0))).toMatch(/whole numbers/);
    const broken = sprite(['ANIM_RUN_1='], 'SKELETON_STAND=HEAD 0,12;TORSO 0,6;LEG 1,2;head 1, 2');
    expect(refusal(broken, (d) => setJointPosition(d, 'SKELETON_STAND', 'HEAD', 0, 0))).toMatch(/lists it again in a form the game rejects/);
    const huge = sprite(['ANIM_RUN_1='], 'SKELETON_STAND=HEAD 0,99999999999;TORSO 0,6;LEG 1,2');
    expect(refusal(huge, (d) => setJointPosition(d, 'SKELETON_STAND', 'HEAD', 0, 0))).toBe(
      'Cannot move HEAD: SKELETON_STAND lists it in a form the game rejects. Fix it first.');
  });

  it('edits a healthy joint next to a broken piece, but not across a malformed escape', () => {
    const t = sprite(['ANIM_RUN_1='], 'SKELETON_STAND=HEAD 0,12;TORSO 0, 6;LEG 1,2');
    expect(edit(t, (d) => setJointPosition(d, 'SKELETON_STAND', 'LEG', 1, 3))).toBe(swap(t, 'LEG 1,2', 'LEG 1,3'));
    const esc = sprite(['ANIM_RUN_1='], 'SKELETON_STAND=HEAD 0,12;TORSO 0,6;LEG 1,2;X \\u12');
    expect(refusal(esc, (d) => setJointPosition(d, 'SKELETON_STAND', 'LEG', 1, 3))).toMatch(/malformed \\u escape/);
  });

  it('moves every joint with moveSkeleton', () => {
    expect(edit(text, (d) => moveSkeleton(d, 'SKELETON_STAND', 1, 0)))
      .toBe(text.replace('HEAD 0,12', 'HEAD 1,12').replace('TORSO 0,6', 'TORSO 1,6').replace('LEG 1,2;', 'LEG 2,2;').replace('LEG 1,2\n', 'LEG 2,2\n'));
  });
});

describe('setFrameMove (drag in a frame)', () => {
  it('updates the joint\'s piece in place', () => {
    const t = sprite(['ANIM_RUN_1=HEAD 1,1;TORSO 0,-1']);
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'TORSO', 0, -2))).toBe(swap(t, 'TORSO 0,-1', 'TORSO 0,-2'));
  });

  it('appends JOINT dx,dy after the last piece, on its line and before trailing spaces', () => {
    const t = sprite(['ANIM_RUN_1=HEAD 1,1;\\', '           TORSO 0,-1   ', '# after']);
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'LEG', -1, 0))).toBe(swap(t, 'TORSO 0,-1   ', 'TORSO 0,-1;LEG -1,0   '));
    const end = sprite(['ANIM_RUN_1=HEAD 1,1;\\', '    TORSO 0,-1']).slice(0, -1);
    expect(edit(end, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'LEG', 0, 5))).toBe(end + ';LEG 0,5');
  });

  it('writes into an empty frame after the separator as written', () => {
    expect(edit(sprite(['ANIM_RUN_1=']), (d) => setFrameMove(d, 'ANIM_RUN', 1, 'HEAD', 1, 0))).toBe(sprite(['ANIM_RUN_1=HEAD 1,0']));
    expect(edit(sprite(['ANIM_RUN_1 = ']), (d) => setFrameMove(d, 'ANIM_RUN', 1, 'HEAD', 1, 0))).toBe(sprite(['ANIM_RUN_1 = HEAD 1,0']));
    expect(edit(sprite(['ANIM_RUN_1']), (d) => setFrameMove(d, 'ANIM_RUN', 1, 'HEAD', 1, 0))).toBe(sprite(['ANIM_RUN_1=HEAD 1,0']));
    expect(edit(sprite(['anim_run_1:']), (d) => setFrameMove(d, 'ANIM_RUN', 1, 'ALL', 0, 1))).toBe(sprite(['anim_run_1:ALL 0,1']));
  });

  it('spells an appended joint as the file does', () => {
    const t = sprite(['ANIM_RUN_1=', 'ANIM_RUN_2=Torso 1,1'], 'SKELETON_STAND=head 0,12;torso 0,6;LEG 1,2');
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'HEAD', 0, 1))).toBe(swap(t, 'ANIM_RUN_1=', 'ANIM_RUN_1=head 0,1'));
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'torso', 0, 1))).toBe(swap(t, 'ANIM_RUN_1=', 'ANIM_RUN_1=Torso 0,1'));
  });

  it('removes a piece that returns to 0,0 with exactly one adjacent ";"', () => {
    const t = sprite(['ANIM_RUN_1=HEAD 1,1;TORSO 0,-1;LEG 2,0']);
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'HEAD', 0, 0))).toBe(swap(t, 'HEAD 1,1;TORSO', 'TORSO'));
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'TORSO', 0, 0))).toBe(swap(t, 'TORSO 0,-1;', ''));
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'LEG', 0, 0))).toBe(swap(t, ';LEG 2,0', ''));
  });

  it('keeps continuations when removing pieces', () => {
    const t = sprite(['ANIM_RUN_1=HEAD 1,1;\\', '    TORSO 0,-1;\\', '    LEG 2,0', '# next']);
    // A piece filling a continuation line takes the whole line; the line above still continues.
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'TORSO', 0, 0))).toBe(swap(t, '    TORSO 0,-1;\\\n', ''));
    // The last piece goes with the ";" and the continuation before it.
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'LEG', 0, 0))).toBe(swap(t, ';\\\n    LEG 2,0', ''));
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'HEAD', 0, 0))).toBe(swap(t, 'HEAD 1,1;', ''));
    // The last piece of a `…;\` line followed by more pieces: the backslash stays.
    const u = sprite(['ANIM_RUN_1=HEAD 1,1;TORSO 0,-1;\\', '    LEG 2,0']);
    expect(edit(u, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'TORSO', 0, 0))).toBe(swap(u, 'TORSO 0,-1;', ''));
    expect(loadAdl(edit(u, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'TORSO', 0, 0))).model.animations.get('ANIM_RUN')!.frames.get(1)!.moves.map((m) => m.joint)).toEqual(['HEAD', 'LEG']);
  });

  it('writes a frame left with no pieces as KEY=, keeping the key and separator as written', () => {
    expect(edit(sprite(['ANIM_RUN_1=HEAD 1,1']), (d) => setFrameMove(d, 'ANIM_RUN', 1, 'HEAD', 0, 0))).toBe(sprite(['ANIM_RUN_1=']));
    expect(edit(sprite(['anim_run_1 : HEAD 1,1  ']), (d) => setFrameMove(d, 'ANIM_RUN', 1, 'HEAD', 0, 0))).toBe(sprite(['anim_run_1 : ']));
    // A continuation right after the separator goes too, or the next line would join the frame.
    const t = sprite(['ANIM_RUN_1=\\', '    HEAD 1,1', 'ANIM_RUN_2=']);
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'HEAD', 0, 0))).toBe(sprite(['ANIM_RUN_1=', 'ANIM_RUN_2=']));
  });

  it('sets the net move when a joint has several pieces', () => {
    const t = sprite(['ANIM_RUN_1=HEAD 1,1;ALL 0,1;HEAD 2,0']);
    // The first piece takes what the others do not give.
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'HEAD', 5, 5))).toBe(swap(t, 'HEAD 1,1', 'HEAD 3,5'));
    // A first piece that becomes 0,0 is removed, the others kept.
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'HEAD', 2, 0))).toBe(swap(t, 'HEAD 1,1;', ''));
    // A net move of 0,0 removes every piece of the joint.
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'HEAD', 0, 0))).toBe(sprite(['ANIM_RUN_1=ALL 0,1']));
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'ALL', 0, 0))).toBe(sprite(['ANIM_RUN_1=HEAD 1,1;HEAD 2,0']));
  });

  it('works on the frame\'s ALL piece', () => {
    const t = sprite(['ANIM_RUN_1=HEAD 1,1;all 0,1']);
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'ALL', 0, 2))).toBe(swap(t, 'all 0,1', 'all 0,2'));
    expect(edit(sprite(['ANIM_RUN_1=HEAD 1,1']), (d) => setFrameMove(d, 'ANIM_RUN', 1, 'all', -1, 0))).toBe(sprite(['ANIM_RUN_1=HEAD 1,1;ALL -1,0']));
  });

  it('keeps CRLF and escapes', () => {
    const t = sprite(['ANIM_RUN_1=HEAD \\u0031,1;\\', '  TORSO 0,1']).replace(/\n/g, '\r\n');
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'HEAD', 4, 1))).toBe(swap(t, '\\u0031,1', '4,1'));
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'TORSO', 0, 0))).toBe(swap(t, ';\\\r\n  TORSO 0,1', ''));
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'LEG', 1, 1))).toBe(swap(t, 'TORSO 0,1', 'TORSO 0,1;LEG 1,1'));
  });

  it('refuses what it cannot do safely', () => {
    const t = sprite(['ANIM_RUN_1=HEAD 1, 1;TORSO 0,1', 'ANIM_RUN_2=TORSO 1,1;', 'ANIM_RUN_3=TORSO 1,1;HEAD \\u00']);
    expect(refusal(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'HEAD', 0, 0))).toMatch(/a piece for it there is in a form the game rejects/);
    expect(refusal(t, (d) => setFrameMove(d, 'ANIM_RUN', 2, 'LEG', 1, 0))).toMatch(/^Cannot edit LEG in ANIM_RUN_2: Empty piece/);
    expect(refusal(t, (d) => setFrameMove(d, 'ANIM_RUN', 3, 'TORSO', 0, 0))).toMatch(/malformed \\u escape/);
    expect(refusal(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'TAIL', 0, 0))).toBe('TAIL is not a joint of SKELETON_STAND.');
    expect(refusal(t, (d) => setFrameMove(d, 'ANIM_RUN', 9, 'HEAD', 0, 0))).toBe('ANIM_RUN_9 does not exist.');
    expect(refusal(t, (d) => setFrameMove(d, 'ANIM_RUN', 0, 'HEAD', 0, 0))).toMatch(/Frame 0 is never shown/);
    expect(refusal(t, (d) => setFrameMove(d, 'ANIM_WALK', 1, 'HEAD', 0, 0))).toBe('There is no animation ANIM_WALK.');
    // An error about the key (frame 2 is missing) does not stop an edit of the value.
    const gap = sprite(['ANIM_RUN_1=', 'ANIM_RUN_3']);
    expect(edit(gap, (d) => setFrameMove(d, 'ANIM_RUN', 3, 'HEAD', 1, 0))).toBe(sprite(['ANIM_RUN_1=', 'ANIM_RUN_3=HEAD 1,0']));
    // A healthy piece in a frame with a broken one stays editable.
    expect(edit(t, (d) => setFrameMove(d, 'ANIM_RUN', 1, 'TORSO', 0, 2))).toBe(swap(t, 'TORSO 0,1', 'TORSO 0,2'));
  });

  it('puts the cursor on the edited piece in the new text', () => {
    const t = sprite(['ANIM_RUN_1=HEAD 1,1']);
    const r = setFrameMove(loadAdl(t), 'ANIM_RUN', 1, 'TORSO', 2, 2);
    expect(r.ok && applyChanges(t, r.changes).slice(r.selection)).toBe('TORSO 2,2\n');
  });
});

describe('anchors', () => {
  const text = sprite(['ANIM_RUN_1=']);

  it('setPartAnchor rewrites the BODYPARTS piece', () => {
    expect(edit(text, (d) => setPartAnchor(d, 'TORSO', 6, 6))).toBe(swap(text, 'TORSO 5,6', 'TORSO 6,6'));
    expect(refusal(text, (d) => setPartAnchor(d, 'torso', 6, 6))).toBe('There is no body part torso in BODYPARTS.');
    expect(refusal(swap(text, 'LEG 2,3', 'LEG 2, 3'), (d) => setPartAnchor(d, 'LEG', 6, 6))).toBe(
      'Cannot move LEG: its BODYPARTS piece is in a form the game rejects. Fix it first.');
  });

  it('anchorForImageMove moves the image, not the joint, as the layout shows', () => {
    const doc = loadAdl(text);
    const part = doc.model.partByName.get('HEAD')!;
    expect(anchorForImageMove(part, 1, 1)).toEqual({ anchorX: 3, anchorY: 5 });
    const before = layoutFrame(doc.model, { kind: 'skeleton', skeleton: 'SKELETON_STAND' })!.joints.find((j) => j.joint === 'HEAD')!;
    const moved = loadAdl(edit(text, (d) => dragEdit(d, { kind: 'skeleton', skeleton: 'SKELETON_STAND' }, { kind: 'anchor', part: 'HEAD' }, 2, -3)));
    const after = layoutFrame(moved.model, { kind: 'skeleton', skeleton: 'SKELETON_STAND' })!.joints.find((j) => j.joint === 'HEAD')!;
    // Right 2 and down 3 in ADL space (y up) is +2 columns and +3 rows in the frame (y down).
    expect([after.left - before.left, after.top - before.top, after.col - before.col, after.row - before.row]).toEqual([2, 3, 0, 0]);
  });
});

describe('dragEdit', () => {
  const text = sprite(['ANIM_RUN_1=HEAD 1,1;ALL 0,1']);
  const frame = { kind: 'animation', animation: 'ANIM_RUN', frame: 1 } as const;
  const rest = { kind: 'skeleton', skeleton: 'SKELETON_STAND' } as const;

  it('adds the drag delta to the snapshot\'s own move', () => {
    const snapshot = loadAdl(text);
    // Every step is computed from the same snapshot with the pointer's total delta.
    for (const [dx, dy, want] of [[1, 0, 'HEAD 2,1'], [3, -2, 'HEAD 4,-1'], [-1, -1, '']] as const) {
      const r = dragEdit(snapshot, frame, { kind: 'joint', joint: 'HEAD' }, dx, dy);
      expect(r.ok && applyChanges(text, r.changes)).toBe(want ? swap(text, 'HEAD 1,1', want) : swap(text, 'HEAD 1,1;', ''));
    }
  });

  it('moves the ALL piece with Shift, the skeleton in a rest pose, every joint with Shift there', () => {
    expect(edit(text, (d) => dragEdit(d, frame, { kind: 'all' }, 1, 1))).toBe(swap(text, 'ALL 0,1', 'ALL 1,2'));
    expect(edit(text, (d) => dragEdit(d, rest, { kind: 'joint', joint: 'head' }, 0, -2))).toBe(swap(text, 'HEAD 0,12', 'HEAD 0,10'));
    expect(edit(text, (d) => dragEdit(d, rest, { kind: 'all' }, 0, 1))).toBe(
      swap(text, 'HEAD 0,12;TORSO 0,6;LEG 1,2', 'HEAD 0,13;TORSO 0,7;LEG 1,3'));
  });

  it('nudges by 1, or 10 with Shift, through the same rules', () => {
    const step = nudgeStep(true);
    expect(step).toBe(10);
    expect(nudgeStep(false)).toBe(1);
    expect(edit(text, (d) => dragEdit(d, frame, { kind: 'joint', joint: 'TORSO' }, 0, -step))).toBe(swap(text, 'ALL 0,1', 'ALL 0,1;TORSO 0,-10'));
  });
});

describe('on the game\'s own formatting (fofu excerpt)', () => {
  const fofu = file([
    'SPRITESHEET=mods/basegame/sprites/fofu/fofu_', 'EXTENSION=.tga', 'CONFIG=SIZE 48,56;ORIGINX 29',
    'BODYPARTS=HEAD 11,11;\\', '          ARM_REST_RIGHT 4,2;\\', '          ARM_REST_LEFT 4,2;\\', '          HELD_ITEM 0,0',
    'SKELETON_STAND=HEAD 0,32;HAIR 0,32;HAIR_FORE 0,32;HEADGEAR 0,32;\\',
    '               ARM_REST_RIGHT -7,23;HELD_ITEM -6,11;\\', '               ARM_REST_LEFT 5,24',
    'ANIM_IDLE=DELAY 2;ROW 1;SKELETON SKELETON_STAND', 'ANIM_IDLE_1=',
    'ANIM_IDLE_2=HEAD 0,-1;HAIR 0,-1;HELD_ITEM 0,-1;\\',
    '            ARM_REST_LEFT 0,-1;ARM_REST_RIGHT 0,-1;\\',
    '            HAIR_FORE 0,-1;HEADGEAR 0,-1',
  ]);
  const clear = (t: string, joint: string) => edit(t, (d) => setFrameMove(d, 'ANIM_IDLE', 2, joint, 0, 0));

  it('removes pieces anywhere in a continued frame and keeps its lines', () => {
    expect(clear(fofu, 'HEADGEAR')).toBe(swap(fofu, ';HEADGEAR 0,-1', ''));
    expect(clear(fofu, 'HELD_ITEM')).toBe(swap(fofu, 'HELD_ITEM 0,-1;', ''));
    const left = clear(fofu, 'ARM_REST_LEFT');
    expect(left).toBe(swap(fofu, 'ARM_REST_LEFT 0,-1;', ''));
    // The line is now only ARM_REST_RIGHT: removing it takes the whole continuation line.
    expect(clear(left, 'ARM_REST_RIGHT')).toBe(swap(fofu, '            ARM_REST_LEFT 0,-1;ARM_REST_RIGHT 0,-1;\\\n', ''));
    expect(edit(fofu, (d) => setFrameMove(d, 'ANIM_IDLE', 2, 'HAIR', 0, -2))).toBe(swap(fofu, 'HAIR 0,-1;HELD', 'HAIR 0,-2;HELD'));
  });

  it('drags a part\'s anchor in BODYPARTS and a joint in the skeleton', () => {
    const rest = { kind: 'skeleton', skeleton: 'SKELETON_STAND' } as const;
    expect(edit(fofu, (d) => dragEdit(d, rest, { kind: 'anchor', part: 'ARM_REST_LEFT' }, 1, 1))).toBe(swap(fofu, 'ARM_REST_LEFT 4,2', 'ARM_REST_LEFT 3,3'));
    expect(edit(fofu, (d) => dragEdit(d, rest, { kind: 'joint', joint: 'ARM_REST_LEFT' }, -1, 1))).toBe(swap(fofu, 'ARM_REST_LEFT 5,24', 'ARM_REST_LEFT 4,25'));
  });
});

