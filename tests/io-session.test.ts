import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { createAutosaver, flushOnHide, QUIET_PER_MIB, WAIT_PER_MIB } from '../src/io/autosave.ts';
import {
  buildSessionRecord, hasUnsavedWork, needsRestorePrompt, parseSessionRecord, type SessionRecord,
} from '../src/io/session.ts';
import type { StorageResult } from '../src/io/storage.ts';

function rec(text: string, lastSavedText: string | null, extra: Partial<SessionRecord> = {}): SessionRecord {
  return { ...buildSessionRecord({ fileName: 'fofu.properties', text, images: [], history: null, view: { view: null, zoom: 2 }, lastSavedText }, 5), ...extra };
}

describe('session records', () => {
  it('keeps the line ending and the autofit flag, and drops a bad line ending', () => {
    const r = rec('A', 'A', { lineEnding: '\r\n', view: { view: null, zoom: 3, autoFit: true } });
    expect(parseSessionRecord(r)).toEqual({ ok: true, record: r });
    const bad = parseSessionRecord({ ...r, lineEnding: '\t', view: { zoom: 3, autoFit: 'yes' } });
    expect(bad.ok && bad.record.lineEnding).toBe(undefined);
    expect(bad.ok && bad.record.view.autoFit).toBe(undefined);
  });

  it('keeps a file handle, and only something shaped like one', () => {
    const handle = { kind: 'file', name: 'fofu.properties' };
    const r = parseSessionRecord({ ...rec('A', 'A'), fileHandle: handle });
    expect(r.ok && r.record.fileHandle).toBe(handle);
    const bad = parseSessionRecord({ ...rec('A', 'A'), fileHandle: { kind: 'directory', name: 'x' } });
    expect(bad.ok && 'fileHandle' in bad.record).toBe(false);
  });

  it('stamps version and time', () => {
    expect(rec('A', 'A')).toMatchObject({ version: 1, savedAt: 5 });
  });

  it('parses what it wrote and repairs what it can', () => {
    const good = rec('A=1', null, { images: [{ part: 'HEAD', name: 'h.tga', bytes: new Uint8Array(1) }] });
    expect(parseSessionRecord(good)).toEqual({ ok: true, record: good });
    const messy = parseSessionRecord({
      version: 1, text: 'A=1', savedAt: 'x', fileName: 3, lastSavedText: 7,
      images: [{ part: 'HEAD', name: 'h', bytes: [1, 2] }, { part: 'TORSO', name: 't', bytes: new Uint8Array(2) }],
      view: { view: { kind: 'animation', animation: 'ANIM_RUN' }, zoom: -1, pan: { x: 1 } },
      layers: [{ kind: 'glow', text: 'G', images: 'no' }, { kind: 'other', text: 'X' }],
      equipment: [{ slot: 'HELD_ITEM', name: 's.png', bytes: new Uint8Array(3) }, null],
    });
    expect(messy).toEqual({
      ok: true,
      record: {
        version: 1, savedAt: 0, fileName: null, text: 'A=1', history: null, lastSavedText: null,
        images: [{ part: 'TORSO', name: 't', bytes: new Uint8Array(2) }],
        view: { view: null, zoom: 1 },
        layers: [{ kind: 'glow', fileName: null, text: 'G', images: [], visible: true }],
        equipment: [{ slot: 'HELD_ITEM', name: 's.png', bytes: new Uint8Array(3) }],
      },
    });
  });

  it('keeps the editor history only when it belongs to the text', () => {
    const h = { doc: 'A=1', selection: {}, history: { done: [] } };
    const same = parseSessionRecord({ ...rec('A=1', null), history: h });
    expect(same.ok && same.record.history).toBe(h);
    const other = parseSessionRecord({ ...rec('A=2', null), history: h });
    expect(other.ok && other.record.history).toBeNull();
  });

  it('gives a history stored without its copy of the text (written once, as the record\'s) that text back', () => {
    const h = { selection: {}, history: { done: [] } };
    const r = parseSessionRecord({ ...rec('A=1', null), history: h });
    expect(r.ok && r.record.history).toEqual({ ...h, doc: 'A=1' });
  });

  it('refuses what is not a record', () => {
    expect(parseSessionRecord(null)).toEqual({ ok: false, reason: 'the saved session is unreadable' });
    expect(parseSessionRecord({ version: 1 })).toEqual({ ok: false, reason: 'the saved session is unreadable' });
    expect(parseSessionRecord({ version: 2, text: '' })).toEqual({ ok: false, reason: 'the saved session was written by a newer version of ADL Studio' });
  });

  it('offers a restore only for work never saved to a file', () => {
    expect(hasUnsavedWork(rec('A=1', 'A=1'))).toBe(false);
    expect(hasUnsavedWork(rec('A=2', 'A=1'))).toBe(true);
    expect(hasUnsavedWork(rec('', null))).toBe(false);
    expect(hasUnsavedWork(rec('A=1', null))).toBe(true);
    expect(needsRestorePrompt(null)).toBe(false);
    expect(needsRestorePrompt(rec('A=1', 'A=1'))).toBe(false);
    expect(needsRestorePrompt(rec('A=2', 'A=1'))).toBe(true);
    expect(needsRestorePrompt(rec('A=2', 'A=1'), { text: 'A=2' })).toBe(false);
    expect(needsRestorePrompt(rec('A=2', 'A=1'), { text: 'A=1' })).toBe(true);
  });
});

describe('the history as the session stores it', () => {
  it('is the state\'s JSON without its copy of the text, and restores undo with the record\'s text', async () => {
    const { EditorState } = await import('@codemirror/state');
    const { history, historyField, undo } = await import('@codemirror/commands');
    const { historyJSON } = await import('../src/app/files/history-json.ts');
    let st = EditorState.create({ doc: 'A=1\n', extensions: [history()] });
    st = st.update({ changes: { from: 4, insert: 'B=2\n'.repeat(3) } }).state;
    st = st.update({ changes: { from: 0, insert: '# x\n' } }).state;
    const { doc, ...rest } = st.toJSON({ history: historyField }) as Record<string, unknown>;
    expect(doc).toBe(st.doc.toString());
    expect(historyJSON(st)).toEqual(rest);
    expect('doc' in historyJSON(st)).toBe(false);
    // Stored and read back: the record's text is the history's own, and undo goes back step by step.
    const parsed = parseSessionRecord({ ...rec(st.doc.toString(), null), history: historyJSON(st) });
    const back = EditorState.fromJSON(parsed.ok ? parsed.record.history : null, { extensions: [history()] }, { history: historyField });
    expect(back.doc.toString()).toBe(st.doc.toString());
    let undone = back;
    undo({ state: undone, dispatch: (tr) => { undone = tr.state; } });
    expect(undone.doc.toString()).toBe('A=1\n' + 'B=2\n'.repeat(3));
    // Without a history field there is only the selection.
    expect(historyJSON(EditorState.create({ doc: 'A' }))).toEqual({ selection: EditorState.create({ doc: 'A' }).selection.toJSON() });
  });
});

describe('createAutosaver', () => {
  beforeEach(() => { vi.useFakeTimers(); });
  afterEach(() => { vi.useRealTimers(); });

  /** A store recording when each save started and what it saved; each save takes `ms`. */
  function slowStore(ms = 0) {
    const saves: { at: number; text: string }[] = [];
    const t0 = Date.now();
    return {
      saves,
      save: vi.fn(async (r: SessionRecord): Promise<StorageResult<void>> => {
        saves.push({ at: Date.now() - t0, text: r.text });
        if (ms) await new Promise((res) => setTimeout(res, ms));
        return { ok: true, value: undefined };
      }),
    };
  }

  it('writes one change 300 ms after it', async () => {
    const store = slowStore();
    const saver = createAutosaver(store);
    saver.schedule(() => rec('A', null));
    expect(saver.pending).toBe(true);
    await vi.advanceTimersByTimeAsync(299);
    expect(store.saves).toEqual([]);
    await vi.advanceTimersByTimeAsync(1);
    expect(store.saves).toEqual([{ at: 300, text: 'A' }]);
    expect(saver.pending).toBe(false);
  });

  it('coalesces rapid changes, yet writes within 500 ms of every change while typing goes on', async () => {
    const store = slowStore();
    const saver = createAutosaver(store, { delayMs: 300 });
    const changes: number[] = [];
    for (let t = 0; t <= 2000; t += 100) {
      changes.push(t);
      const text = `T${t}`;
      saver.schedule(() => rec(text, null));
      await vi.advanceTimersByTimeAsync(100);
    }
    await vi.advanceTimersByTimeAsync(1000);
    expect(store.saves.length).toBeLessThanOrEqual(6);
    for (const c of changes) {
      const next = store.saves.find((s) => s.at >= c);
      expect(next, `change at ${c}`).toBeDefined();
      expect(next!.at - c).toBeLessThanOrEqual(500);
    }
    expect(store.saves.at(-1)!.text).toBe('T2000');
  });

  it('waits longer for a big text: writes when typing pauses, and within about 10 s while it goes on (5 MB)', async () => {
    const store = slowStore();
    const t0 = Date.now();
    const size = 5_000_000;
    const saver = createAutosaver(store, { size: () => size });
    const quiet = 300 + Math.round(QUIET_PER_MIB * size / 1_048_576), most = 500 + Math.round(WAIT_PER_MIB * size / 1_048_576);
    expect([quiet, most]).toEqual([1254, 10037]);
    // Typing a key every 100 ms for 5 s: no write (each would block the page for a few hundred ms).
    for (let t = 0; t < 5000; t += 100) {
      saver.schedule(() => rec(`K${t}`, null));
      await vi.advanceTimersByTimeAsync(100);
    }
    expect(store.saves).toEqual([]);
    // A pause: written once the quiet time has passed after the last key.
    await vi.advanceTimersByTimeAsync(quiet - 101);
    expect(store.saves).toEqual([]);
    await vi.advanceTimersByTimeAsync(1);
    expect(store.saves.map((s) => s.text)).toEqual(['K4900']);
    // Typing that never pauses is still written, at the longest wait after its first key.
    const start = Date.now() - t0;
    for (let t = 0; t < 12_000; t += 100) {
      saver.schedule(() => rec(`L${t}`, null));
      await vi.advanceTimersByTimeAsync(100);
    }
    const during = store.saves.slice(1);
    expect(during.map((s) => s.at - start)).toEqual([most]);
    expect(saver.pending).toBe(true);
    // A small text keeps about the same waits (20,000 characters: 4 ms more).
    const small = slowStore();
    const quick = createAutosaver(small, { size: () => 20_000 });
    quick.schedule(() => rec('S', null));
    await vi.advanceTimersByTimeAsync(303);
    expect(small.saves).toEqual([]);
    await vi.advanceTimersByTimeAsync(1);
    expect(small.saves.map((s) => s.text)).toEqual(['S']);
  });

  it('waits while busy (a drag under way), writes within delayMs after, and flushes at once even when busy', async () => {
    const store = slowStore();
    let busy = true;
    const saver = createAutosaver(store, { busy: () => busy });
    saver.schedule(() => rec('D', null));
    await vi.advanceTimersByTimeAsync(2000);
    expect(store.saves).toEqual([]);
    busy = false;
    await vi.advanceTimersByTimeAsync(300);
    expect(store.saves.map((s) => s.text)).toEqual(['D']);
    busy = true;
    saver.schedule(() => rec('E', null));
    await saver.flush();
    expect(store.saves.map((s) => s.text)).toEqual(['D', 'E']);
  });

  describe('dragActive', () => {
    it('is set by drag steps and cleared by the release and by any other transaction', async () => {
      const { EditorState } = await import('@codemirror/state');
      const { dragActive, dragStep } = await import('../src/editor/drag-history.ts');
      let st = EditorState.create({ doc: 'A=1', extensions: [dragActive] });
      expect(st.field(dragActive)).toBe(false);
      st = st.update({ changes: { from: 2, to: 3, insert: '2' }, annotations: dragStep.of('start') }).state;
      expect(st.field(dragActive)).toBe(true);
      st = st.update({ changes: { from: 2, to: 3, insert: '3' }, annotations: dragStep.of('move') }).state;
      expect(st.field(dragActive)).toBe(true);
      st = st.update({ annotations: dragStep.of('end') }).state;
      expect(st.field(dragActive)).toBe(false);
      st = st.update({ annotations: dragStep.of('move') }).state;
      st = st.update({ changes: { from: 0, insert: '#' } }).state;
      expect(st.field(dragActive)).toBe(false);
    });
  });

  it('never runs two writes at once, and writes again right after a slow one', async () => {
    const store = slowStore(1000);
    const saver = createAutosaver(store);
    saver.schedule(() => rec('A', null));
    await vi.advanceTimersByTimeAsync(300);
    saver.schedule(() => rec('B', null));
    await vi.advanceTimersByTimeAsync(500);
    expect(store.saves).toEqual([{ at: 300, text: 'A' }]);
    await vi.advanceTimersByTimeAsync(500);
    expect(store.saves).toEqual([{ at: 300, text: 'A' }, { at: 1300, text: 'B' }]);
  });

  it('flushes at once, and reports nothing to do', async () => {
    const store = slowStore();
    const saver = createAutosaver(store);
    expect(await saver.flush()).toBeNull();
    saver.schedule(() => rec('A', null));
    expect(await saver.flush()).toEqual({ ok: true, value: undefined });
    expect(store.saves).toEqual([{ at: 0, text: 'A' }]);
    await vi.advanceTimersByTimeAsync(1000);
    expect(store.saves).toHaveLength(1);
  });

  it('flush waits for a running write, then writes the newest change', async () => {
    const store = slowStore(200);
    const saver = createAutosaver(store);
    saver.schedule(() => rec('A', null));
    await vi.advanceTimersByTimeAsync(300);
    saver.schedule(() => rec('B', null));
    const done = saver.flush();
    await vi.advanceTimersByTimeAsync(400);
    expect(await done).toEqual({ ok: true, value: undefined });
    expect(store.saves.map((s) => s.text)).toEqual(['A', 'B']);
  });

  it('reports failures, including a snapshot that throws, and keeps going', async () => {
    const results: StorageResult<void>[] = [];
    const store = { save: vi.fn(async (): Promise<StorageResult<void>> => ({ ok: false, error: { kind: 'quota', message: 'full' } })) };
    const saver = createAutosaver(store, { onResult: (r) => results.push(r) });
    saver.schedule(() => { throw new Error('boom'); });
    await vi.advanceTimersByTimeAsync(300);
    saver.schedule(() => rec('A', null));
    await vi.advanceTimersByTimeAsync(300);
    expect(results).toEqual([
      { ok: false, error: { kind: 'failed', message: 'Autosave failed: boom' } },
      { ok: false, error: { kind: 'quota', message: 'full' } },
    ]);
  });

  it('stops when disposed', async () => {
    const store = slowStore();
    const saver = createAutosaver(store);
    saver.schedule(() => rec('A', null));
    saver.dispose();
    saver.schedule(() => rec('B', null));
    await vi.advanceTimersByTimeAsync(1000);
    expect(store.saves).toEqual([]);
  });

  it('flushes on pagehide and when the page is hidden', () => {
    const win = new EventTarget();
    const doc = Object.assign(new EventTarget(), { visibilityState: 'visible' });
    const flush = vi.fn(async () => null);
    const off = flushOnHide({ flush }, { window: win, document: doc });
    doc.dispatchEvent(new Event('visibilitychange'));
    expect(flush).not.toHaveBeenCalled();
    doc.visibilityState = 'hidden';
    doc.dispatchEvent(new Event('visibilitychange'));
    win.dispatchEvent(new Event('pagehide'));
    expect(flush).toHaveBeenCalledTimes(2);
    off();
    win.dispatchEvent(new Event('pagehide'));
    expect(flush).toHaveBeenCalledTimes(2);
  });
});
