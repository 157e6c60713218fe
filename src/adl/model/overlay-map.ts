// A map that is another map with a few keys' values replaced, without copying it (a drag step's
// copy of a large table was garbage for the old generation: bench/NOTES.md). Every layer reads one plain map (the root) and
// its own few replaced values: a lookup is two, iteration walks the root once, and a layer keeps
// no older layer alive. Past LIMIT distinct replaced keys the next map is a plain copy. Read-only,
// like every map of a loaded model: set, delete and clear throw.

const LIMIT = 16;

class OverlayMap<K, V> extends Map<K, V> {
  constructor(
    readonly root: ReadonlyMap<K, V>,
    readonly replaced: ReadonlyMap<K, V>,
  ) {
    super();
  }

  override get size(): number {
    return this.root.size;
  }

  override get(k: K): V | undefined {
    return this.replaced.has(k) ? this.replaced.get(k) : this.root.get(k);
  }

  override has(k: K): boolean {
    return this.root.has(k);
  }

  override forEach(fn: (value: V, key: K, map: Map<K, V>) => void, thisArg?: unknown): void {
    const r = this.replaced;
    this.root.forEach((v, k) => fn.call(thisArg, r.has(k) ? r.get(k)! : v, k, this));
  }

  override *entries(): MapIterator<[K, V]> {
    const r = this.replaced;
    for (const [k, v] of this.root) yield [k, r.has(k) ? r.get(k)! : v];
  }

  override keys(): MapIterator<K> {
    return this.root.keys();
  }

  override *values(): MapIterator<V> {
    const r = this.replaced;
    for (const [k, v] of this.root) yield r.has(k) ? r.get(k)! : v;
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
export function withEntry<K, V>(base: ReadonlyMap<K, V>, key: K, value: V): ReadonlyMap<K, V> {
  if (base.has(key) && typeof key === 'string') {
    if (!(base instanceof OverlayMap)) return new OverlayMap(base, new Map([[key, value]]));
    const o = base as OverlayMap<K, V>;
    if (o.replaced.size < LIMIT || o.replaced.has(key)) return new OverlayMap(o.root, new Map(o.replaced).set(key, value));
  }
  const out = new Map<K, V>();
  base.forEach((v, k) => out.set(k, v));
  return out.set(key, value);
}
