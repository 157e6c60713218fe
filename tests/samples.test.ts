// The real ADL files of the game (../shared/samples) load as the game loads them.
import { describe, expect, it } from 'vitest';
import { inspectModel, loadAdl, positionDiagnostics } from '../src/adl/index.ts';
import { sample, sampleNames } from './support/adl.ts';

const LOADABLE = ['fofu.properties', 'fofu_glow.properties', 'taimu.properties', 'taimu2.properties', 'test_sprite.properties', 'velki_whitevalley.properties'];

describe('samples', () => {
  it('are all there', () => {
    expect(sampleNames()).toEqual([...LOADABLE, 'furry_sprite.properties'].sort());
  });

  it.each(LOADABLE)('%s loads with no error and no warning', (name) => {
    const doc = loadAdl(sample(name));
    expect(doc.diagnostics.filter((d) => d.severity !== 'info')).toEqual([]);
    expect(doc.refused).toBe(false);
    expect(inspectModel(doc)).not.toBeNull();
  });

  it('fofu: the whole model', () => {
    const m = inspectModel(loadAdl(sample('fofu.properties')))!;
    expect(m).toMatchObject({ frameWidth: 80, frameHeight: 72, originX: 29, rows: 2, cols: 4 });
    expect(m.bodyparts).toEqual({
      HEADGEAR: [11, 11], HEAD: [11, 11], ARM_REST_RIGHT: [4, 2], ARM_REST_LEFT: [4, 2], LEG_REST_RIGHT: [4, 7],
      LEG_REST_LEFT: [4, 7], TORSO: [10, 4], TAIL_0: [20, 1], HELD_ITEM: [0, 0],
    });
    expect(m.files.TAIL_0).toBe('mods/basegame/sprites/fofu/fofu_tail_0.tga');
    expect(m.skeletons.SKELETON_STAND!.map((j) => j[0])).toEqual([
      'HEADGEAR', 'HAIR_FORE', 'ARM_REST_RIGHT', 'HELD_ITEM', 'HAIR', 'HEAD', 'TORSO', 'LEG_REST_RIGHT', 'LEG_REST_LEFT', 'ARM_REST_LEFT', 'TAIL_0',
    ]);
    expect(m.animations).toEqual({
      ANIM_RUN: { delay: 0.15, row: 2, frames: 4, skeleton: 'SKELETON_STAND' },
      ANIM_IDLE: { delay: 2, row: 1, frames: 2, skeleton: 'SKELETON_STAND' },
    });
  });

  it('fofu_glow has fofu\'s skeleton and another image prefix', () => {
    const a = inspectModel(loadAdl(sample('fofu.properties')))!;
    const b = inspectModel(loadAdl(sample('fofu_glow.properties')))!;
    expect(b.skeletons).toEqual(a.skeletons);
    expect(b.files.HEAD).toBe('mods/basegame/sprites/fofu/fofuglow_head.tga');
  });

  it('taimu: a 96 × 114 frame', () => {
    const m = inspectModel(loadAdl(sample('taimu.properties')))!;
    expect([m.frameWidth, m.frameHeight, m.originX]).toEqual([96, 114, 40]);
    expect(m.animations.ANIM_RUN).toEqual({ delay: 0.18, row: 2, frames: 4, skeleton: 'SKELETON_STAND' });
  });

  it('test_sprite: slots without parts are only infos', () => {
    const doc = loadAdl(sample('test_sprite.properties'));
    expect(doc.diagnostics.map((d) => [d.code, doc.text.slice(d.from, d.to)])).toEqual([
      ['joint-no-bodypart', 'HEADGEAR'], ['joint-no-bodypart', 'HELD_ITEM'], ['joint-no-bodypart', 'TAIL0'],
    ]);
  });

  it('furry_sprite: the game refuses it for the missing BODYPARTS, marked where BODYPARTS belongs', () => {
    const text = sample('furry_sprite.properties');
    const doc = loadAdl(text);
    expect(doc.refused).toBe(true);
    expect(inspectModel(doc)).toBeNull();
    expect(doc.diagnostics.map((d) => d.code)).toEqual(['missing-reserved-key']);
    const d = doc.diagnostics[0]!;
    expect(d.message).toMatch(/^BODYPARTS is missing/);
    // The first entry after CONFIG: the key SKELETON_STAND.
    const at = text.indexOf('SKELETON_STAND=');
    expect([d.from, d.to]).toEqual([at, at + 'SKELETON_STAND'.length]);
    const [p] = positionDiagnostics(text, doc.diagnostics);
    expect([p!.line, p!.column, p!.endLine, p!.endColumn]).toEqual([18, 1, 18, 15]);
  });
});
