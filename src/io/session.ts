// The autosaved session: everything needed to reopen the page exactly where the artist left it.
import type { View } from '../adl/index.ts';
import type { LayerKind } from './files.ts';

/** Bump when the record's shape changes; older records are migrated or refused in parseSessionRecord. */
export const SESSION_VERSION = 1;

/** An image the session holds, with the part it was given to (matching may have been fuzzy or by hand). */
export interface SessionImage {
  part: string;
  /** The dropped file's path or name, for the parts panel. */
  name: string;
  bytes: Uint8Array;
  /** Matching's naming warning, kept for the parts panel. */
  warning?: string;
  /** Dropped by the user onto the part's row: opening another document must not lose it silently. */
  dropped?: boolean;
}

/** An image that matches no part (issue 17.2): kept, listed under Unused images, matched again as the text changes. */
export interface SessionUnused {
  /** The dropped file's path or name: the game's naming rule is matched against it. */
  name: string;
  bytes: Uint8Array;
}

/** An equipment preview image (HELD_ITEM, HEADGEAR): shown, never part of the document. */
export interface SessionEquipment {
  slot: string;
  name: string;
  bytes: Uint8Array;
}

/** A glow or emissive sibling shown over the main layer. */
export interface SessionLayer {
  kind: LayerKind;
  fileName: string | null;
  text: string;
  images: SessionImage[];
  visible: boolean;
}

/** What the stage shows. */
export interface SessionView {
  /** The animation and frame, or the skeleton, on the stage; null before any. */
  view: View | null;
  zoom: number;
  pan?: { x: number; y: number };
  playing?: boolean;
  /** The stage refits on resize until the artist zooms or pans. */
  autoFit?: boolean;
}

export interface SessionRecord {
  version: typeof SESSION_VERSION;
  /** Date.now() when the snapshot was taken. */
  savedAt: number;
  /** The ADL file's name, as opened or last saved; null for a new document. */
  fileName: string | null;
  text: string;
  images: SessionImage[];
  /**
   * The editor's `state.toJSON({history: historyField})`, stored as given; it holds its own copy
   * of the text, and is dropped on load when that copy is not `text` (so undo never jumps).
   * Written without that copy (`doc`), it belongs to `text`, which parseSessionRecord puts back.
   */
  history: unknown;
  view: SessionView;
  /** The text as last read from or written to a real file; null if it never was. */
  lastSavedText: string | null;
  equipment?: SessionEquipment[];
  layers?: SessionLayer[];
  /** Images that match no part, kept for later matching. */
  unused?: SessionUnused[];
  /** The opened file's line ending (`\r\n`, `\r` or `\n`), restored when saving; the editor keeps `\n`. */
  lineEnding?: string;
  /**
   * The file's File System Access handle, so Save still writes back to it after a reload (IndexedDB
   * stores real handles; the browser asks for write permission again on the first save).
   */
  fileHandle?: unknown;
  /** Counts the session's changes (compared with the localStorage fallback's; the higher is newer). */
  revision?: number;
}

/** Fields the UI fills in; version and savedAt are added here. */
export type SessionSnapshot = Omit<SessionRecord, 'version' | 'savedAt'>;

/** Stamps a snapshot of the UI's state as a record. */
export function buildSessionRecord(snapshot: SessionSnapshot, now: number = Date.now()): SessionRecord {
  return { ...snapshot, version: SESSION_VERSION, savedAt: now };
}

const isObj = (x: unknown): x is Record<string, unknown> => typeof x === 'object' && x !== null && !Array.isArray(x);
const isStr = (x: unknown): x is string => typeof x === 'string';
const isStrOrNull = (x: unknown): x is string | null => x === null || typeof x === 'string';
const isNum = (x: unknown): x is number => typeof x === 'number' && Number.isFinite(x);

function parseView(x: unknown): View | null {
  if (!isObj(x)) return null;
  if (x.kind === 'animation' && isStr(x.animation) && isNum(x.frame)) return { kind: 'animation', animation: x.animation, frame: x.frame };
  if (x.kind === 'skeleton' && isStr(x.skeleton)) return { kind: 'skeleton', skeleton: x.skeleton };
  return null;
}

function parseImages<T extends 'part' | 'slot'>(x: unknown, keyField: T): ({ [K in T]: string } & { name: string; bytes: Uint8Array })[] {
  if (!Array.isArray(x)) return [];
  const out: ({ [K in T]: string } & { name: string; bytes: Uint8Array })[] = [];
  for (const i of x) {
    if (isObj(i) && isStr(i[keyField]) && isStr(i.name) && i.bytes instanceof Uint8Array) {
      const item = { [keyField]: i[keyField], name: i.name, bytes: i.bytes } as { [K in T]: string } & { name: string; bytes: Uint8Array; warning?: string };
      if (isStr(i.warning)) item.warning = i.warning;
      if (i.dropped === true) (item as { dropped?: boolean }).dropped = true;
      out.push(item);
    }
  }
  return out;
}

/**
 * The history blob if it belongs to this text (CodeMirror's JSON has `doc`), else null. One
 * without `doc` was written with the record's text as its own (stored once): it gets it back.
 */
function historyFor(history: unknown, text: string): unknown {
  if (!isObj(history)) return null;
  if (!('doc' in history)) return { ...history, doc: text };
  return history.doc === text ? history : null;
}

export type ParsedSession = { ok: true; record: SessionRecord } | { ok: false; reason: string };

/**
 * Checks a record read back from storage; tolerant of missing optional parts (a bad image or
 * layer is dropped), strict about the text, which is the work that must not be lost.
 */
export function parseSessionRecord(x: unknown): ParsedSession {
  if (!isObj(x)) return { ok: false, reason: 'the saved session is unreadable' };
  if (isNum(x.version) && x.version > SESSION_VERSION) {
    return { ok: false, reason: 'the saved session was written by a newer version of ADL Studio' };
  }
  if (x.version !== SESSION_VERSION || !isStr(x.text)) return { ok: false, reason: 'the saved session is unreadable' };
  const view = isObj(x.view) ? x.view : {};
  const record: SessionRecord = {
    version: SESSION_VERSION,
    savedAt: isNum(x.savedAt) ? x.savedAt : 0,
    fileName: isStrOrNull(x.fileName) ? x.fileName : null,
    text: x.text,
    images: parseImages(x.images, 'part'),
    history: historyFor(x.history, x.text),
    view: { view: parseView(view.view), zoom: isNum(view.zoom) && view.zoom > 0 ? view.zoom : 1 },
    lastSavedText: isStrOrNull(x.lastSavedText) ? x.lastSavedText : null,
  };
  if (isObj(view.pan) && isNum(view.pan.x) && isNum(view.pan.y)) record.view.pan = { x: view.pan.x, y: view.pan.y };
  if (typeof view.playing === 'boolean') record.view.playing = view.playing;
  if (typeof view.autoFit === 'boolean') record.view.autoFit = view.autoFit;
  if (isNum(x.revision)) record.revision = x.revision;
  if (x.lineEnding === '\n' || x.lineEnding === '\r\n' || x.lineEnding === '\r') record.lineEnding = x.lineEnding;
  if (isObj(x.fileHandle) && x.fileHandle.kind === 'file' && isStr(x.fileHandle.name)) record.fileHandle = x.fileHandle;
  if (Array.isArray(x.equipment)) record.equipment = parseImages(x.equipment, 'slot');
  if (Array.isArray(x.unused)) record.unused = x.unused.filter(isObj).filter((u) => isStr(u.name) && u.bytes instanceof Uint8Array).map((u) => ({ name: u.name as string, bytes: u.bytes as Uint8Array }));
  if (Array.isArray(x.layers)) {
    record.layers = x.layers.filter(isObj).filter((l) => (l.kind === 'glow' || l.kind === 'emsv') && isStr(l.text)).map((l) => ({
      kind: l.kind as LayerKind,
      fileName: isStrOrNull(l.fileName) ? l.fileName : null,
      text: l.text as string,
      images: parseImages(l.images, 'part'),
      visible: l.visible !== false,
    }));
  }
  return { ok: true, record };
}

/** True when the record holds text that was never saved to a real file. */
export function hasUnsavedWork(record: SessionRecord): boolean {
  if (record.lastSavedText === null) return record.text.length > 0;
  return record.text !== record.lastSavedText;
}

/**
 * Whether to offer `Restore previous session` for a stored record: it holds work not saved to a
 * file (a crash or a closed tab), and the page does not already show that very text.
 */
export function needsRestorePrompt(record: SessionRecord | null, current?: { text: string } | null): boolean {
  if (!record || !hasUnsavedWork(record)) return false;
  return !current || current.text !== record.text;
}

/** What the fallback store keeps of a record: the text and what it belongs to. */
export interface TextCopy {
  revision: number;
  savedAt: number;
  fileName: string | null;
  text: string;
  lastSavedText: string | null;
  lineEnding?: string;
}

/**
 * The record with the newer of its own text and a copy kept apart (the fallback), by revision;
 * a copy alone (IndexedDB never written) makes a record without images. `newer` says the copy won.
 */
export function withTextCopy(record: SessionRecord | null, copy: TextCopy | null | undefined): { record: SessionRecord | null; newer: boolean } {
  if (!copy || (record && (record.revision ?? 0) >= copy.revision)) return { record, newer: false };
  const base: SessionRecord = record ?? {
    version: SESSION_VERSION, savedAt: copy.savedAt, fileName: copy.fileName, text: copy.text, images: [], history: null,
    view: { view: null, zoom: 1, autoFit: true }, lastSavedText: copy.lastSavedText,
  };
  const out: SessionRecord = { ...base, savedAt: copy.savedAt, fileName: copy.fileName, text: copy.text, lastSavedText: copy.lastSavedText, revision: copy.revision };
  if (copy.lineEnding) out.lineEnding = copy.lineEnding;
  return { record: out, newer: record !== null || copy.text.length > 0 };
}
