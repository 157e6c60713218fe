import { describe, expect, it } from 'vitest';
import { loadAdl, type DiagnosticCode } from '../src/adl/index.ts';
import { applyChanges, quickFixes } from '../src/adl/index.ts';
import { editDistance, nearestNames } from '../src/adl/edit/fix-names.ts';

const file = (lines: string[], eol = '\n') => lines.join(eol) + eol;
const HEAD = ['SPRITESHEET=mods/test/t_', 'EXTENSION=.tga', 'CONFIG=SIZE 20,20;ORIGINX 10', 'BODYPARTS=HEAD 1,1;LEG_LEFT 1,1;LEG_RIGHT 1,1;ARM_RIGHT 1,1'];
const SKEL = ['SKELETON_STAND=HEAD 0,12;\\', '               LEG_LEFT -1,4;LEG_RIGHT 1,4;ARM_RIGHT 2,8', 'SKELETON_SIT=HEAD 0,8'];

function fixesOf(text: string, code: DiagnosticCode) {
  const doc = loadAdl(text);
  const d = doc.diagnostics.find((x) => x.code === code);
  if (!d) throw new Error(`no ${code} in ${JSON.stringify(doc.diagnostics.map((x) => x.code))}`);
  return quickFixes(doc, d).map((f) => ({ title: f.title, text: applyChanges(text, f.changes) }));
}

describe('name distance', () => {
  it('counts a swap of neighbours as one edit (Damerau-Levenshtein)', () => {
    expect(editDistance('LEG_RIHGT', 'LEG_RIGHT')).toBe(1);
    expect(editDistance('LEG_RIGHT', 'LEG_LEFT')).toBe(4);
    expect(editDistance('', 'ABC')).toBe(3);
    expect(editDistance('HEAD', 'HEAD')).toBe(0);
  });
  it('ranks the nearest names first, case ignored, at most three', () => {
    expect(nearestNames('leg_rihgt', ['HEAD', 'LEG_LEFT', 'LEG_RIGHT', 'ARM_RIGHT'])).toEqual(['LEG_RIGHT', 'ARM_RIGHT', 'LEG_LEFT']);
    expect(nearestNames('HAED', ['HEAD', 'LEG_LEFT', 'LEG_RIGHT', 'ARM_RIGHT'])).toEqual(['HEAD']);
  });
});

describe('quick fixes for names and separators', () => {
  it('frame-unknown-joint: "Change to LEG_RIGHT" first, the nearest joints of the frame\'s skeleton', () => {
    const t = file([...HEAD, ...SKEL, 'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_RUN_1=HEAD 0,1;LEG_RIHGT 2,0']);
    const fixes = fixesOf(t, 'frame-unknown-joint');
    expect(fixes[0]).toEqual({ title: 'Change to LEG_RIGHT', text: t.replace('LEG_RIHGT', 'LEG_RIGHT') });
    expect(fixes.map((f) => f.title)).not.toContain('Change to HEAD');
    expect(loadAdl(fixes[0]!.text).refused).toBe(false);
  });

  it('skeleton-missing: "Use SKELETON_STAND", and "Create SKELETON_WALK as a copy of SKELETON_STAND" after it', () => {
    const t = file([...HEAD, ...SKEL, 'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_WALK', 'ANIM_RUN_1=HEAD 0,1'], '\r\n');
    const fixes = fixesOf(t, 'skeleton-missing');
    const use = fixes.find((f) => f.title === 'Use SKELETON_STAND')!;
    expect(use.text).toBe(t.replace('SKELETON SKELETON_WALK', 'SKELETON SKELETON_STAND'));
    expect(fixes.map((f) => f.title)).toContain('Use SKELETON_SIT');
    const create = fixes.find((f) => f.title === 'Create SKELETON_WALK as a copy of SKELETON_STAND')!;
    expect(create.text).toBe(file([...HEAD, ...SKEL.slice(0, 2), 'SKELETON_WALK=HEAD 0,12;\\', '               LEG_LEFT -1,4;LEG_RIGHT 1,4;ARM_RIGHT 2,8',
      SKEL[2]!, 'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_WALK', 'ANIM_RUN_1=HEAD 0,1'], '\r\n'));
    for (const f of [use, create]) expect(loadAdl(f.text).refused).toBe(false);
  });

  it('skeleton-missing at the end of a text without a final line break still gives its own line', () => {
    const t = [...HEAD, 'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_WALK', 'ANIM_RUN_1=HEAD 0,1', 'SKELETON_STAND=HEAD 0,12'].join('\n');
    const create = fixesOf(t, 'skeleton-missing').find((f) => f.title.startsWith('Create'))!;
    expect(create.text).toBe(`${t}\nSKELETON_WALK=HEAD 0,12`);
    expect(loadAdl(create.text).refused).toBe(false);
  });

  it('piece-extra-text that is another piece: inserts the missing ";" (before removing it is offered)', () => {
    const t = file([...HEAD, ...SKEL, 'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_RUN_1=HEAD 0,1 LEG_LEFT 2,0']);
    const fixes = fixesOf(t, 'piece-extra-text');
    expect(fixes[0]).toEqual({ title: 'Insert ";" before LEG_LEFT', text: t.replace('HEAD 0,1 LEG_LEFT', 'HEAD 0,1;LEG_LEFT') });
    expect(fixes[1]!.title).toBe('Remove the text the game ignores');
    const after = loadAdl(fixes[0]!.text);
    expect(after.diagnostics.filter((d) => d.severity !== 'info')).toEqual([]);
    // Text that is no piece is only removed.
    const words = file([...HEAD, ...SKEL, 'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_RUN_1=HEAD 0,1 left foot']);
    expect(fixesOf(words, 'piece-extra-text').map((f) => f.title)).toEqual(['Remove the text the game ignores']);
  });
});
