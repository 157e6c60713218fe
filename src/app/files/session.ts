// The autosaved session: every change is written to IndexedDB within half a second (text,
// images, undo history, what is on stage, zoom). A reload restores it exactly; a page opened
// afresh restores a saved document silently, and offers work that was never saved to a file (a
// crash, a closed tab) with `Restore previous session`.
import { historyField } from '@codemirror/commands';
import { EditorState, type Extension } from '@codemirror/state';
import { decodeImage } from '../../adl/codecs/index.ts';
import { loadAdl } from '../../adl/load.ts';
import { dragActive } from '../../editor/drag-history.ts';
import { docText, studioOf } from '../../editor/state.ts';
import { createAutosaver, flushOnHide, type Autosaver } from '../../io/autosave.ts';
import { decodeSessionImages } from '../../io/importer.ts';
import { EQUIPMENT_SLOTS, type EquipmentSlot } from '../../io/preview.ts';
import { buildSessionRecord, startupAction, type SessionRecord } from '../../io/session.ts';
import { openSessionStore, type SessionStore, type StorageError } from '../../io/storage.ts';
import { clampLevel } from '../../stage/camera.ts';
import { defaultView } from '../selection.ts';
import { sessionEquipment, sessionLayers, type EquipmentItem, type HeldImages, type Library } from './assets.ts';
import { UNTITLED, type DocIdentity, type FilesContext } from './context.ts';
import { confirmReplace } from './dialogs.ts';
import type { FileHandle } from './fsa.ts';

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
      if (docText(state.doc) === record.text) return state;
    } catch {
      // An unreadable history: the text alone is restored.
    }
  }
  return EditorState.create({ doc: record.text, extensions });
}

function heldFrom(record: SessionRecord, library: Library): HeldImages {
  const equipment = new Map<EquipmentSlot, EquipmentItem>();
  for (const e of record.equipment ?? []) {
    if (!(EQUIPMENT_SLOTS as readonly string[]).includes(e.slot)) continue;
    const r = decodeImage(e.bytes, e.name);
    if (r.ok) equipment.set(e.slot as EquipmentSlot, { slot: e.slot as EquipmentSlot, name: e.name, image: r.image, bytes: e.bytes });
  }
  const layers = (record.layers ?? []).map((l) => ({
    kind: l.kind, fileName: l.fileName, text: l.text, model: loadAdl(l.text).model, images: decodeSessionImages(l.images), visible: l.visible,
  }));
  return { library, parts: decodeSessionImages(record.images), equipment, layers };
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

/** This page load is a reload (or back/forward) of the same tab. */
function reloaded(): boolean {
  const nav = performance.getEntriesByType?.('navigation')[0] as PerformanceNavigationTiming | undefined;
  return nav?.type === 'reload' || nav?.type === 'back_forward';
}

function when(t: number): string {
  if (!t) return 'earlier';
  const d = new Date(t);
  return `${d.toLocaleDateString()} ${d.toLocaleTimeString()}`;
}

export function createSession(ctx: FilesContext, options: { store?: SessionStore } = {}): SessionWiring {
  const store = options.store ?? openSessionStore();
  const { notices, host } = ctx;
  let record: SessionRecord | null = null;
  let startup: 'fresh' | 'restore' | 'prompt' = 'fresh';
  let saver: Autosaver | null = null;
  let started = false;
  let saves = 0, failures = 0;
  let lastError: StorageError | null = null;
  let shownError: string | null = null;

  const offMark = document.createElement('span');
  offMark.className = 'autosave-off';
  offMark.textContent = 'autosave off';
  offMark.hidden = true;
  host.shell.fileName.parentElement?.append(offMark);

  function storageProblem(error: StorageError) {
    lastError = error;
    offMark.hidden = false;
    offMark.title = error.message;
    if (shownError === error.kind) return;
    shownError = error.kind;
    notices.show({ kind: 'error', key: 'autosave', title: error.message });
  }

  function snapshot(): SessionRecord {
    const state = ctx.editor().state;
    const s = host.ui.get();
    return buildSessionRecord({
      fileName: ctx.doc.fileName,
      text: docText(state.doc),
      images: ctx.held.parts.files,
      history: state.toJSON({ history: historyField }),
      view: { view: s.picked, zoom: s.camera.level, pan: { x: s.camera.panX, y: s.camera.panY }, playing: s.playing, autoFit: s.autoFit },
      lastSavedText: ctx.doc.lastSavedText,
      equipment: sessionEquipment(ctx.held),
      layers: sessionLayers(ctx.held),
      lineEnding: ctx.doc.lineEnding,
      ...(storableHandle(ctx.doc.handle) ? { fileHandle: ctx.doc.handle } : {}),
    });
  }

  function applyView(r: SessionRecord) {
    const model = studioOf(ctx.editor().state).doc.model;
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

  async function restore(r: SessionRecord) {
    if (ctx.dirty() && !(await confirmReplace(ctx.displayName(), 'Restoring the previous session'))) return;
    ctx.installState(restoredState(r, ctx.extensions ?? []), identityFrom(r), heldFrom(r, ctx.held.library));
    applyView(r);
    notices.show({ kind: 'ok', key: 'restore', title: `Restored ${r.fileName ?? UNTITLED}`, lines: [{ text: 'Text, images, undo history and view are as you left them; the text is not saved to a file yet.' }] });
  }

  return {
    async prepare() {
      const r = await store.load();
      if (!r.ok) {
        // Keep working without a session; say why once the page is up.
        queueMicrotask(() => storageProblem(r.error));
        return;
      }
      record = r.value;
      startup = startupAction(record);
      // A reload of this very tab is not a crash or a closed tab: it comes back as it was, unsaved work included.
      if (startup === 'prompt' && reloaded()) startup = 'restore';
    },

    initialState(text, extensions) {
      return startup === 'restore' && record ? restoredState(record, extensions) : EditorState.create({ doc: text, extensions });
    },

    start(library) {
      if (startup === 'restore' && record) {
        ctx.doc = identityFrom(record);
        ctx.setHeld(heldFrom(record, library));
        applyView(record);
      } else {
        ctx.setHeld({ ...ctx.held, library });
      }
      ctx.updateTitle();
      if (startup === 'prompt' && record) {
        const previous = record;
        // A copy that later autosaves cannot overwrite, whatever the artist answers.
        void store.save(previous, 'previous');
        notices.show({
          kind: 'warning', key: 'restore', sticky: true,
          title: 'Unsaved work from an earlier visit',
          lines: [{ path: previous.fileName ?? UNTITLED, text: `changed ${when(previous.savedAt)} and never saved to a file.` }],
          actions: [
            { label: 'Restore previous session', primary: true, run: () => void restore(previous) },
            { label: 'Start fresh', run: () => undefined },
          ],
        });
      }
      saver = createAutosaver(store, {
        // Serialising the session mid-drag would cost the drag frames; it is written on release.
        busy: () => ctx.editor().state.field(dragActive, false) ?? false,
        onResult(result) {
          if (result.ok) {
            saves++;
            if (shownError) notices.dismiss('autosave');
            shownError = null;
            lastError = null;
            offMark.hidden = true;
          } else {
            failures++;
            storageProblem(result.error);
          }
        },
      });
      flushOnHide(saver, { window, document });
      ctx.onChange(() => {
        if (started) saver!.schedule(snapshot);
      });
      host.ui.subscribe((s, prev) => {
        const view = s.picked !== prev.picked && (!s.playing || s.picked?.kind !== prev.picked?.kind ||
          (s.picked?.kind === 'animation' && prev.picked?.kind === 'animation' && s.picked.animation !== prev.picked.animation));
        if (view || s.camera !== prev.camera || s.playing !== prev.playing || s.autoFit !== prev.autoFit) ctx.changed();
      });
      started = true;
    },

    async flush() {
      await saver?.flush();
    },

    stats: () => ({ saves, failures, lastError, pending: saver?.pending ?? false, startup }),
  };
}
