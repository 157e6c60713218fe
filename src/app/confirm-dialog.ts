// A modal question before an edit that removes things: the action's button or Cancel (Escape).
// The edit itself stays one undo step; the question only keeps a stray click from making it.
import { h } from './dom.ts';
import './editing/toolbar.css';

export interface ConfirmRequest {
  title: string;
  message: string;
  /** The confirming button's text, e.g. "Delete". */
  action: string;
  run: () => void;
}

export type Confirm = (request: ConfirmRequest) => void;

let made = 0;

export function createConfirmDialog(parent: HTMLElement): Confirm {
  const id = `confirm-${++made}`;
  const title = h('h2', { id: `${id}-title` });
  const message = h('p', { class: 'confirm-message' });
  const cancel = h('button', { type: 'button', class: 'tool', text: 'Cancel' });
  const ok = h('button', { type: 'button', class: 'tool primary' });
  const dialog = h('dialog', { class: 'edit-dialog', 'aria-labelledby': `${id}-title`, 'aria-describedby': `${id}-message` },
    title, message, h('div', { class: 'dialog-buttons' }, cancel, ok));
  message.id = `${id}-message`;
  parent.append(dialog);
  let pending: ConfirmRequest | null = null;
  let returnFocus: HTMLElement | null = null;
  cancel.addEventListener('click', () => dialog.close());
  ok.addEventListener('click', () => {
    const r = pending;
    pending = null;
    dialog.close();
    r?.run();
  });
  dialog.addEventListener('close', () => {
    pending = null;
    returnFocus?.focus({ preventScroll: true });
    returnFocus = null;
  });
  return (request) => {
    pending = request;
    title.textContent = request.title;
    message.textContent = request.message;
    ok.textContent = request.action;
    returnFocus = document.activeElement instanceof HTMLElement ? document.activeElement : null;
    dialog.showModal();
    ok.focus();
  };
}
