// Draw order from the Parts panel: drag a row above or below another (pointer events, so mouse,
// pen and touch alike), or Alt+ArrowUp/Down on a control of a focused row. The list shows the
// top-most part first; the edit moves the joint in every SKELETON (src/adl/edit/reorder.ts) as
// one transaction.
import type { EditorView } from '@codemirror/view';
import { reorderPart, type DropPlace } from '../adl/index.ts';
import type { Studio } from '../editor/state.ts';
import type { Commands } from './commands.ts';
import type { Notice } from './notice.ts';

interface Host { editor: EditorView; studio: () => Studio; notice: Notice; commands: Commands }

const ROW = '.parts-panel .part-row[data-part]';
/** Pixels the pointer travels before a press on a row becomes a drag (a click stays a click). */
const SLOP = 4;

export function installPartReorder(root: HTMLElement, host: Host): void {
  const rows = () => [...root.querySelectorAll<HTMLElement>(ROW)];

  function move(part: string, target: string, place: DropPlace, refocus?: HTMLElement): void {
    const r = reorderPart(host.studio().doc, part, target, place);
    if (!r.ok) return host.notice.alert(r.reason);
    if (r.changes.length === 0) return;
    host.editor.dispatch({ changes: r.changes, userEvent: 'move.part-order' });
    // The panel re-inserts its rows in the new order, which drops the focus: give it back.
    if (refocus) {
      const again = () => { if (refocus.isConnected && document.activeElement !== refocus) refocus.focus(); };
      again();
      requestAnimationFrame(again);
    }
  }

  let drag: { part: string; row: HTMLElement; id: number; y0: number; on: boolean; target: HTMLElement | null; place: DropPlace } | null = null;
  const clearMarks = () => {
    for (const r of rows()) r.classList.remove('drop-above', 'drop-below', 'dragging');
  };
  const end = () => {
    clearMarks();
    drag = null;
  };

  root.addEventListener('pointerdown', (e) => {
    if (e.button !== 0 || !(e.target instanceof Element)) return;
    if (e.target.closest('button, input, select, a')) return;
    const row = e.target.closest<HTMLElement>(ROW);
    if (!row) return;
    drag = { part: row.dataset.part!, row, id: e.pointerId, y0: e.clientY, on: false, target: null, place: 'above' };
  });
  window.addEventListener('pointermove', (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    if (!drag.on) {
      if (Math.abs(e.clientY - drag.y0) < SLOP) return;
      drag.on = true;
      drag.row.classList.add('dragging');
    }
    e.preventDefault();
    // Near the list's top or bottom edge the list scrolls, so a row can go past what is shown.
    const box = drag.row.parentElement?.getBoundingClientRect();
    if (box && drag.row.parentElement) {
      if (e.clientY < box.top + 16) drag.row.parentElement.scrollTop -= 12;
      else if (e.clientY > box.bottom - 16) drag.row.parentElement.scrollTop += 12;
    }
    const list = rows();
    let target: HTMLElement | null = null;
    let place: DropPlace = 'above';
    for (const r of list) {
      const box = r.getBoundingClientRect();
      if (e.clientY < box.top + box.height / 2) { target = r; place = 'above'; break; }
      target = r;
      place = 'below';
    }
    if (target === drag.row) target = null;
    drag.target = target;
    drag.place = place;
    for (const r of list) {
      r.classList.toggle('drop-above', r === target && place === 'above');
      r.classList.toggle('drop-below', r === target && place === 'below');
    }
  });
  window.addEventListener('pointerup', (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    const { on, target, part, place } = drag;
    end();
    if (on && target) move(part, target.dataset.part!, place);
  });
  window.addEventListener('pointercancel', end);
  // Escape cancels a row drag wherever the focus is (a command of the one keymap, app/keys.ts).
  host.commands.register({
    id: 'part-row-drag-cancel', label: 'Cancel the row drag', keys: ['Escape'], scope: 'anywhere', keyText: [],
    when: () => drag?.on === true, run: end,
  });
  // A drag is not a click on what it started over (a row's thumbnail, say).
  root.addEventListener('click', (e) => { if (drag?.on) e.stopPropagation(); }, true);

  root.addEventListener('keydown', (e) => {
    if (!e.altKey || e.ctrlKey || e.metaKey || (e.key !== 'ArrowUp' && e.key !== 'ArrowDown')) return;
    if (!(e.target instanceof HTMLElement)) return;
    const row = e.target.closest<HTMLElement>(ROW);
    if (!row) return;
    e.preventDefault();
    const list = rows();
    const i = list.indexOf(row);
    const up = e.key === 'ArrowUp';
    const next = list[up ? i - 1 : i + 1];
    if (!next) return;
    move(row.dataset.part!, next.dataset.part!, up ? 'above' : 'below', e.target);
  });

  host.commands.describe(
    { group: 'Editing', input: 'Drag a part row', does: 'Change the draw order: the Parts list shows the top-most part first (written to every SKELETON); Escape cancels the drag' },
    { group: 'Editing', input: 'Alt+ArrowUp / Alt+ArrowDown on a part row', does: 'Move the part one place up (drawn over) or down in the draw order' },
  );
}
