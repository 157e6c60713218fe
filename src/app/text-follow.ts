// The text follows the stage: a frame or rest pose picked on the timeline puts the editor's cursor
// on the line that defines it, scrolled into view, without taking the focus from where it is.
import { EditorSelection, type StateEffect, type Text } from '@codemirror/state';
import { EditorView } from '@codemirror/view';
import type { View } from '../adl/index.ts';
import { fromStage } from '../editor/selection-sync.ts';
import { studioOf } from '../editor/state.ts';

/** Where a view is defined in the text: its frame's key (or the animation's), or the skeleton's. */
export function lineOfView(editor: EditorView, view: View): number | null {
  const m = studioOf(editor.state).doc.model;
  if (view.kind === 'skeleton') return m.skeletons.get(view.skeleton)?.entry.keySpan.from ?? null;
  const anim = m.animations.get(view.animation);
  if (!anim) return null;
  return (anim.frames.get(view.frame)?.entry ?? anim.entry).keySpan.from;
}

export function showLineOf(editor: EditorView, view: View): void {
  const pos = lineOfView(editor, view);
  if (pos === null || pos > editor.state.doc.length) return;
  editor.dispatch({
    selection: { anchor: pos }, userEvent: 'select.stage', annotations: fromStage.of(true),
    effects: EditorView.scrollIntoView(pos, { y: 'center', x: 'start' }),
  });
}

/**
 * Scrolls a piece into view keeping its line's start on screen when both fit (a narrow editor
 * scrolled to the piece would show `1; HEAD 0,1` and hide the key); when they do not, the piece's
 * end wins. `doc` is the document the positions are in.
 */
export function revealPiece(doc: Text, from: number, to: number): StateEffect<unknown> {
  const end = Math.min(Math.max(from, to), doc.length);
  return EditorView.scrollIntoView(EditorSelection.range(doc.lineAt(Math.min(from, doc.length)).from, end), { y: 'nearest', x: 'nearest' });
}
