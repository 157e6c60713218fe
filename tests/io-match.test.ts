import { describe, expect, it } from 'vitest';
import { loadAdl } from '../src/adl/index.ts';
import { matchImages, MAX_IMAGE_BYTES, type DroppedFile } from '../src/io/match.ts';
import { partRows, type PartImageState } from '../src/io/parts.ts';

const FOFU = [
  'SPRITESHEET=mods/basegame/sprites/fofu/fofu_',
  'EXTENSION=.tga',
  'CONFIG=SIZE 48,56;ORIGINX 29',
  'BODYPARTS=HEAD 11,11;TORSO 10,4;LEG_REST_LEFT 4,7;TAIL_0 20,1',
  'SKELETON_STAND=HEAD 0,32;TORSO 0,22;LEG_REST_LEFT 2,7',
  'ANIM_IDLE=DELAY 2;ROW 1;SKELETON SKELETON_STAND',
  'ANIM_IDLE_1=',
].join('\n');
const model = loadAdl(FOFU).model;
const f = (path: string, size = 100): DroppedFile => ({ path, size });

describe('matchImages', () => {
  it('matches exact base names from a loose drop, in BODYPARTS order', () => {
    const r = matchImages(model, [f('fofu_torso.tga'), f('fofu_head.tga')]);
    expect(r.matches).toEqual([{ part: 'HEAD', path: 'fofu_head.tga' }, { part: 'TORSO', path: 'fofu_torso.tga' }]);
    expect(r.unmatched).toEqual([]);
  });

  it('prefers the file whose folders agree with SPRITESHEET', () => {
    const r = matchImages(model, [f('old/fofu_head.tga'), f('sprites/fofu/fofu_head.tga'), f('fofu/fofu_head.tga')]);
    expect(r.matches).toEqual([{ part: 'HEAD', path: 'sprites/fofu/fofu_head.tga' }]);
    expect(r.unmatched).toEqual([
      { path: 'old/fofu_head.tga', reason: 'another file already matched HEAD' },
      { path: 'fofu/fofu_head.tga', reason: 'another file already matched HEAD' },
    ]);
  });

  it('accepts a whole assets tree and Windows separators', () => {
    const r = matchImages(model, [f('assets\\mods\\basegame\\sprites\\fofu\\fofu_head.tga')]);
    expect(r.matches).toEqual([{ part: 'HEAD', path: 'assets\\mods\\basegame\\sprites\\fofu\\fofu_head.tga' }]);
  });

  it('accepts the other image extension with a warning', () => {
    const r = matchImages(model, [f('fofu_head.png')]);
    expect(r.matches).toHaveLength(1);
    expect(r.matches[0]!.part).toBe('HEAD');
    expect(r.matches[0]!.warning).toMatch(/looks for fofu_head\.tga.*EXTENSION=\.png/);
  });

  it('accepts a case difference with a warning about case-sensitive file systems', () => {
    const r = matchImages(model, [f('Fofu_Head.tga'), f('FOFU_TORSO.PNG')]);
    expect(r.matches.map((m) => m.part)).toEqual(['HEAD', 'TORSO']);
    expect(r.matches[0]!.warning).toMatch(/case-sensitive/);
    expect(r.matches[1]!.warning).toMatch(/extension differs.*case/);
  });

  it('prefers exact over another extension over a case difference, whatever the order', () => {
    const r = matchImages(model, [f('FOFU_HEAD.tga'), f('fofu_head.png'), f('fofu_head.tga')]);
    expect(r.matches).toEqual([{ part: 'HEAD', path: 'fofu_head.tga' }]);
    expect(r.unmatched.map((u) => u.path)).toEqual(['FOFU_HEAD.tga', 'fofu_head.png']);
    const r2 = matchImages(model, [f('FOFU_HEAD.tga'), f('fofu_head.png')]);
    expect(r2.matches[0]!.path).toBe('fofu_head.png');
  });

  it('an exact name beats better-agreeing folders with a fuzzy name', () => {
    const r = matchImages(model, [f('mods/basegame/sprites/fofu/fofu_head.png'), f('x/fofu_head.tga')]);
    expect(r.matches[0]!.path).toBe('x/fofu_head.tga');
  });

  it('lists files no part uses, non-images and oversized images with reasons', () => {
    const r = matchImages(model, [f('fofu_hair.tga'), f('notes.md'), f('fofu_head.tga', MAX_IMAGE_BYTES + 1), f('fofu_torso.tga', MAX_IMAGE_BYTES)]);
    expect(r.matches).toEqual([{ part: 'TORSO', path: 'fofu_torso.tga' }]);
    expect(r.unmatched).toEqual([
      { path: 'fofu_hair.tga', reason: 'no body part uses this file name; the game looks for names such as fofu_head.tga' },
      { path: 'notes.md', reason: 'not a TGA or PNG image' },
      { path: 'fofu_head.tga', reason: 'too large: 32.1 MiB; an image may be at most 32 MiB' },
    ]);
  });

  it('gives one file to parts that open the same file, and keeps the prefix case rule', () => {
    const m = loadAdl(FOFU.replace('BODYPARTS=HEAD 11,11', 'BODYPARTS=HEAD 11,11;head 1,1')).model;
    const r = matchImages(m, [f('fofu_head.tga')]);
    expect(r.matches).toEqual([{ part: 'HEAD', path: 'fofu_head.tga' }, { part: 'head', path: 'fofu_head.tga' }]);
    const upper = loadAdl(FOFU.replace('fofu/fofu_', 'fofu/Fofu_')).model;
    expect(matchImages(upper, [f('fofu_head.tga')]).matches[0]!.warning).toMatch(/case/);
  });

  it('refuses everything when the model names no image files', () => {
    const m = loadAdl('CONFIG=SIZE 1,1;ORIGINX 0\nBODYPARTS=HEAD 0,0').model;
    const r = matchImages(m, [f('a_head.tga')]);
    expect(r.matches).toEqual([]);
    expect(r.unmatched[0]!.reason).toMatch(/no SPRITESHEET or EXTENSION/);
  });

  it('a second copy of the same path loses to the first', () => {
    const r = matchImages(model, [f('fofu_head.tga'), f('fofu_head.tga')]);
    expect(r.matches).toHaveLength(1);
    expect(r.unmatched).toEqual([{ path: 'fofu_head.tga', reason: 'another file already matched HEAD' }]);
  });

  it('matches the glow layer by its own SPRITESHEET prefix', () => {
    const glow = loadAdl(FOFU.replace('fofu/fofu_', 'fofu/fofuglow_')).model;
    const r = matchImages(glow, [f('fofu/fofu_head.tga'), f('fofu/fofuglow_head.tga')]);
    expect(r.matches).toEqual([{ part: 'HEAD', path: 'fofu/fofuglow_head.tga' }]);
    expect(r.unmatched.map((u) => u.path)).toEqual(['fofu/fofu_head.tga']);
  });
});

describe('partRows', () => {
  it('reports loaded, missing, unreadable and unused parts', () => {
    const images = new Map<string, PartImageState>([
      ['HEAD', { state: 'loaded', path: 'Fofu_head.tga', warning: 'case' }],
      ['TORSO', { state: 'unreadable', path: 'fofu_torso.tga', error: 'truncated' }],
      ['TAIL_0', { state: 'loaded', path: 'fofu_tail_0.tga' }],
    ]);
    const rows = partRows(model, images);
    expect(rows.map((r) => [r.name, r.expectedFile, r.status])).toEqual([
      ['HEAD', 'fofu_head.tga', 'loaded'],
      ['TORSO', 'fofu_torso.tga', 'unreadable: truncated'],
      ['LEG_REST_LEFT', 'fofu_leg_rest_left.tga', 'missing'],
      ['TAIL_0', 'fofu_tail_0.tga', 'not used by any skeleton'],
    ]);
    expect(rows[0]!.warning).toBe('case');
    expect(rows[0]!.expectedPath).toBe('mods/basegame/sprites/fofu/fofu_head.tga');
    expect(rows[3]!.image).toBe('loaded');
  });
});
