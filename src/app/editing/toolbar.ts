// The Edit toolbar: the frame, animation and joint commands as buttons with visible labels; the
// shortcut is in each tooltip and in aria-keyshortcuts. Buttons are disabled where they cannot apply.
import type { Commands } from '../commands.ts';
import { h } from '../dom.ts';
import type { EditCommand } from './commands.ts';
import './toolbar.css';

const GROUPS: { group: EditCommand['group']; label: string }[] = [
  { group: 'frame', label: 'Frame' },
  { group: 'animation', label: 'Animation' },
  { group: 'joint', label: 'Joint' },
];

/**
 * Mounts the toolbar before `before` (the editor: the commands write the text, and the stage
 * keeps all its height); returns the function that refreshes which buttons apply.
 */
export function mountEditToolbar(before: HTMLElement, list: readonly EditCommand[], commands: Commands): () => void {
  const buttons: { c: EditCommand; b: HTMLButtonElement }[] = [];
  const groups = GROUPS.map(({ group, label }) => {
    const items = list.filter((c) => c.group === group).map((c) => {
      const b = h('button', {
        type: 'button', class: 'tool',
        title: c.shortcut ? `${c.title} (${c.shortcut.text})` : c.title,
        'aria-keyshortcuts': c.shortcut?.aria,
      }, h('span', { text: c.label }));
      b.addEventListener('click', () => commands.run(c.id));
      buttons.push({ c, b });
      return b;
    });
    // No group names: tests and users find the buttons by their own labels ("Add frame", …).
    // The label stays on the line of its first button when the bar wraps.
    const [first, ...rest] = items;
    return h('div', { class: 'group' },
      h('span', { class: 'edit-lead' }, h('span', { class: 'group-label', 'aria-hidden': 'true', text: label }), first), ...rest);
  });
  const bar = h('div', { class: 'toolbar edit-toolbar', role: 'toolbar', 'aria-label': 'Edit' }, ...groups);
  before.before(bar);
  return () => {
    for (const { c, b } of buttons) {
      const off = !c.available();
      if (b.disabled !== off) b.disabled = off;
    }
  };
}
