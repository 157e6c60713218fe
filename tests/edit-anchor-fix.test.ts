// An anchor outside its image: a warning at the anchor, and a fix that moves it to the nearest
// pixel inside the image, changing only its numbers.
import { describe, expect, it } from 'vitest';
import { anchorDiagnostics, loadAdl } from '../src/adl/index.ts';
import { applyChanges, quickFixes } from '../src/adl/index.ts';

const TEXT = [
  'SPRITESHEET=s/bob_', 'EXTENSION=.png', 'CONFIG=SIZE 16,24;ORIGINX 8',
  '# anchors', 'BODYPARTS=HEAD   6,13;\\', '          TORSO 4,-1 ;ARM 2,2', 'SKELETON_STAND=HEAD 0,16;TORSO 0,8;ARM 3,8',
  'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_RUN_1=', '',
].join('\n');
const SIZES = new Map([['HEAD', { width: 8, height: 8 }], ['TORSO', { width: 6, height: 8 }], ['ARM', { width: 3, height: 6 }]]);

describe('an anchor outside its image', () => {
  const doc = loadAdl(TEXT);
  const found = anchorDiagnostics(doc.model, (p) => SIZES.get(p.name));

  it('is a warning at the anchor of each part whose anchor is not one of its pixels', () => {
    expect(found.map((d) => [d.code, d.severity, d.subject, TEXT.slice(d.from, d.to)])).toEqual([
      ['anchor-outside-image', 'warning', 'HEAD', '6,13'],
      ['anchor-outside-image', 'warning', 'TORSO', '4,-1'],
    ]);
    expect(found[0]!.message).toBe('HEAD: the anchor 6,13 is outside its 8 × 8 image, so the game draws the part away from its joint.');
  });

  it('is not raised on the last pixel of the image, nor without a known image', () => {
    expect(anchorDiagnostics(loadAdl(TEXT.replace('6,13', '7,7').replace('4,-1', '5,0')).model, (p) => SIZES.get(p.name))).toEqual([]);
    expect(anchorDiagnostics(doc.model, () => undefined)).toEqual([]);
  });

  it('has a fix moving the anchor to the nearest pixel inside, keeping the spacing and the rest of the text', () => {
    const [head, torso] = found;
    const fixes = quickFixes(doc, head!, { partSizes: SIZES });
    expect(fixes.map((f) => f.title)).toEqual(['Move the anchor inside the image (to 6,7)']);
    const fixed = applyChanges(TEXT, fixes[0]!.changes);
    expect(fixed).toBe(TEXT.replace('HEAD   6,13', 'HEAD   6,7'));
    const t = quickFixes(doc, torso!, { partSizes: SIZES });
    expect(applyChanges(TEXT, t[0]!.changes)).toBe(TEXT.replace('TORSO 4,-1 ;', 'TORSO 4,0 ;'));
    // After both, nothing is left to warn about.
    const both = applyChanges(applyChanges(TEXT, fixes[0]!.changes), quickFixes(loadAdl(fixed), anchorDiagnostics(loadAdl(fixed).model, (p) => SIZES.get(p.name))[0]!, { partSizes: SIZES })[0]!.changes);
    expect(anchorDiagnostics(loadAdl(both).model, (p) => SIZES.get(p.name))).toEqual([]);
  });

  it('offers no fix without the image size', () => {
    expect(quickFixes(doc, found[0]!, {})).toEqual([]);
  });
});
