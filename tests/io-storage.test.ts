import { history, historyField, undo } from '@codemirror/commands';
import { EditorState } from '@codemirror/state';
import { describe, expect, it } from 'vitest';
import { buildSessionRecord, type SessionRecord } from '../src/io/session.ts';
import { openSessionStore } from '../src/io/storage.ts';

// A tiny in-memory IndexedDB: the subset storage.ts uses, with IDB's shape of events. Requests run
// in order after the creating task; a failing request fires its error, bubbles to the
// transaction and aborts it, rolling everything back.
type Mode = 'ok' | 'throw' | 'error' | 'blocked' | 'hang';
type Store = Map<IDBValidKey, unknown>;

class FakeRequest {
  result: unknown = undefined;
  error: unknown = null;
  onsuccess: (() => void) | null = null;
  onerror: (() => void) | null = null;
  onupgradeneeded: (() => void) | null = null;
  onblocked: (() => void) | null = null;
}

const sizeOf = (v: unknown): number => (v instanceof Uint8Array ? v.byteLength : JSON.stringify(v)?.length ?? 0);

class FakeDb {
  closed = false;
  onversionchange: (() => void) | null = null;
  objectStoreNames = { contains: (n: string) => this.data.has(n) };
  constructor(readonly data: Map<string, Store>, readonly factory: FakeFactory) {}
  createObjectStore(name: string): void { this.data.set(name, new Map()); }
  close(): void { this.closed = true; }
  transaction(names: string[], mode: string): FakeTx {
    if (this.closed) throw new DOMException('The database connection is closing.', 'InvalidStateError');
    return new FakeTx(this, names, mode);
  }
}

class FakeTx {
  error: unknown = null;
  oncomplete: (() => void) | null = null;
  onerror: (() => void) | null = null;
  onabort: (() => void) | null = null;
  private queue: { req: FakeRequest; run: () => unknown }[] = [];
  private backup: Map<string, Store>;
  private finished = false;
  constructor(private db: FakeDb, private names: string[], private mode: string) {
    this.backup = new Map([...db.data].map(([k, v]) => [k, new Map(v)]));
    setTimeout(() => this.run(), 0);
  }
  objectStore(name: string) {
    if (!this.names.includes(name)) throw new DOMException('not in scope', 'NotFoundError');
    const store = this.db.data.get(name)!;
    const f = this.db.factory;
    const op = (run: () => unknown): FakeRequest => {
      const req = new FakeRequest();
      this.queue.push({ req, run });
      return req;
    };
    const writable = (): void => { if (this.mode !== 'readwrite') throw new DOMException('read only', 'ReadOnlyError'); };
    return {
      put: (value: unknown, key: IDBValidKey) => {
        writable();
        const copy = structuredClone(value); // throws DataCloneError synchronously, as IDB does
        return op(() => {
          if (name === 'images') f.imagePuts++;
          store.set(key, copy);
          if (f.used() > f.quota) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
          return key;
        });
      },
      get: (key: IDBValidKey) => op(() => structuredClone(store.get(key))),
      delete: (key: IDBValidKey) => { writable(); return op(() => { store.delete(key); }); },
      getAllKeys: () => op(() => [...store.keys()]),
      getAll: () => op(() => [...store.values()].map((v) => structuredClone(v))),
    };
  }
  abort(): void {
    if (this.finished) return;
    this.fail(new DOMException('aborted', 'AbortError'));
  }
  private fail(e: unknown): void {
    this.finished = true;
    this.db.data.clear();
    for (const [k, v] of this.backup) this.db.data.set(k, v);
    this.error = e;
    this.onabort?.();
  }
  private run(): void {
    while (!this.finished && this.queue.length > 0) {
      const { req, run } = this.queue.shift()!;
      try {
        req.result = run();
      } catch (e) {
        req.error = e;
        req.onerror?.();
        this.onerror?.();
        this.fail(e);
        return;
      }
      try {
        req.onsuccess?.();
      } catch {
        // IDB aborts a transaction whose event handler threw.
        this.fail(new DOMException('handler threw', 'AbortError'));
      }
    }
    if (this.finished) return;
    this.finished = true;
    this.oncomplete?.();
  }
}

class FakeFactory {
  databases = new Map<string, { version: number; data: Map<string, Store> }>();
  connections: FakeDb[] = [];
  quota = Infinity;
  imagePuts = 0;
  constructor(public mode: Mode = 'ok') {}
  used(): number {
    let n = 0;
    for (const db of this.databases.values()) for (const s of db.data.values()) for (const v of s.values()) n += sizeOf(v);
    return n;
  }
  open(name: string, version: number): FakeRequest {
    if (this.mode === 'throw') throw new DOMException('The operation is insecure.', 'SecurityError');
    const req = new FakeRequest();
    setTimeout(() => {
      if (this.mode === 'hang') return;
      if (this.mode === 'blocked') return req.onblocked?.();
      if (this.mode === 'error') {
        req.error = new DOMException('denied', 'UnknownError');
        return req.onerror?.();
      }
      let entry = this.databases.get(name);
      const upgrade = !entry || entry.version < version;
      entry ??= { version, data: new Map() };
      entry.version = version;
      this.databases.set(name, entry);
      const db = new FakeDb(entry.data, this);
      this.connections.push(db);
      req.result = db;
      if (upgrade) req.onupgradeneeded?.();
      req.onsuccess?.();
    }, 0);
    return req;
  }
  store(name: string): Store {
    return this.databases.get('adl-studio')!.data.get(name)!;
  }
}

const asFactory = (f: FakeFactory) => f as unknown as IDBFactory;

function editorJson(text: string): unknown {
  let state = EditorState.create({ doc: 'A=1', extensions: [history()] });
  state = state.update({ changes: { from: 3, insert: text.slice(3) } }).state;
  return state.toJSON({ history: historyField });
}

function record(text = 'A=1;2', images: { part: string; name: string; bytes: Uint8Array }[] = []): SessionRecord {
  return buildSessionRecord({
    fileName: 'fofu.properties', text, images, history: editorJson(text),
    view: { view: { kind: 'animation', animation: 'ANIM_RUN', frame: 2 }, zoom: 4, pan: { x: 3, y: -2 }, playing: false },
    lastSavedText: 'A=1',
  }, 1000);
}

const head = Uint8Array.from([1, 2, 3, 4]);
const torso = Uint8Array.from([5, 6, 7]);

describe('openSessionStore', () => {
  it('lists every tab\'s record by key, with its text and no images read', async () => {
    const store = openSessionStore({ factory: asFactory(new FakeFactory()) });
    await store.save({ ...record('A=1', [{ part: 'HEAD', name: 'h', bytes: head }]), revision: 3 }, 'tab:a');
    await store.save(record('B=2', []), 'tab:b');
    const listed = await store.list();
    expect(listed.ok && listed.value.map((s) => [s.key, s.text, s.revision, s.images])).toEqual([['tab:a', 'A=1', 3, 1], ['tab:b', 'B=2', 0, 0]]);
  });

  it('loads nothing from a fresh database', async () => {
    expect(await openSessionStore({ factory: asFactory(new FakeFactory()) }).load()).toEqual({ ok: true, value: null });
  });

  it('round-trips the whole session, and the editor state undoes after restore', async () => {
    const fake = new FakeFactory();
    const rec: SessionRecord = {
      ...record('A=1;2', [{ part: 'HEAD', name: 'fofu_head.tga', bytes: head }]),
      equipment: [{ slot: 'HELD_ITEM', name: 'sword.png', bytes: torso }],
      layers: [{ kind: 'glow', fileName: 'fofu_glow.properties', text: 'G=1', images: [{ part: 'HEAD', name: 'g.tga', bytes: head }], visible: true }],
    };
    expect(await openSessionStore({ factory: asFactory(fake) }).save(rec)).toEqual({ ok: true, value: undefined });
    const back = await openSessionStore({ factory: asFactory(fake) }).load();
    expect(back).toEqual({ ok: true, value: rec });
    const restored = EditorState.fromJSON((back as { value: SessionRecord }).value.history, { extensions: [history()] }, { history: historyField });
    let undone = restored;
    undo({ state: restored, dispatch: (tr) => (undone = tr.state) });
    expect(restored.doc.toString()).toBe('A=1;2');
    expect(undone.doc.toString()).toBe('A=1');
    // The layer shares the main image's bytes: stored once.
    expect(fake.store('images').size).toBe(2);
  });

  it('does not rewrite unchanged images, and drops replaced ones', async () => {
    const fake = new FakeFactory();
    const store = openSessionStore({ factory: asFactory(fake) });
    await store.save(record('A=1;2', [{ part: 'HEAD', name: 'h', bytes: head }, { part: 'TORSO', name: 't', bytes: torso }]));
    expect(fake.imagePuts).toBe(2);
    await store.save(record('A=1;23', [{ part: 'HEAD', name: 'h', bytes: head }, { part: 'TORSO', name: 't', bytes: torso }]));
    expect(fake.imagePuts).toBe(2);
    const newHead = Uint8Array.from([9]);
    await store.save(record('A=1;23', [{ part: 'HEAD', name: 'h2', bytes: newHead }]));
    expect(fake.imagePuts).toBe(3);
    expect([...fake.store('images').values()]).toEqual([newHead]);
  });

  it('rewrites images another tab or a cleared site removed', async () => {
    const fake = new FakeFactory();
    const store = openSessionStore({ factory: asFactory(fake) });
    await store.save(record('A=1;2', [{ part: 'HEAD', name: 'h', bytes: head }]));
    fake.store('images').clear();
    await store.save(record('A=1;22', [{ part: 'HEAD', name: 'h', bytes: head }]));
    const back = await store.load();
    expect(back.ok && back.value!.images[0]!.bytes).toEqual(head);
  });

  it('keeps keys apart and clears one', async () => {
    const fake = new FakeFactory();
    const store = openSessionStore({ factory: asFactory(fake) });
    await store.save(record('A=1;2', [{ part: 'HEAD', name: 'h', bytes: head }]));
    await store.save(record('A=1;old', [{ part: 'HEAD', name: 'h', bytes: head }]), 'previous');
    expect(await store.clear()).toEqual({ ok: true, value: undefined });
    expect(await store.load()).toEqual({ ok: true, value: null });
    const prev = await store.load('previous');
    expect(prev.ok && prev.value!.text).toBe('A=1;old');
    expect(prev.ok && prev.value!.images[0]!.bytes).toEqual(head);
  });

  it('reports a full storage and leaves the last good record intact', async () => {
    const fake = new FakeFactory();
    const store = openSessionStore({ factory: asFactory(fake) });
    await store.save(record('A=1;2', [{ part: 'HEAD', name: 'h', bytes: head }]));
    fake.quota = fake.used() + 10;
    const r = await store.save(record('A=1;2', [{ part: 'HEAD', name: 'h', bytes: new Uint8Array(100) }]));
    expect(r.ok).toBe(false);
    expect(!r.ok && r.error.kind).toBe('quota');
    expect(!r.ok && r.error.message).toMatch(/storage for this page is full.*save it to a file/);
    const back = await store.load();
    expect(back.ok && back.value!.images[0]!.bytes).toEqual(head);
    // Space freed: the same store saves again.
    fake.quota = Infinity;
    expect((await store.save(record('A=1;3'))).ok).toBe(true);
  });

  it('reports storage that is missing, refused, failing, blocked or silent, without throwing', async () => {
    const kind = async (factory: IDBFactory | null) => {
      const r = await openSessionStore({ factory, openTimeoutMs: 30 }).save(record());
      return r.ok ? 'ok' : r.error.kind;
    };
    expect(await kind(null)).toBe('unavailable');
    expect(await kind(asFactory(new FakeFactory('throw')))).toBe('unavailable');
    expect(await kind(asFactory(new FakeFactory('error')))).toBe('unavailable');
    expect(await kind(asFactory(new FakeFactory('blocked')))).toBe('blocked');
    expect(await kind(asFactory(new FakeFactory('hang')))).toBe('unavailable');
    const load = await openSessionStore({ factory: null }).load();
    expect(!load.ok && load.error.message).toMatch(/^Autosave is off/);
  });

  it('retries opening after a failure, and reopens after a version change closes it', async () => {
    const fake = new FakeFactory('error');
    const store = openSessionStore({ factory: asFactory(fake) });
    expect((await store.save(record())).ok).toBe(false);
    fake.mode = 'ok';
    expect((await store.save(record())).ok).toBe(true);
    fake.connections[0]!.onversionchange?.();
    expect(fake.connections[0]!.closed).toBe(true);
    expect((await store.save(record('A=1;9'))).ok).toBe(true);
    expect(fake.connections).toHaveLength(2);
    fake.connections[1]!.close(); // closed under us without notice
    expect((await store.load()).ok).toBe(false);
    expect((await store.load()).ok).toBe(true);
  });

  it('reports what cannot be stored instead of throwing', async () => {
    const bad = { ...record(), history: { doc: 'A=1;2', f: () => 1 } };
    const r = await openSessionStore({ factory: asFactory(new FakeFactory()) }).save(bad);
    expect(!r.ok && r.error.kind).toBe('failed');
    expect(!r.ok && r.error.message).toMatch(/could not be cloned/);
  });

  it('refuses a damaged or newer record with a reason', async () => {
    const fake = new FakeFactory();
    const store = openSessionStore({ factory: asFactory(fake) });
    await store.save(record());
    fake.store('sessions').set('current', { version: 1, text: 42 });
    const r = await store.load();
    expect(!r.ok && r.error.kind).toBe('corrupt');
    fake.store('sessions').set('current', { version: 99, text: '' });
    const r2 = await store.load();
    expect(!r2.ok && r2.error.message).toMatch(/newer version/);
  });

  it('keeps the text when an image blob is gone', async () => {
    const fake = new FakeFactory();
    const store = openSessionStore({ factory: asFactory(fake) });
    await store.save(record('A=1;2', [{ part: 'HEAD', name: 'h', bytes: head }]));
    fake.store('images').clear();
    const r = await store.load();
    expect(r.ok && [r.value!.text, r.value!.images]).toEqual(['A=1;2', []]);
  });
});
