// The Problems panel: every diagnostic with severity, line and message; clicking one puts the
// editor's cursor on it.
import type { EditorView } from '@codemirror/view';
import type { DiagnosticCounts } from '../adl/index.ts';
import type { Diagnostic } from '../adl/index.ts';
import { applyFix, fixesOf } from '../editor/lint.ts';
import { studioOf } from '../editor/state.ts';
import { h, setProp } from './dom.ts';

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

  function jump(d: Diagnostic) {
    const view = editor;
    const len = view.state.doc.length;
    const from = Math.min(d.from, len), to = Math.min(Math.max(d.to, from), len);
    view.dispatch({ selection: { anchor: from, head: to }, scrollIntoView: true, userEvent: 'select.problem' });
    view.focus();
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
    const items = listed.map((d, i) => {
      const line = lines[i]!;
      const id = `problem-${i}`;
      // A short name (where and how bad); the message is its description.
      const b = h('button', {
        type: 'button', class: 'problem', title: `Go to line ${line}`,
        'aria-label': `${SEVERITY_LABEL[d.severity]}, line ${line}`, 'aria-describedby': id,
      },
        h('span', { class: `sev sev-${d.severity}`, text: SEVERITY_LABEL[d.severity] }),
        h('span', { class: 'where', text: `Line ${line}` }),
        h('span', { class: 'message', id, text: d.message }),
        h('span', { class: 'code', text: d.code }),
      );
      // The list outlives edits that keep its content: jump to where the problem is now.
      b.addEventListener('click', () => jump(shown?.[i] ?? d));
      // Its quick fixes, as buttons named by the fix (the same the hover offers).
      const fixes = i < FIX_ROWS ? fixesOf(studio.doc, d, studio.assets) : [];
      if (fixes.length === 0) return h('li', { class: `problem-item sev-${d.severity}` }, b);
      const row = h('div', { class: 'problem-fixes', role: 'group', 'aria-label': `Fixes for line ${line}` },
        ...fixes.map((f) => {
          const fb = h('button', { type: 'button', class: 'tool problem-fix', text: f.title });
          fb.addEventListener('click', () => {
            const view = editor;
            if (applyFix(view, shown?.[i] ?? d, f.title)) view.focus();
          });
          return fb;
        }));
      return h('li', { class: `problem-item sev-${d.severity}` }, b, row);
    });
    if (total > LIMIT) {
      items.push(h('li', { class: 'problem-more', text: `Showing first ${LIMIT.toLocaleString('en-US')} of ${total.toLocaleString('en-US')}` }));
    }
    list.replaceChildren(...items);
    setProp(empty, 'hidden', total > 0);
  };
}
