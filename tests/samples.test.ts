// Our test characters (tests/fixtures/characters) load as the game loads files like them; the
// game's own files are checked apart (npm run check:corpus -- DIR, expectations in tests/corpus).
import { describe, expect, it } from 'vitest';
import { inspectModel, loadAdl, positionDiagnostics } from '../src/adl/index.ts';
import { character, characterNames } from './support/adl.ts';

const LOADABLE = ['hero.properties', 'hero_glow.properties', 'slots.properties', 'tall.properties'];

describe('test characters', () => {
  it('are all there', () => {
    expect(characterNames()).toEqual([...LOADABLE, 'refused.properties'].sort());
  });

  it.each(LOADABLE)('%s loads with no error and no warning', (name) => {
    const doc = loadAdl(character(name));
    expect(doc.diagnostics.filter((d) => d.severity !== 'info')).toEqual([]);
    expect(doc.refused).toBe(false);
    expect(inspectModel(doc)).not.toBeNull();
  });

  it('hero: the whole model, read through its comments and continued lines', () => {
    const m = inspectModel(loadAdl(character('hero.properties')))!;
    // SIZE 40,60 plus 32 columns and 16 rows; ROW 2 is the highest row, frame 4 the highest frame.
    expect(m).toMatchObject({ frameWidth: 72, frameHeight: 76, originX: 25, rows: 2, cols: 4 });
    expect(m.bodyparts).toEqual({
      HEADGEAR: [9, 10], HEAD: [9, 10], ARM_FRONT: [3, 2], ARM_BACK: [3, 2], LEG_FRONT: [3, 8],
      LEG_BACK: [3, 8], TORSO: [8, 5], TAIL_0: [15, 2], HELD_ITEM: [0, 0],
    });
    expect(m.files.TAIL_0).toBe('mods/testmod/sprites/hero/hero_tail_0.tga');
    expect(m.skeletons.SKELETON_STAND!.map((j) => j[0])).toEqual([
      'HEADGEAR', 'HAIR_FORE', 'ARM_FRONT', 'HELD_ITEM', 'HAIR', 'HEAD', 'TORSO', 'LEG_FRONT', 'LEG_BACK', 'ARM_BACK', 'TAIL_0',
    ]);
    expect(m.animations).toEqual({
      ANIM_RUN: { delay: 0.12, row: 2, frames: 4, skeleton: 'SKELETON_STAND' },
      ANIM_IDLE: { delay: 1.5, row: 1, frames: 2, skeleton: 'SKELETON_STAND' },
    });
  });

  it('hero: the slots without a part (HAIR, HAIR_FORE) are infos, nothing more', () => {
    const doc = loadAdl(character('hero.properties'));
    expect(doc.diagnostics.map((d) => [d.severity, d.code, doc.text.slice(d.from, d.to)])).toEqual([
      ['info', 'joint-no-bodypart', 'HAIR_FORE'], ['info', 'joint-no-bodypart', 'HAIR'],
    ]);
  });

  it('hero_glow differs from hero only in its image prefix, and has hero\'s skeleton', () => {
    const main = character('hero.properties'), glow = character('hero_glow.properties');
    expect(glow.replace('SPRITESHEET=mods/testmod/sprites/hero/heroglow_', 'SPRITESHEET=mods/testmod/sprites/hero/hero_')).toBe(main);
    const a = inspectModel(loadAdl(main))!;
    const b = inspectModel(loadAdl(glow))!;
    expect(b.skeletons).toEqual(a.skeletons);
    expect(b.animations).toEqual(a.animations);
    expect(b.files.HEAD).toBe('mods/testmod/sprites/hero/heroglow_head.tga');
  });

  it('tall: a 96 × 114 frame', () => {
    const m = inspectModel(loadAdl(character('tall.properties')))!;
    expect([m.frameWidth, m.frameHeight, m.originX]).toEqual([96, 114, 44]);
    expect(m.animations.ANIM_RUN).toEqual({ delay: 0.2, row: 2, frames: 3, skeleton: 'SKELETON_STAND' });
  });

  it('slots: joints without parts are only infos', () => {
    const doc = loadAdl(character('slots.properties'));
    expect(doc.diagnostics.map((d) => [d.code, doc.text.slice(d.from, d.to)])).toEqual([
      ['joint-no-bodypart', 'HEADGEAR'], ['joint-no-bodypart', 'HELD_ITEM'], ['joint-no-bodypart', 'WING0'],
    ]);
  });

  it('refused: the game refuses it for the missing BODYPARTS, marked where BODYPARTS belongs', () => {
    const text = character('refused.properties');
    const doc = loadAdl(text);
    expect(doc.refused).toBe(true);
    expect(inspectModel(doc)).toBeNull();
    expect(doc.diagnostics.map((d) => d.code)).toEqual(['missing-reserved-key']);
    const d = doc.diagnostics[0]!;
    expect(d.message).toMatch(/^BODYPARTS is missing/);
    // The first entry after CONFIG: the key SKELETON_STAND, on line 11 after the comments.
    const at = text.indexOf('SKELETON_STAND=');
    expect([d.from, d.to]).toEqual([at, at + 'SKELETON_STAND'.length]);
    const [p] = positionDiagnostics(text, doc.diagnostics);
    expect([p!.line, p!.column, p!.endLine, p!.endColumn]).toEqual([11, 1, 11, 15]);
  });
});
