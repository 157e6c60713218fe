// The session store over IndexedDB. Every call resolves to a result, never throws: storage that is
// full, missing or blocked must not stop the artist from working.
import { parseSessionRecord, type SessionImage, type SessionRecord } from './session.ts';

export type StorageErrorKind = 'unavailable' | 'blocked' | 'quota' | 'corrupt' | 'failed';

/** A storage failure the UI can show as it is. */
export interface StorageError {
  kind: StorageErrorKind;
  message: string;
}

export type StorageResult<T> = { ok: true; value: T } | { ok: false; error: StorageError };

export interface SessionStore {
  /** Writes the record under key (default `current`) in one transaction: all or nothing. */
  save(record: SessionRecord, key?: string): Promise<StorageResult<void>>;
  /** The record under key, null if none. */
  load(key?: string): Promise<StorageResult<SessionRecord | null>>;
  /** Every stored record's key with its text and name (no images read), for telling tabs' sessions apart. */
  list(): Promise<StorageResult<SessionSummary[]>>;
  /** Forgets the record under key and its images. */
  clear(key?: string): Promise<StorageResult<void>>;
  close(): void;
}

/** A stored record without its images or history. */
export interface SessionSummary {
  key: string;
  fileName: string | null;
  savedAt: number;
  text: string;
  lastSavedText: string | null;
  revision: number;
  /** How many part images it holds. */
  images: number;
}

export interface StoreOptions {
  /** The IndexedDB factory; defaults to globalThis.indexedDB. Null means unavailable. */
  factory?: IDBFactory | null;
  dbName?: string;
  /** How long to wait for the database to open before calling it unavailable. */
  openTimeoutMs?: number;
}

const DB_VERSION = 1;
const SESSIONS = 'sessions';
const IMAGES = 'images';
export const DEFAULT_KEY = 'current';

const MESSAGES: Record<StorageErrorKind, string> = {
  unavailable: 'Autosave is off: this browser does not let the page store data here (private window or storage disabled). Your work stays open; save it to a file.',
  blocked: 'Autosave is waiting: another ADL Studio tab holds the storage open. Close other ADL Studio tabs; your work stays open meanwhile.',
  quota: 'Autosave failed: the browser\'s storage for this page is full. Your work stays open; save it to a file, or free space and keep editing.',
  corrupt: 'The saved session could not be read, so it was not restored.',
  failed: 'Autosave failed. Your work stays open; save it to a file.',
};

function fail(kind: StorageErrorKind, detail?: string): { ok: false; error: StorageError } {
  return { ok: false, error: { kind, message: detail ? `${MESSAGES[kind]} (${detail})` : MESSAGES[kind] } };
}

function errorName(e: unknown): string {
  return e && typeof e === 'object' && 'name' in e ? String((e as { name: unknown }).name) : '';
}

function isQuota(e: unknown): boolean {
  const name = errorName(e);
  return name === 'QuotaExceededError' || name === 'NS_ERROR_DOM_QUOTA_REACHED' ||
    (e !== null && typeof e === 'object' && (e as { code?: unknown }).code === 22);
}

function toFailure(e: unknown): { ok: false; error: StorageError } {
  if (isQuota(e)) return fail('quota');
  const name = errorName(e);
  if (name === 'SecurityError') return fail('unavailable', name);
  return fail('failed', e instanceof Error && e.message ? e.message : name || String(e));
}

/** Wraps a request callback: an exception aborts the transaction and becomes its reported cause. */
type Guard = (fn: () => void) => () => void;

/** Runs body in one transaction; resolves when it commits, rejects with the cause when it aborts. */
function inTransaction<T>(db: IDBDatabase, mode: IDBTransactionMode, body: (tx: IDBTransaction, guard: Guard) => () => T): Promise<T> {
  return new Promise<T>((resolve, reject) => {
    let tx: IDBTransaction;
    try {
      tx = db.transaction([SESSIONS, IMAGES], mode);
    } catch (e) {
      reject(e);
      return;
    }
    let cause: unknown = null;
    let done: () => T = () => undefined as T;
    tx.oncomplete = () => {
      try { resolve(done()); } catch (e) { reject(e); }
    };
    // A failed request bubbles here first; the abort that follows carries the same error.
    tx.onerror = () => { cause ??= tx.error; };
    tx.onabort = () => reject(cause ?? tx.error ?? new Error('the transaction was aborted'));
    const abortWith = (e: unknown): void => {
      cause = e;
      try { tx.abort(); } catch { reject(e); }
    };
    const guard: Guard = (fn) => () => {
      try { fn(); } catch (e) { abortWith(e); }
    };
    try {
      done = body(tx, guard);
    } catch (e) {
      abortWith(e);
    }
  });
}

/** The stored form: images by reference into the images store, so a text edit rewrites no pixels. */
interface StoredRecord extends Omit<SessionRecord, 'images' | 'layers' | 'equipment'> {
  images: StoredImage[];
  layers?: (Omit<NonNullable<SessionRecord['layers']>[number], 'images'> & { images: StoredImage[] })[];
  equipment?: { slot: string; name: string; ref: string }[];
}
interface StoredImage { part: string; name: string; ref: string; warning?: string }

const list = (x: unknown): unknown[] => (Array.isArray(x) ? x : []);
const field = (x: unknown, name: string): unknown => (x && typeof x === 'object' ? (x as Record<string, unknown>)[name] : undefined);

/** Every image reference a stored record names, whatever shape it turned out to have. */
function refsIn(stored: unknown): Set<string> {
  const images = [...list(field(stored, 'images')), ...list(field(stored, 'equipment')),
    ...list(field(stored, 'layers')).flatMap((l) => list(field(l, 'images')))];
  return new Set(images.map((i) => field(i, 'ref')).filter((r): r is string => typeof r === 'string'));
}

/** Opens the session store; the database is opened on first use and reopened after a failure. */
export function openSessionStore(options: StoreOptions = {}): SessionStore {
  const factory = options.factory === undefined ? (globalThis as { indexedDB?: IDBFactory }).indexedDB ?? null : options.factory;
  const dbName = options.dbName ?? 'adl-studio';
  const timeoutMs = options.openTimeoutMs ?? 5000;
  let dbPromise: Promise<StorageResult<IDBDatabase>> | null = null;
  // Which byte arrays are already stored under which reference, per key; filled only after commits.
  const stored = new Map<string, WeakMap<Uint8Array, string>>();
  let counter = 0;

  function open(): Promise<StorageResult<IDBDatabase>> {
    dbPromise ??= new Promise<StorageResult<IDBDatabase>>((resolve) => {
      if (!factory) { resolve(fail('unavailable')); return; }
      let settled = false;
      const settle = (r: StorageResult<IDBDatabase>): void => {
        if (settled) { if (r.ok) r.value.close(); return; }
        settled = true;
        clearTimeout(timer);
        resolve(r);
      };
      const timer = setTimeout(() => settle(fail('unavailable', 'the storage did not answer')), timeoutMs);
      let req: IDBOpenDBRequest;
      try {
        req = factory.open(dbName, DB_VERSION);
      } catch (e) {
        settle(fail('unavailable', errorName(e) || String(e)));
        return;
      }
      req.onupgradeneeded = () => {
        const db = req.result;
        if (!db.objectStoreNames.contains(SESSIONS)) db.createObjectStore(SESSIONS);
        if (!db.objectStoreNames.contains(IMAGES)) db.createObjectStore(IMAGES);
      };
      req.onsuccess = () => {
        const db = req.result;
        // Another tab upgrading the schema: step aside; the next call reopens.
        db.onversionchange = () => { db.close(); dbPromise = null; };
        settle({ ok: true, value: db });
      };
      req.onerror = () => settle(fail('unavailable', errorName(req.error)));
      req.onblocked = () => settle(fail('blocked'));
    }).then((r) => {
      if (!r.ok) dbPromise = null;
      return r;
    });
    return dbPromise;
  }

  async function withDb<T>(work: (db: IDBDatabase) => Promise<StorageResult<T>>): Promise<StorageResult<T>> {
    try {
      const db = await open();
      if (!db.ok) return db;
      return await work(db.value);
    } catch (e) {
      // A closed or broken connection: start over on the next call.
      if (errorName(e) === 'InvalidStateError') dbPromise = null;
      return toFailure(e);
    }
  }

  function refsFor(key: string): WeakMap<Uint8Array, string> {
    let m = stored.get(key);
    if (!m) stored.set(key, (m = new WeakMap()));
    return m;
  }

  return {
    save(record, key = DEFAULT_KEY) {
      return withDb(async (db) => {
        const known = refsFor(key);
        const pairs = new Map<Uint8Array, string>();
        const refOf = (bytes: Uint8Array): string => {
          let ref = pairs.get(bytes) ?? known.get(bytes);
          ref ??= `${key}:${Date.now().toString(36)}-${(counter++).toString(36)}`;
          pairs.set(bytes, ref);
          return ref;
        };
        const toStored = (images: SessionImage[]): StoredImage[] => images.map(({ bytes, ...i }) => ({ ...i, ref: refOf(bytes) }));
        const { images, layers, equipment, ...rest } = record;
        const out: StoredRecord = { ...rest, images: toStored(images) };
        if (layers) out.layers = layers.map((l) => ({ ...l, images: toStored(l.images) }));
        if (equipment) out.equipment = equipment.map((e) => ({ slot: e.slot, name: e.name, ref: refOf(e.bytes) }));
        const referenced = new Set(pairs.values());
        await inTransaction(db, 'readwrite', (tx, guard) => {
          const imgStore = tx.objectStore(IMAGES);
          // What is really stored decides what to write: another tab, or a cleared site, may
          // have removed images this tab wrote before.
          const keys = imgStore.getAllKeys();
          keys.onsuccess = guard(() => {
            const existing = new Set(keys.result);
            for (const [bytes, ref] of pairs) if (!existing.has(ref)) imgStore.put(bytes, ref);
            tx.objectStore(SESSIONS).put(out, key);
            for (const k of existing) if (typeof k === 'string' && k.startsWith(`${key}:`) && !referenced.has(k)) imgStore.delete(k);
          });
          return () => undefined;
        });
        for (const [bytes, ref] of pairs) known.set(bytes, ref);
        return { ok: true, value: undefined };
      });
    },

    load(key = DEFAULT_KEY) {
      return withDb(async (db) => {
        const raw = await inTransaction(db, 'readonly', (tx, guard) => {
          const result: { record: unknown; images: Map<string, unknown> } = { record: undefined, images: new Map() };
          const imgStore = tx.objectStore(IMAGES);
          const req = tx.objectStore(SESSIONS).get(key);
          req.onsuccess = guard(() => {
            result.record = req.result;
            for (const ref of refsIn(req.result)) {
              const g = imgStore.get(ref);
              g.onsuccess = () => result.images.set(ref, g.result);
            }
          });
          return () => result;
        });
        if (raw.record === undefined) return { ok: true, value: null };
        const known = refsFor(key);
        const bytesOf = (ref: unknown): Uint8Array | undefined => {
          const b = typeof ref === 'string' ? raw.images.get(ref) : undefined;
          if (b instanceof Uint8Array) known.set(b, ref as string);
          return b instanceof Uint8Array ? b : undefined;
        };
        const withBytes = (images: unknown): unknown[] => list(images).map((i) => ({ ...(i as object), bytes: bytesOf(field(i, 'ref')) }));
        const r = raw.record as Record<string, unknown>;
        const parsed = parseSessionRecord({
          ...r,
          images: withBytes(r.images),
          equipment: Array.isArray(r.equipment) ? withBytes(r.equipment) : undefined,
          layers: Array.isArray(r.layers) ? r.layers.map((l) => ({ ...(l as object), images: withBytes(field(l, 'images')) })) : undefined,
        });
        return parsed.ok ? { ok: true, value: parsed.record } : fail('corrupt', parsed.reason);
      });
    },

    list() {
      return withDb(async (db) => {
        const out = await inTransaction(db, 'readonly', (tx, guard) => {
          const found: SessionSummary[] = [];
          const sessions = tx.objectStore(SESSIONS);
          const keys = sessions.getAllKeys();
          const values = sessions.getAll();
          // Both come back in key order; the second request answers last.
          values.onsuccess = guard(() => {
            keys.result.forEach((key, i) => {
              const v = values.result[i] as Record<string, unknown> | null;
              if (typeof key !== 'string' || !v || typeof v.text !== 'string') return;
              found.push({
                key, text: v.text,
                fileName: typeof v.fileName === 'string' ? v.fileName : null,
                savedAt: typeof v.savedAt === 'number' ? v.savedAt : 0,
                lastSavedText: typeof v.lastSavedText === 'string' ? v.lastSavedText : null,
                revision: typeof v.revision === 'number' ? v.revision : 0,
                images: list(v.images).length,
              });
            });
          });
          return () => found;
        });
        return { ok: true, value: out };
      });
    },

    clear(key = DEFAULT_KEY) {
      return withDb(async (db) => {
        await inTransaction(db, 'readwrite', (tx, guard) => {
          const imgStore = tx.objectStore(IMAGES);
          tx.objectStore(SESSIONS).delete(key);
          const keys = imgStore.getAllKeys();
          keys.onsuccess = guard(() => {
            for (const k of keys.result) if (typeof k === 'string' && k.startsWith(`${key}:`)) imgStore.delete(k);
          });
          return () => undefined;
        });
        stored.delete(key);
        return { ok: true, value: undefined };
      });
    },

    close() {
      const p = dbPromise;
      dbPromise = null;
      void p?.then((r) => { if (r.ok) r.value.close(); });
    },
  };
}
