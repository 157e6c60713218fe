// The text's last resort: a small record written synchronously to localStorage when the page is
// hidden or left (IndexedDB writes are asynchronous and a reload can cut them off), and whenever
// autosave fails (storage full). On start, whichever of it and the IndexedDB record has the higher
// revision wins. Images are not kept here: only what the artist typed.
import type { TextCopy } from './session.ts';

export const FALLBACK_PREFIX = 'adl-studio-fallback:';

/** The session's text copy (its revision: the higher of two copies is the newer), and whose it is. */
export interface FallbackRecord extends TextCopy {
  /** The session record's key (`tab:<id>`). */
  key: string;
  /** Autosave had failed when this was written: the edits are in no IndexedDB record. */
  autosaveFailed: boolean;
}

type Store = Pick<Storage, 'getItem' | 'setItem' | 'removeItem' | 'key' | 'length'>;

function local(): Store | null {
  try { return globalThis.localStorage ?? null; } catch { return null; }
}

/** Writes the record; false when localStorage refuses (full, disabled). */
export function writeFallback(record: FallbackRecord, store: Store | null = local()): boolean {
  if (!store) return false;
  try {
    store.setItem(FALLBACK_PREFIX + record.key, JSON.stringify(record));
    return true;
  } catch {
    return false;
  }
}

export function removeFallback(key: string, store: Store | null = local()): void {
  try { store?.removeItem(FALLBACK_PREFIX + key); } catch { /* nothing to do */ }
}

function parse(x: unknown): FallbackRecord | null {
  if (!x || typeof x !== 'object') return null;
  const r = x as Record<string, unknown>;
  const strOrNull = (v: unknown): v is string | null => v === null || typeof v === 'string';
  if (typeof r.key !== 'string' || typeof r.text !== 'string' || typeof r.revision !== 'number' || !strOrNull(r.fileName) || !strOrNull(r.lastSavedText)) return null;
  const out: FallbackRecord = {
    key: r.key, revision: r.revision, savedAt: typeof r.savedAt === 'number' ? r.savedAt : 0, fileName: r.fileName, text: r.text,
    lastSavedText: r.lastSavedText, autosaveFailed: r.autosaveFailed === true,
  };
  if (r.lineEnding === '\n' || r.lineEnding === '\r\n' || r.lineEnding === '\r') out.lineEnding = r.lineEnding;
  return out;
}

/** Every fallback record stored, by session key. */
export function readFallbacks(store: Store | null = local()): Map<string, FallbackRecord> {
  const out = new Map<string, FallbackRecord>();
  if (!store) return out;
  try {
    for (let i = 0; i < store.length; i++) {
      const k = store.key(i);
      if (!k?.startsWith(FALLBACK_PREFIX)) continue;
      let r: FallbackRecord | null = null;
      try { r = parse(JSON.parse(store.getItem(k) ?? '')); } catch { r = null; }
      if (r && FALLBACK_PREFIX + r.key === k) out.set(r.key, r);
    }
  } catch { /* unavailable */ }
  return out;
}
