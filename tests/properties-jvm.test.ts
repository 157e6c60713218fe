// parseProperties against what a real JVM's Properties.load made of the same texts
// (recorded once into the fixture by scripts/record-jvm-properties.ts; no JVM needed here).
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseProperties } from '../src/adl/index.ts';

interface JvmCase {
  text: string;
  props?: Record<string, string>;
  error?: string;
}

const fixture = JSON.parse(readFileSync(new URL('./fixtures/properties-jvm.json', import.meta.url), 'utf8')) as { cases: JvmCase[] };

describe('parseProperties matches java.util.Properties.load', () => {
  it('has a corpus with both loads and failures', () => {
    expect(fixture.cases.length).toBeGreaterThan(300);
    expect(fixture.cases.some((c) => c.error !== undefined)).toBe(true);
    expect(fixture.cases.filter((c) => c.props !== undefined).length).toBeGreaterThan(200);
  });

  it.each(fixture.cases.map((c, i) => [i, JSON.stringify(c.text).slice(0, 60), c] as const))('case %i %s', (_i, _label, c) => {
    const result = parseProperties(c.text);
    if (c.error !== undefined) {
      expect(result.errors.length, 'the JVM throws on a malformed \\u escape').toBeGreaterThan(0);
      return;
    }
    expect(result.errors).toEqual([]);
    expect(Object.fromEntries([...result.map].map(([k, e]) => [k, e.value]))).toEqual(c.props);
  });

  it('covers the tricky shapes', () => {
    const texts = fixture.cases.map((c) => c.text);
    const has = (re: RegExp) => texts.filter((t) => re.test(t)).length;
    expect(has(/\r(?!\n)/)).toBeGreaterThan(20);
    expect(has(/\r\n/)).toBeGreaterThan(20);
    expect(has(/(^|[^\\])(\\\\)*\\$/)).toBeGreaterThan(10); // continuation at end of input
    expect(has(/\\u/)).toBeGreaterThan(50);
    expect(has(/\\(\r\n|\r|\n)[ \t\f]*[#!]/)).toBeGreaterThan(10); // comment-looking line after a continuation
    expect(has(/[ \t\f][=:]|[=:][ \t\f]/)).toBeGreaterThan(50);
    expect(has(/\f/)).toBeGreaterThan(10);
  });
});
