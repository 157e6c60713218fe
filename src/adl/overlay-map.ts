// A map that is another map with one key's value replaced, without copying it. A drag step
// changes one entry of a 5,000-entry table on every move, and the copy was a large object that
// lived until the next full garbage collection. Reads see through to the base; every DEPTH layers
// the next one is a plain copy, so a read never walks far. Read-only, like every map of a loaded
// model: set, delete and clear throw.

const DEPTH = 8;

class OverlayMap<K, V> extends Map<K, V> {
  constructor(
    private readonly base: ReadonlyMap<K, V>,
    private readonly key: K,
    private readonly value: V,
    readonly depth: number,
  ) {
    super();
  }

  override get size(): number {
    return this.base.size;
  }

  override get(k: K): V | undefined {
    return k === this.key ? this.value : this.base.get(k);
  }

  override has(k: K): boolean {
    return this.base.has(k);
  }

  override forEach(fn: (value: V, key: K, map: Map<K, V>) => void, thisArg?: unknown): void {
    this.base.forEach((v, k) => fn.call(thisArg, k === this.key ? this.value : v, k, this));
  }

  override *entries(): MapIterator<[K, V]> {
    for (const [k, v] of this.base) yield [k, k === this.key ? this.value : v];
  }

  override *keys(): MapIterator<K> {
    yield* this.base.keys();
  }

  override *values(): MapIterator<V> {
    for (const [, v] of this.entries()) yield v;
  }

  override [Symbol.iterator](): MapIterator<[K, V]> {
    return this.entries();
  }

  override set(): this {
    throw new TypeError('a loaded model is read-only');
  }

  override delete(): boolean {
    throw new TypeError('a loaded model is read-only');
  }

  override clear(): void {
    throw new TypeError('a loaded model is read-only');
  }
}

/**
 * `base` with `key` set to `value`: the same entries in the same order as a copy with set() would
 * have. A key `base` lacks gives a plain copy (it would go last).
 */
export function withEntry<K, V>(base: ReadonlyMap<K, V>, key: K, value: V): Map<K, V> {
  const depth = base instanceof OverlayMap ? base.depth + 1 : 1;
  if (depth < DEPTH && base.has(key) && typeof key === 'string') return new OverlayMap(base, key, value, depth);
  const out = new Map<K, V>();
  base.forEach((v, k) => out.set(k, v));
  return out.set(key, value);
}
