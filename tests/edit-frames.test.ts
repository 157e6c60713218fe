import { describe, expect, it } from 'vitest';
import { loadAdl, type AdlDocument } from '../src/adl/index.ts';
import {
  addFrameAfter, applyChanges, deleteFrame, duplicateAnimation, duplicateFrame, moveFrame, newAnimation,
  renameAnimation, type EditResult,
} from '../src/adl/index.ts';

const HEADER = [
  'SPRITESHEET=mods/test/t_',
  'EXTENSION=.tga',
  'CONFIG=SIZE 20,20;ORIGINX 10',
  'BODYPARTS=HEAD 4,4;TORSO 5,6',
  '# the skeleton',
  'SKELETON_STAND=HEAD 0,12;TORSO 0,6',
];
const file = (lines: string[], eol = '\n') => lines.join(eol) + eol;
const sprite = (lines: string[], eol = '\n') => file([...HEADER, ...lines], eol);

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

/** Each frame's moves as `JOINT dx,dy` lists, in frame order. */
function frames(text: string, anim = 'ANIM_RUN'): string[] {
  const a = loadAdl(text).model.animations.get(anim)!;
  const out: string[] = [];
  for (let n = 1; n <= a.frameCount; n++) out.push(a.frames.get(n)!.moves.map((m) => `${m.joint} ${m.dx},${m.dy}`).join(';'));
  return out;
}

const RUN = [
  'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND',
  'ANIM_RUN_1=HEAD 0,1;\\',
  '           TORSO 0,1',
  '# second',
  'ANIM_RUN_2=HEAD 0,2',
  'ANIM_RUN_3=HEAD 0,3',
];

describe('addFrameAfter', () => {
  it('inserts an empty frame after frame n and renumbers the following keys in place', () => {
    const t = sprite(RUN);
    const out = edit(t, (d) => addFrameAfter(d, 'ANIM_RUN', 1));
    expect(out).toBe(sprite([
      'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND',
      'ANIM_RUN_1=HEAD 0,1;\\',
      '           TORSO 0,1',
      'ANIM_RUN_2=',
      '# second',
      'ANIM_RUN_3=HEAD 0,2',
      'ANIM_RUN_4=HEAD 0,3',
    ]));
    expect(frames(out)).toEqual(['HEAD 0,1;TORSO 0,1', '', 'HEAD 0,2', 'HEAD 0,3']);
    const r = addFrameAfter(loadAdl(t), 'ANIM_RUN', 1);
    expect(r.ok && out.slice(r.selection, r.selection! + 2)).toBe('\n#');
  });

  it('adds at the start (n = 0) and at the end, with the file\'s CRLF, case and separator', () => {
    const t = sprite(['ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', '  anim_run_1 = HEAD 0,1', '  anim_run_2 = '], '\r\n');
    expect(edit(t, (d) => addFrameAfter(d, 'ANIM_RUN', 0))).toBe(sprite([
      'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', '  anim_run_1 =', '  anim_run_2 = HEAD 0,1', '  anim_run_3 = '], '\r\n'));
    expect(edit(t, (d) => addFrameAfter(d, 'ANIM_RUN', 2))).toBe(sprite([
      'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', '  anim_run_1 = HEAD 0,1', '  anim_run_2 = ', '  anim_run_3 ='], '\r\n'));
  });

  it('renumbers ignored duplicates and escaped digits too, never frame 0', () => {
    const t = sprite(['ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_RUN_0=HEAD 9,9', 'ANIM_RUN_2=HEAD 0,7',
      'ANIM_RUN_1=', 'ANIM_RUN_\\u0032=HEAD 0,2']);
    const out = edit(t, (d) => addFrameAfter(d, 'ANIM_RUN', 1));
    expect(out).toBe(sprite(['ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_RUN_0=HEAD 9,9', 'ANIM_RUN_3=HEAD 0,7',
      'ANIM_RUN_1=', 'ANIM_RUN_2=', 'ANIM_RUN_3=HEAD 0,2']));
    expect(frames(out)).toEqual(['', '', 'HEAD 0,2']);
  });

  it('gives an animation without frames its first one, and refuses a missing frame', () => {
    const t = sprite(['ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', '# end']);
    expect(edit(t, (d) => addFrameAfter(d, 'ANIM_RUN', 0))).toBe(sprite(['ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_RUN_1=', '# end']));
    const gap = sprite(['ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_RUN_1=', 'ANIM_RUN_3=']);
    expect(refusal(gap, (d) => addFrameAfter(d, 'ANIM_RUN', 2))).toBe('ANIM_RUN_2 does not exist.');
    expect(refusal(gap, (d) => addFrameAfter(d, 'ANIM_RUN', 4))).toBe('ANIM_RUN has frames 1 to 3.');
  });
});

describe('duplicateFrame', () => {
  it('copies the frame\'s lines as written after it and renumbers the rest', () => {
    expect(edit(sprite(RUN), (d) => duplicateFrame(d, 'ANIM_RUN', 1))).toBe(sprite([
      'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND',
      'ANIM_RUN_1=HEAD 0,1;\\',
      '           TORSO 0,1',
      'ANIM_RUN_2=HEAD 0,1;\\',
      '           TORSO 0,1',
      '# second',
      'ANIM_RUN_3=HEAD 0,2',
      'ANIM_RUN_4=HEAD 0,3',
    ]));
    expect(edit(sprite(RUN), (d) => duplicateFrame(d, 'ANIM_RUN', 3))).toBe(sprite([...RUN, 'ANIM_RUN_4=HEAD 0,3']));
  });
});

describe('deleteFrame', () => {
  it('removes the entry\'s whole lines, continuation lines included, and renumbers', () => {
    const out = edit(sprite(RUN), (d) => deleteFrame(d, 'ANIM_RUN', 1));
    expect(out).toBe(sprite(['ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', '# second', 'ANIM_RUN_1=HEAD 0,2', 'ANIM_RUN_2=HEAD 0,3']));
    expect(frames(out)).toEqual(['HEAD 0,2', 'HEAD 0,3']);
  });

  it('deletes the last line of a file without a final line break, and ignored duplicates', () => {
    const t = sprite(['ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'anim_run_2=HEAD 0,9', 'ANIM_RUN_1=', 'ANIM_RUN_2=HEAD 0,2'], '\r\n').slice(0, -2);
    expect(edit(t, (d) => deleteFrame(d, 'ANIM_RUN', 2))).toBe(sprite(['ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_RUN_1='], '\r\n').slice(0, -2));
  });

  it('refuses to delete the only frame', () => {
    const t = sprite(['ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_RUN_1=']);
    expect(refusal(t, (d) => deleteFrame(d, 'ANIM_RUN', 1))).toMatch(/needs at least one frame/);
  });
});

describe('moveFrame', () => {
  it('swaps the numbers in the two keys and leaves the text order', () => {
    const out = edit(sprite(RUN), (d) => moveFrame(d, 'ANIM_RUN', 2, 1));
    expect(out).toBe(sprite(RUN).replace('ANIM_RUN_2', 'ANIM_RUN_X').replace('ANIM_RUN_3', 'ANIM_RUN_2').replace('ANIM_RUN_X', 'ANIM_RUN_3'));
    expect(frames(out)).toEqual(['HEAD 0,1;TORSO 0,1', 'HEAD 0,3', 'HEAD 0,2']);
    expect(edit(sprite(RUN), (d) => moveFrame(d, 'anim_run', 2, -1))).toBe(
      sprite(RUN).replace('ANIM_RUN_1', 'ANIM_RUN_X').replace('ANIM_RUN_2', 'ANIM_RUN_1').replace('ANIM_RUN_X', 'ANIM_RUN_2'));
  });

  it('refuses to move past either end', () => {
    expect(refusal(sprite(RUN), (d) => moveFrame(d, 'ANIM_RUN', 1, -1))).toBe('ANIM_RUN_1 is already the first frame.');
    expect(refusal(sprite(RUN), (d) => moveFrame(d, 'ANIM_RUN', 3, 1))).toBe('ANIM_RUN_3 is already the last frame.');
  });
});

describe('newAnimation', () => {
  const base = sprite(['ANIM_RUN=DELAY 0.1;ROW 2;SKELETON SKELETON_STAND', 'ANIM_RUN_1=']);

  it('appends an animation on the next row with the first skeleton and one empty frame', () => {
    const out = edit(base, (d) => newAnimation(d));
    expect(out).toBe(base + 'ANIM_NEW=DELAY 0.2;ROW 3;SKELETON SKELETON_STAND\nANIM_NEW_1=\n');
    expect(loadAdl(out).refused).toBe(false);
    expect(edit(out, (d) => newAnimation(d))).toBe(out + 'ANIM_NEWB=DELAY 0.2;ROW 4;SKELETON SKELETON_STAND\nANIM_NEWB_1=\n');
    const r = newAnimation(loadAdl(base), 'ANIM_WALK');
    expect(r.ok && applyChanges(base, r.changes).slice(r.selection)).toBe('ANIM_WALK=DELAY 0.2;ROW 3;SKELETON SKELETON_STAND\nANIM_WALK_1=\n');
  });

  it('keeps CRLF, a missing final line break, and never joins a trailing continuation', () => {
    const crlf = base.replace(/\n/g, '\r\n');
    expect(edit(crlf, (d) => newAnimation(d, 'ANIM_JUMP'))).toBe(crlf + 'ANIM_JUMP=DELAY 0.2;ROW 3;SKELETON SKELETON_STAND\r\nANIM_JUMP_1=\r\n');
    const bare = base.slice(0, -1);
    expect(edit(bare, (d) => newAnimation(d, 'ANIM_JUMP'))).toBe(bare + '\nANIM_JUMP=DELAY 0.2;ROW 3;SKELETON SKELETON_STAND\nANIM_JUMP_1=');
    const cont = base + 'ANIM_RUN_2=HEAD 1,1;\\\n';
    const out = edit(cont, (d) => newAnimation(d, 'ANIM_JUMP'));
    expect(out).toBe(cont + '\nANIM_JUMP=DELAY 0.2;ROW 3;SKELETON SKELETON_STAND\nANIM_JUMP_1=\n');
    expect(loadAdl(out).model.animations.get('ANIM_JUMP')?.frameCount).toBe(1);
    // A comment line never continues, so it needs no blank line.
    expect(edit(base + '# end \\\n', (d) => newAnimation(d, 'ANIM_JUMP'))).toBe(base + '# end \\\nANIM_JUMP=DELAY 0.2;ROW 3;SKELETON SKELETON_STAND\nANIM_JUMP_1=\n');
  });

  it('refuses a bad or taken name', () => {
    expect(refusal(base, (d) => newAnimation(d, 'ANIM_RUN2'))).toMatch(/cannot name an animation/);
    expect(refusal(base, (d) => newAnimation(d, 'WALK'))).toMatch(/cannot name an animation/);
    expect(refusal(base, (d) => newAnimation(d, 'anim_run'))).toBe('ANIM_RUN is already used in this file.');
    expect(refusal(base + 'ANIM_FLY_3=\n', (d) => newAnimation(d, 'ANIM_FLY'))).toBe('ANIM_FLY_3 already exists, so ANIM_FLY would take it as a frame.');
  });
});

describe('duplicateAnimation', () => {
  it('copies the animation and its frames under a new name on the next row, as written', () => {
    const t = sprite(['anim_run = DELAY 0.1;ROW 2;SKELETON SKELETON_STAND', ...RUN.slice(1), '# other', 'ANIM_IDLE=DELAY 1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_IDLE_1=']);
    const out = edit(t, (d) => duplicateAnimation(d, 'ANIM_RUN'));
    expect(out).toBe(sprite(['anim_run = DELAY 0.1;ROW 2;SKELETON SKELETON_STAND', ...RUN.slice(1),
      'ANIM_RUNCOPY = DELAY 0.1;ROW 3;SKELETON SKELETON_STAND',
      'ANIM_RUNCOPY_1=HEAD 0,1;\\',
      '           TORSO 0,1',
      'ANIM_RUNCOPY_2=HEAD 0,2',
      'ANIM_RUNCOPY_3=HEAD 0,3',
      '# other', 'ANIM_IDLE=DELAY 1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_IDLE_1=']));
    expect(frames(out, 'ANIM_RUNCOPY')).toEqual(frames(t));
    expect(loadAdl(out).refused).toBe(false);
  });
});

describe('renameAnimation', () => {
  it('renames the key and the name part of every frame key, duplicates included', () => {
    const t = sprite([...RUN, 'anim_run_3=HEAD 0,9']);
    const out = edit(t, (d) => renameAnimation(d, 'ANIM_RUN', 'ANIM_DASH'));
    expect(out).toBe(t.replace(/ANIM_RUN|anim_run/g, 'ANIM_DASH'));
    expect(frames(out, 'ANIM_DASH')).toEqual(frames(t));
  });

  it('validates the new name', () => {
    const t = sprite([...RUN, 'ANIM_IDLE=DELAY 1;ROW 3;SKELETON SKELETON_STAND', 'ANIM_IDLE_1=']);
    expect(refusal(t, (d) => renameAnimation(d, 'ANIM_RUN', 'ANIM_IDLE'))).toBe('ANIM_IDLE is already used in this file.');
    expect(refusal(t, (d) => renameAnimation(d, 'ANIM_RUN', 'ANIM_RUN_FAST'))).toMatch(/cannot name an animation/);
    expect(refusal(t, (d) => renameAnimation(d, 'ANIM_WALK', 'ANIM_X'))).toBe('There is no animation ANIM_WALK.');
    // Only the case changes: allowed.
    expect(edit(t, (d) => renameAnimation(d, 'ANIM_RUN', 'Anim_Run'))).toBe(t.replace(/ANIM_RUN/g, 'Anim_Run'));
  });
});
