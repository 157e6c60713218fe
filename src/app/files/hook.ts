// A read-only window into the file features for end-to-end tests: the document's identity, the
// held images, notices and the autosave. `flushAutosave` only writes what is already pending.
import type { FilesContext } from './context.ts';
import type { SessionWiring } from './session.ts';

export interface FilesHook {
  fileName(): string;
  dirty(): boolean;
  lineEnding(): string;
  hasHandle(): boolean;
  lastSavedText(): string | null;
  /** The artist's part images: part, file, state. */
  images(): { part: string; path: string; state: string; warning?: string; error?: string }[];
  equipment(): { slot: string; name: string; width: number; height: number }[];
  /** Images kept although they match no part (issue 17.2). */
  unused(): { name: string; width: number; height: number }[];
  layers(): { kind: string; fileName: string | null; visible: boolean }[];
  notices(): { kind: string; title: string; lines: string[] }[];
  autosave(): { saves: number; failures: number; error: string | null; pending: boolean; startup: string };
  flushAutosave(): Promise<void>;
}

declare global {
  interface Window {
    __adlFiles?: FilesHook;
  }
}

export function installFilesHook(ctx: FilesContext, session: SessionWiring): void {
  window.__adlFiles = Object.freeze({
    fileName: () => ctx.displayName(),
    dirty: () => ctx.dirty(),
    lineEnding: () => ctx.doc.lineEnding,
    hasHandle: () => ctx.doc.handle !== null,
    lastSavedText: () => ctx.doc.lastSavedText,
    images: () => [...ctx.held.parts.states].map(([part, s]) => (s.state === 'loaded'
      ? { part, path: s.path, state: s.state, ...(s.warning ? { warning: s.warning } : {}) }
      : { part, path: s.path, state: s.state, error: s.error })),
    equipment: () => [...ctx.held.equipment.values()].map((e) => ({ slot: e.slot, name: e.name, width: e.image.width, height: e.image.height })),
    unused: () => (ctx.held.unused ?? []).map((u) => ({ name: u.name, width: u.image.width, height: u.image.height })),
    layers: () => ctx.held.layers.map((l) => ({ kind: l.kind, fileName: l.fileName, visible: l.visible })),
    notices: () => ctx.notices.current(),
    autosave: () => {
      const s = session.stats();
      return { saves: s.saves, failures: s.failures, error: s.lastError?.message ?? null, pending: s.pending, startup: s.startup };
    },
    flushAutosave: () => session.flush(),
  });
}
