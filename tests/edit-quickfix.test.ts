import { describe, expect, it } from 'vitest';
import { loadAdl, type DiagnosticCode } from '../src/adl/index.ts';
import { applyChanges, quickFixes, renameJoint, type ImageSizes } from '../src/adl/index.ts';

const file = (lines: string[], eol = '\n') => lines.join(eol) + eol;
const HEAD = ['SPRITESHEET=mods/test/t_', 'EXTENSION=.tga', 'CONFIG=SIZE 20,20;ORIGINX 10'];
const ANIM = ['ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_RUN_1=HEAD 0,1'];
/** A file with the given BODYPARTS and skeleton lines. */
const sprite = (bodyparts: string[], skeleton: string[], anim = ANIM, eol = '\n') => file([...HEAD, ...bodyparts, ...skeleton, ...anim], eol);

/** Applies the first quick fix for the first diagnostic with `code`; checks it is gone at that place. */
function fix(text: string, code: DiagnosticCode, options = {}, which = 0): { text: string; title: string } {
  const doc = loadAdl(text);
  const d = doc.diagnostics.find((x) => x.code === code);
  if (!d) throw new Error(`no ${code} in ${JSON.stringify(doc.diagnostics)}`);
  const fixes = quickFixes(doc, d, options);
  const f = fixes[which];
  if (!f) throw new Error(`no fix for ${code}`);
  const out = applyChanges(text, f.changes);
  const after = loadAdl(out).diagnostics.filter((x) => x.code === code);
  expect(after.length).toBeLessThan(doc.diagnostics.filter((x) => x.code === code).length);
  return { text: out, title: f.title };
}

describe('quick fixes', () => {
  it('frame-missing: inserts the missing frames in order after the previous one', () => {
    const t = file([...HEAD, 'BODYPARTS=HEAD 1,1', 'SKELETON_STAND=HEAD 0,12', 'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND',
      '  anim_run_2 = HEAD 0,1;\\', '    HEAD 0,1', '  anim_run_5 = ', '# end'], '\r\n');
    const r = fix(t, 'frame-missing');
    expect(r.title).toBe('Add ANIM_RUN_1, ANIM_RUN_3, ANIM_RUN_4 as empty frames');
    expect(r.text).toBe(file([...HEAD, 'BODYPARTS=HEAD 1,1', 'SKELETON_STAND=HEAD 0,12', 'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND',
      '  anim_run_1 =', '  anim_run_2 = HEAD 0,1;\\', '    HEAD 0,1', '  anim_run_3 =', '  anim_run_4 =', '  anim_run_5 = ', '# end'], '\r\n'));
    expect(loadAdl(r.text).refused).toBe(false);
  });

  it('empty-piece: drops the trailing or doubled ";"', () => {
    const t = sprite(['BODYPARTS=HEAD 1,1;\\', '          TORSO 2,2;'], ['SKELETON_STAND=HEAD 0,12;;TORSO 0,6']);
    const once = fix(t, 'empty-piece');
    expect(once).toEqual({ title: 'Remove the extra ";"', text: t.replace('TORSO 2,2;', 'TORSO 2,2') });
    expect(fix(once.text, 'empty-piece').text).toBe(once.text.replace(';;', ';'));
    expect(fix(sprite(['BODYPARTS=HEAD 1,1'], ['SKELETON_STAND=HEAD 0,12'], [ANIM[0]!, 'ANIM_RUN_1=;']), 'empty-piece').text)
      .toBe(sprite(['BODYPARTS=HEAD 1,1'], ['SKELETON_STAND=HEAD 0,12'], [ANIM[0]!, 'ANIM_RUN_1=']));
  });

  it('space-after-semicolon: removes the spaces, keeping the continuation', () => {
    const t = sprite(['BODYPARTS=HEAD 1,1;  TORSO 2,2'], ['SKELETON_STAND=HEAD 0,12;\\', '  \\ TORSO 0,6']);
    const once = fix(t, 'space-after-semicolon');
    expect(once).toEqual({ title: 'Remove the space after ";"', text: t.replace(';  TORSO', ';TORSO') });
    expect(fix(once.text, 'space-after-semicolon').text).toBe(once.text.replace('  \\ TORSO', '  TORSO'));
    expect(loadAdl(fix(once.text, 'space-after-semicolon').text).refused).toBe(false);
  });

  it('space-in-vector: 11, 11 becomes 11,11', () => {
    const t = sprite(['BODYPARTS=HEAD 11, 11;TORSO 2 ,  2'], ['SKELETON_STAND=HEAD 0,12;TORSO 0,6']);
    const once = fix(t, 'space-in-vector');
    expect(once).toEqual({ title: 'Write 11,11 without spaces', text: t.replace('11, 11', '11,11') });
    expect(fix(once.text, 'space-in-vector').text).toBe(once.text.replace('2 ,  2', '2,2'));
  });

  it('tab-in-piece: a tab between name and position becomes a space', () => {
    const t = sprite(['BODYPARTS=HEAD\t11,11;TORSO \\t2,2'], ['SKELETON_STAND=HEAD 0,12;TORSO 0,6']);
    const once = fix(t, 'tab-in-piece');
    expect(once).toEqual({ title: 'Replace the tab with a space', text: t.replace('HEAD\t11', 'HEAD 11') });
    expect(fix(once.text, 'tab-in-piece').text).toBe(once.text.replace('TORSO \\t2,2', 'TORSO  2,2'));
    expect(loadAdl(fix(once.text, 'tab-in-piece').text).refused).toBe(false);
  });

  it('piece-extra-text: removes what the game ignores', () => {
    const t = sprite(['BODYPARTS=HEAD 1,1  # the head;TORSO 2,2'], ['SKELETON_STAND=HEAD 0,12;TORSO 0,6']);
    expect(fix(t, 'piece-extra-text')).toEqual({ title: 'Remove the text the game ignores', text: t.replace('  # the head', '') });
  });

  it('reserved-key-case and bodypart-case: upper-case the key or name as written', () => {
    const t = sprite(['bodyParts = Head 1,1;TORSO 2,2'], ['SKELETON_STAND=HEAD 0,12;TORSO 0,6']);
    const key = fix(t, 'reserved-key-case');
    expect(key).toEqual({ title: 'Write BODYPARTS', text: t.replace('bodyParts', 'BODYPARTS') });
    expect(fix(key.text, 'bodypart-case')).toEqual({ title: 'Write HEAD', text: key.text.replace('Head', 'HEAD') });
  });

  describe('missing BODYPARTS (old files)', () => {
    const old = file([...HEAD, '# skeleton', 'SKELETON_STAND=HEAD 0,12;HAIR 0,12;\\', '   TORSO 0,6;HEAD 0,1', ...ANIM]);

    it('generates it from the joints with images, anchored at the image centres', () => {
      const sizes: ImageSizes = new Map([['HEAD', { width: 9, height: 8 }], ['TORSO', { width: 12, height: 5 }]]);
      const r = fix(old, 'missing-reserved-key', { imageSizes: sizes });
      expect(r.title).toBe('Add BODYPARTS for the 2 joints with images (anchors at the image centres)');
      expect(r.text).toBe(old.replace('ORIGINX 10\n', 'ORIGINX 10\nBODYPARTS=HEAD 4,4;\\\n          TORSO 6,2\n'));
      expect(loadAdl(r.text).refused).toBe(false);
    });

    it('offers a clearly titled 0,0 template when no image is known', () => {
      const r = fix(old.replace(/\n/g, '\r\n'), 'missing-reserved-key');
      expect(r.title).toMatch(/template .*0,0/);
      expect(r.text).toBe(old.replace('ORIGINX 10\n', 'ORIGINX 10\nBODYPARTS=HEAD 0,0;\\\n          HAIR 0,0;\\\n          TORSO 0,0\n').replace(/\n/g, '\r\n'));
    });

    it('offers nothing for another missing key', () => {
      const t = file(['EXTENSION=.tga', 'CONFIG=SIZE 20,20;ORIGINX 10', 'BODYPARTS=HEAD 1,1', 'SKELETON_STAND=HEAD 0,12', ...ANIM]);
      const doc = loadAdl(t);
      expect(quickFixes(doc, doc.diagnostics.find((d) => d.code === 'missing-reserved-key')!)).toEqual([]);
    });
  });
});

describe('renameJoint', () => {
  const t = file([...HEAD, 'BODYPARTS=HEAD 1,1;\\', '          TORSO 2,2', 'SKELETON_STAND=head 0,12;TORSO 0,6', 'skeleton_sit = HEAD 0,8',
    'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_RUN_0=HEAD 9,9', 'ANIM_RUN_1=Head 0,1;ALL 0,1;HEAD 1,1',
    'ANIM_SIT=DELAY 0.1;ROW 2;SKELETON SKELETON_SIT', 'ANIM_SIT_1=\\', '    HE\\u0041D 0,-1']);

  it('renames the part, every skeleton piece and every frame piece', () => {
    const r = renameJoint(loadAdl(t), 'head', 'skull');
    if (!r.ok) throw new Error(r.reason);
    expect(applyChanges(t, r.changes)).toBe(t.replace(/HE\\u0041D|head|Head|HEAD/g, 'SKULL'));
    expect(r.note).toBe('The part\'s image is now mods/test/t_skull.tga: rename the image file too.');
    expect(loadAdl(applyChanges(t, r.changes)).refused).toBe(false);
  });

  it('refuses a name in use or one the engine would misread', () => {
    const reason = (a: string, b: string) => { const r = renameJoint(loadAdl(t), a, b); return r.ok ? '' : r.reason; };
    expect(reason('HEAD', 'torso')).toBe('TORSO is already a joint of SKELETON_STAND.');
    expect(reason('HEAD', 'ALL')).toBe('ALL has a meaning of its own in ADL and cannot name a joint.');
    expect(reason('HEAD', 'TWO WORDS')).toMatch(/letters, digits and "_" only/);
    expect(reason('TAIL', 'TAIL2')).toBe('No joint or body part is named TAIL.');
  });
});
