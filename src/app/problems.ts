// The Problems panel: every diagnostic with severity, line and message; clicking one puts the
// editor's cursor on it.
import type { EditorView } from '@codemirror/view';
import type { DiagnosticCounts } from '../adl/index.ts';
import type { Diagnostic, QuickFix } from '../adl/index.ts';
import { applyFix, fixesOf } from '../editor/lint.ts';
import { studioOf } from '../editor/state.ts';
import { h, setAttr, setProp } from './dom.ts';

/** More than this many are summarised; a 5,000-line file should not build 5,000 list items. */
const LIMIT = 400;
/** Problems whose quick fixes get buttons (each is worked out from the text). */
const FIX_ROWS = 100;
const SEVERITY_LABEL = { error: 'Error', warning: 'Warning', info: 'Info' } as const;

/** What the panel lists: the counts, and the first problems in the text (the editor's Studio). */
export interface ProblemSource {
  counts: DiagnosticCounts;
  head(count: number): readonly Diagnostic[];
}

export function mountProblems(el: HTMLElement, editor: EditorView) {
  const count = h('span', { class: 'count' });
  const list = h('ul', { class: 'problem-list' });
  const empty = h('p', { class: 'problems-empty', text: 'No problems: the game loads this file as it is.' });
  el.append(h('div', { class: 'pane-head' }, h('h2', { text: 'Problems' }), count), list, empty);
  let shownFrom: ProblemSource | null = null;
  let shown: readonly Diagnostic[] | null = null;
  let shownKey: string | null = null;
  /** The rows listed, by what they read, for the next list to reuse. */
  let rows = new Map<string, Row[]>();

  function jump(d: Diagnostic) {
    const len = editor.state.doc.length;
    const from = Math.min(d.from, len), to = Math.min(Math.max(d.to, from), len);
    editor.dispatch({ selection: { anchor: from, head: to }, scrollIntoView: true, userEvent: 'select.problem' });
    editor.focus();
  }

  return (source: ProblemSource, lineOf: (pos: number) => number) => {
    if (source === shownFrom) return;
    shownFrom = source;
    // The counts and the first LIMIT only: a keystroke in a file with 100,000 problems lists none of the others.
    const { errors, warnings, infos, total } = source.counts;
    const listed = source.head(LIMIT);
    shown = listed;
    const lines = listed.map((d) => lineOf(d.from));
    // A drag or a keystroke elsewhere keeps the same counts and problems at the same lines: keep the list.
    const key = `${errors}|${warnings}|${infos}\n` + listed.map((d, i) => `${d.severity}|${lines[i]}|${d.code}|${d.message}`).join('\n');
    if (key === shownKey) return;
    shownKey = key;
    const studio = studioOf(editor.state);
    setProp(count, 'textContent', total === 0 ? 'none'
      : [errors && `${errors} error${errors > 1 ? 's' : ''}`, warnings && `${warnings} warning${warnings > 1 ? 's' : ''}`, infos && `${infos} info`]
        .filter(Boolean).join(' · '));
    setProp(count, 'className', `count ${errors ? 'has-error' : warnings ? 'has-warning' : ''}`);
    // A row that reads exactly as before (severity, line, message, fixes) is kept: a keystroke
    // that adds or removes one problem builds one row, not the 400 listed.
    const reusable = rows;
    rows = new Map();
    const items: HTMLElement[] = listed.map((d, i) => {
      const line = lines[i]!;
      const fixes = i < FIX_ROWS ? fixesOf(studio.doc, d, studio.assets) : [];
      const rowKey = `${d.severity}|${line}|${d.code}|${d.message}|${fixes.map((f) => f.title).join('|')}`;
      const row = reusable.get(rowKey)?.pop() ?? makeRow(d, line, fixes);
      row.slot.i = i;
      const id = `problem-${i}`;
      if (row.message.id !== id) {
        row.message.id = id;
        setAttr(row.button, 'aria-describedby', id);
      }
      const same = rows.get(rowKey);
      if (same) same.push(row);
      else rows.set(rowKey, [row]);
      return row.li;
    });
    if (total > LIMIT) {
      items.push(h('li', { class: 'problem-more', text: `Showing first ${LIMIT.toLocaleString('en-US')} of ${total.toLocaleString('en-US')}` }));
    }
    patchChildren(list, items);
    setProp(empty, 'hidden', total > 0);
  };

  function makeRow(d: Diagnostic, line: number, fixes: readonly QuickFix[]): Row {
    // The row's place in the list now (the list outlives edits that keep its content).
    const slot = { i: 0 };
    // A short name (where and how bad); the message is its description.
    const message = h('span', { class: 'message', text: d.message });
    const button = h('button', {
      type: 'button', class: 'problem', title: `Go to line ${line}`, 'aria-label': `${SEVERITY_LABEL[d.severity]}, line ${line}`,
    },
      h('span', { class: `sev sev-${d.severity}`, text: SEVERITY_LABEL[d.severity] }),
      h('span', { class: 'where', text: `Line ${line}` }),
      message,
      h('span', { class: 'code', text: d.code }),
    );
    // Jump to where the problem is now.
    button.addEventListener('click', () => jump(shown?.[slot.i] ?? d));
    // Its quick fixes, as buttons named by the fix (the same the hover offers).
    if (fixes.length === 0) return { li: h('li', { class: `problem-item sev-${d.severity}` }, button), button, message, slot };
    const group = h('div', { class: 'problem-fixes', role: 'group', 'aria-label': `Fixes for line ${line}` },
      ...fixes.map((f) => {
        const fb = h('button', { type: 'button', class: 'tool problem-fix', text: f.title });
        fb.addEventListener('click', () => {
          if (applyFix(editor, shown?.[slot.i] ?? d, f.title)) editor.focus();
        });
        return fb;
      }));
    return { li: h('li', { class: `problem-item sev-${d.severity}` }, button, group), button, message, slot };
  }
}

interface Row {
  li: HTMLElement;
  button: HTMLButtonElement;
  message: HTMLElement;
  slot: { i: number };
}

/** Makes `parent`'s children exactly `items`, moving only what changed place. */
function patchChildren(parent: HTMLElement, items: readonly HTMLElement[]): void {
  let at = parent.firstElementChild;
  for (const el of items) {
    if (el === at) at = at.nextElementSibling;
    else parent.insertBefore(el, at);
  }
  while (at) {
    const next = at.nextElementSibling;
    at.remove();
    at = next;
  }
}
