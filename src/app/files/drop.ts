// The whole window takes file drops, with an overlay saying what a drop will do. A part's row and
// an equipment slot take a single image for themselves. Listens in the capture phase, so the
// text editor never inserts a dropped file's bytes as text.
import { collectDrop, type DropSource } from '../../io/walk.ts';
import { h } from '../dom.ts';

/** Where a drop landed: the window, a part's row, or an equipment slot. */
export type DropTarget = { kind: 'window' } | { kind: 'part'; part: string; el: HTMLElement } | { kind: 'slot'; slot: string; el: HTMLElement };

export const PART_DROP_ATTR = 'data-part-drop';
export const SLOT_DROP_ATTR = 'data-slot-drop';

function hasFiles(dt: DataTransfer | null): boolean {
  return !!dt && Array.from(dt.types ?? []).includes('Files');
}

function targetOf(e: Event): DropTarget {
  const el = e.target instanceof Element ? e.target.closest<HTMLElement>(`[${PART_DROP_ATTR}], [${SLOT_DROP_ATTR}]`) : null;
  const part = el?.getAttribute(PART_DROP_ATTR);
  if (el && part) return { kind: 'part', part, el };
  const slot = el?.getAttribute(SLOT_DROP_ATTR);
  if (el && slot) return { kind: 'slot', slot, el };
  return { kind: 'window' };
}

/** Installs the window drop target; onDrop gets what the drop carried, taken synchronously. */
export function mountDropTarget(onDrop: (source: DropSource<File>, target: DropTarget) => void): { overlay: HTMLElement } {
  const text = h('p', { class: 'drop-text' });
  const hint = h('p', { class: 'drop-hint', text: 'ADL files (.properties, .adl, .txt), TGA and PNG images, or a whole folder' });
  const overlay = h('div', { class: 'drop-overlay', hidden: true, 'aria-hidden': 'true' }, h('div', { class: 'drop-card' }, text, hint));
  document.body.append(overlay);
  let hideTimer: ReturnType<typeof setTimeout> | null = null;
  let over: HTMLElement | null = null;

  function mark(el: HTMLElement | null) {
    if (over === el) return;
    over?.classList.remove('drop-over');
    over = el;
    over?.classList.add('drop-over');
  }

  function hide() {
    if (hideTimer) clearTimeout(hideTimer);
    hideTimer = null;
    overlay.hidden = true;
    mark(null);
  }

  function show(target: DropTarget) {
    overlay.hidden = false;
    overlay.classList.toggle('targeted', target.kind !== 'window');
    if (target.kind === 'part') text.textContent = `Drop one image to use it for ${target.part}`;
    else if (target.kind === 'slot') text.textContent = `Drop one image to preview it at ${target.slot}`;
    else text.textContent = 'Drop to open';
    hint.hidden = target.kind !== 'window';
    mark(target.kind === 'window' ? null : target.el);
    // dragover repeats while the pointer is over the window; silence means the drag left.
    if (hideTimer) clearTimeout(hideTimer);
    hideTimer = setTimeout(hide, 400);
  }

  const onOver = (e: DragEvent) => {
    if (!hasFiles(e.dataTransfer)) return;
    e.preventDefault();
    e.stopPropagation();
    e.dataTransfer!.dropEffect = 'copy';
    show(targetOf(e));
  };
  addEventListener('dragenter', onOver, true);
  addEventListener('dragover', onOver, true);
  addEventListener('dragleave', (e) => {
    if (e.relatedTarget === null && hasFiles(e.dataTransfer)) hide();
  }, true);
  addEventListener('dragend', hide, true);
  addEventListener('drop', (e) => {
    if (!hasFiles(e.dataTransfer)) return;
    e.preventDefault();
    e.stopPropagation();
    const target = targetOf(e);
    hide();
    // The DataTransfer is emptied once this handler returns: take everything now.
    const dt = e.dataTransfer!;
    onDrop(collectDrop<File>(dt.items as unknown as ArrayLike<DataTransferItem & { getAsFile(): File | null }>, dt.files), target);
  }, true);
  return { overlay };
}
