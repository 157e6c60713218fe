// What an edit has to say: a refusal (role=alert, read out at once) or a note such as "rename
// the image file too" (role=status). Shown over the bottom of the stage until the next edit says
// something else, the user dismisses it, or a while has passed.
import { h } from './dom.ts';
import './editing/toolbar.css';

export interface Notice {
  /** A refused edit: nothing was written, and this is why. */
  alert(message: string): void;
  /** Something worth knowing about an edit that was made. */
  status(message: string): void;
  clear(): void;
}

const SHOWN_MS = 8000;

export function mountNotice(parent: HTMLElement): Notice {
  const alertText = h('span', { class: 'edit-notice-text' });
  const statusText = h('span', { class: 'edit-notice-text' });
  // The live regions stay in the page (empty when quiet) so screen readers announce changes.
  const alertBox = h('div', { class: 'edit-notice refused', role: 'alert' }, alertText);
  const statusBox = h('div', { class: 'edit-notice', role: 'status' }, statusText);
  const close = h('button', { type: 'button', class: 'edit-notice-close', 'aria-label': 'Dismiss message', text: '×' });
  const wrap = h('div', { class: 'edit-notices' }, alertBox, statusBox, close);
  parent.append(wrap);
  let timer = 0;
  const show = (which: 'alert' | 'status', message: string) => {
    alertText.textContent = which === 'alert' ? message : '';
    statusText.textContent = which === 'status' ? message : '';
    wrap.dataset.shown = which;
    clearTimeout(timer);
    timer = window.setTimeout(clear, SHOWN_MS);
  };
  const clear = () => {
    if (!wrap.dataset.shown) return;
    alertText.textContent = '';
    statusText.textContent = '';
    delete wrap.dataset.shown;
  };
  close.addEventListener('click', clear);
  return { alert: (m) => show('alert', m), status: (m) => show('status', m), clear };
}
