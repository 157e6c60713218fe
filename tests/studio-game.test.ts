// The editor's reading of §8 (ADL-ENGINE.md): the file name decides main file or layer, images
// known make the portrait's crash an error, held siblings get their drift, the verdict tells
// "refused" from "loads, but crashes".
import { describe, expect, it } from 'vitest';
import { loadAdl } from '../src/adl/index.ts';
import { deriveStudio, type AssetSet } from '../src/editor/state.ts';
import { toLintDiagnostics } from '../src/editor/lint.ts';
import { solid } from './fixtures/sheet/characters.ts';
import { HEAD_LINES } from './support/adl.ts';

const STAND = 'SKELETON_STAND=HEAD 0,32;TORSO 0,22';
const text = (...lines: string[]) => [...HEAD_LINES, STAND, ...lines].join('\n') + '\n';
const IDLE = ['ANIM_IDLE=DELAY 1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_IDLE_1='];
const RUN = ['ANIM_RUN=DELAY 0.1;ROW 2;SKELETON SKELETON_STAND', 'ANIM_RUN_1=', 'ANIM_RUN_2='];
const assets = (extra: Partial<AssetSet> = {}): AssetSet => ({ images: new Map(), unreadable: new Map(), ready: true, ...extra });
const codes = (s: ReturnType<typeof deriveStudio>) => s.diagnostics.map((d) => d.code).filter((c) => !c.startsWith('part-image'));

describe('deriveStudio and §8', () => {
  it('a main file (or a new one) without ANIM_RUN: an error, the verdict "crashes when the player walks", the game still loads it', () => {
    for (const fileName of ['kit.properties', null]) {
      const s = deriveStudio(loadAdl(text(...IDLE)), assets({ fileName }));
      expect(codes(s)).toEqual(['player-run-missing']);
      expect(s.refused).toBe(false);
      expect(s.verdict).toEqual({ kind: 'crashes', when: 'when the player walks' });
    }
  });
  it('the same text named as a layer: warnings, and the game loads it', () => {
    const s = deriveStudio(loadAdl(text(...IDLE)), assets({ fileName: 'kit_glow.properties' }));
    expect(codes(s)).toEqual(['layer-run-missing']);
    expect(s.verdict).toEqual({ kind: 'loads' });
  });
  it('a refused file is "refused", whatever else', () => {
    const s = deriveStudio(loadAdl(text(...IDLE).replace('TORSO 10,4', 'TORSO 10')), assets({ fileName: 'kit.properties' }));
    expect(s.verdict).toEqual({ kind: 'refused' });
  });
  it('the quick fix is offered as a lint action', () => {
    const doc = loadAdl(text(...IDLE));
    const s = deriveStudio(doc, assets({ fileName: 'kit.properties' }));
    const lint = toLintDiagnostics(doc.text.length, doc, s.diagnostics, s.assets);
    expect(lint.find((d) => d.source === 'player-run-missing')?.actions?.map((a) => a.name)).toEqual(['Add ANIM_RUN (one frame of SKELETON_STAND)']);
  });
  it('images known: a HAIR image without a HAIR entry is an error; from the library by path or given to the part', () => {
    const doc = loadAdl(text(...IDLE, ...RUN));
    const hair = solid(2, 2, [1, 2, 3, 255]);
    const byPath = deriveStudio(doc, assets({ fileName: 'kit.properties', images: new Map([['mods/basegame/sprites/t/t_hair.tga', hair]]) }));
    expect(codes(byPath)).toEqual(['portrait-part-missing']);
    expect(byPath.verdict).toEqual({ kind: 'crashes', when: 'when the player\'s sprite is created' });
    expect(byPath.portraitImages('HAIR')).toBe(hair);
    const byPart = deriveStudio(doc, assets({ fileName: 'kit.properties', byPart: new Map([['HAIR', hair]]) }));
    expect(codes(byPart)).toEqual(['portrait-part-missing']);
    // While images load, nothing is known yet.
    expect(codes(deriveStudio(doc, assets({ fileName: 'kit.properties', ready: false, byPart: new Map([['HAIR', hair]]) })))).toEqual([]);
  });
  it('held siblings: their drift and their own ANIM_RUN/ANIM_IDLE, by file and line', () => {
    const doc = loadAdl(text(...IDLE, ...RUN));
    const glowText = text('ANIM_RUN=DELAY 0.1;ROW 2;SKELETON SKELETON_STAND', 'ANIM_RUN_1=');
    const s = deriveStudio(doc, assets({
      fileName: 'kit.properties',
      siblings: [{ kind: 'glow', fileName: 'kit_glow.properties', text: glowText, model: loadAdl(glowText).model, byPart: new Map() }],
    }));
    expect(codes(s)).toEqual([]);
    expect(s.siblingProblems).toHaveLength(1);
    expect(s.siblingProblems[0]!.fileName).toBe('kit_glow.properties');
    expect(s.siblingProblems[0]!.diagnostics.map((d) => [d.line, d.code])).toEqual([[6, 'layer-idle-missing'], [6, 'layer-anim-missing'], [6, 'layer-frames-differ']]);
    expect(s.siblingProblems[0]!.diagnostics[2]!.message).toContain('The glow layer has 1 frame of ANIM_RUN, the body 2: the glow runs ahead');
  });
});
