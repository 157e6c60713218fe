// withEntry: a map with one value replaced reads exactly like a copy with set(), layer on layer.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { withEntry } from '../src/adl/model/overlay-map.ts';

/** Everything a reader can see of a map. */
function seen(m: ReadonlyMap<string, number>, probes: string[]) {
  const each: [string, number][] = [];
  m.forEach((v, k) => each.push([k, v]));
  return {
    size: m.size, entries: [...m], spread: [...m.entries()], keys: [...m.keys()], values: [...m.values()], each,
    gets: probes.map((k) => [m.get(k), m.has(k)]), copy: [...new Map(m)],
  };
}

describe('withEntry', () => {
  it('matches a copy with set() after any sequence of replacements, in order and by lookup', () => {
    const key = fc.constantFrom('A', 'B', 'C', 'D', 'E', 'F', 'G', 'H');
    fc.assert(fc.property(fc.uniqueArray(key, { minLength: 1 }), fc.array(fc.tuple(key, fc.integer()), { maxLength: 30 }), (keys, writes) => {
      let real = new Map(keys.map((k, i) => [k, i]));
      let layered: ReadonlyMap<string, number> = new Map(real);
      for (const [k, v] of writes) {
        real = new Map(real).set(k, v);
        layered = withEntry(layered, k, v);
        expect(seen(layered, ['A', 'E', 'H', 'Z'])).toEqual(seen(real, ['A', 'E', 'H', 'Z']));
        expect(new Map(layered)).toEqual(real);
      }
    }), { numRuns: 300 });
  });

  it('matches a copy with set() when more keys are replaced than a layer holds (the plain copy)', () => {
    const key = fc.integer({ min: 0, max: 39 }).map((i) => `K${i}`);
    fc.assert(fc.property(fc.array(fc.tuple(key, fc.integer()), { minLength: 1, maxLength: 80 }), (writes) => {
      let real = new Map(Array.from({ length: 40 }, (_, i) => [`K${i}`, -i]));
      let layered: ReadonlyMap<string, number> = new Map(real);
      for (const [k, v] of writes) {
        real = new Map(real).set(k, v);
        layered = withEntry(layered, k, v);
      }
      expect(seen(layered, ['K0', 'K7', 'K39', 'Z'])).toEqual(seen(real, ['K0', 'K7', 'K39', 'Z']));
    }), { numRuns: 200 });
  });

  it('replaces one key again and again without copying the map (a drag move after move)', () => {
    const base = new Map(Array.from({ length: 5000 }, (_, i) => [`K${i}`, i]));
    let m: ReadonlyMap<string, number> = base;
    for (let i = 0; i < 1000; i++) m = withEntry(m, 'K2500', i);
    expect(Object.getPrototypeOf(m)).not.toBe(Map.prototype);
    expect(m.get('K2500')).toBe(999);
    expect(m.get('K2501')).toBe(2501);
    expect([...m.values()][2500]).toBe(999);
    expect(m.size).toBe(5000);
  });

  it('leaves the map it was made from as it was, and refuses writes (at compile time, and at run time from untyped code)', () => {
    const base = new Map([['A', 1], ['B', 2]]);
    const next = withEntry(base, 'B', 3);
    expect([...base]).toEqual([['A', 1], ['B', 2]]);
    expect([...next]).toEqual([['A', 1], ['B', 3]]);
    // @ts-expect-error a model's map is a ReadonlyMap: writing to it does not compile
    expect(() => next.set('C', 4)).toThrow(TypeError);
    // @ts-expect-error as above
    expect(() => next.delete('A')).toThrow(TypeError);
    // @ts-expect-error as above
    expect(() => next.clear()).toThrow(TypeError);
    expect(next).toBeInstanceOf(Map);
  });
});
