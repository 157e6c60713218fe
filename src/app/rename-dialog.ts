// The rename dialog: a modal <dialog> with a labelled name field (and, for joints, which one),
// Enter to rename, Escape or Cancel to leave. A refused name keeps it open with the reason.
import { h } from './dom.ts';
import './editing/toolbar.css';

export interface RenameRequest {
  title: string;
  /** The name field's label and starting value. */
  label: string;
  value: string;
  /** The submit button's text. */
  action: string;
  /** A choice of what to rename (e.g. which joint); the name field follows the choice. */
  choice?: { label: string; options: string[]; value: string };
  /** Does the rename: null when done, else why not (shown in the dialog). */
  submit: (choice: string, name: string) => string | null;
}

export interface RenameDialog {
  open(request: RenameRequest): void;
  readonly element: HTMLDialogElement;
}

export function createRenameDialog(parent: HTMLElement): RenameDialog {
  const title = h('h2', { id: 'rename-title' });
  const choiceLabel = h('span');
  const choice = h('select', { id: 'rename-choice' });
  const choiceField = h('label', {}, choiceLabel, choice);
  const nameLabel = h('span');
  const input = h('input', { id: 'rename-name', type: 'text', autocomplete: 'off', spellcheck: 'false', autocapitalize: 'characters', required: true });
  const error = h('p', { class: 'dialog-error', role: 'alert' });
  const cancel = h('button', { type: 'button', class: 'tool', text: 'Cancel' });
  const submit = h('button', { type: 'submit', class: 'tool primary' });
  const form = h('form', { method: 'dialog' },
    choiceField, h('label', {}, nameLabel, input), error, h('div', { class: 'dialog-buttons' }, cancel, submit));
  const dialog = h('dialog', { class: 'edit-dialog', 'aria-labelledby': 'rename-title' }, title, form);
  parent.append(dialog);

  let request: RenameRequest | null = null;
  let returnFocus: HTMLElement | null = null;
  choice.addEventListener('change', () => {
    input.value = choice.value;
    input.select();
  });
  cancel.addEventListener('click', () => dialog.close());
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    if (!request) return;
    const reason = request.submit(request.choice ? choice.value : request.value, input.value);
    if (reason) {
      error.textContent = reason;
      input.focus();
      return;
    }
    dialog.close();
  });
  dialog.addEventListener('close', () => {
    request = null;
    returnFocus?.focus({ preventScroll: true });
    returnFocus = null;
  });

  return {
    element: dialog,
    open(r) {
      request = r;
      returnFocus = focusedElement();
      title.textContent = r.title;
      nameLabel.textContent = r.label;
      submit.textContent = r.action;
      error.textContent = '';
      choiceField.hidden = !r.choice;
      if (r.choice) {
        choiceLabel.textContent = r.choice.label;
        choice.replaceChildren(...r.choice.options.map((o) => h('option', { value: o, text: o })));
        choice.value = r.choice.value;
      }
      input.value = r.value;
      dialog.showModal();
      input.focus();
      input.select();
    },
  };
}

/** The focused element, looking into shadow roots (the editor lives in one). */
function focusedElement(): HTMLElement | null {
  let a: Element | null = document.activeElement;
  while (a?.shadowRoot?.activeElement) a = a.shadowRoot.activeElement;
  return a instanceof HTMLElement ? a : null;
}
