// The undo history as the session stores it: CodeMirror's state JSON without its copy of the
// text. The record holds the text once, and parseSessionRecord puts it back as the history's
// own; state.toJSON would join the whole text again on every write (5 MB for a big file).
import { historyField } from '@codemirror/commands';
import type { EditorState } from '@codemirror/state';

/** A state field's spec, which holds its toJSON (not in the field's public type). */
type WithSpec = { spec?: { toJSON?: (value: unknown, state: EditorState) => unknown } };

/** `state.toJSON({ history: historyField })` without `doc`. */
export function historyJSON(state: EditorState): Record<string, unknown> {
  const toJSON = (historyField as unknown as WithSpec).spec?.toJSON;
  const value: unknown = state.field(historyField, false);
  if (toJSON) return value === undefined ? { selection: state.selection.toJSON() } : { selection: state.selection.toJSON(), history: toJSON(value, state) };
  // Should CodeMirror keep the spec elsewhere one day: the whole JSON, less the text.
  const { doc: _doc, ...rest } = state.toJSON({ history: historyField }) as Record<string, unknown>;
  return rest;
}
