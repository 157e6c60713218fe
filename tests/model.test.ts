// The model (ADL-ENGINE.md §2–3): what the engine's loader builds from the values.
import { describe, expect, it } from 'vitest';
import { inspectModel, loadAdl, type AdlDocument } from '../src/adl/index.ts';
import { VALID, variant } from './support/adl.ts';

const codes = (doc: AdlDocument) => doc.diagnostics.map((d) => d.code);
const errors = (doc: AdlDocument) => doc.diagnostics.filter((d) => d.severity === 'error').map((d) => d.code);

describe('the valid base file', () => {
  it('loads into the engine\'s model', () => {
    const doc = loadAdl(VALID);
    expect(errors(doc)).toEqual([]);
    expect(inspectModel(doc)).toEqual({
      frameWidth: 80, frameHeight: 72, originX: 29, rows: 1, cols: 2,
      bodyparts: { HEAD: [11, 11], TORSO: [10, 4] },
      files: { HEAD: 'mods/basegame/sprites/t/t_head.tga', TORSO: 'mods/basegame/sprites/t/t_torso.tga' },
      skeletons: { SKELETON_STAND: [['HEAD', 0, 32], ['TORSO', 0, 22]] },
      animations: { ANIM_IDLE: { delay: 2, row: 1, frames: 2, skeleton: 'SKELETON_STAND' } },
    });
  });
});

describe('typing of inputs where the engine needs them', () => {
  it.each([
    ['SIZE with a space after the comma', { 2: 'CONFIG=SIZE 48, 56;ORIGINX 29' }, 'config-size-invalid'],
    ['SIZE as a float', { 2: 'CONFIG=SIZE 48;ORIGINX 29' }, 'config-size-invalid'],
    ['ORIGINX as a vector', { 2: 'CONFIG=SIZE 48,56;ORIGINX 29,0' }, 'config-originx-invalid'],
    ['DELAY .5', { 5: 'ANIM_IDLE=DELAY .5;ROW 1;SKELETON SKELETON_STAND' }, 'anim-delay-invalid'],
    ['DELAY 1e3', { 5: 'ANIM_IDLE=DELAY 1e3;ROW 1;SKELETON SKELETON_STAND' }, 'anim-delay-invalid'],
    ['ROW +1', { 5: 'ANIM_IDLE=DELAY 2;ROW +1;SKELETON SKELETON_STAND' }, 'anim-row-invalid'],
  ])('%s is refused', (_name, replace, code) => {
    expect(errors(loadAdl(variant(replace)))).toEqual([code]);
  });

  it.each([
    ['2.', 2], ['0.15', Math.fround(0.15)], ['-0.5', -0.5], ['7', 7],
  ])('DELAY %s is the float %d', (input, delay) => {
    const doc = loadAdl(variant({ 5: `ANIM_IDLE=DELAY ${input};ROW 1;SKELETON SKELETON_STAND` }));
    expect(errors(doc)).toEqual([]);
    expect(doc.model.animations.get('ANIM_IDLE')!.delay).toBe(delay);
  });
});

describe('reserved keys and the header', () => {
  it('reserved keys must be spelled in upper case', () => {
    const doc = loadAdl(variant({ 0: 'spritesheet=a/b_' }));
    expect(errors(doc)).toEqual(['reserved-key-case']);
    expect(doc.model.spritesheet).toBe('a/b_'); // the table itself ignores case
    expect(inspectModel(doc)).toBeNull();
  });

  it.each([
    ['SPRITESHEET=a/b_;junk', 'a/b_'],
    ['SPRITESHEET=a/my sheet_', 'a/my'],
  ])('SPRITESHEET is the first piece\'s name: %s', (line, sheet) => {
    const doc = loadAdl(variant({ 0: line }));
    expect(doc.model.spritesheet).toBe(sheet);
    expect(inspectModel(doc)!.files.HEAD).toBe(`${sheet}head.tga`);
  });

  it('EXTENSION is the first piece\'s name', () => {
    expect(inspectModel(loadAdl(variant({ 1: 'EXTENSION=.png;.tga' })))!.files.TORSO).toBe('mods/basegame/sprites/t/t_torso.png');
  });

  it.each([
    ['size 48,56;ORIGINX 29', ['config-size-missing']],
    ['SIZE 48,56;originx 29', ['config-originx-missing']],
    ['Size 48,56;OriginX 29', ['config-size-missing', 'config-originx-missing']],
  ])('CONFIG %s: SIZE and ORIGINX need exact case', (config, expected) => {
    expect(errors(loadAdl(variant({ 2: `CONFIG=${config}` })))).toEqual(expected);
  });

  it('CONFIG uses the FIRST SIZE and ORIGINX', () => {
    const m = loadAdl(variant({ 2: 'CONFIG=SIZE 10,20;ORIGINX 3;SIZE 48,56;ORIGINX 29' })).model;
    expect([m.sizeW, m.sizeH, m.frameWidth, m.frameHeight, m.originX]).toEqual([10, 20, 42, 36, 3]);
  });

  it.each([
    ['29', 29], ['29.9', 29], ['0.5', 0], ['-0.5', 0], ['-3.7', -3], ['79', 79],
  ])('ORIGINX %s is column %d (truncated toward zero)', (input, col) => {
    expect(loadAdl(variant({ 2: `CONFIG=SIZE 48,56;ORIGINX ${input}` })).model.originX).toBe(col);
  });

  it('frameWidth = w + 32, frameHeight = h + 16', () => {
    const m = loadAdl(variant({ 2: 'CONFIG=SIZE 64,98;ORIGINX 40' })).model;
    expect([m.frameWidth, m.frameHeight]).toEqual([96, 114]);
  });
});

describe('BODYPARTS', () => {
  it('names are kept as written; the file name lower-cases them', () => {
    const doc = loadAdl(variant({ 3: 'BODYPARTS=Head 11,11;TORSO 10,4' }));
    expect(doc.model.parts.map((p) => [p.name, p.anchorX, p.anchorY, p.file])).toEqual([
      ['Head', 11, 11, 'mods/basegame/sprites/t/t_head.tga'],
      ['TORSO', 10, 4, 'mods/basegame/sprites/t/t_torso.tga'],
    ]);
    expect(doc.model.partByName.has('HEAD')).toBe(false);
    expect(codes(doc)).toContain('bodypart-case');
  });

  it('a duplicate: the later anchor wins', () => {
    const m = loadAdl(variant({ 3: 'BODYPARTS=HEAD 11,11;TORSO 10,4;HEAD 1,2' })).model;
    expect(m.partByName.get('HEAD')!.anchorX).toBe(1);
    expect(m.parts.map((p) => p.name)).toEqual(['TORSO', 'HEAD']);
  });
});

describe('animations and skeletons', () => {
  it('a SKELETON piece in any case makes an animation', () => {
    const doc = loadAdl(variant({ 5: 'ANIM_IDLE=DELAY 2;ROW 1;skeleton SKELETON_STAND' }));
    expect(errors(doc)).toEqual([]);
    expect(doc.model.animations.has('ANIM_IDLE')).toBe(true);
  });

  it('any key with a SKELETON piece is an animation, named ANIM_ or not', () => {
    const doc = loadAdl(variant({}, 'WALK=DELAY 1;ROW 2;SKELETON SKELETON_STAND'));
    expect(doc.model.animations.has('WALK')).toBe(true);
    expect(errors(doc)).toEqual(['anim-no-frames']);
  });

  it('the last piece of each upper-cased name counts', () => {
    const doc = loadAdl(variant({ 5: 'ANIM_IDLE=DELAY 1;ROW 4;delay 2;Row 1;SKELETON NOPE;Skeleton SKELETON_STAND' }));
    expect(errors(doc)).toEqual([]);
    const a = doc.model.animations.get('ANIM_IDLE')!;
    expect([a.delay, a.row, a.skeleton]).toEqual([2, 1, 'SKELETON_STAND']);
  });

  it('SKELETON needs a string: SKELETON 5 fails', () => {
    expect(errors(loadAdl(variant({ 5: 'ANIM_IDLE=DELAY 2;ROW 1;SKELETON 5' })))).toEqual(['skeleton-ref-invalid']);
  });

  it('ROW is truncated; rows is the highest ROW', () => {
    const doc = loadAdl(variant({ 5: 'ANIM_IDLE=DELAY 2;ROW 1.9;SKELETON SKELETON_STAND' }, 'ANIM_RUN=DELAY 1;ROW 3;SKELETON SKELETON_STAND', 'ANIM_RUN_1='));
    expect(doc.model.animations.get('ANIM_IDLE')!.row).toBe(1);
    expect(doc.model.rows).toBe(3);
  });

  it('joint names are upper-cased, in list order, and the reference ignores case', () => {
    const doc = loadAdl(variant({ 4: 'skeleton_stand=torso 0,22;Head 0,32', 5: 'ANIM_IDLE=DELAY 2;ROW 1;SKELETON Skeleton_Stand' }));
    expect(errors(doc)).toEqual([]);
    expect(inspectModel(doc)!.skeletons).toEqual({ SKELETON_STAND: [['TORSO', 0, 22], ['HEAD', 0, 32]] });
  });

  it('only skeletons an animation uses are checked', () => {
    const doc = loadAdl(variant({}, 'SKELETON_SPARE=HEAD 11;TORSO'));
    expect(errors(doc)).toEqual([]);
    expect(inspectModel(doc)!.skeletons).not.toHaveProperty('SKELETON_SPARE');
  });
});

describe('frames', () => {
  it('keys are case-insensitive: anim_idle_3 is frame 3 of ANIM_IDLE', () => {
    const doc = loadAdl(variant({}, 'anim_idle_3=torso 0,1'));
    const a = doc.model.animations.get('ANIM_IDLE')!;
    expect(a.frameCount).toBe(3);
    expect(a.frames.get(3)!.moves.map((m) => [m.joint, m.dx, m.dy])).toEqual([['TORSO', 0, 1]]);
    expect(doc.model.cols).toBe(3);
  });

  it('an empty value is no change; moves are kept in order with ALL', () => {
    const doc = loadAdl(variant({ 7: 'ANIM_IDLE_2=ALL 0,1;head 0,-1;ALL 1,0' }));
    const a = doc.model.animations.get('ANIM_IDLE')!;
    expect(a.frames.get(1)!.moves).toEqual([]);
    expect(a.frames.get(2)!.moves.map((m) => [m.joint, m.dx, m.dy])).toEqual([['ALL', 0, 1], ['HEAD', 0, -1], ['ALL', 1, 0]]);
  });

  it('only ANIM_ + letters + _digits belong to an animation', () => {
    const doc = loadAdl(variant({}, 'ANIM_RUN2=DELAY 1;ROW 2;SKELETON SKELETON_STAND', 'ANIM_RUN2_1='));
    expect(errors(doc)).toEqual(['anim-bad-name']);
    expect(doc.model.animations.get('ANIM_RUN2')!.frameCount).toBe(0);
  });

  it('cols is the highest _N over ALL scanned keys', () => {
    const doc = loadAdl(variant({}, 'NOTE_7=hello'));
    expect(doc.model.cols).toBe(7);
    expect(codes(doc)).toContain('sheet-widened');
    expect(errors(doc)).toEqual([]);
  });

  it('a frame 0 is never shown and does not count', () => {
    const doc = loadAdl(variant({}, 'ANIM_IDLE_0=HEAD 0,5'));
    expect(doc.model.animations.get('ANIM_IDLE')!.frameCount).toBe(2);
    expect(doc.model.animations.get('ANIM_IDLE')!.frames.has(0)).toBe(false);
  });

  it('a joint given twice in a skeleton: the frame move goes to the last copy (see layout)', () => {
    const doc = loadAdl(variant({ 4: 'SKELETON_STAND=HEAD 0,32;TORSO 0,22;HEAD 0,30' }));
    expect(errors(doc)).toEqual([]);
    expect(codes(doc)).toContain('joint-duplicate');
  });

  it('with no animation, rows and cols are -1', () => {
    const doc = loadAdl(variant({ 5: null, 6: null, 7: null }, 'EXTRA_4=x'));
    expect([doc.model.rows, doc.model.cols]).toEqual([-1, -1]);
    expect(errors(doc)).toEqual(['no-animation']);
  });
});

describe('frame values', () => {
  it('one piece with an empty name is no change, even with an input (ANIM_IDLE_2=\\ 1,1)', () => {
    const doc = loadAdl(variant({ 7: 'ANIM_IDLE_2=\\ 1,1' }));
    expect(errors(doc)).toEqual([]);
    expect(doc.model.animations.get('ANIM_IDLE')!.frames.get(2)!.moves).toEqual([]);
  });

  it('moves keep the skeleton\'s joint names and skip what the game refuses', () => {
    const doc = loadAdl(variant({ 7: 'ANIM_IDLE_2=head 0,1;TAIL 1,1;torso 2,2' }));
    expect(errors(doc)).toEqual(['frame-unknown-joint']);
    expect(doc.model.animations.get('ANIM_IDLE')!.frames.get(2)!.moves.map((m) => [m.joint, m.dx, m.dy, m.piece.text])).toEqual([
      ['HEAD', 0, 1, 'head 0,1'], ['TORSO', 2, 2, 'torso 2,2'],
    ]);
  });
});
