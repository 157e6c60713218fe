// Modal questions (which character to open, whether to replace unsaved work), as <dialog>
// elements built from nodes: names shown are file names, so they only reach textContent.
import { h } from '../dom.ts';

export interface Choice<T> {
  label: string;
  value: T;
  /** A second line under the label. */
  detail?: string;
  primary?: boolean;
}

let counter = 0;

/** Shows a modal dialog and resolves with the chosen value, or null when cancelled (Escape, Cancel). */
export function ask<T>(title: string, message: string, choices: Choice<T>[], cancelLabel = 'Cancel'): Promise<T | null> {
  return new Promise((resolve) => {
    const id = `file-dialog-${++counter}`;
    const dialog = h('dialog', { class: 'file-dialog', 'aria-labelledby': `${id}-title`, 'aria-describedby': `${id}-text` });
    let result: T | null = null;
    const buttons = choices.map((c) => {
      const b = h('button', { type: 'button', class: `tool dialog-choice${c.primary ? ' primary' : ''}` },
        h('span', { class: 'choice-label', text: c.label }), c.detail ? h('span', { class: 'choice-detail', text: c.detail }) : null);
      b.addEventListener('click', () => {
        result = c.value;
        dialog.close();
      });
      return b;
    });
    const cancel = h('button', { type: 'button', class: 'tool', text: cancelLabel });
    cancel.addEventListener('click', () => dialog.close());
    dialog.append(
      h('h2', { id: `${id}-title`, class: 'dialog-title', text: title }),
      h('p', { id: `${id}-text`, class: 'dialog-text', text: message }),
      h('div', { class: `dialog-choices${choices.length > 2 ? ' stacked' : ''}` }, ...buttons, cancel),
    );
    dialog.addEventListener('close', () => {
      dialog.remove();
      resolve(result);
    });
    document.body.append(dialog);
    dialog.showModal();
    (buttons.find((_, i) => choices[i]!.primary) ?? buttons[0] ?? cancel).focus();
  });
}

/** Asks whether unsaved work may be replaced; true to go ahead. */
export async function confirmReplace(fileName: string, action: string): Promise<boolean> {
  const r = await ask('Replace unsaved changes?', `${fileName} has changes that are not saved to a file. ${action} replaces the text and its undo history.`,
    [{ label: 'Replace', value: true, primary: true }]);
  return r === true;
}

/** An image the user dropped on a part, which the next document would not keep. */
export interface DroppedImage {
  part: string;
  name: string;
}

/**
 * Asks before replacing the document when that loses unsaved text or images dropped on parts
 * (the new document has no part of their name); true to go ahead, with no question when nothing is lost.
 */
export async function confirmLoss(unsavedName: string | null, action: string, lost: readonly DroppedImage[], go: string): Promise<boolean> {
  if (unsavedName === null && lost.length === 0) return true;
  if (lost.length === 0) return confirmReplace(unsavedName!, action);
  const list = lost.map((l) => `the image ${l.name} you dropped on ${l.part}`);
  const images = list.length === 1 ? list[0]! : `${list.slice(0, -1).join(', ')} and ${list[list.length - 1]}`;
  const text = unsavedName === null ? '' : ` and the unsaved changes to ${unsavedName}`;
  const r = await ask(lost.length === 1 ? 'Discard the dropped image?' : 'Discard the dropped images?', `${action} discards ${images}${text}.`,
    [{ label: go, value: true, primary: true }]);
  return r === true;
}

/** The images dropped on parts that the next document would not keep. */
export function droppedLost<F extends { part: string; name: string; dropped?: boolean }>(files: readonly F[], keeps: (file: F) => boolean): DroppedImage[] {
  return files.filter((f) => f.dropped && !keeps(f)).map((f) => ({ part: f.part, name: f.name }));
}
