import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { hashMapOrder, javaSpreadHash, javaStringHash } from '../src/adl/render/javaorder.ts';
import { prng } from './fixtures/sheet/characters.ts';

// Expected values below were printed by OpenJDK 17 (tests/jvm/HashOrder.java).

describe('javaStringHash', () => {
  it.each([
    ['', 0], ['a', 97], ['hello', 99162322], ['ANIM_RUN_1', 1656547247],
    ['ä', 228], ['😀', 1772899], ['ANIM_ÄRGER_12', -749163768], ['polygenelubricants', -2147483648],
  ])('hash of %j is %i', (s, h) => {
    expect(javaStringHash(s)).toBe(h);
  });

  it('spreads the high half into the low half', () => {
    expect(javaSpreadHash('ANIM_RUN_1')).toBe(1656547247 ^ (1656547247 >>> 16));
    expect(javaSpreadHash('polygenelubricants')).toBe(-2147483648 ^ 0x8000);
  });
});

/** Keys in insertion order and the JVM's iteration order of a HashMap filled with them. */
const CASES: Record<string, [string[], string[]]> = {
  'fofu frames': [
    ['ANIM_RUN_1', 'ANIM_RUN_2', 'ANIM_RUN_3', 'ANIM_RUN_4', 'ANIM_IDLE_1', 'ANIM_IDLE_2'],
    ['ANIM_RUN_1', 'ANIM_IDLE_2', 'ANIM_IDLE_1', 'ANIM_RUN_2', 'ANIM_RUN_3', 'ANIM_RUN_4'],
  ],
  'thirty frames: the table grows twice': [
    Array.from({ length: 30 }, (_, i) => `ANIM_WALK_${i + 1}`),
    [25, 24, 23, 22, 29, 28, 27, 26, 21, 20, 5, 4, 7, 6, 1, 3, 2, 19, 14, 13, 12, 11, 18, 17, 16, 15, 9, 10, 8, 30].map((n) => `ANIM_WALK_${n}`),
  ],
  'a crowded bucket below capacity 64 resizes the table': [
    ['ANIM_C_0', 'ANIM_C_10', 'ANIM_C_21', 'ANIM_C_32', 'ANIM_C_43', 'ANIM_C_54', 'ANIM_C_65', 'ANIM_C_76', 'ANIM_C_87', 'ANIM_C_98'],
    ['ANIM_C_0', 'ANIM_C_21', 'ANIM_C_43', 'ANIM_C_65', 'ANIM_C_87', 'ANIM_C_10', 'ANIM_C_32', 'ANIM_C_54', 'ANIM_C_76', 'ANIM_C_98'],
  ],
  'a tree bin moves its root to the front': [
    ['ANIM_T_0', 'ANIM_T_819', 'ANIM_T_918', 'ANIM_T_1060', 'ANIM_T_1082', 'ANIM_T_1181', 'ANIM_T_1280', 'ANIM_T_2051', 'ANIM_T_2073', 'ANIM_T_2095', 'ANIM_T_2150', 'ANIM_T_2172'],
    ['ANIM_T_2051', 'ANIM_T_0', 'ANIM_T_819', 'ANIM_T_918', 'ANIM_T_1060', 'ANIM_T_1082', 'ANIM_T_1181', 'ANIM_T_1280', 'ANIM_T_2073', 'ANIM_T_2095', 'ANIM_T_2150', 'ANIM_T_2172'],
  ],
  'equal hash codes below treeification': [
    ['AaAa', 'BBBB', 'AaBB', 'BBAa', 'AaAaAa', 'BBBBBB', 'AaBBAa', 'BBAaBB', 'AaAaBB', 'BBBBAa', 'AaBBBB', 'BBAaAa'],
    ['AaAaAa', 'BBBBBB', 'AaBBAa', 'BBAaBB', 'AaAaBB', 'BBBBAa', 'AaBBBB', 'BBAaAa', 'AaAa', 'BBBB', 'AaBB', 'BBAa'],
  ],
  'equal hash codes in a tree bin, ordered by compareTo': [
    ['ANIM_BBAaBBAa_1', 'ANIM_AaAaBBBB_1', 'ANIM_AaAaAaAa_1', 'ANIM_BBAaAaBB_1', 'ANIM_AaBBBBBB_1', 'ANIM_BBBBAaAa_1', 'ANIM_BBBBBBAa_1', 'ANIM_AaBBAaBB_1',
      'ANIM_BBAaAaAa_1', 'ANIM_BBBBBBBB_1', 'ANIM_AaBBBBAa_1', 'ANIM_BBBBAaBB_1', 'ANIM_AaBBAaAa_1', 'ANIM_BBAaBBBB_1', 'ANIM_AaAaAaBB_1', 'ANIM_AaAaBBAa_1'],
    ['ANIM_BBAaAaBB_1', 'ANIM_BBAaBBAa_1', 'ANIM_BBAaBBBB_1', 'ANIM_AaAaBBBB_1', 'ANIM_AaAaAaAa_1', 'ANIM_AaAaAaBB_1', 'ANIM_AaAaBBAa_1', 'ANIM_AaBBBBBB_1',
      'ANIM_BBBBAaAa_1', 'ANIM_BBBBBBAa_1', 'ANIM_BBBBAaBB_1', 'ANIM_AaBBAaBB_1', 'ANIM_AaBBAaAa_1', 'ANIM_BBAaAaAa_1', 'ANIM_BBBBBBBB_1', 'ANIM_AaBBBBAa_1'],
  ],
};

describe('hashMapOrder (orders recorded from a JVM)', () => {
  it.each(Object.entries(CASES))('%s', (_, [keys, expected]) => {
    expect(hashMapOrder(keys)).toEqual(expected);
  });

  it('keeps the first place of a key put twice, and handles no keys', () => {
    expect(hashMapOrder(['ANIM_RUN_2', 'ANIM_RUN_1', 'ANIM_RUN_2'])).toEqual(hashMapOrder(['ANIM_RUN_2', 'ANIM_RUN_1']));
    expect(hashMapOrder([])).toEqual([]);
  });
});

const hasJava = spawnSync('javac', ['-version']).status === 0 && spawnSync('java', ['-version']).status === 0;

describe.skipIf(!hasJava)('hashMapOrder against a live JVM', () => {
  const dir = mkdtempSync(join(tmpdir(), 'adl-hashorder-'));
  afterAll(() => rmSync(dir, { recursive: true, force: true }));
  const run = (mode: string[], sets: string[][]): string[][] => {
    const out = execFileSync('java', ['-cp', dir, 'HashOrder', ...mode], {
      input: sets.map((s) => s.join('\n')).join('\n\n') + '\n', maxBuffer: 1 << 26,
    }).toString();
    return out.replace(/\n$/, '').split('\n\n').map((b) => (b === '' ? [] : b.split('\n')));
  };

  it('compiles the probe', () => {
    execFileSync('javac', ['-d', dir, join(import.meta.dirname, 'jvm', 'HashOrder.java')]);
  });

  it('matches on random frame names, crowded buckets and equal hash codes', () => {
    const rnd = prng(20240601);
    const sets: string[][] = [];
    for (let t = 0; t < 150; t++) {
      const s: string[] = [];
      const n = 1 + rnd(250);
      for (let i = 0; i < n; i++) {
        let name = 'ANIM_';
        for (let j = 0, len = 1 + rnd(10); j < len; j++) name += String.fromCharCode(65 + rnd(26));
        s.push(`${name}_${1 + rnd(24)}`);
      }
      sets.push(s);
    }
    for (let t = 0; t < 40; t++) {
      // Keys sharing their low hash bits, so buckets fill up, split and turn into trees.
      const mask = [15, 63, 255, 1023][t % 4]!;
      const s: string[] = [];
      for (let i = 0; s.length < 9 + t; i++) {
        const k = `ANIM_K${t}_${i}`;
        if ((javaSpreadHash(k) & mask) === (t & mask)) s.push(k);
      }
      for (let i = 0, n = rnd(200); i < n; i++) s.splice(rnd(s.length + 1), 0, `ANIM_F_${rnd(5000)}`);
      for (let m = 0; m < 64; m += 1 + rnd(4)) {
        let k = 'ANIM_';
        for (let b = 0; b < 6; b++) k += (m >> b) & 1 ? 'BB' : 'Aa';
        s.splice(rnd(s.length + 1), 0, k);
      }
      sets.push(s);
    }
    const jvm = run([], sets);
    sets.forEach((s, i) => expect(hashMapOrder(s), `set ${i}`).toEqual(jvm[i]));
  });

  it('matches String.hashCode on random UTF-16 text', () => {
    const rnd = prng(7);
    const keys = Array.from({ length: 200 }, () => {
      let s = 'K';
      for (let i = 0, n = rnd(30); i < n; i++) s += String.fromCharCode(rnd(3) === 0 ? 0x20 + rnd(0xd700) : 0x21 + rnd(90));
      return s;
    });
    const jvm = run(['--hash'], [keys])[0]!.map((line) => Number(line.slice(line.lastIndexOf('\t') + 1)));
    expect(keys.map(javaStringHash)).toEqual(jvm);
  });
});
