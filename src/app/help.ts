// Help: the "Keyboard and mouse" sheet, built from the command registry (every command with a key,
// every gesture registered beside the code that handles it), so it cannot disagree with the keys;
// and a first-visit tip on the demo, dismissed for good with one click.
import { keyName, type Command, type Commands, type InputHelp } from './commands.ts';
import { h } from './dom.ts';
import './help.css';

/** localStorage key: set once the first-visit tip was dismissed. */
export const TIP_DISMISSED = 'adl-studio.tip-dismissed';
const TIP = 'New here? Drag a part to move its joint · Alt+drag its anchor · Shift+drag the whole body · ? lists every key';

/** Every way to run a command from the keyboard, as shown to people ("Space", "Ctrl+Alt+N"); its keyText when it has one. */
export function keysOf(c: Command): string[] {
  if (c.keyText) return c.keyText;
  const own = (c.keys ?? []).map(keyName);
  const shortcut = (c as { shortcut?: { text: string } }).shortcut?.text;
  return [...own, ...(shortcut ? [shortcut] : [])];
}

export interface HelpRow {
  keys: string;
  does: string;
}

/** The sheet's sections: commands that have keys, then the gestures, grouped. */
export function helpSections(commands: Commands): { title: string; rows: HelpRow[] }[] {
  const keyed = commands.list().filter((c) => keysOf(c).length > 0);
  const stage = keyed.filter((c) => c.scope === 'stage').map((c) => ({ keys: keysOf(c).join(' or '), does: `${c.label} (stage focused)` }));
  const global = keyed.filter((c) => c.scope !== 'stage').map((c) => ({ keys: keysOf(c).join(' or '), does: c.label }));
  const groups = new Map<InputHelp['group'], HelpRow[]>();
  for (const i of commands.described()) {
    const rows = groups.get(i.group) ?? [];
    rows.push({ keys: i.input, does: i.does });
    groups.set(i.group, rows);
  }
  return [
    { title: 'Keys', rows: [...stage, ...global] },
    ...[...groups].map(([title, rows]) => ({ title: title === 'Stage' ? 'Mouse and keys on the stage' : title, rows })),
  ].filter((s) => s.rows.length > 0);
}

export function mountHelp(parent: HTMLElement, headerActions: HTMLElement, commands: Commands): { showTip(tipHost: HTMLElement): void } {
  const body = h('div', { class: 'help-body' });
  const close = h('button', { type: 'button', class: 'tool', text: 'Close' });
  const dialog = h('dialog', { class: 'edit-dialog help-dialog', 'aria-labelledby': 'help-title' },
    h('h2', { id: 'help-title', text: 'Keyboard and mouse' }), body, h('div', { class: 'dialog-buttons' }, close));
  parent.append(dialog);
  close.addEventListener('click', () => dialog.close());
  let returnFocus: HTMLElement | null = null;
  dialog.addEventListener('close', () => returnFocus?.focus({ preventScroll: true }));

  const open = () => {
    if (dialog.open) return;
    // Built when opened: whatever the registry holds now is what the sheet says.
    body.replaceChildren(...helpSections(commands).map((s) => h('section', {},
      h('h3', { text: s.title }),
      h('table', {}, h('tbody', {}, ...s.rows.map((r) => h('tr', {}, h('th', { scope: 'row' }, h('kbd', { text: r.keys })), h('td', { text: r.does }))))))));
    returnFocus = document.activeElement instanceof HTMLElement ? document.activeElement : null;
    dialog.showModal();
    close.focus();
  };
  commands.register({ id: 'help', label: 'Keyboard and mouse (this sheet)', keys: ['?'], run: open });
  const button = h('button', { type: 'button', class: 'tool', title: 'Keyboard and mouse (?)', 'aria-keyshortcuts': '?', text: 'Help' });
  button.addEventListener('click', () => commands.run('help'));
  headerActions.append(button);

  return {
    showTip(tipHost) {
      if (storage()?.getItem(TIP_DISMISSED) === '1') return;
      const got = h('button', { type: 'button', class: 'tip-close', text: 'Got it' });
      const tip = h('div', { class: 'first-tip', role: 'note', 'aria-label': 'Tip' },
        h('span', { text: TIP, title: TIP }), got);
      got.addEventListener('click', () => {
        storage()?.setItem(TIP_DISMISSED, '1');
        tip.remove();
      });
      tipHost.append(tip);
    },
  };
}

function storage(): Storage | null {
  try {
    return globalThis.localStorage ?? null;
  } catch {
    return null;
  }
}
