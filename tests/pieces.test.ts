// Layer two (ADL-ENGINE.md §2): values split into pieces, pieces into name and typed input.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { floatToInt, parseProperties, splitPieces, toFloat32, type Piece } from '../src/adl/index.ts';
import { plainVectorName } from '../src/adl/index.ts';
import { checkVectorPiece } from '../src/adl/model/piece-checks.ts';

const KEY = 'K=';

function pieces(value: string): Piece[] {
  return splitPieces(parseProperties(KEY + value).entries[0]!);
}

/** The source text a span covers, with the `K=` prefix taken off the offsets. */
const at = (text: string, s: { from: number; to: number } | null) => (s ? text.slice(s.from, s.to) : null);

describe('splitting on ;', () => {
  it.each([
    ['one piece', 'A 1,1', ['A 1,1']],
    ['a trailing ; gives an empty piece', 'A 1,1;', ['A 1,1', '']],
    ['two ; in a row', 'A 1,1;;B 2,2', ['A 1,1', '', 'B 2,2']],
    ['no trimming', 'X; A 1,1 ; B', ['X', ' A 1,1 ', ' B']],
    ['an empty value is one empty piece', '', ['']],
    ['only ;', ';;', ['', '', '']],
  ])('%s', (_name, value, expected) => {
    expect(pieces(value).map((p) => p.text)).toEqual(expected);
  });

  it('piece spans and decoded ranges follow continuations', () => {
    const text = KEY + 'A 1,1;\\\n  B 2,2';
    const ps = splitPieces(parseProperties(text).entries[0]!);
    expect(ps.map((p) => at(text, p.span))).toEqual(['A 1,1', 'B 2,2']);
    expect(ps.map((p) => [p.from, p.to])).toEqual([[0, 5], [6, 11]]);
  });

  it('an empty piece is marked at the ; next to it', () => {
    const text = KEY + 'A 1,1;;B 2,2;';
    const ps = splitPieces(parseProperties(text).entries[0]!);
    expect(ps.map((p) => [p.mark.from, p.mark.to])).toEqual([[2, 7], [7, 8], [9, 14], [14, 15]]);
    const leading = KEY + ';A 1,1';
    expect(splitPieces(parseProperties(leading).entries[0]!)[0]!.mark).toEqual({ from: 2, to: 3 });
  });
});

describe('name and input: Kotlin split(Regex(" +")) keeping empty parts', () => {
  it.each([
    ['a bare name has no space', 'HEAD', 'HEAD', null, 'none'],
    ['a tab is not a separator: still a bare name', 'HEAD\t11,11', 'HEAD\t11,11', null, 'none'],
    ['name and ivec2', 'HEAD 11,11', 'HEAD', '11,11', 'ivec2'],
    ['a run of spaces is one separator', 'HEAD   11,11', 'HEAD', '11,11', 'ivec2'],
    ['a trailing space gives an empty string input', 'HEAD ', 'HEAD', '', 'string'],
    ['a leading space gives an empty name', ' TORSO 0,1', '', 'TORSO', 'string'],
    ['only the first two parts count', 'HEAD 11,11 12,12', 'HEAD', '11,11', 'ivec2'],
    ['a space inside a vector cuts it', 'HEAD 11, 11', 'HEAD', '11,', 'string'],
    ['spaces only', '  ', '', '', 'string'],
  ])('%s', (_name, value, name, input, kind) => {
    // After a first piece, so the properties layer does not skip leading whitespace.
    const p = pieces(`X;${value}`)[1];
    expect([p!.name, p!.input, p!.kind]).toEqual([name, input, kind]);
  });

  it('rest after a second run of spaces is marked (the engine ignores it)', () => {
    const text = KEY + 'HEAD 11,11  extra words';
    const [p] = splitPieces(parseProperties(text).entries[0]!);
    expect(at(text, p!.restSpan)).toBe('extra words');
    expect(pieces('HEAD 11,11  ')[0]!.restSpan).toBeNull();
  });

  it('name, input and component spans are exact', () => {
    const text = KEY + 'X 0,0;ARM_L  -7,23';
    const p = splitPieces(parseProperties(text).entries[0]!)[1]!;
    expect([at(text, p.nameSpan), at(text, p.inputSpan), at(text, p.xSpan), at(text, p.ySpan)]).toEqual(['ARM_L', '-7,23', '-7', '23']);
    expect(p.nameSpan).toEqual({ from: 8, to: 13 });
    expect(p.inputSpan).toEqual({ from: 15, to: 20 });
  });

  it('spans map through escapes', () => {
    const text = KEY + 'HEAD\\u0020\\u0031,2';
    const [p] = splitPieces(parseProperties(text).entries[0]!);
    expect([p!.name, p!.input, p!.kind]).toEqual(['HEAD', '1,2', 'ivec2']);
    expect(at(text, p!.xSpan)).toBe('\\u0031');
  });
});

describe('input types', () => {
  it.each([
    ['11,11', 'ivec2', 11, 11],
    ['-7,23', 'ivec2', -7, 23],
    ['0,-999', 'ivec2', 0, -999],
    ['007,-0', 'ivec2', 7, 0],
    ['2147483647,-2147483648', 'ivec2', 2147483647, -2147483648],
    ['11,', 'string', NaN, NaN],
    ['+1,2', 'string', NaN, NaN],
    ['1,2,3', 'string', NaN, NaN],
    ['1.5,2', 'string', NaN, NaN],
    ['--1,2', 'string', NaN, NaN],
  ])('%s is %s', (input, kind, x, y) => {
    const [p] = pieces(`N ${input}`);
    expect(p!.kind).toBe(kind);
    expect([p!.x, p!.y]).toEqual([x, y]);
  });

  it.each([
    ['2', 'float', 2],
    ['0.15', 'float', Math.fround(0.15)],
    ['2.', 'float', 2],
    ['-1.5', 'float', -1.5],
    ['-0', 'float', -0],
    ['16777217', 'float', 16777216], // a Java float has 24 bits of mantissa
    ['.5', 'string', NaN],
    ['+1', 'string', NaN],
    ['1e3', 'string', NaN],
    ['1.2.3', 'string', NaN],
    ['-', 'string', NaN],
    ['SKELETON_STAND', 'string', NaN],
    ['0x10', 'string', NaN],
  ])('%s is %s', (input, kind, num) => {
    const [p] = pieces(`N ${input}`);
    expect(p!.kind).toBe(kind);
    expect(p!.num).toEqual(num);
  });

  it('ivec2 components go through toInt(): outside 32 bits they are NaN (the engine throws)', () => {
    expect(pieces('N 2147483648,0')[0]!.x).toBeNaN();
    expect(pieces('N 0,-2147483649')[0]!.y).toBeNaN();
    expect(pieces('N 99999999999999999999,1')[0]!.kind).toBe('ivec2');
  });

  it('ivec2 components are never -0 (Java ints have no sign of zero)', () => {
    const [p] = pieces('N -0,-00');
    expect(Object.is(p!.x, 0) && Object.is(p!.y, 0)).toBe(true);
  });
});

describe('Java number conversions', () => {
  it.each([
    [2.9, 2], [-2.9, -2], [-0.5, 0], [NaN, 0], [Infinity, 2147483647], [-Infinity, -2147483648], [1e12, 2147483647],
  ])('Float.toInt(%d) = %d', (f, i) => {
    expect(floatToInt(f)).toBe(i);
    expect(Object.is(floatToInt(f), -0)).toBe(false);
  });

  it('toFloat32 rounds to a Java float', () => {
    expect(toFloat32('0.1')).toBe(Math.fround(0.1));
    expect(toFloat32('0.1')).not.toBe(0.1);
    expect(toFloat32('1' + '0'.repeat(50))).toBe(Infinity);
  });
});

describe('the fast check of a plain move (plainVectorName)', () => {
  // Pieces built from the characters that matter: names, blanks, signs, digits, commas, numbers
  // at and past the int range, letters after numbers.
  const TOKENS = ['HEAD', 'arm_l', 'ALL', 'X', ' ', '  ', '\t', '-', '+', ',', '0', '7', '12', '2147483647', '2147483648', '-2147483648', '99999999999', 'x', '.', '\u00e9'];
  const soup = fc.array(fc.constantFrom(...TOKENS), { maxLength: 8 }).map((ts) => ts.join(''));
  // And pieces shaped like a move, each part right or just wrong.
  const num = fc.constantFrom('0', '7', '-12', '2147483647', '2147483648', '-2147483648', '-2147483649', '99999999999', '-', '', '+1', '1.5');
  const blank = fc.constantFrom('', ' ', '  ', '\t');
  const name = fc.constantFrom('HEAD', 'arm_l', 'ALL', 'X', '', '\u00e9', 'HE AD');
  const shaped = fc.tuple(name, blank, num, fc.constantFrom(',', '', ',,', ', '), num, blank).map((ps) => ps.join(''));
  const piece = fc.oneof(shaped, soup);

  it('names a piece only when the full check accepts it without a word, and names it the same', () => {
    fc.assert(fc.property(piece, (v) => {
      const fast = plainVectorName(v, 0, v.length);
      // After a first piece, so that the properties reader keeps the piece's leading blanks.
      const p = pieces('A 0,0;' + v)[1];
      const words: string[] = [];
      const ok = checkVectorPiece(p!, true, 'frame K', { add: (code) => void words.push(code) });
      if (fast !== null) {
        expect(ok, v).toBe(true);
        expect(words, v).toEqual([]);
        expect(fast, v).toBe(p!.name.toUpperCase());
      } else if (ok && words.length === 0 && /^[\x21-\x7e]+$/.test(p!.name)) {
        // Whatever the full check takes without a word, the fast one takes too (ASCII names).
        expect.unreachable(`the fast check refused ${JSON.stringify(v)}`);
      }
    }), { numRuns: 3000 });
  });
});
