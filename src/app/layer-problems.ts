// The Problems panel's part for the held glow and emissive layer files (ADL-ENGINE.md §8): what
// the game does with them beside the open file. Their text is not in the editor, so an entry
// names the file and line instead of jumping there.
import type { SiblingProblems } from '../editor/state.ts';
import { h, setProp } from './dom.ts';

const SEVERITY_LABEL = { error: 'Error', warning: 'Warning', info: 'Info' } as const;
const LAYER_LABEL = { glow: 'glow', emsv: 'emissive' } as const;

export function mountLayerProblems(parent: HTMLElement): (list: readonly SiblingProblems[]) => void {
  const list = h('ul', { class: 'problem-list layer-problem-list' });
  const section = h('section', { class: 'layer-problems', 'aria-label': 'Layer files', hidden: true },
    h('h3', { class: 'layer-problems-head', text: 'Layer files' }), list);
  parent.append(section);
  let shown: readonly SiblingProblems[] | null = null;
  return (problems) => {
    if (problems === shown || (shown && problems.length === shown.length && problems.every((p, i) => p === shown![i]))) return;
    shown = problems;
    const items = problems.flatMap((p) => p.diagnostics.map((d) =>
      h('li', { class: `problem-item layer-problem sev-${d.severity}`, 'aria-label': `${SEVERITY_LABEL[d.severity]}, ${LAYER_LABEL[p.kind]} layer ${p.fileName} line ${d.line}` },
        h('span', { class: `sev sev-${d.severity}`, text: SEVERITY_LABEL[d.severity] }),
        h('span', { class: 'where', text: `${p.fileName}:${d.line}` }),
        h('span', { class: 'message', text: d.message }),
        h('span', { class: 'code', text: d.code }))));
    list.replaceChildren(...items);
    setProp(section, 'hidden', items.length === 0);
  };
}
