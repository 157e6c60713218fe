import { describe, expect, it } from 'vitest';
import { applyChanges, diffTexts, lineEnding, mapOffset, normalizeChanges } from '../src/adl/index.ts';

describe('text changes', () => {
  it('applies sorted or unsorted changes against the original offsets', () => {
    expect(applyChanges('HEAD 1,1;TORSO 2,2', [{ from: 15, to: 16, insert: '-7' }, { from: 5, to: 6, insert: '10' }])).toBe('HEAD 10,1;TORSO -7,2');
    expect(applyChanges('abc', [])).toBe('abc');
    expect(applyChanges('abc', [{ from: 3, to: 3, insert: 'd' }, { from: 0, to: 1, insert: '' }])).toBe('bcd');
  });

  it('rejects overlapping changes and drops no-ops', () => {
    expect(() => normalizeChanges([{ from: 0, to: 2, insert: '' }, { from: 1, to: 3, insert: '' }])).toThrow(/overlapping/);
    expect(() => normalizeChanges([{ from: 1, to: 1, insert: 'a' }, { from: 1, to: 1, insert: 'b' }])).toThrow(/overlapping/);
    expect(normalizeChanges([{ from: 4, to: 4, insert: '' }, { from: 1, to: 2, insert: 'x' }])).toEqual([{ from: 1, to: 2, insert: 'x' }]);
  });

  it('maps offsets through the changes', () => {
    const changes = [{ from: 2, to: 4, insert: 'XYZ' }, { from: 6, to: 6, insert: '++' }];
    expect([0, 2, 3, 4, 5, 6, 7].map((p) => mapOffset(changes, p))).toEqual([0, 5, 5, 5, 6, 7, 10]);
    expect(mapOffset(changes, 6, true)).toBe(9);
  });

  it('diffTexts gives the one change from the current text to the next drag step', () => {
    const a = 'SKEL=HEAD 0,12;TORSO 0,6\n';
    const b = 'SKEL=HEAD 0,9;TORSO 0,6\n';
    expect(diffTexts(a, b)).toEqual([{ from: 12, to: 14, insert: '9' }]);
    expect(applyChanges(a, diffTexts(a, b))).toBe(b);
    expect(diffTexts(a, a)).toEqual([]);
    expect(applyChanges('aaa', diffTexts('aaa', 'aaaa'))).toBe('aaaa');
  });

  it('finds the file\'s line ending', () => {
    expect(['a\r\nb', 'a\nb\r\n', 'a\rb', 'ab'].map(lineEnding)).toEqual(['\r\n', '\n', '\r', '\n']);
  });
});
