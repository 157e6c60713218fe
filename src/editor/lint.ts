// A thin adapter from the core's diagnostics to @codemirror/lint marks, pushed straight from the
// model field after every change (no lint timer), so a mark shows in the same frame as the edit.
import { setDiagnostics, type Action, type Diagnostic as LintDiagnostic } from '@codemirror/lint';
import type { EditorState } from '@codemirror/state';
import { ViewPlugin, type EditorView, type ViewUpdate } from '@codemirror/view';
import type { Diagnostic } from '../adl/index.ts';
import { studioField } from './state.ts';

/** Quick fixes for slips whose repair is certain. */
function actionsFor(d: Diagnostic, state: EditorState): Action[] | undefined {
  const text = state.sliceDoc(d.from, d.to);
  const replace = (name: string, insert: string, from = d.from, to = d.to): Action => ({
    name,
    apply: (view) => view.dispatch({ changes: { from, to, insert }, userEvent: 'input.fix' }),
  });
  switch (d.code) {
    case 'space-in-vector':
      return [replace('Remove the spaces', text.replace(/ +/g, ''))];
    case 'space-after-semicolon': {
      // The span starts at the piece; the spaces are its start.
      const spaces = /^ +/.exec(text);
      return spaces ? [replace('Remove the space', '', d.from, d.from + spaces[0].length)] : undefined;
    }
    case 'empty-piece':
      return text === ';' ? [replace('Remove the extra ";"', '')] : undefined;
    case 'tab-in-piece':
      return [replace('Use a space', text.replace(/\t+/g, ' '))];
    default:
      return undefined;
  }
}

/** The core's diagnostics as lint diagnostics, clamped to the document. */
export function toLintDiagnostics(state: EditorState, list: readonly Diagnostic[]): LintDiagnostic[] {
  const len = state.doc.length;
  return list.map((d) => {
    const from = Math.min(Math.max(0, d.from), len);
    const to = Math.min(Math.max(from, d.to), len);
    const actions = actionsFor(d, state);
    return { from, to, severity: d.severity, message: d.message, source: d.code, ...(actions ? { actions } : {}) };
  });
}

/**
 * Pushes the field's diagnostics into the lint state. A plugin cannot dispatch during an update,
 * so the push runs as a microtask: after this update, before the browser paints.
 */
export const diagnosticsSync = ViewPlugin.fromClass(
  class {
    private queued = false;
    private live = true;
    constructor(private readonly view: EditorView) {
      this.queue();
    }
    update(u: ViewUpdate) {
      if (u.state.field(studioField) !== u.startState.field(studioField)) this.queue();
    }
    destroy() {
      this.live = false;
    }
    private queue() {
      if (this.queued) return;
      this.queued = true;
      queueMicrotask(() => {
        this.queued = false;
        if (!this.live) return;
        const state = this.view.state;
        this.view.dispatch(setDiagnostics(state, toLintDiagnostics(state, state.field(studioField).diagnostics)));
      });
    }
  },
);
