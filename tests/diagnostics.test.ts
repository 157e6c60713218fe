// Every diagnostic of the core (ADL-ENGINE.md §6 errors, §7 warnings), with its exact range.
import { describe, expect, it } from 'vitest';
import { partImageDiagnostics } from '../src/adl/index.ts';
import { anchorDiagnostics } from '../src/adl/index.ts';
import { DIAGNOSTIC_CODES, gameDiagnostics, loadAdl, type Diagnostic, type DiagnosticCode, type GameContext } from '../src/adl/index.ts';
import { VALID, variant } from './support/adl.ts';

interface Row {
  /** The §6/§7 bullet the row illustrates. */
  bullet: string;
  name: string;
  text: string;
  code: DiagnosticCode;
  /** text.slice(from, to) of the diagnostic. */
  marked: string;
  /** Where to start looking for `marked` in the text, when it occurs earlier too. */
  after?: string;
  /** For diagnostics that need more than the text (images). */
  run?: (text: string) => Diagnostic[];
}

const anim = (body: string) => ({ 5: `ANIM_IDLE=${body}` });
const STAND = 'SKELETON SKELETON_STAND';

const ERRORS: Row[] = [
  // one of the four reserved keys missing or not spelled in upper case
  { bullet: 'reserved', name: 'EXTENSION missing', text: variant({ 1: null }), code: 'missing-reserved-key', marked: 'CONFIG' },
  { bullet: 'reserved', name: 'BODYPARTS missing', text: variant({ 3: null }), code: 'missing-reserved-key', marked: 'SKELETON_STAND' },
  { bullet: 'reserved', name: 'a byte-order mark hides SPRITESHEET', text: '\ufeff' + VALID, code: 'missing-reserved-key', marked: '\ufeffSPRITESHEET' },
  { bullet: 'reserved', name: 'Extension in mixed case', text: variant({ 1: 'Extension=.tga' }), code: 'reserved-key-case', marked: 'Extension' },
  // CONFIG without SIZE w,h or ORIGINX n (exact case), ORIGINX not a float, SIZE not ivec2
  { bullet: 'config', name: 'no SIZE', text: variant({ 2: 'CONFIG=ORIGINX 29' }), code: 'config-size-missing', marked: 'ORIGINX 29' },
  { bullet: 'config', name: 'size in lower case', text: variant({ 2: 'CONFIG=size 48,56;ORIGINX 29' }), code: 'config-size-missing', marked: 'size 48,56;ORIGINX 29' },
  { bullet: 'config', name: 'empty CONFIG', text: variant({ 2: 'CONFIG=' }), code: 'config-size-missing', marked: 'CONFIG' },
  { bullet: 'config', name: 'no ORIGINX', text: variant({ 2: 'CONFIG=SIZE 48,56' }), code: 'config-originx-missing', marked: 'SIZE 48,56' },
  { bullet: 'config', name: 'ORIGINX .5', text: variant({ 2: 'CONFIG=SIZE 48,56;ORIGINX .5' }), code: 'config-originx-invalid', marked: '.5' },
  { bullet: 'config', name: 'bare ORIGINX', text: variant({ 2: 'CONFIG=SIZE 48,56;ORIGINX' }), code: 'config-originx-invalid', marked: 'ORIGINX' },
  { bullet: 'config', name: 'SIZE 48', text: variant({ 2: 'CONFIG=SIZE 48;ORIGINX 29' }), code: 'config-size-invalid', marked: '48' },
  { bullet: 'config', name: 'SIZE 48, 56', text: variant({ 2: 'CONFIG=SIZE 48, 56;ORIGINX 29' }), code: 'config-size-invalid', marked: '48, 56' },
  { bullet: 'config', name: 'SIZE too large to read', text: variant({ 2: 'CONFIG=SIZE 48,5600000000;ORIGINX 29' }), code: 'number-out-of-range', marked: '5600000000' },
  { bullet: 'config', name: 'SIZE giving no frame', text: variant({ 2: 'CONFIG=SIZE -40,56;ORIGINX 29' }), code: 'frame-size-invalid', marked: '-40,56' },
  // a BODYPARTS piece without an ivec2
  { bullet: 'bodyparts', name: 'a trailing ;', text: variant({ 3: 'BODYPARTS=HEAD 11,11;TORSO 10,4;' }), code: 'empty-piece', marked: ';', after: '10,4' },
  { bullet: 'bodyparts', name: 'two ; in a row', text: variant({ 3: 'BODYPARTS=HEAD 11,11;;TORSO 10,4' }), code: 'empty-piece', marked: ';', after: ';;' },
  { bullet: 'bodyparts', name: 'HEAD 11', text: variant({ 3: 'BODYPARTS=HEAD 11;TORSO 10,4' }), code: 'vector-expected', marked: '11', after: 'BODYPARTS' },
  { bullet: 'bodyparts', name: 'a bare name', text: variant({ 3: 'BODYPARTS=HEAD;TORSO 10,4' }), code: 'vector-expected', marked: 'HEAD', after: 'BODYPARTS' },
  { bullet: 'bodyparts', name: 'HEAD 11, 11', text: variant({ 3: 'BODYPARTS=HEAD 11, 11;TORSO 10,4' }), code: 'space-in-vector', marked: '11, 11' },
  { bullet: 'bodyparts', name: 'HEAD<tab>11,11', text: variant({ 3: 'BODYPARTS=HEAD\t11,11;TORSO 10,4' }), code: 'tab-in-piece', marked: 'HEAD\t11,11' },
  { bullet: 'bodyparts', name: 'a space after ;', text: variant({ 3: 'BODYPARTS=HEAD 11,11; TORSO 10,4' }), code: 'space-after-semicolon', marked: ' ', after: '11,11;' },
  { bullet: 'bodyparts', name: 'a number beyond 32 bits', text: variant({ 3: 'BODYPARTS=HEAD 11,11;TORSO 10,4444444444' }), code: 'number-out-of-range', marked: '4444444444' },
  // a skeleton piece without an ivec2, or a SKELETON reference to a key that does not exist
  { bullet: 'skeleton', name: 'a joint without position', text: variant({ 4: 'SKELETON_STAND=HEAD 0,32;TORSO' }), code: 'vector-expected', marked: 'TORSO', after: 'SKELETON_STAND=' },
  { bullet: 'skeleton', name: 'a trailing ; in a skeleton', text: variant({ 4: 'SKELETON_STAND=HEAD 0,32;TORSO 0,22;' }), code: 'empty-piece', marked: ';', after: '0,22' },
  { bullet: 'skeleton', name: 'an undefined skeleton', text: variant(anim('DELAY 2;ROW 1;SKELETON SKELETON_RUN')), code: 'skeleton-missing', marked: 'SKELETON_RUN' },
  { bullet: 'skeleton', name: 'SKELETON 5', text: variant(anim('DELAY 2;ROW 1;SKELETON 5')), code: 'skeleton-ref-invalid', marked: '5', after: 'SKELETON ' },
  { bullet: 'skeleton', name: 'a bare SKELETON', text: variant(anim('DELAY 2;ROW 1;SKELETON')), code: 'skeleton-ref-invalid', marked: 'SKELETON', after: 'ROW 1;' },
  // an animation without DELAY or ROW as floats, without any frame, or badly named while it has frames
  { bullet: 'animation', name: 'no DELAY', text: variant(anim(`ROW 1;${STAND}`)), code: 'anim-delay-missing', marked: 'ANIM_IDLE' },
  { bullet: 'animation', name: 'DELAY .5', text: variant(anim(`DELAY .5;ROW 1;${STAND}`)), code: 'anim-delay-invalid', marked: '.5' },
  { bullet: 'animation', name: 'no ROW', text: variant(anim(`DELAY 2;${STAND}`)), code: 'anim-row-missing', marked: 'ANIM_IDLE' },
  { bullet: 'animation', name: 'ROW one', text: variant(anim(`DELAY 2;ROW one;${STAND}`)), code: 'anim-row-invalid', marked: 'one' },
  { bullet: 'animation', name: 'no frame', text: variant({ 6: null, 7: null }), code: 'anim-no-frames', marked: 'ANIM_IDLE' },
  { bullet: 'animation', name: 'ANIM_RUN2 with frames', text: variant({}, `ANIM_RUN2=DELAY 1;ROW 2;${STAND}`, 'ANIM_RUN2_1='), code: 'anim-bad-name', marked: 'ANIM_RUN2' },
  { bullet: 'animation', name: 'ANIM_RUN_FAST with frames', text: variant({}, `ANIM_RUN_FAST=DELAY 1;ROW 2;${STAND}`, 'ANIM_RUN_FAST_1='), code: 'anim-bad-name', marked: 'ANIM_RUN_FAST' },
  { bullet: 'animation', name: 'WALK with frames', text: variant({}, `WALK=DELAY 1;ROW 2;${STAND}`, 'WALK_1='), code: 'anim-bad-name', marked: 'WALK' },
  // a missing frame; a frame piece that is not JOINT dx,dy / ALL dx,dy or names no joint; an empty piece
  { bullet: 'frame', name: 'frame 3 missing', text: variant({}, 'ANIM_IDLE_4='), code: 'frame-missing', marked: 'ANIM_IDLE_4' },
  { bullet: 'frame', name: 'frames 2 and 3 missing, 4 not the last', text: variant({ 7: null }, 'ANIM_IDLE_4=', 'ANIM_IDLE_5=HEAD 0,1'), code: 'frame-missing', marked: 'ANIM_IDLE_5' },
  { bullet: 'frame', name: 'a joint not in the skeleton', text: variant({ 7: 'ANIM_IDLE_2=TAIL 0,1' }), code: 'frame-unknown-joint', marked: 'TAIL' },
  { bullet: 'frame', name: 'a move without dx,dy', text: variant({ 7: 'ANIM_IDLE_2=HEAD' }), code: 'vector-expected', marked: 'HEAD', after: 'ANIM_IDLE_2' },
  { bullet: 'frame', name: 'ALL 1', text: variant({ 7: 'ANIM_IDLE_2=ALL 1' }), code: 'vector-expected', marked: '1', after: 'ALL' },
  { bullet: 'frame', name: 'ANIM_IDLE_1=;', text: variant({ 6: 'ANIM_IDLE_1=;' }), code: 'empty-piece', marked: ';', after: 'ANIM_IDLE_1=' },
  { bullet: 'frame', name: 'a trailing ; in a frame', text: variant({ 7: 'ANIM_IDLE_2=HEAD 0,-1;' }), code: 'empty-piece', marked: ';', after: '0,-1' },
  // a key with _digits whose tail after the last _ is not an integer
  { bullet: 'frame number', name: 'SKELETON_2ND', text: variant({}, 'SKELETON_2ND=HEAD 0,1'), code: 'frame-number-invalid', marked: '2ND' },
  { bullet: 'frame number', name: 'a key ending in _', text: variant({}, 'PART_1_=x'), code: 'frame-number-invalid', marked: 'PART_1_' },
  // a malformed \u escape
  { bullet: 'unicode', name: '\\u12x', text: variant({}, 'NOTE=\\u12x'), code: 'bad-unicode-escape', marked: '\\u12x' },
  // no animation at all
  { bullet: 'no animation', name: 'no animation', text: variant({ 5: null, 6: null, 7: null }), code: 'no-animation', marked: 'SPRITESHEET' },
];

const WARNINGS: Row[] = [
  // ANIM_X_0, a frame count widened by a stray key, two animations on one ROW, a ROW below 1
  { bullet: 'frames', name: 'ANIM_IDLE_0', text: variant({}, 'ANIM_IDLE_0=HEAD 0,1'), code: 'frame-zero', marked: 'ANIM_IDLE_0' },
  { bullet: 'frames', name: 'a stray NOTE_7', text: variant({}, 'NOTE_7=x'), code: 'sheet-widened', marked: 'NOTE_7' },
  { bullet: 'frames', name: 'two on ROW 1', text: variant({}, `ANIM_RUN=DELAY 1;ROW 1;${STAND}`, 'ANIM_RUN_1='), code: 'row-shared', marked: 'ANIM_RUN', after: 'ANIM_IDLE_2' },
  { bullet: 'frames', name: 'ROW 0', text: variant(anim(`DELAY 2;ROW 0;${STAND}`)), code: 'row-below-one', marked: '0', after: 'ROW ' },
  // DELAY below 0.0625, negative DELAY
  { bullet: 'delay', name: 'DELAY 0.05', text: variant(anim(`DELAY 0.05;ROW 1;${STAND}`)), code: 'delay-clamped', marked: '0.05' },
  { bullet: 'delay', name: 'DELAY -1', text: variant(anim(`DELAY -1;ROW 1;${STAND}`)), code: 'delay-negative', marked: '-1' },
  // BODYPARTS name not upper case, part used by no skeleton, joint with no part, missing image
  { bullet: 'parts', name: 'Head', text: variant({ 3: 'BODYPARTS=Head 11,11;TORSO 10,4' }), code: 'bodypart-case', marked: 'Head' },
  { bullet: 'parts', name: 'TAIL unused', text: variant({ 3: 'BODYPARTS=HEAD 11,11;TORSO 10,4;TAIL 1,1' }), code: 'bodypart-unused', marked: 'TAIL' },
  { bullet: 'parts', name: 'HEAD twice', text: variant({ 3: 'BODYPARTS=HEAD 11,11;TORSO 10,4;HEAD 1,2' }), code: 'bodypart-duplicate', marked: 'HEAD', after: 'BODYPARTS' },
  { bullet: 'parts', name: 'HAIR has no part', text: variant({ 4: 'SKELETON_STAND=HAIR 0,32;HEAD 0,32;TORSO 0,22' }), code: 'joint-no-bodypart', marked: 'HAIR' },
  {
    bullet: 'parts', name: 'TORSO has no image', text: VALID, code: 'part-image-missing', marked: 'TORSO',
    run: (text) => partImageDiagnostics(loadAdl(text).model, [{ name: 'TORSO', path: 'mods/basegame/sprites/t/t_torso.tga', status: 'missing' }]),
  },
  {
    bullet: 'parts', name: 'HEADGEAR has no image (equipment fills it: an info)', text: variant({ 3: 'BODYPARTS=HEAD 11,11;TORSO 10,4;HEADGEAR 1,1' }),
    code: 'equipment-slot-empty', marked: 'HEADGEAR',
    run: (text) => partImageDiagnostics(loadAdl(text).model, [{ name: 'HEADGEAR', path: 'mods/basegame/sprites/t/t_headgear.tga', status: 'missing' }]),
  },
  {
    bullet: 'parts', name: 'HEAD\'s image cannot be decoded', text: VALID, code: 'part-image-unreadable', marked: 'HEAD', after: 'BODYPARTS',
    run: (text) => partImageDiagnostics(loadAdl(text).model, [{ name: 'HEAD', path: 'mods/basegame/sprites/t/t_head.tga', status: 'unreadable', error: 'not a TGA' }]),
  },
  {
    bullet: 'parts', name: 'HEAD 11,11 on an 8 × 8 head', text: VALID, code: 'anchor-outside-image', marked: '11,11', after: 'BODYPARTS',
    run: (text) => anchorDiagnostics(loadAdl(text).model, (p) => (p.name === 'HEAD' ? { width: 8, height: 8 } : { width: 32, height: 32 })),
  },
  // the same key twice, or twice in different case
  { bullet: 'keys', name: 'ANIM_IDLE_2 twice', text: variant({}, 'ANIM_IDLE_2=TORSO 0,1'), code: 'duplicate-key', marked: 'ANIM_IDLE_2' },
  { bullet: 'keys', name: 'anim_idle_2 and ANIM_IDLE_2', text: variant({}, 'anim_idle_2=TORSO 0,1'), code: 'duplicate-key-case', marked: 'anim_idle_2' },
  // ORIGINX or ROW with a fraction, ORIGINX outside the frame
  { bullet: 'fractions', name: 'ORIGINX 29.5', text: variant({ 2: 'CONFIG=SIZE 48,56;ORIGINX 29.5' }), code: 'originx-fraction', marked: '29.5' },
  { bullet: 'fractions', name: 'ROW 1.5', text: variant(anim(`DELAY 2;ROW 1.5;${STAND}`)), code: 'row-fraction', marked: '1.5' },
  { bullet: 'fractions', name: 'ORIGINX 80 in an 80-wide frame', text: variant({ 2: 'CONFIG=SIZE 48,56;ORIGINX 80' }), code: 'originx-outside', marked: '80' },
  { bullet: 'fractions', name: 'ORIGINX -1', text: variant({ 2: 'CONFIG=SIZE 48,56;ORIGINX -1' }), code: 'originx-outside', marked: '-1' },
  // a joint named ALL in a skeleton
  { bullet: 'all', name: 'ALL as a joint', text: variant({ 4: 'SKELETON_STAND=HEAD 0,32;TORSO 0,22;ALL 0,0' }), code: 'joint-named-all', marked: 'ALL' },
  // beyond the list: surprises the editor points out
  { bullet: 'more', name: 'a byte-order mark before a blank line', text: '\ufeff\n' + VALID, code: 'byte-order-mark', marked: '\ufeff' },
  { bullet: 'more', name: 'HEAD twice in a skeleton', text: variant({ 4: 'SKELETON_STAND=HEAD 0,32;TORSO 0,22;HEAD 0,30' }), code: 'joint-duplicate', marked: 'HEAD', after: '0,22' },
  { bullet: 'more', name: 'text after the vector', text: variant({ 3: 'BODYPARTS=HEAD 11,11 (the face);TORSO 10,4' }), code: 'piece-extra-text', marked: '(the face)' },
  { bullet: 'more', name: 'a tab after ";" keeps the name from matching', text: variant({ 4: 'SKELETON_STAND=HEAD 0,32;\tTORSO 0,22' }), code: 'name-whitespace', marked: '\tTORSO' },
  { bullet: 'more', name: 'an unused key', text: variant({}, 'NOTE=hello'), code: 'key-unused', marked: 'NOTE' },
  { bullet: 'more', name: 'an unused skeleton', text: variant({}, 'SKELETON_SIT=HEAD 0,20'), code: 'key-unused', marked: 'SKELETON_SIT' },
];

// §8: the game around the loader; these need the file's name, its images or its main file.
const MAIN = loadAdl(variant({}, 'ANIM_RUN=DELAY 0.1;ROW 2;SKELETON SKELETON_STAND', 'ANIM_RUN_1=')).model;
const game = (context: Omit<GameContext, 'fileName'> & { fileName?: string }) => (text: string) =>
  gameDiagnostics(loadAdl(text).model, { fileName: 'kit_glow.properties', ...context });
const hairImage = { width: 1, height: 1, data: new Uint8Array(4) };
const GAME: Row[] = [
  { bullet: 'player', name: 'a main file without ANIM_RUN', text: VALID, code: 'player-run-missing', marked: 'ANIM_IDLE', run: game({ fileName: 'kit.properties' }) },
  { bullet: 'player', name: 'a main file without ANIM_IDLE', text: variant({ 5: 'ANIM_RUN=DELAY 2;ROW 1;SKELETON SKELETON_STAND', 6: 'ANIM_RUN_1=', 7: 'ANIM_RUN_2=HEAD 0,-1' }), code: 'player-idle-missing', marked: 'ANIM_RUN', run: game({ fileName: 'kit.properties' }) },
  { bullet: 'player', name: 'a glow layer without ANIM_RUN', text: VALID, code: 'layer-run-missing', marked: 'ANIM_IDLE', run: game({}) },
  { bullet: 'player', name: 'an emissive layer without ANIM_IDLE', text: variant({ 5: 'ANIM_RUN=DELAY 2;ROW 1;SKELETON SKELETON_STAND', 6: 'ANIM_RUN_1=', 7: 'ANIM_RUN_2=HEAD 0,-1' }), code: 'layer-idle-missing', marked: 'ANIM_RUN', run: game({ fileName: 'kit_emsv.properties' }) },
  { bullet: 'portrait', name: 'a HAIR image without a HAIR entry', text: VALID, code: 'portrait-part-missing', marked: 'BODYPARTS', run: game({ fileName: 'kit.properties', images: (n) => (n === 'HAIR' ? hairImage : null) }) },
  { bullet: 'layers', name: 'the body has ANIM_RUN, the glow does not', text: VALID, code: 'layer-anim-missing', marked: 'ANIM_IDLE', run: game({ main: MAIN }) },
  { bullet: 'layers', name: 'the glow has ANIM_JUMP, the body does not', text: variant({}, 'ANIM_RUN=DELAY 0.1;ROW 2;SKELETON SKELETON_STAND', 'ANIM_RUN_1=', 'ANIM_JUMP=DELAY 1;ROW 3;SKELETON SKELETON_STAND', 'ANIM_JUMP_1='), code: 'layer-anim-extra', marked: 'ANIM_JUMP', run: game({ main: MAIN }) },
  { bullet: 'layers', name: 'one frame of ANIM_IDLE in the glow, two in the body', text: variant({ 7: null }, 'ANIM_RUN=DELAY 0.1;ROW 2;SKELETON SKELETON_STAND', 'ANIM_RUN_1='), code: 'layer-frames-differ', marked: 'ANIM_IDLE', run: game({ main: MAIN }) },
  { bullet: 'layers', name: 'DELAY 1 in the glow, 2 in the body', text: variant({ 5: 'ANIM_IDLE=DELAY 1;ROW 1;SKELETON SKELETON_STAND' }, 'ANIM_RUN=DELAY 0.1;ROW 2;SKELETON SKELETON_STAND', 'ANIM_RUN_1='), code: 'layer-delay-differs', marked: '1', after: 'DELAY', run: game({ main: MAIN }) },
  { bullet: 'layers', name: 'HEAD elsewhere in the glow', text: variant({ 4: 'SKELETON_STAND=HEAD 0,30;TORSO 0,22' }, 'ANIM_RUN=DELAY 0.1;ROW 2;SKELETON SKELETON_STAND', 'ANIM_RUN_1='), code: 'layer-skeleton-differs', marked: '0,30', run: game({ main: MAIN }) },
];

const ROWS = [...ERRORS, ...WARNINGS, ...GAME];

function diagnose(row: Row): readonly Diagnostic[] {
  return row.run ? row.run(row.text) : loadAdl(row.text).diagnostics;
}

describe('every code has a row', () => {
  it('covers all of DIAGNOSTIC_CODES', () => {
    const covered = new Set(ROWS.map((r) => r.code));
    expect(Object.keys(DIAGNOSTIC_CODES).filter((c) => !covered.has(c as DiagnosticCode))).toEqual([]);
  });

  it('errors in the §6 table, the rest in the §7 table', () => {
    for (const r of ERRORS) expect(DIAGNOSTIC_CODES[r.code], r.name).toBe('error');
    for (const r of WARNINGS) expect(DIAGNOSTIC_CODES[r.code], r.name).not.toBe('error');
  });

  it('covers each bullet of §6 and §7', () => {
    expect(new Set(ERRORS.map((r) => r.bullet)).size).toBe(9);
    expect(new Set(WARNINGS.map((r) => r.bullet)).size).toBe(7);
  });
});

describe.each([['§6 errors', ERRORS], ['§7 warnings', WARNINGS], ['§8 game', GAME]] as const)('%s', (_title, rows) => {
  it.each(rows.map((r) => [`${r.bullet}: ${r.name}`, r] as const))('%s', (_label, row) => {
    const found = diagnose(row).filter((d) => d.code === row.code);
    expect(found.length, `expected one ${row.code}`).toBe(1);
    const d = found[0]!;
    expect(d.severity).toBe(DIAGNOSTIC_CODES[row.code]);
    const from = row.text.indexOf(row.marked, row.after ? row.text.indexOf(row.after) : 0);
    expect(from).toBeGreaterThanOrEqual(0);
    expect({ marked: row.text.slice(d.from, d.to), from: d.from, to: d.to }).toEqual({ marked: row.marked, from, to: from + row.marked.length });
    expect(d.message).not.toMatch(/undefined|NaN|null|\[object/);
    // A warning alone does not stop the game; an error does.
    if (!row.run) expect(loadAdl(row.text).refused).toBe(d.severity === 'error' || diagnose(row).some((x) => x.severity === 'error'));
  });
});

describe('a valid file', () => {
  it('has no error and no warning', () => {
    const doc = loadAdl(VALID);
    expect(doc.diagnostics).toEqual([]);
    expect(doc.refused).toBe(false);
  });

  it('warnings only leave it loadable', () => {
    const doc = loadAdl(variant({ 2: 'CONFIG=SIZE 48,56;ORIGINX 29.5' }, 'NOTE=x'));
    expect(doc.diagnostics.map((d) => d.code)).toEqual(['originx-fraction', 'key-unused']);
    expect(doc.refused).toBe(false);
  });

  it('diagnostics come sorted by position', () => {
    const doc = loadAdl(variant({ 3: 'BODYPARTS=HEAD 11;TORSO 10,4;', 5: 'ANIM_IDLE=DELAY .5;ROW 1;SKELETON SKELETON_STAND' }));
    const froms = doc.diagnostics.map((d) => d.from);
    expect(froms).toEqual([...froms].sort((a, b) => a - b));
  });
});

describe('one slip, one report', () => {
  it('a broken BODYPARTS piece does not also make its joint "without a part"', () => {
    const doc = loadAdl(variant({ 3: 'BODYPARTS=HEAD 11,11;TORSO 10' }));
    expect(doc.diagnostics.map((d) => d.code)).toEqual(['vector-expected']);
  });

  it('a broken skeleton reference does not make every part "unused"', () => {
    const doc = loadAdl(variant({ 5: 'ANIM_IDLE=DELAY 2;ROW 1;SKELETON SKELETON_RUN' }));
    expect(doc.diagnostics.filter((d) => d.code === 'bodypart-unused')).toEqual([]);
  });

  it('a byte-order mark before SPRITESHEET is one error, not also an unused key', () => {
    expect(loadAdl('\ufeff' + VALID).diagnostics.map((d) => d.code)).toEqual(['missing-reserved-key']);
  });

  it(';; in a frame is reported once', () => {
    expect(loadAdl(variant({ 6: 'ANIM_IDLE_1=;' })).diagnostics.map((d) => d.code)).toEqual(['empty-piece']);
  });
});
