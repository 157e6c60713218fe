// ADL-ENGINE.md §8, ANIM_RUN and ANIM_IDLE: what the game asks of a main file and of its layers,
// and the quick fix that adds the missing animation.
import { describe, expect, it } from 'vitest';
import { applyChanges } from '../src/adl/index.ts';
import { quickFixes } from '../src/adl/index.ts';
import { fileRole, gameDiagnostics, gameVerdict, loadAdl, withGameDiagnostics } from '../src/adl/index.ts';
import { HEAD_LINES } from './support/adl.ts';

const STAND = 'SKELETON_STAND=HEAD 0,32;TORSO 0,22';
const SIT = 'SKELETON_SIT=HEAD 0,20;TORSO 0,10';
const text = (...anims: string[]) => [...HEAD_LINES, STAND, SIT, ...anims].join('\n') + '\n';
const IDLE = ['ANIM_IDLE=DELAY 2;ROW 1;SKELETON SKELETON_STAND', 'ANIM_IDLE_1='];
const RUN = ['ANIM_RUN=DELAY 0.1;ROW 2;SKELETON SKELETON_STAND', 'ANIM_RUN_1='];
const codes = (t: string, name: string | null) => gameDiagnostics(loadAdl(t).model, { fileName: name }).map((d) => `${d.severity} ${d.code}`);

describe('fileRole', () => {
  it.each([
    ['fofu.properties', 'main'], [null, 'main'], ['untitled.properties', 'main'], ['fofu_glow.properties', 'glow'],
    ['sprites/fofu_emsv.properties', 'emsv'], ['C:\\mods\\FOFU_GLOW.PROPERTIES', 'glow'], ['fofu_Emsv.Properties', 'emsv'],
    ['fofu_glow_old.properties', 'main'], ['glow.properties', 'main'], ['fofuglow.properties', 'main'],
  ] as const)('%s is %s', (name, role) => expect(fileRole(name)).toBe(role));
});

describe('player animations', () => {
  it('a main file with ANIM_RUN and ANIM_IDLE has nothing to say', () => {
    expect(codes(text(...IDLE, ...RUN), 'fofu.properties')).toEqual([]);
  });
  it('a main file without ANIM_RUN is an error the game loads but crashes on when the player walks', () => {
    const t = text(...IDLE);
    const ds = gameDiagnostics(loadAdl(t).model, { fileName: 'fofu.properties' });
    expect(ds.map((d) => `${d.severity} ${d.code}`)).toEqual(['error player-run-missing']);
    expect(ds[0]!.message).toContain('crashes as soon as the player walks');
    // At the first animation's key.
    expect(t.slice(ds[0]!.from, ds[0]!.to)).toBe('ANIM_IDLE');
    expect(loadAdl(t).refused).toBe(false);
    expect(gameVerdict(false, withGameDiagnostics(loadAdl(t), { fileName: 'fofu.properties' }))).toEqual({ kind: 'crashes', when: 'when the player walks' });
  });
  it('a main file without ANIM_IDLE is a warning: nothing is drawn while the player stands', () => {
    const ds = gameDiagnostics(loadAdl(text(...RUN)).model, { fileName: null });
    expect(ds.map((d) => `${d.severity} ${d.code}`)).toEqual(['warning player-idle-missing']);
    expect(ds[0]!.message).toContain('nothing is drawn while the player stands');
    expect(gameVerdict(false, ds)).toEqual({ kind: 'loads' });
  });
  it('a layer file without either has two warnings: the layer vanishes', () => {
    const t = text('ANIM_SIT=DELAY 1;ROW 1;SKELETON SKELETON_SIT', 'ANIM_SIT_1=');
    const ds = gameDiagnostics(loadAdl(t).model, { fileName: 'fofu_glow.properties' });
    expect(ds.map((d) => `${d.severity} ${d.code}`)).toEqual(['warning layer-run-missing', 'warning layer-idle-missing']);
    expect(ds[0]!.message).toContain('glow layer vanishes while the player walks');
    expect(codes(t, 'x_EMSV.properties')).toEqual(['warning layer-run-missing', 'warning layer-idle-missing']);
    expect(gameDiagnostics(loadAdl(t).model, { fileName: 'x_emsv.properties' })[1]!.message).toContain('emissive layer vanishes while the player stands');
  });
  it('a lower-case anim_run counts: keys are upper-cased', () => {
    expect(codes(text(...IDLE, 'anim_run=DELAY 0.1;ROW 2;SKELETON SKELETON_STAND', 'anim_run_1='), 'a.properties')).toEqual([]);
  });
  it('a file with no animation is refused already and gets no player diagnostics', () => {
    const t = [...HEAD_LINES, STAND].join('\n');
    expect(loadAdl(t).refused).toBe(true);
    expect(codes(t, 'a.properties')).toEqual([]);
    expect(gameVerdict(true, loadAdl(t).diagnostics)).toEqual({ kind: 'refused' });
  });
});

describe('the quick fix adds the animation', () => {
  function fix(t: string, name: string | null, code: string) {
    const doc = loadAdl(t);
    const d = gameDiagnostics(doc.model, { fileName: name }).find((x) => x.code === code)!;
    const fixes = quickFixes(doc, d);
    expect(fixes).toHaveLength(1);
    return { title: fixes[0]!.title, after: applyChanges(t, fixes[0]!.changes) };
  }
  it('ANIM_RUN: one empty frame, the first skeleton, the next free ROW, appended as two lines', () => {
    const t = text(...IDLE, 'ANIM_SIT=DELAY 1;ROW 4;SKELETON SKELETON_SIT', 'ANIM_SIT_1=');
    const { title, after } = fix(t, 'fofu.properties', 'player-run-missing');
    expect(title).toBe('Add ANIM_RUN (one frame of SKELETON_STAND)');
    expect(after).toBe(t + 'ANIM_RUN=DELAY 0.2;ROW 5;SKELETON SKELETON_STAND\nANIM_RUN_1=\n');
    const doc = loadAdl(after);
    expect(doc.refused).toBe(false);
    expect(gameDiagnostics(doc.model, { fileName: 'fofu.properties' })).toEqual([]);
  });
  it('ANIM_IDLE in a layer file, keeping CRLF line endings', () => {
    const t = text(...RUN).replace(/\n/g, '\r\n');
    const { after } = fix(t, 'fofu_glow.properties', 'layer-idle-missing');
    expect(after).toBe(t + 'ANIM_IDLE=DELAY 0.2;ROW 3;SKELETON SKELETON_STAND\r\nANIM_IDLE_1=\r\n');
    expect(codes(after, 'fofu_glow.properties')).toEqual([]);
  });
  it('a file ending without a line break gets one before the new lines', () => {
    const t = text(...IDLE).trimEnd();
    expect(fix(t, null, 'player-run-missing').after).toBe(t + '\nANIM_RUN=DELAY 0.2;ROW 2;SKELETON SKELETON_STAND\nANIM_RUN_1=');
  });
});

describe('the files the editor starts from are player characters the game can walk', () => {
  it('the demo Kit and the New template have ANIM_RUN and ANIM_IDLE', async () => {
    const { readFileSync } = await import('node:fs');
    const { NEW_TEMPLATE } = await import('../src/io/templates.ts');
    const kit = readFileSync(new URL('../public/demo/kit.properties', import.meta.url), 'utf8');
    expect(gameDiagnostics(loadAdl(kit).model, { fileName: 'kit.properties' })).toEqual([]);
    expect(gameDiagnostics(loadAdl(NEW_TEMPLATE).model, { fileName: 'untitled.properties' })).toEqual([]);
    expect(loadAdl(NEW_TEMPLATE).refused).toBe(false);
  });
});
