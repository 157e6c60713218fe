// The source pane's "Wrap lines" toggle: long lines wrap instead of scrolling sideways in a narrow
// editor. Remembered across visits in localStorage (where the browser allows it).
import { Compartment, StateEffect } from '@codemirror/state';
import { EditorView } from '@codemirror/view';
import { h, setAttr } from './dom.ts';

export const WRAP_KEY = 'adl-studio.wrap';

function remembered(): boolean {
  try {
    return localStorage.getItem(WRAP_KEY) === 'on';
  } catch {
    return false;
  }
}

function remember(on: boolean) {
  try {
    localStorage.setItem(WRAP_KEY, on ? 'on' : 'off');
  } catch {
    // Storage refused (private mode, quota): the toggle still works for this visit.
  }
}

export function mountWrapToggle(parent: HTMLElement, editor: EditorView): void {
  const slot = new Compartment();
  let on = remembered();
  const button = h('button', { type: 'button', class: 'toggle wrap-toggle', 'aria-pressed': String(on), title: 'Wrap long lines instead of scrolling sideways' },
    h('span', { text: 'Wrap lines' }));
  editor.dispatch({ effects: StateEffect.appendConfig.of(slot.of(on ? EditorView.lineWrapping : [])) });
  button.addEventListener('click', () => {
    on = !on;
    setAttr(button, 'aria-pressed', String(on));
    remember(on);
    editor.dispatch({ effects: slot.reconfigure(on ? EditorView.lineWrapping : []) });
  });
  parent.append(button);
}
