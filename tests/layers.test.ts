// ADL-ENGINE.md §8, layers in step: each way a glow or emissive file drifts from its main file is
// a warning on the layer, at the key concerned, saying which way it drifts.
import { describe, expect, it } from 'vitest';
import { gameDiagnostics, layerDriftDiagnostics, loadAdl } from '../src/adl/index.ts';
import { HEAD_LINES } from './support/adl.ts';

const file = (skeleton: string, ...anims: string[]) => [...HEAD_LINES, skeleton, ...anims].join('\n') + '\n';
const STAND = 'SKELETON_STAND=HEAD 0,32;TORSO 0,22';
const run = (frames: number, delay = '0.1') => [`ANIM_RUN=DELAY ${delay};ROW 1;SKELETON SKELETON_STAND`, ...Array.from({ length: frames }, (_, i) => `ANIM_RUN_${i + 1}=`)];
const IDLE = ['ANIM_IDLE=DELAY 1;ROW 2;SKELETON SKELETON_STAND', 'ANIM_IDLE_1='];
const BODY = file(STAND, ...run(6), ...IDLE);

function drift(layerText: string, kind: 'glow' | 'emsv' = 'glow', body = BODY) {
  return layerDriftDiagnostics(loadAdl(layerText).model, loadAdl(body).model, kind).map((d) => ({
    code: d.code, severity: d.severity, at: layerText.slice(d.from, d.to), message: d.message,
  }));
}

describe('layerDriftDiagnostics', () => {
  it('a layer in step has nothing to say', () => {
    expect(drift(BODY)).toEqual([]);
    // DELAYs the game clamps to the same 1/16 s do not drift.
    expect(drift(file(STAND, ...run(6, '0.01'), ...IDLE), 'glow', file(STAND, ...run(6, '0.05'), ...IDLE))).toEqual([]);
  });
  it('fewer frames: the glow runs ahead, at the animation key', () => {
    const d = drift(file(STAND, ...run(4), ...IDLE));
    expect(d).toEqual([{
      code: 'layer-frames-differ', severity: 'warning', at: 'ANIM_RUN',
      message: 'The glow layer has 4 frames of ANIM_RUN, the body 6: the glow runs ahead (it starts over after 4 while the body plays 6).',
    }]);
  });
  it('more frames: the emissive layer lags behind', () => {
    expect(drift(file(STAND, ...run(8), ...IDLE), 'emsv')[0]!.message).toContain('The emissive layer has 8 frames of ANIM_RUN, the body 6: the emissive lags behind');
  });
  it('a different DELAY, at the DELAY value', () => {
    const [d] = drift(file(STAND, ...run(6, '0.05'), ...IDLE), 'glow', file(STAND, ...run(6, '0.2'), ...IDLE));
    expect(d).toMatchObject({ code: 'layer-delay-differs', at: '0.05' });
    expect(d!.message).toBe('The glow layer\'s ANIM_RUN has DELAY 0.05, the body\'s 0.2: the glow runs ahead (its frames change faster).');
    expect(drift(file(STAND, ...run(6, '0.3'), ...IDLE))[0]!.message).toContain('lags behind (its frames change slower)');
  });
  it('an animation missing from the layer, and one the body lacks', () => {
    const d = drift(file(STAND, ...run(6), 'ANIM_JUMP=DELAY 1;ROW 3;SKELETON SKELETON_STAND', 'ANIM_JUMP_1='));
    expect(d.map((x) => [x.code, x.at])).toEqual([['layer-anim-missing', 'ANIM_RUN'], ['layer-anim-extra', 'ANIM_JUMP']]);
    expect(d[0]!.message).toContain('The body has ANIM_IDLE but the glow layer does not');
    expect(d[1]!.message).toContain('The glow layer has ANIM_JUMP but the body does not');
  });
  it('a joint at another position: which way the layer is drawn, at its position', () => {
    const d = drift(file('SKELETON_STAND=HEAD -1,34;TORSO 0,22', ...run(6), ...IDLE));
    expect(d).toEqual([expect.objectContaining({ code: 'layer-skeleton-differs', at: '-1,34' })]);
    expect(d[0]!.message).toBe('HEAD is at -1,34 in the glow layer\'s SKELETON_STAND, at 0,32 in the body\'s: the glow layer is drawn 2 px higher and 1 px to the left than the body.');
  });
  it('joints the body lacks, and joints the layer lacks', () => {
    const d = drift(file('SKELETON_STAND=HEAD 0,32;WISP 3,3', ...run(6), ...IDLE));
    expect(d.map((x) => [x.code, x.at])).toEqual([['layer-skeleton-differs', 'WISP'], ['layer-skeleton-differs', 'SKELETON_STAND']]);
    expect(d[1]!.message).toContain('lacks TORSO');
  });
  it('a skeleton under another name is compared by the animation that uses it, once', () => {
    const layer = [...HEAD_LINES, 'SKELETON_GLOW=HEAD 0,30;TORSO 0,22', 'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_GLOW',
      ...run(6).slice(1), 'ANIM_IDLE=DELAY 1;ROW 2;SKELETON SKELETON_GLOW', 'ANIM_IDLE_1='].join('\n');
    const d = drift(layer);
    expect(d.map((x) => x.code)).toEqual(['layer-skeleton-differs']);
    expect(d[0]!.message).toContain('SKELETON_GLOW (the body\'s SKELETON_STAND)');
    expect(d[0]!.message).toContain('2 px lower');
  });
  it('through gameDiagnostics: only for a layer file with its main file known', () => {
    const layer = loadAdl(file(STAND, ...run(4), ...IDLE)).model, body = loadAdl(BODY).model;
    expect(gameDiagnostics(layer, { fileName: 'kit_glow.properties', main: body }).map((d) => d.code)).toEqual(['layer-frames-differ']);
    // A sibling missing entirely: nothing to compare, nothing said.
    expect(gameDiagnostics(layer, { fileName: 'kit_glow.properties', main: null })).toEqual([]);
    // A main file is never compared.
    expect(gameDiagnostics(layer, { fileName: 'kit.properties', main: body })).toEqual([]);
  });
});
