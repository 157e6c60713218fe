import { describe, expect, it } from 'vitest';
import { composeSheet, exportAnimation, listViews, loadAdl, sheetFrameOrder } from '../src/adl/index.ts';
import { deleteFrame, quickFixes } from '../src/adl/index.ts';

// A stray key such as ANIM_RUN_2147483647 makes the engine's frame count 2^31 - 1: nothing may
// loop over 1..frameCount then (each of these hung or ran out of memory before).
const TEXT = [
  'SPRITESHEET=s/a_', 'EXTENSION=.tga', 'CONFIG=SIZE 8,8;ORIGINX 20', 'BODYPARTS=HEAD 1,1',
  'SKELETON_STAND=HEAD 0,4', 'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND',
  'ANIM_RUN_1=HEAD 0,1', 'ANIM_RUN_2=', 'ANIM_RUN_2147483647=',
].join('\n');

describe('a frame number near 2^31', () => {
  const doc = loadAdl(TEXT);
  it('is reported, with the count the engine would use', () => {
    expect(doc.model.animations.get('ANIM_RUN')!.frameCount).toBe(2147483647);
    expect(doc.diagnostics.map((d) => d.code)).toContain('frame-missing');
  });
  it('does not hang the sheet, views, animation export, quick fixes or frame commands', () => {
    expect(sheetFrameOrder(doc.model).map((f) => f.key)).toHaveLength(3);
    expect(composeSheet(doc.model, new Map())).toBeNull();
    expect(listViews(doc.model)).toHaveLength(4);
    const exported = exportAnimation(doc.model, 'ANIM_RUN', new Map());
    expect(exported.ok).toBe(false);
    const missing = doc.diagnostics.find((d) => d.code === 'frame-missing')!;
    expect(quickFixes(doc, missing)).toEqual([]);
    const deleted = deleteFrame(doc, 'ANIM_RUN', 1);
    expect(deleted.ok).toBe(true);
  });
});
