// The autosaved session: every change is written to IndexedDB within half a second, later for a
// big text (io/autosave.ts; text, images, undo history, what is on stage, zoom). A reload restores it exactly; a page opened
// afresh restores a saved document silently, and offers work that was never saved to a file (a
// crash, a closed tab) with `Restore previous session`.
import { historyField } from '@codemirror/commands';
import { EditorState, type Extension } from '@codemirror/state';
import { decodeImage, formatBytes } from '../../adl/index.ts';
import { loadAdl } from '../../adl/index.ts';
import { dragActive } from '../../editor/drag-history.ts';
import { docText, studioOf } from '../../editor/state.ts';
import { createAutosaver, flushOnHide, type Autosaver } from '../../io/autosave.ts';
import { spendBudget } from '../../io/budget.ts';
import { decodeSessionImages, emptyImageSet } from '../../io/importer.ts';
import { EQUIPMENT_SLOTS, type EquipmentSlot } from '../../io/preview.ts';
import { readFallbacks, removeFallback, writeFallback, type FallbackRecord } from '../../io/fallback.ts';
import { buildSessionRecord, hasUnsavedWork, withTextCopy, type SessionRecord } from '../../io/session.ts';
import { openSessionStore, type SessionStore, type SessionSummary, type StorageError } from '../../io/storage.ts';
import { claimTab, idOfKey, liveTabIds, recordKey } from '../../io/tabs.ts';
import { announceTab } from './tab-channel.ts';
import { clampLevel } from '../../stage/camera.ts';
import { defaultView } from '../view-choice.ts';
import type { UnusedImage } from '../../io/unused.ts';
import { sessionEquipment, sessionLayers, sessionUnused, type EquipmentItem, type HeldImages, type Library } from './assets.ts';
import { UNTITLED, type DocIdentity, type FilesContext } from './context.ts';
import { ledgerFor } from './budget.ts';
import { ask, confirmLoss, droppedLost } from './dialogs.ts';
import type { FileHandle } from './fsa.ts';
import { historyJSON } from './history-json.ts';

export interface SessionWiring {
  /** Reads the stored session (call early; the editor waits for it). */
  prepare(): Promise<void>;
  /** The editor's first state: the restored one, or a fresh one on text. */
  initialState(text: string, extensions: Extension): EditorState;
  /** After the editor exists: restores images and view, or offers the previous session; starts autosaving. */
  start(library: Library): void;
  flush(): Promise<void>;
  stats(): { saves: number; failures: number; lastError: StorageError | null; pending: boolean; startup: string };
}

function restoredState(record: SessionRecord, extensions: Extension): EditorState {
  if (record.history) {
    try {
      const state = EditorState.fromJSON(record.history, { extensions }, { history: historyField });
      const had = docText(state);
      if (had === record.text) return state;
      // Newer text from the fallback: the history's own text plus one step to it, so undo still works.
      let from = 0, end = 0;
      const want = record.text;
      while (from < had.length && from < want.length && had[from] === want[from]) from++;
      while (end < had.length - from && end < want.length - from && had[had.length - 1 - end] === want[want.length - 1 - end]) end++;
      return state.update({ changes: { from, to: had.length - end, insert: want.slice(from, want.length - end) } }).state;
    } catch {
      // An unreadable history: the text alone is restored.
    }
  }
  return EditorState.create({ doc: record.text, extensions });
}

/** The record's images decoded within the budget; without images (a restore that failed before) none are. */
function heldFrom(record: SessionRecord, library: Library, withImages = true): HeldImages {
  const ledger = ledgerFor(null);
  if (!withImages) return { library, parts: emptyImageSet(), equipment: new Map(), layers: (record.layers ?? []).map((l) => ({ kind: l.kind, fileName: l.fileName, text: l.text, model: loadAdl(l.text).model, images: emptyImageSet(), visible: l.visible })) };
  const parts = decodeSessionImages(record.images, ledger);
  const equipment = new Map<EquipmentSlot, EquipmentItem>();
  for (const e of record.equipment ?? []) {
    if (!(EQUIPMENT_SLOTS as readonly string[]).includes(e.slot) || spendBudget(ledger, e.bytes)) continue;
    const r = decodeImage(e.bytes, e.name);
    if (r.ok) equipment.set(e.slot as EquipmentSlot, { slot: e.slot as EquipmentSlot, name: e.name, image: r.image, bytes: e.bytes });
  }
  const layers = (record.layers ?? []).map((l) => ({
    kind: l.kind, fileName: l.fileName, text: l.text, model: loadAdl(l.text).model, images: decodeSessionImages(l.images, ledger), visible: l.visible,
  }));
  const unused: UnusedImage[] = [];
  for (const u of record.unused ?? []) {
    if (spendBudget(ledger, u.bytes)) continue;
    const r = decodeImage(u.bytes, u.name);
    if (r.ok) unused.push({ name: u.name, bytes: u.bytes, image: r.image });
  }
  return { library, parts, equipment, layers, unused };
}

/** A handle IndexedDB can keep: a real FileSystemFileHandle (stand-ins in tests cannot be stored). */
function storableHandle(handle: unknown): unknown {
  const Ctor = (globalThis as { FileSystemFileHandle?: abstract new () => unknown }).FileSystemFileHandle;
  return typeof Ctor === 'function' && handle instanceof Ctor ? handle : undefined;
}

function identityFrom(record: SessionRecord): DocIdentity {
  const h = record.fileHandle as FileHandle | undefined;
  const handle = h && typeof h.createWritable === 'function' && h.name === record.fileName ? h : null;
  return { fileName: record.fileName, handle, lastSavedText: record.lastSavedText, lineEnding: record.lineEnding ?? '\n' };
}

const RESTORING_KEY = 'adl-studio-restoring';

function restoringMark(): string | null {
  try { return localStorage.getItem(RESTORING_KEY); } catch { return null; }
}

function setRestoringMark(value: string | null): void {
  try {
    if (value === null) localStorage.removeItem(RESTORING_KEY);
    else localStorage.setItem(RESTORING_KEY, value);
  } catch { /* no storage: no mark */ }
}

/** Another tab's session as listed: its newest text (IndexedDB or fallback) and whether its tab is open. */
interface OtherSession {
  key: string;
  fileName: string | null;
  savedAt: number;
  unsaved: boolean;
  live: boolean;
  /** Its newest edits are only in the fallback: autosave had failed in that tab. */
  unsavedEdits: boolean;
}

function otherSessions(listed: SessionSummary[], fallbacks: Map<string, FallbackRecord>, own: string, live: Set<string> | null): OtherSession[] {
  const out = new Map<string, OtherSession>();
  const add = (key: string, s: { fileName: string | null; savedAt: number; text: string; lastSavedText: string | null }, unsavedEdits: boolean) => {
    if (key === own || key === 'previous') return;
    const id = idOfKey(key);
    const unsaved = s.lastSavedText === null ? s.text.length > 0 : s.text !== s.lastSavedText;
    out.set(key, { key, fileName: s.fileName, savedAt: s.savedAt, unsaved, live: id !== null && live !== null && live.has(id), unsavedEdits });
  };
  for (const s of listed) {
    const fb = fallbacks.get(s.key);
    if (fb && fb.revision > s.revision) add(s.key, fb, fb.autosaveFailed);
    else add(s.key, s, false);
  }
  for (const [key, fb] of fallbacks) if (!out.has(key)) add(key, fb, fb.autosaveFailed);
  return [...out.values()].sort((a, b) => b.savedAt - a.savedAt);
}

function when(t: number): string {
  if (!t) return 'earlier';
  const d = new Date(t);
  return `${d.toLocaleDateString()} ${d.toLocaleTimeString()}`;
}

export function createSession(ctx: FilesContext, options: { store?: SessionStore } = {}): SessionWiring {
  const session = new Session(ctx, options.store ?? openSessionStore());
  return {
    prepare: () => session.prepare(),
    initialState: (text, extensions) => session.initialState(text, extensions),
    start: (library) => session.start(library),
    flush: () => session.flush(),
    stats: () => session.stats(),
  };
}

/** One tab's session: what it found at start, its record's key and revisions, and the autosaver. */
class Session {
  private record: SessionRecord | null = null;
  private startup: 'fresh' | 'restore' | 'prompt' = 'fresh';
  // This tab's record key, and other tabs' sessions found at start.
  private key = recordKey('unclaimed');
  private others: OtherSession[] = [];
  /** Records taken over by this tab: forgotten once this tab's own record is written. */
  private readonly adopted: string[] = [];
  /** The restored text came from the fallback because autosave had failed. */
  private recoveredEdits = false;
  // Counts changes; savedRevision is the one IndexedDB holds.
  private revision = 0;
  private savedRevision = -1;
  private snapRevision = 0;
  /** A record whose images were not restored (a restore failed before): kept in the session meanwhile. */
  private kept: SessionRecord | null = null;
  private saver: Autosaver | null = null;
  private started = false;
  private saves = 0;
  private failures = 0;
  private lastError: StorageError | null = null;
  private shownError: string | null = null;
  private readonly offMark = document.createElement('span');

  constructor(private readonly ctx: FilesContext, private readonly store: SessionStore) {
    const mark = this.offMark;
    mark.className = 'autosave-off';
    mark.textContent = 'autosave off';
    mark.hidden = true;
    ctx.host.shell.fileName.parentElement?.append(mark);
  }

  private storageProblem(error: StorageError) {
    this.lastError = error;
    this.offMark.hidden = false;
    this.offMark.title = error.message;
    if (this.shownError === error.kind) return;
    this.shownError = error.kind;
    this.ctx.notices.show({ kind: 'error', key: 'autosave', title: error.message });
  }

  private snapshot(): SessionRecord {
    const { ctx, kept } = this;
    const state = ctx.editor.state;
    const s = ctx.host.ui.get();
    this.snapRevision = this.revision;
    return buildSessionRecord({
      revision: this.revision,
      fileName: ctx.doc.fileName,
      text: docText(state),
      // Images not restored yet (after a failed restore) stay in the session until the artist decides.
      images: kept ? kept.images : ctx.held.parts.files,
      history: historyJSON(state),
      view: { view: s.picked, zoom: s.camera.level, pan: { x: s.camera.panX, y: s.camera.panY }, playing: s.playing, autoFit: s.autoFit },
      lastSavedText: ctx.doc.lastSavedText,
      equipment: sessionEquipment(ctx.held),
      layers: sessionLayers(ctx.held),
      unused: kept ? kept.unused ?? [] : sessionUnused(ctx.held),
      lineEnding: ctx.doc.lineEnding,
      ...(storableHandle(ctx.doc.handle) ? { fileHandle: ctx.doc.handle } : {}),
    });
  }

  private applyView(r: SessionRecord) {
    const { host } = this.ctx;
    const model = studioOf(this.ctx.editor.state).doc.model;
    const v = r.view;
    host.ui.set({
      picked: v.view ?? defaultView(model),
      camera: { level: clampLevel(v.zoom), panX: Math.round(v.pan?.x ?? 0), panY: Math.round(v.pan?.y ?? 0) },
      autoFit: v.autoFit ?? false,
      playing: v.playing ?? host.ui.get().playing,
      run: null,
      selectedPart: null,
    });
    if (v.autoFit) host.fit();
  }

  /**
   * The text as a last resort in localStorage, synchronously (a reload or a closed tab can cut an
   * IndexedDB write off); dropped again when IndexedDB already holds this revision.
   */
  private keepText(failed: boolean) {
    if (!this.started) return;
    const { ctx, key } = this;
    if (!failed && !this.lastError && this.savedRevision === this.revision) {
      removeFallback(key);
      return;
    }
    writeFallback({
      key, revision: this.revision, savedAt: Date.now(), fileName: ctx.doc.fileName, text: ctx.text(), lastSavedText: ctx.doc.lastSavedText,
      lineEnding: ctx.doc.lineEnding, autosaveFailed: failed || this.lastError !== null,
    });
  }

  /** A stored session with its newest text; null (and a notice) when it cannot be read. */
  private async loadOther(k: string): Promise<SessionRecord | null> {
    const r = await this.store.load(k);
    if (!r.ok) {
      this.storageProblem(r.error);
      return null;
    }
    return withTextCopy(r.value, readFallbacks().get(k)).record;
  }

  private async restoreOther(choice: OtherSession) {
    const r = await this.loadOther(choice.key);
    if (r) await this.restore(r, choice.key);
  }

  private async offerChoice(offered: OtherSession[]) {
    if (offered.length === 1) return this.restoreOther(offered[0]!);
    const pick = await ask('Restore which session?', `${offered.length} closed tabs left work that was never saved to a file. Restore one here; the others are offered again in the next new tab.`,
      offered.map((o, i) => ({ label: o.fileName ?? UNTITLED, detail: `changed ${when(o.savedAt)}`, value: o, primary: i === 0 })));
    if (pick) await this.restoreOther(pick);
  }

  private async decline(offered: OtherSession[]) {
    // The newest is kept aside as `previous`; the artist chose to start fresh.
    const newest = await this.loadOther(offered[0]!.key);
    if (newest) await this.store.save(newest, 'previous');
    for (const o of offered) {
      await this.store.clear(o.key);
      removeFallback(o.key);
    }
  }

  /**
   * Decodes a record's images with a mark in localStorage that is cleared once the page has drawn
   * them: a mark left over means that restore never finished (the tab ran out of memory), and the
   * next start opens the text without the images and offers them.
   */
  private imagesFor(r: SessionRecord, from: string, library: Library): HeldImages {
    const { ctx } = this;
    const count = r.images.length + (r.equipment?.length ?? 0) + (r.unused?.length ?? 0) + (r.layers ?? []).reduce((n, l) => n + l.images.length, 0);
    if (count === 0) return heldFrom(r, library);
    if (restoringMark() === from) {
      this.kept = r;
      ctx.notices.show({
        kind: 'warning', key: 'restore-images', sticky: true,
        title: 'The last start did not finish restoring this session',
        lines: [
          { text: `Its ${count} image${count === 1 ? '' : 's'} (${formatBytes(r.images.reduce((n, i) => n + i.bytes.length, 0))} of files) may take more memory than the page has. The text is back; the images are not loaded yet.` },
        ],
        actions: [
          { label: 'Open without images', primary: true, run: () => { this.kept = null; setRestoringMark(null); ctx.changed(); } },
          { label: 'Restore the images', run: () => { this.kept = null; ctx.setHeld(markedImages(r, from, ctx.held.library)); } },
        ],
      });
      return heldFrom(r, library, false);
    }
    return markedImages(r, from, library);
  }

  private async restore(r: SessionRecord, from?: string) {
    const { ctx } = this;
    // The restored images replace the held ones: an image dropped on a part is named unless the record has it too.
    const lost = droppedLost(ctx.held.parts.files, (f) => r.images.some((i) => i.part === f.part && i.name === f.name));
    if (!(await confirmLoss(ctx.dirty() ? ctx.displayName() : null, 'Restoring the previous session', lost, 'Restore anyway'))) return;
    if (from) this.adopted.push(from);
    this.revision = Math.max(this.revision, (r.revision ?? 0)) + 1;
    ctx.installState(restoredState(r, ctx.host.extensions()), identityFrom(r), this.imagesFor(r, from ?? this.key, ctx.held.library));
    this.applyView(r);
    ctx.notices.show({ kind: 'ok', key: 'restore', title: `Restored ${r.fileName ?? UNTITLED}`, lines: [{ text: this.kept ? 'Text, undo history and view are as you left them; the images wait for your answer. The text is not saved to a file yet.' : 'Text, images, undo history and view are as you left them; the text is not saved to a file yet.' }] });
  }

  /** Reads the stored sessions: this tab's own comes back, a closed tab's saved one is taken over, unsaved work elsewhere is offered. */
  async prepare(): Promise<void> {
    const tab = await claimTab();
    const key = this.key = recordKey(tab.id);
    const [own, listed, live] = await Promise.all([this.store.load(key), this.store.list(), liveTabIds()]);
    const fallbacks = readFallbacks();
    if (!own.ok) {
      // Keep working without a session; say why once the page is up.
      queueMicrotask(() => this.storageProblem(own.error));
    }
    const mine = withTextCopy(own.ok ? own.value : null, fallbacks.get(key));
    this.recoveredEdits = mine.newer && fallbacks.get(key)?.autosaveFailed === true;
    this.others = otherSessions(listed.ok ? listed.value : [], fallbacks, key, live);
    this.record = mine.record;
    // This tab's own session (a reload, or back after leaving) comes back as it was, unsaved work included.
    if (this.record) {
      this.startup = 'restore';
      this.revision = this.record.revision ?? 0;
      if (!mine.newer) this.savedRevision = this.revision;
      return;
    }
    const abandoned = this.others.filter((o) => !o.live);
    if (abandoned.some((o) => o.unsaved)) {
      this.startup = 'prompt';
      return;
    }
    // A closed tab's document saved to a file comes back silently, and this tab takes its record over.
    const saved = abandoned[0];
    if (saved) await this.adoptSaved(saved);
  }

  private async adoptSaved(saved: OtherSession) {
    const record = await this.loadOther(saved.key);
    if (record && !hasUnsavedWork(record)) {
      this.record = record;
      this.startup = 'restore';
      this.revision = record.revision ?? 0;
      this.adopted.push(saved.key);
    } else {
      this.record = null;
    }
  }

  initialState(text: string, extensions: Extension): EditorState {
    return this.startup === 'restore' && this.record ? restoredState(this.record, extensions) : EditorState.create({ doc: text, extensions });
  }

  start(library: Library): void {
    const { ctx, record } = this;
    if (this.startup === 'restore' && record) {
      ctx.put({ doc: identityFrom(record) });
      ctx.setHeld(this.imagesFor(record, this.adopted[0] ?? this.key, library));
      this.applyView(record);
    } else {
      ctx.setHeld({ ...ctx.held, library });
    }
    ctx.updateTitle();
    announceTab(idOfKey(this.key) ?? this.key, ctx.displayName(), ctx.notices);
    this.showStartNotices();
    this.startAutosave();
    this.started = true;
  }

  /** Edits recovered from the fallback, unsaved work of closed tabs (offered), other open tabs. */
  private showStartNotices() {
    const { notices } = this.ctx;
    if (this.recoveredEdits) {
      notices.show({
        kind: 'warning', key: 'recovered',
        title: 'The latest edits were not in the saved session',
        lines: [{ text: 'Autosave had failed (the browser\'s storage was full); the text was kept apart in this browser and is back. Save it to a file.' }],
      });
    }
    const offered = this.others.filter((o) => !o.live && o.unsaved);
    if (this.startup === 'prompt' && offered.length) {
      notices.show({
        kind: 'warning', key: 'restore', sticky: true,
        title: offered.length === 1 ? 'Unsaved work from an earlier visit' : `Unsaved work from ${offered.length} earlier visits`,
        lines: offered.map((o) => ({
          path: o.fileName ?? UNTITLED,
          text: `changed ${when(o.savedAt)} and never saved to a file.${o.unsavedEdits ? ' The latest edits were not in the saved session (autosave had failed); they were kept apart and come back with it.' : ''}`,
        })),
        actions: [
          { label: 'Restore previous session', primary: true, run: () => void this.offerChoice(offered) },
          { label: 'Start fresh', run: () => void this.decline(offered) },
        ],
      });
    }
    const open = this.others.filter((o) => o.live);
    if (open.length) {
      notices.show({
        kind: 'info', key: 'tabs',
        title: open.length === 1 ? 'ADL Studio is open in another tab' : `ADL Studio is open in ${open.length} other tabs`,
        lines: [
          ...open.map((o) => ({ path: o.fileName ?? UNTITLED, text: o.unsaved ? 'open there with changes not saved to a file' : 'open there' })),
          { text: 'Each tab keeps its own session: what you type here does not change the other tab, and each tab\'s reload brings back its own work.' },
        ],
      });
    }
  }

  /** Every change (text, images, what is on stage) is written by the autosaver; the text is kept aside on hide. */
  private startAutosave() {
    const { ctx } = this;
    const saver = this.saver = createAutosaver({ save: (r) => this.store.save(r, this.key) }, {
      // A big text waits for a pause in typing (each write serialises all of it).
      size: () => ctx.editor.state.doc.length,
      // Serialising the session mid-drag would cost the drag frames; it is written on release.
      busy: () => ctx.editor.state.field(dragActive, false) ?? false,
      onResult: (result) => {
        if (result.ok) this.saved();
        else {
          this.failures++;
          this.storageProblem(result.error);
          this.keepText(true);
        }
      },
    });
    // Before the flush: the synchronous copy is what survives a reload cutting the write off.
    document.addEventListener('visibilitychange', () => { if (document.visibilityState === 'hidden') this.keepText(false); });
    addEventListener('pagehide', () => this.keepText(false));
    flushOnHide(saver, { window, document });
    ctx.onChange(() => {
      if (!this.started) return;
      this.revision++;
      saver.schedule(() => this.snapshot());
    });
    ctx.host.ui.subscribe((s, prev) => {
      const view = s.picked !== prev.picked && (!s.playing || s.picked?.kind !== prev.picked?.kind ||
        (s.picked?.kind === 'animation' && prev.picked?.kind === 'animation' && s.picked.animation !== prev.picked.animation));
      if (view || s.camera !== prev.camera || s.playing !== prev.playing || s.autoFit !== prev.autoFit) ctx.changed();
    });
  }

  /** A write went through: the fallback and the records taken over go, a storage problem is over. */
  private saved() {
    this.saves++;
    this.savedRevision = this.snapRevision;
    if (this.savedRevision === this.revision) removeFallback(this.key);
    for (const k of this.adopted.splice(0)) {
      void this.store.clear(k);
      removeFallback(k);
    }
    if (this.shownError) this.ctx.notices.dismiss('autosave');
    this.shownError = null;
    this.lastError = null;
    this.offMark.hidden = true;
  }

  async flush(): Promise<void> {
    await this.saver?.flush();
  }

  stats() {
    return { saves: this.saves, failures: this.failures, lastError: this.lastError, pending: this.saver?.pending ?? false, startup: this.startup };
  }
}

/** The images of a record, with the mark that tells a restore that never finished (Session.imagesFor). */
function markedImages(r: SessionRecord, from: string, library: Library): HeldImages {
  setRestoringMark(from);
  const held = heldFrom(r, library);
  // Two frames: the stage has taken the images and drawn with them.
  requestAnimationFrame(() => requestAnimationFrame(() => { if (restoringMark() === from) setRestoringMark(null); }));
  return held;
}
