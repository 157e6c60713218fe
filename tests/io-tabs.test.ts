import { describe, expect, it } from 'vitest';
import { readFallbacks, removeFallback, writeFallback, type FallbackRecord } from '../src/io/fallback.ts';
import { buildSessionRecord, withTextCopy } from '../src/io/session.ts';
import { claimTab, liveTabIds, type Locks } from '../src/io/tabs.ts';

/** Web Locks as one browser holds them across tabs: a held name is refused to everyone else. */
class FakeLocks implements Locks {
  held = new Set<string>();
  async request(name: string, options: { ifAvailable?: boolean; signal?: AbortSignal }, cb: (lock: unknown) => unknown) {
    if (this.held.has(name)) {
      if (options.signal) throw new DOMException('timed out', 'AbortError');
      return cb(null);
    }
    this.held.add(name);
    void cb({ name });
    return undefined;
  }
  async query() { return { held: [...this.held].map((name) => ({ name })) }; }
}

class MemoryStorage {
  map = new Map<string, string>();
  get length() { return this.map.size; }
  key(i: number) { return [...this.map.keys()][i] ?? null; }
  getItem(k: string) { return this.map.get(k) ?? null; }
  setItem(k: string, v: string) { this.map.set(k, v); }
  removeItem(k: string) { this.map.delete(k); }
}

describe('claimTab', () => {
  it('keeps the id in sessionStorage across reloads, and gives a duplicated tab a new one', async () => {
    const locks = new FakeLocks();
    let n = 0;
    const session = new MemoryStorage();
    const first = await claimTab({ session, locks, newId: () => `id${++n}` });
    expect(first).toEqual({ id: 'id1', reused: false });
    expect(await liveTabIds(locks)).toEqual(new Set(['id1']));
    // A duplicate copies sessionStorage while the first still holds the lock.
    const dup = await claimTab({ session: new MemoryStorage(), locks, newId: () => `id${++n}` });
    expect(dup.id).toBe('id2');
    const copied = new MemoryStorage();
    copied.setItem('adl-studio-tab', 'id1');
    expect(await claimTab({ session: copied, locks, newId: () => `id${++n}` })).toEqual({ id: 'id3', reused: false });
    // After the first page went (its lock released), its reload finds its id again.
    locks.held.delete('adl-studio-session:id1');
    expect(await claimTab({ session, locks, newId: () => `id${++n}` })).toEqual({ id: 'id1', reused: true });
  });
});

describe('the fallback copy', () => {
  const fb: FallbackRecord = { key: 'tab:a', revision: 5, savedAt: 9, fileName: 'x.properties', text: 'NEW', lastSavedText: null, autosaveFailed: true };

  it('round-trips through localStorage and is removed by key', () => {
    const store = new MemoryStorage();
    expect(writeFallback(fb, store)).toBe(true);
    store.setItem('adl-studio-fallback:bad', '{not json');
    expect([...readFallbacks(store).values()]).toEqual([fb]);
    removeFallback('tab:a', store);
    expect(readFallbacks(store).size).toBe(0);
  });

  it('wins over the IndexedDB record only when its revision is higher', () => {
    const rec = { ...buildSessionRecord({ fileName: 'x.properties', text: 'OLD', images: [], history: null, view: { view: null, zoom: 2 }, lastSavedText: null }), revision: 4 };
    const merged = withTextCopy(rec, fb);
    expect(merged.newer).toBe(true);
    expect(merged.record?.text).toBe('NEW');
    expect(merged.record?.view.zoom).toBe(2);
    expect(withTextCopy({ ...rec, revision: 5 }, fb)).toEqual({ record: { ...rec, revision: 5 }, newer: false });
    // No IndexedDB record at all (storage full from the start): the copy alone comes back.
    expect(withTextCopy(null, fb).record?.text).toBe('NEW');
  });
});
