// Typing over a selection goes through CodeMirror, not the browser's own editing: Chromium,
// deleting a selection that crosses the editor's coloured spans, writes style attributes to keep
// their look, which the strict style-src refuses (a CSP violation in the console for each).
import { EditorView } from '@codemirror/view';

export const typeOverSelection = EditorView.domEventHandlers({
  beforeinput(event, view) {
    // Composition (IME) input stays with the browser: CodeMirror follows it as it goes.
    if (event.inputType !== 'insertText' || event.isComposing || event.data === null) return false;
    if (view.state.selection.ranges.every((r) => r.empty)) return false;
    event.preventDefault();
    view.dispatch(view.state.replaceSelection(event.data), { scrollIntoView: true, userEvent: 'input.type' });
    return true;
  },
});
