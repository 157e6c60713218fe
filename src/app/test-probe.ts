// A small read-only window into the running app for end-to-end tests and benchmarks: what was
// composed and drawn, and where. Nothing here changes state.
import { redoDepth, undoDepth } from '@codemirror/commands';
import type { EditorView } from '@codemirror/view';
import { docText, studioOf, textsBuilt } from '../editor/state.ts';
import type { Commands } from './commands.ts';
import type { StageFigures, StageShown } from './stage-view.ts';
import type { Ui } from './ui.ts';

export interface StudioProbe {
  text(): string;
  /** Times a document's whole text was built (joined from its lines). */
  textsBuilt(): number;
  ui(): Record<string, unknown>;
  /** The core's composed frame (straight RGBA) and the uploaded display image (opaque). */
  frame(): { width: number; height: number; data: number[] } | null;
  display(): { width: number; height: number; data: number[] } | null;
  transform(): { zoom: number; offsetX: number; offsetY: number; flip: boolean; originX: number; dpr: number; width: number; height: number; stale: boolean } | null;
  draws(): number;
  /** Draws that rendered (a draw whose picture is unchanged renders nothing). */
  renders(): number;
  /**
   * Where the stage is drawn (a worker, or the page's thread where a worker cannot), how many
   * scenes asked for are not on the canvas yet, and how many of them are in the worker unrendered.
   */
  stageThread(): { by: 'worker' | 'page' | null; pending: number; queued: number; lags: number[] };
  /** performance.now() of the first drawn frame (from navigation start) and of the last draw (its picture on the canvas). */
  firstDrawAt(): number;
  lastDrawAt(): number;
  diagnostics(): { severity: string; code: string; from: number; to: number }[];
  commands(): string[];
  /** The editor's main selection (offsets into text()). */
  selection(): { anchor: number; head: number };
  /** Undo and redo steps in the editor's history. */
  history(): { undo: number; redo: number };
}

declare global {
  interface Window {
    __adlStudio?: StudioProbe;
  }
}

const copy = (img: { width: number; height: number; data: Uint8Array }) => ({ width: img.width, height: img.height, data: Array.from(img.data) });

export function installTestProbe(app: { editor: EditorView; ui: Ui; stage: { shown(): StageShown; figures(): StageFigures }; commands: Commands }): void {
  const { editor, ui, stage, commands } = app;
  const drawn = () => stage.shown().drawn;
  window.__adlStudio = Object.freeze({
    text: () => docText(editor.state),
    textsBuilt: () => textsBuilt(editor.state),
    ui: () => ({ ...ui.get() }),
    frame: () => {
      const d = drawn();
      return d ? copy(d.frame) : null;
    },
    display: () => {
      const d = drawn();
      return d ? copy(d.display) : null;
    },
    transform: () => {
      const d = drawn();
      return d ? { ...d.transform, dpr: d.viewport.dpr, width: d.viewport.width, height: d.viewport.height, stale: d.stale } : null;
    },
    draws: () => stage.figures().draws,
    renders: () => stage.figures().renders,
    stageThread: () => {
      const f = stage.figures();
      return { by: f.drawnBy, pending: f.pending, queued: f.queued, lags: [...f.lags] };
    },
    firstDrawAt: () => stage.figures().firstDrawAt,
    lastDrawAt: () => stage.figures().lastDrawAt,
    diagnostics: () => studioOf(editor.state).diagnostics.map(({ severity, code, from, to }) => ({ severity, code, from, to })),
    commands: () => commands.list().map((c) => c.id),
    selection: () => ({ anchor: editor.state.selection.main.anchor, head: editor.state.selection.main.head }),
    history: () => ({ undo: undoDepth(editor.state), redo: redoDepth(editor.state) }),
  });
}
