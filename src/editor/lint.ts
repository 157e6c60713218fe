// A thin adapter from the core's diagnostics to @codemirror/lint marks. The marks ride along in
// the very transaction that changed the text (no lint timer, no second dispatch), so they are
// drawn in the same update as the keystroke.
import { linter, setDiagnosticsEffect, type Action, type Diagnostic as LintDiagnostic } from '@codemirror/lint';
import { EditorState, type Extension } from '@codemirror/state';
import type { AdlDocument, Diagnostic } from '../adl/index.ts';
import { quickFixes } from '../adl/edit/index.ts';
import { assetsField, deriveStudio, parseAdl, setAssets } from './state.ts';

const FIXABLE = new Set<string>([
  'frame-missing', 'reserved-key-case', 'missing-reserved-key', 'empty-piece', 'space-after-semicolon',
  'space-in-vector', 'tab-in-piece', 'piece-extra-text', 'bodypart-case',
]);
/** Beyond this many diagnostics, fixes are not offered (each search scans the entries). */
const FIX_LIMIT = 200;

/** The core's quick fixes as lint actions; each applies as one undoable transaction. */
function actionsFor(doc: AdlDocument, d: Diagnostic): Action[] | undefined {
  if (!FIXABLE.has(d.code)) return undefined;
  const fixes = quickFixes(doc, d);
  if (fixes.length === 0) return undefined;
  return fixes.map((f) => ({
    name: f.title,
    apply: (view) => {
      // Only apply to the text the fix was computed for.
      if (view.state.doc.toString() !== doc.text) return;
      view.dispatch({ changes: f.changes, userEvent: 'input.fix', scrollIntoView: true });
    },
  }));
}

/** The core's diagnostics as lint diagnostics, clamped to the document. */
export function toLintDiagnostics(len: number, doc: AdlDocument, list: readonly Diagnostic[]): LintDiagnostic[] {
  return list.map((d, i) => {
    const from = Math.min(Math.max(0, d.from), len);
    const to = Math.min(Math.max(from, d.to), len);
    const actions = i < FIX_LIMIT ? actionsFor(doc, d) : undefined;
    return { from, to, severity: d.severity, message: d.message, source: d.code, ...(actions ? { actions } : {}) };
  });
}

/**
 * Adds the new text's diagnostics to every transaction that changes the text or the images. The
 * parse is cached by text, so the model field reuses this very reading instead of parsing again.
 */
const diagnosticsInTransaction = EditorState.transactionExtender.of((tr) => {
  const assetsChanged = tr.effects.some((e) => e.is(setAssets));
  if (!tr.docChanged && !assetsChanged) return null;
  let assets = tr.startState.field(assetsField);
  for (const e of tr.effects) if (e.is(setAssets)) assets = e.value;
  const doc = parseAdl(tr.newDoc.toString());
  const studio = deriveStudio(doc, assets);
  return { effects: setDiagnosticsEffect.of(toLintDiagnostics(tr.newDoc.length, doc, studio.diagnostics)) };
});

/** The lint state (marks, hover, gutter data) without a lint source, fed by the extender. */
export const adlLint: Extension = [linter(null), diagnosticsInTransaction];
