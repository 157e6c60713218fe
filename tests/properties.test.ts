// Layer one (ADL-ENGINE.md §1): the text as java.util.Properties.load reads it, with exact spans.
import { describe, expect, it } from 'vitest';
import { parseProperties } from '../src/adl/index.ts';

/** key, value, keySpan from/to, valueSpan from/to */
type Row = [string, string, number, number, number, number];

function entries(text: string): Row[] {
  return parseProperties(text).entries.map((e) => [e.key, e.value, e.keySpan.from, e.keySpan.to, e.valueSpan.from, e.valueSpan.to]);
}

function check(cases: [string, string, Row[]][]) {
  it.each(cases)('%s', (_name, text, expected) => {
    const result = parseProperties(text);
    expect(result.errors).toEqual([]);
    expect(entries(text)).toEqual(expected);
  });
}

describe('line ends: \\n, \\r and \\r\\n', () => {
  check([
    ['LF', 'a=1\nb=2', [['a', '1', 0, 1, 2, 3], ['b', '2', 4, 5, 6, 7]]],
    ['CR', 'a=1\rb=2', [['a', '1', 0, 1, 2, 3], ['b', '2', 4, 5, 6, 7]]],
    ['CRLF', 'a=1\r\nb=2', [['a', '1', 0, 1, 2, 3], ['b', '2', 5, 6, 7, 8]]],
    ['mixed, with a trailing CR', 'a=1\n\r\nb=2\r', [['a', '1', 0, 1, 2, 3], ['b', '2', 6, 7, 8, 9]]],
    ['LF CR is two line ends', 'a=1\n\rb=2', [['a', '1', 0, 1, 2, 3], ['b', '2', 5, 6, 7, 8]]],
  ]);
});

describe('blank and comment lines', () => {
  check([
    ['blank lines of whitespace are skipped', '\n  \n\t\f\nk=v', [['k', 'v', 7, 8, 9, 10]]],
    ['# comment', '# c\nk=v', [['k', 'v', 4, 5, 6, 7]]],
    ['! and # after leading whitespace', '  ! c\r\n\t# d\rk=v', [['k', 'v', 12, 13, 14, 15]]],
    ['# after a value is part of it', 'k=v # not a comment', [['k', 'v # not a comment', 0, 1, 2, 19]]],
    ['# inside a key is part of it', 'k#=v', [['k#', 'v', 0, 2, 3, 4]]],
    ['a # line reached by continuation is value', 'k=a\\\n#b', [['k', 'a#b', 0, 1, 2, 7]]],
    ['a ! line with indentation reached by continuation', 'k=a;\\\n   ! b', [['k', 'a;! b', 0, 1, 2, 12]]],
    ['a comment line never continues', '# c\\\nk=v', [['k', 'v', 5, 6, 7, 8]]],
    ['a \\-only line followed by a # line: the # line is a comment', '\\\n# c\nk=v', [['k', 'v', 6, 7, 8, 9]]],
    ['a \\-only line followed by an entry continues into it', '\\\n  x=1', [['x', '1', 4, 5, 6, 7]]],
  ]);

  it('records comment spans without the line end', () => {
    expect(parseProperties('  ! c\r\n\t# d\rk=v\n#').comments).toEqual([{ from: 2, to: 5 }, { from: 8, to: 11 }, { from: 16, to: 17 }]);
  });
});

describe('continuations', () => {
  check([
    ['odd backslashes (1) continue', 'k=a\\\nb', [['k', 'ab', 0, 1, 2, 6]]],
    ['even backslashes (2) do not', 'k=a\\\\\nb=c', [['k', 'a\\', 0, 1, 2, 5], ['b', 'c', 6, 7, 8, 9]]],
    ['odd backslashes (3) continue, keeping one', 'k=a\\\\\\\nb', [['k', 'a\\b', 0, 1, 2, 8]]],
    ['the next line\'s leading whitespace is skipped', 'k=a\\\n \t\fb', [['k', 'ab', 0, 1, 2, 9]]],
    ['a blank next line ends it', 'k=a\\\n\nb=c', [['k', 'a', 0, 1, 2, 3], ['b', 'c', 6, 7, 8, 9]]],
    ['a whitespace-only next line ends it', 'k=a\\\n  \nb=c', [['k', 'a', 0, 1, 2, 3], ['b', 'c', 8, 9, 10, 11]]],
    ['\\r\\n after a continuation is one line end', 'k=a\\\r\nb', [['k', 'ab', 0, 1, 2, 7]]],
    ['\\r after a continuation', 'k=a\\\rb', [['k', 'ab', 0, 1, 2, 6]]],
    ['\\r then \\r\\n: the second is a blank line', 'k=a\\\r\r\nb', [['k', 'a', 0, 1, 2, 3], ['b', '', 7, 8, 8, 8]]],
    ['several continuations', 'k=a;\\\n  b;\\\r\n  c', [['k', 'a;b;c', 0, 1, 2, 16]]],
    ['a continuation inside the key', 'ke\\\n  y=v', [['key', 'v', 0, 7, 8, 9]]],
    ['at end of input, the backslash is dropped', 'k=a\\', [['k', 'a', 0, 1, 2, 3]]],
    ['at end of input after a newline', 'k=a\\\n', [['k', 'a', 0, 1, 2, 3]]],
    ['at end of input after whitespace', 'k=a\\\n   ', [['k', 'a', 0, 1, 2, 3]]],
    ['two backslashes at end of input are one', 'k=a\\\\', [['k', 'a\\', 0, 1, 2, 5]]],
    ['a lone backslash is an entry with an empty key', '\\', [['', '', 0, 0, 0, 0]]],
  ]);

  it('entry spans run from the first character to the last, a final backslash included', () => {
    const spans = (t: string) => parseProperties(t).entries.map((e) => t.slice(e.span.from, e.span.to));
    expect(spans('  k=a;\\\n  b\nx=1\\')).toEqual(['k=a;\\\n  b', 'x=1\\']);
    expect(spans('\\\n  x=1')).toEqual(['x=1']);
  });
});

describe('keys and separators', () => {
  check([
    ['KEY=v', 'KEY=v', [['KEY', 'v', 0, 3, 4, 5]]],
    ['KEY: v', 'KEY: v', [['KEY', 'v', 0, 3, 5, 6]]],
    ['KEY v', 'KEY v', [['KEY', 'v', 0, 3, 4, 5]]],
    ['KEY = v', 'KEY = v', [['KEY', 'v', 0, 3, 6, 7]]],
    ['tabs and form feeds around =', 'KEY\t=\f v', [['KEY', 'v', 0, 3, 7, 8]]],
    ['leading whitespace before the key', ' \tKEY=v', [['KEY', 'v', 2, 5, 6, 7]]],
    ['only one separator is taken (==)', 'KEY==v', [['KEY', '=v', 0, 3, 4, 6]]],
    ['only one separator is taken (:=)', 'KEY:=v', [['KEY', '=v', 0, 3, 4, 6]]],
    ['whitespace then = then whitespace then =', 'KEY = = v', [['KEY', '= v', 0, 3, 6, 9]]],
    ['a key alone', 'KEY', [['KEY', '', 0, 3, 3, 3]]],
    ['a key and separator alone', 'KEY=', [['KEY', '', 0, 3, 4, 4]]],
    ['a key and trailing whitespace', 'KEY  ', [['KEY', '', 0, 3, 5, 5]]],
    ['escaped = in a key', 'a\\=b=c', [['a=b', 'c', 0, 4, 5, 6]]],
    ['escaped space in a key', 'a\\ b c', [['a b', 'c', 0, 4, 5, 6]]],
    ['escaped : in a key', 'a\\:b', [['a:b', '', 0, 4, 4, 4]]],
    ['an escaped backslash before = does not escape it', 'a\\\\=b', [['a\\', 'b', 0, 3, 4, 5]]],
    ['empty key with =', '=v', [['', 'v', 0, 0, 1, 2]]],
    ['empty key with : after whitespace', ' :v', [['', 'v', 1, 1, 2, 3]]],
  ]);
});

describe('escapes', () => {
  check([
    ['\\t \\n \\r \\f', 'k=\\t\\n\\r\\f', [['k', '\t\n\r\f', 0, 1, 2, 10]]],
    ['\\uXXXX, both cases of hex', 'k=\\u0041\\u00e9\\u00E9', [['k', 'Aéé', 0, 1, 2, 20]]],
    ['\\c for any other c is c', 'k=\\q\\ \\#\\\\\\=', [['k', 'q #\\=', 0, 1, 2, 12]]],
    ['escapes in a key', 'k\\u0041\\t=v', [['kA\t', 'v', 0, 9, 10, 11]]],
    ['trailing whitespace of a value is kept', 'k=v  \t', [['k', 'v  \t', 0, 1, 2, 6]]],
    ['leading whitespace of a value is not', 'k=  \tv', [['k', 'v', 0, 1, 5, 6]]],
    ['escaped leading space is kept', 'k=\\  v', [['k', '  v', 0, 1, 2, 6]]],
    ['a \\u escape split by a continuation', 'k=\\u00\\\n  41', [['k', 'A', 0, 1, 2, 12]]],
  ]);

  it.each([
    ['too few digits', 'k=\\u12', 2, 6],
    ['nothing after \\u', 'k=\\u', 2, 4],
    ['a non-hex digit', 'k=\\uGHIJ', 2, 8],
    ['a non-hex fourth digit', 'k=\\u004x;more', 2, 8],
    ['in a key', 'a\\u12=v', 1, 5],
    ['on a later line', 'a=1\nb=x\\u1\nc=2', 7, 10],
  ])('malformed \\u: %s is an error with its exact range', (_name, text, from, to) => {
    const { errors, entries: list } = parseProperties(text);
    expect(errors).toHaveLength(1);
    expect(errors[0]).toMatchObject({ code: 'bad-unicode-escape', span: { from, to } });
    expect(errors[0]!.message).toMatch(/four hex digits/);
    expect(list.length).toBeGreaterThan(0); // the rest is still read
  });
});

describe('duplicates', () => {
  it('the last key wins, every entry is kept in order', () => {
    const r = parseProperties('k=1\nK=x\nk=2');
    expect(r.map.get('k')!.value).toBe('2');
    expect(r.map.get('k')!.index).toBe(2);
    expect(r.entries.map((e) => e.value)).toEqual(['1', 'x', '2']);
    expect(r.map.size).toBe(2);
  });
});

describe('TextMap maps decoded characters back to the source', () => {
  /** [text, 'key' | 'value', decoded index, start, end] */
  it.each([
    ['plain', 'k=abc', 'value', 1, 3, 4],
    ['past an escape', 'k=\\tb', 'value', 1, 4, 5],
    ['the escape itself', 'k=\\tb', 'value', 0, 2, 4],
    ['a \\u escape', 'k=\\u0041b', 'value', 0, 2, 8],
    ['past a \\u escape', 'k=\\u0041b', 'value', 1, 8, 9],
    ['across a continuation', 'k=a\\\n   b', 'value', 1, 8, 9],
    ['across a CRLF continuation', 'k=a\\\r\n\tb', 'value', 1, 7, 8],
    ['before a continuation', 'k=a\\\n   b', 'value', 0, 2, 3],
    ['the end of the value', 'k=a\\\n   b', 'value', 2, 9, 9],
    ['a key through an escape', 'a\\ b=c', 'key', 2, 3, 4],
    ['a \\u split by a continuation', 'k=\\u00\\\n  41x', 'value', 1, 12, 13],
  ] as const)('%s', (_name, text, which, i, start, end) => {
    const e = parseProperties(text).entries[0]!;
    const map = which === 'key' ? e.keyMap : e.valueMap;
    expect([map.start(i), map.end(i)]).toEqual([start, end]);
  });

  it('span() of a decoded range covers its source text', () => {
    const text = 'k=HEAD 1,1;\\\n    TORSO\\u0020 0,1';
    const e = parseProperties(text).entries[0]!;
    expect(e.value).toBe('HEAD 1,1;TORSO  0,1');
    const i = e.value.indexOf('TORSO');
    const s = e.valueMap.span(i, i + 6);
    expect(text.slice(s.from, s.to)).toBe('TORSO\\u0020');
    const empty = e.valueMap.span(i, i);
    expect(empty).toEqual({ from: 17, to: 17 });
  });
});
