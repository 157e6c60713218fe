import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import type { RgbaImage } from '../src/adl/index.ts';
import { loadAdl } from '../src/adl/index.ts';
import type { AdlModel } from '../src/adl/index.ts';
import { composeSheet, MAX_SHEET_SIDE, sheetFrameOrder, sheetProblem, sheetSize } from '../src/adl/index.ts';
import { bigCharacter, pixel, solid } from './fixtures/sheet/characters.ts';
import { character, characterNames } from './support/adl.ts';

type Rgba = [number, number, number, number];
const RED: Rgba = [255, 0, 0, 255];
const GREEN: Rgba = [0, 255, 0, 255];
const BLUE: Rgba = [0, 0, 255, 255];

/** SIZE 8,4 and ORIGINX 5: 40 × 20 frames. */
function load(...lines: string[]): AdlModel {
  const doc = loadAdl(['SPRITESHEET=t/t_', 'EXTENSION=.tga', 'CONFIG=SIZE 8,4;ORIGINX 5', ...lines].join('\n'));
  expect(doc.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
  return doc.model;
}

/** §4 SourceOver of one pixel, for expected values. */
function over([dr, dg, db, da]: Rgba, [sr, sg, sb, sa]: Rgba): Rgba {
  if (sa === 0) return [dr, dg, db, da];
  const dap = da - Math.floor((da * sa) / 255);
  const a = dap + sa;
  const c = (d: number, s: number) => Math.floor((d * dap + s * sa) / a);
  return [c(dr, sr), c(dg, sg), c(db, sb), a];
}

function paintedCells(sheet: RgbaImage, fw: number, fh: number): string[] {
  const cells = new Set<string>();
  for (let y = 0; y < sheet.height; y++) {
    for (let x = 0; x < sheet.width; x++) if (pixel(sheet, x, y)[3] !== 0) cells.add(`${Math.floor(x / fw) + 1}@${Math.floor(y / fh) + 1}`);
  }
  return [...cells].sort();
}

describe('composeSheet', () => {
  it('is cols × frameWidth by rows × frameHeight, frame n of ROW r at ((n-1)·w, (r-1)·h)', () => {
    const m = load('BODYPARTS=P 0,0', 'SKELETON_S=P 0,0',
      'ANIM_A=DELAY 1;ROW 1;SKELETON SKELETON_S', 'ANIM_A_1=', 'ANIM_A_2=P 1,0',
      'ANIM_B=DELAY 1;ROW 3;SKELETON SKELETON_S', 'ANIM_B_1=', 'ANIM_B_2=', 'ANIM_B_3=P 0,1');
    const sheet = composeSheet(m, new Map([['P', solid(1, 1, RED)]]))!;
    expect([sheet.width, sheet.height]).toEqual([120, 60]);
    expect(sheetSize(m)).toEqual({ width: 120, height: 60 });
    expect(pixel(sheet, 5, 19)).toEqual(RED); // ANIM_A_1
    expect(pixel(sheet, 40 + 6, 19)).toEqual(RED); // ANIM_A_2
    expect(pixel(sheet, 5, 40 + 19)).toEqual(RED); // ANIM_B_1
    expect(pixel(sheet, 80 + 5, 40 + 18)).toEqual(RED); // ANIM_B_3
    expect(paintedCells(sheet, 40, 20)).toEqual(['1@1', '1@3', '2@1', '2@3', '3@3']);
  });

  it('never draws frame 0, nor a ROW below 1; a stray _N key widens the sheet', () => {
    const m = load('BODYPARTS=P 0,0', 'SKELETON_S=P 0,0',
      'ANIM_A=DELAY 1;ROW 1;SKELETON SKELETON_S', 'ANIM_A_0=P 1,1', 'ANIM_A_1=',
      'ANIM_B=DELAY 1;ROW 0;SKELETON SKELETON_S', 'ANIM_B_1=', 'NOTE_4=');
    const sheet = composeSheet(m, new Map([['P', solid(1, 1, RED)]]))!;
    expect([sheet.width, sheet.height]).toEqual([160, 20]);
    expect(paintedCells(sheet, 40, 20)).toEqual(['1@1']);
    expect(pixel(sheet, 6, 18)).toEqual([0, 0, 0, 0]);
  });

  it('keeps each frame to its own cell: nothing bleeds into a neighbour', () => {
    const m = load('BODYPARTS=P 2,2', 'SKELETON_S=P 0,0',
      'ANIM_A=DELAY 1;ROW 1;SKELETON SKELETON_S', 'ANIM_A_1=P 34,0', 'ANIM_A_2=P -5,19',
      'ANIM_B=DELAY 1;ROW 2;SKELETON SKELETON_S', 'ANIM_B_1=P 0,25', 'ANIM_B_2=');
    const sheet = composeSheet(m, new Map([['P', solid(5, 5, GREEN)]]))!;
    // A_1's part reaches column 41 and B_1's reaches row 16 of the row above; both are clipped.
    expect(pixel(sheet, 39, 19)).toEqual(GREEN);
    expect(pixel(sheet, 40, 19)).toEqual([0, 0, 0, 0]);
    expect(pixel(sheet, 5, 20)).toEqual([0, 0, 0, 0]);
    expect(pixel(sheet, 40, 0)).toEqual(GREEN);
    for (let y = 0; y < 20; y++) expect(pixel(sheet, 38, y)[3] === 0 || y >= 17, `row ${y}`).toBe(true);
  });

  it('stacks animations sharing a ROW in the engine\'s HashMap order, not source order', () => {
    // The JVM iterates ANIM_RUN_1, ANIM_WALK_1, ANIM_JUMP_1, ANIM_JUMP_2, ANIM_WALK_2, ANIM_RUN_2.
    const m = load('BODYPARTS=W 0,0;R 0,0;J 0,0', 'SKELETON_W=W 0,0', 'SKELETON_R=R 0,0', 'SKELETON_J=J 0,0',
      'ANIM_WALK=DELAY 1;ROW 1;SKELETON SKELETON_W', 'ANIM_WALK_1=', 'ANIM_WALK_2=',
      'ANIM_RUN=DELAY 1;ROW 1;SKELETON SKELETON_R', 'ANIM_RUN_1=', 'ANIM_RUN_2=',
      'ANIM_JUMP=DELAY 1;ROW 1;SKELETON SKELETON_J', 'ANIM_JUMP_1=', 'ANIM_JUMP_2=');
    expect(sheetFrameOrder(m).map((f) => f.key)).toEqual(['ANIM_RUN_1', 'ANIM_WALK_1', 'ANIM_JUMP_1', 'ANIM_JUMP_2', 'ANIM_WALK_2', 'ANIM_RUN_2']);
    const sheet = composeSheet(m, new Map([['W', solid(1, 1, RED)], ['R', solid(1, 1, GREEN)], ['J', solid(1, 1, BLUE)]]))!;
    expect(pixel(sheet, 5, 19)).toEqual(BLUE);
    expect(pixel(sheet, 45, 19)).toEqual(GREEN);
  });

  it('composes each frame alone, then blends it onto the sheet', () => {
    // The JVM iterates ANIM_AA_2, ANIM_AA_1, ANIM_AA_3, ANIM_ZZ_1..3: every ZZ frame lands on an AA frame.
    const p1: Rgba = [200, 100, 50, 128], p2: Rgba = [11, 21, 31, 64], base: Rgba = [90, 200, 10, 200];
    const m = load('BODYPARTS=X 0,0;P 0,0;Q 0,0', 'SKELETON_A=X 0,0', 'SKELETON_Z=Q 0,0;P 0,0',
      'ANIM_ZZ=DELAY 1;ROW 1;SKELETON SKELETON_Z', 'ANIM_ZZ_1=', 'ANIM_ZZ_2=', 'ANIM_ZZ_3=',
      'ANIM_AA=DELAY 1;ROW 1;SKELETON SKELETON_A', 'ANIM_AA_1=', 'ANIM_AA_2=', 'ANIM_AA_3=');
    expect(sheetFrameOrder(m).map((f) => f.key)).toEqual(['ANIM_AA_2', 'ANIM_AA_1', 'ANIM_AA_3', 'ANIM_ZZ_1', 'ANIM_ZZ_2', 'ANIM_ZZ_3']);
    const sheet = composeSheet(m, new Map([['X', solid(1, 1, base)], ['P', solid(1, 1, p1)], ['Q', solid(1, 1, p2)]]))!;
    const frameZ = over(over([0, 0, 0, 0], p1), p2); // P paints first (reversed skeleton), then Q
    const expected = over(base, frameZ);
    expect(expected).toEqual([113, 110, 31, 235]);
    expect(over(over(base, p1), p2)).toEqual([112, 109, 31, 235]); // what drawing straight onto the sheet gives
    expect(pixel(sheet, 5, 19)).toEqual(expected);
    expect(pixel(sheet, 85, 19)).toEqual(expected);
  });

  it('skips parts without an image', () => {
    const m = load('BODYPARTS=P 0,0;Q 0,0', 'SKELETON_S=P 0,0;Q 1,0', 'ANIM_A=DELAY 1;ROW 1;SKELETON SKELETON_S', 'ANIM_A_1=');
    const sheet = composeSheet(m, new Map([['Q', solid(1, 1, RED)]]))!;
    expect(paintedCells(sheet, 40, 20)).toEqual(['1@1']);
    expect(pixel(sheet, 5, 19)).toEqual([0, 0, 0, 0]);
    expect(pixel(sheet, 6, 19)).toEqual(RED);
  });
});

describe('sheetProblem', () => {
  it('accepts a normal model', () => {
    expect(sheetProblem(load('BODYPARTS=P 0,0', 'SKELETON_S=P 0,0', 'ANIM_A=DELAY 1;ROW 1;SKELETON SKELETON_S', 'ANIM_A_1='))).toBeNull();
  });

  it('refuses a sheet with no rows', () => {
    const m = load('BODYPARTS=P 0,0', 'SKELETON_S=P 0,0', 'ANIM_A=DELAY 1;ROW 0;SKELETON SKELETON_S', 'ANIM_A_1=');
    expect(sheetProblem(m)).toMatch(/ROW is below 1/);
    expect(composeSheet(m, new Map())).toBeNull();
  });

  it('refuses an absurdly wide sheet', () => {
    const m = load('BODYPARTS=P 0,0', 'SKELETON_S=P 0,0', 'ANIM_A=DELAY 1;ROW 1;SKELETON SKELETON_S', 'ANIM_A_1=', 'NOTE_99999=');
    expect(sheetProblem(m)).toMatch(/3999960 × 20/);
    expect(MAX_SHEET_SIDE).toBeLessThan(65536);
    expect(composeSheet(m, new Map())).toBeNull();
  });

  it('refuses a model without frame size or animation', () => {
    const doc = loadAdl('SPRITESHEET=a\nEXTENSION=.tga\nCONFIG=ORIGINX 1\nBODYPARTS=P 0,0\n');
    expect(sheetProblem(doc.model)).toMatch(/frame size/);
    const doc2 = loadAdl('SPRITESHEET=a\nEXTENSION=.tga\nCONFIG=SIZE 1,1;ORIGINX 1\nBODYPARTS=P 0,0\n');
    expect(sheetProblem(doc2.model)).toMatch(/no animation/);
  });
});


describe('sheetFrameOrder', () => {
  it('is the JVM\'s order for fofu', () => {
    const m = load('BODYPARTS=P 0,0', 'SKELETON_S=P 0,0', 'ANIM_RUN=DELAY 1;ROW 2;SKELETON SKELETON_S',
      'ANIM_RUN_1=', 'ANIM_RUN_2=', 'ANIM_RUN_3=', 'ANIM_RUN_4=', 'ANIM_IDLE=DELAY 1;ROW 1;SKELETON SKELETON_S', 'ANIM_IDLE_1=', 'ANIM_IDLE_2=');
    expect(sheetFrameOrder(m).map((f) => `${f.key}@${f.x},${f.y}`)).toEqual(
      ['ANIM_RUN_1@0,20', 'ANIM_IDLE_2@40,0', 'ANIM_IDLE_1@0,0', 'ANIM_RUN_2@40,20', 'ANIM_RUN_3@80,20', 'ANIM_RUN_4@120,20']);
  });

  const hasJava = spawnSync('javac', ['-version']).status === 0;
  describe.skipIf(!hasJava)('against a live JVM replaying the engine\'s two maps', () => {
    const dir = mkdtempSync(join(tmpdir(), 'adl-sheetorder-'));
    afterAll(() => rmSync(dir, { recursive: true, force: true }));
    it('matches for every loadable test character and a big character', () => {
      execFileSync('javac', ['-d', dir, join(import.meta.dirname, 'jvm', 'HashOrder.java')]);
      const texts = characterNames().map(character);
      texts.push(bigCharacter(26, 24, 5, 8));
      for (const text of texts) {
        const doc = loadAdl(text);
        if (doc.refused) continue;
        const input = [...doc.model.animations.values()].map((a) => `${a.name} ${a.frameCount}`).join('\n') + '\n';
        const jvm = execFileSync('java', ['-cp', dir, 'HashOrder', '--sheet'], { input }).toString().trim().split('\n');
        expect(sheetFrameOrder(doc.model).map((f) => f.key)).toEqual(jvm);
      }
    });
  });
});
