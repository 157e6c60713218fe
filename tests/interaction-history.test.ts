// A drag through the editor's history: many text steps, one undo step, older history intact, and
// Escape leaving text and history as they were. Runs on a bare EditorState (no view needed).
import { history, redo, redoDepth, undo, undoDepth } from '@codemirror/commands';
import { EditorState, Transaction, type TransactionSpec } from '@codemirror/state';
import { describe, expect, it } from 'vitest';
import { applyChanges, diffTexts } from '../src/adl/index.ts';
import { joinDragSteps, stepChange, TextDrag, type EditorHost } from '../src/editor/drag-history.ts';

function host(doc: string): EditorHost & { texts(): string } {
  const h = {
    state: EditorState.create({ doc, extensions: history({ joinToEvent: joinDragSteps }) }),
    dispatch(tr: Transaction) {
      h.state = tr.state;
    },
    texts: () => h.state.doc.toString(),
  };
  return h;
}

const run = (h: EditorHost, cmd: typeof undo) => cmd({ state: h.state, dispatch: (tr) => h.dispatch(tr) });
const type = (h: EditorHost, spec: TransactionSpec) => h.dispatch(h.state.update({ userEvent: 'input.type', ...spec }));

/** A drag of the digit at `at` through the values given, released on the last one. */
function drag(h: EditorHost, at: number, values: string[], end: 'commit' | 'cancel' = 'commit') {
  const d = new TextDrag(h);
  for (const v of values) d.update([{ from: at, to: at + 1, insert: v }], at);
  if (end === 'commit') d.commit();
  else d.cancel();
}

describe('a drag in the history', () => {
  it('is one undo step however many moves it writes, and redo brings back the final text', () => {
    const h = host('HEAD 0,17');
    drag(h, 5, ['1', '2', '3', '2']);
    expect(h.texts()).toBe('HEAD 2,17');
    expect(undoDepth(h.state)).toBe(1);
    run(h, undo);
    expect(h.texts()).toBe('HEAD 0,17');
    run(h, redo);
    expect(h.texts()).toBe('HEAD 2,17');
  });

  it('two drags of one joint undo one by one to the exact texts (the naive way corrupts them)', () => {
    const h = host('HEAD 0,17');
    drag(h, 5, ['1', '2']);
    drag(h, 5, ['3', '4', '5']);
    expect(undoDepth(h.state)).toBe(2);
    run(h, undo);
    expect(h.texts()).toBe('HEAD 2,17');
    run(h, undo);
    expect(h.texts()).toBe('HEAD 0,17');
    run(h, redo);
    run(h, redo);
    expect(h.texts()).toBe('HEAD 5,17');

    // What "moves with addToHistory: false, then revert and one recorded change" gives instead.
    let s = EditorState.create({ doc: 'HEAD 0,17', extensions: history() });
    const set = (d: string, recorded: boolean) => {
      s = s.update({ changes: { from: 5, to: 6, insert: d }, ...(recorded ? {} : { annotations: Transaction.addToHistory.of(false) }), userEvent: 'input.drag' }).state;
    };
    set('1', false); set('0', false); set('2', true);
    set('3', false); set('2', false); set('5', true);
    undo({ state: s, dispatch: (tr) => { s = tr.state; } });
    undo({ state: s, dispatch: (tr) => { s = tr.state; } });
    expect(s.doc.toString()).toBe('HEAD 20,17');
  });

  it('never joins the typing before it or after it', () => {
    const h = host('HEAD 0,17');
    type(h, { changes: { from: 9, insert: ';' } });
    drag(h, 5, ['1', '2']);
    type(h, { changes: { from: 10, insert: 'T' } });
    expect(undoDepth(h.state)).toBe(3);
    run(h, undo);
    expect(h.texts()).toBe('HEAD 2,17;');
    run(h, undo);
    expect(h.texts()).toBe('HEAD 0,17;');
    run(h, undo);
    expect(h.texts()).toBe('HEAD 0,17');
  });

  it('joins steps that touch different places (x, then y, then a new piece)', () => {
    const h = host('A 0,0');
    const d = new TextDrag(h);
    d.update(diffTexts('A 0,0', 'A 1,0'));
    d.update([{ from: 2, to: 3, insert: '1' }, { from: 4, to: 5, insert: '5' }]);
    d.update([{ from: 2, to: 3, insert: '1' }, { from: 4, to: 5, insert: '5' }, { from: 5, to: 5, insert: ';B 2,2' }]);
    expect(h.texts()).toBe('A 1,5;B 2,2');
    d.commit();
    expect(undoDepth(h.state)).toBe(1);
    run(h, undo);
    expect(h.texts()).toBe('A 0,0');
  });

  it('Escape restores the text and the older history exactly, and leaves nothing to redo that changes text', () => {
    const h = host('HEAD 0,17');
    type(h, { changes: { from: 9, insert: ';' } });
    const before = h.state.doc;
    drag(h, 5, ['1', '2', '3'], 'cancel');
    expect(h.texts()).toBe('HEAD 0,17;');
    expect(h.state.doc.eq(before)).toBe(true);
    expect(undoDepth(h.state)).toBe(1);
    // The next undo is the typing before the drag.
    run(h, undo);
    expect(h.texts()).toBe('HEAD 0,17');

    const r = host('HEAD 0,17');
    drag(r, 5, ['1', '2'], 'cancel');
    run(r, redo);
    expect(r.texts()).toBe('HEAD 0,17');
  });

  it('a drag that wrote nothing leaves no trace, and stops writing once someone else changes the text', () => {
    const h = host('HEAD 0,17');
    const quiet = new TextDrag(h);
    quiet.update([]);
    quiet.commit();
    expect(undoDepth(h.state)).toBe(0);
    const d = new TextDrag(h);
    d.update(diffTexts('HEAD 0,17', 'HEAD 1,17'));
    type(h, { changes: { from: 0, insert: '#' } });
    expect(d.interrupted).toBe(true);
    expect(d.update(diffTexts('HEAD 0,17', 'HEAD 2,17'))).toBe(false);
    d.cancel();
    expect(h.texts()).toBe('#HEAD 1,17');
    expect(redoDepth(h.state)).toBe(0);
  });
});

describe('a drag step', () => {
  it('is the change between the snapshot with one edit and with the next, found in the touched stretch only', () => {
    const snap = 'X=1\nSKELETON=HEAD 0,17;TORSO 0,7\nANIM_A_1=HEAD 1,0\n# end\n';
    const x = snap.indexOf('0,17'), y = x + 2, f = snap.indexOf('1,0'), end = snap.indexOf('\n# end');
    const edits = [
      [],
      [{ from: x, to: x + 1, insert: '12' }],
      [{ from: x, to: x + 1, insert: '12' }, { from: y, to: y + 2, insert: '-3' }],
      [{ from: f, to: f + 1, insert: '2' }],
      [{ from: end, to: end, insert: ';TORSO 1,1' }],
      [],
    ];
    for (let i = 1; i < edits.length; i++) {
      const a = applyChanges(snap, edits[i - 1]!), b = applyChanges(snap, edits[i]!);
      const c = stepChange(snap, edits[i - 1]!, edits[i]!);
      expect(c && applyChanges(a, [c])).toBe(b);
      // As small as a whole-text diff.
      expect(c).toEqual(diffTexts(a, b)[0]);
    }
    // An edit that rewrites a number as it was gives no step.
    expect(stepChange(snap, [{ from: x, to: x + 1, insert: '0' }], [])).toBeNull();
  });
});
