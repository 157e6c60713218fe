// The Parts panel (one row per BODYPARTS part: thumbnail, the file the game opens, its status;
// drop an image on a row to replace it) and the Preview panel (equipment slots and sibling layers).
import { drawOrder, paintingSkeleton } from '../../adl/index.ts';
import type { RgbaImage } from '../../adl/index.ts';
import type { Studio } from '../../editor/state.ts';
import { baseName } from '../../io/files.ts';
import { partRows, type PartRow } from '../../io/parts.ts';
import { EQUIPMENT_SLOTS, slotsInModel, type EquipmentSlot } from '../../io/preview.ts';
import { h, putPixels, setProp } from '../dom.ts';
import { partStates } from './assets.ts';
import type { FilesContext } from './context.ts';
import { PART_DROP_ATTR, SLOT_DROP_ATTR } from './drop.ts';
import { mountPortrait } from './portrait-view.ts';

const THUMB = 32;

/** Draws an image into a canvas at a whole-number scale that fits THUMB × THUMB (smaller when it must). */
export function drawThumb(canvas: HTMLCanvasElement, image: RgbaImage | undefined): void {
  if (!image || image.width === 0 || image.height === 0) {
    canvas.width = 1;
    canvas.height = 1;
    canvas.classList.add('empty');
    return;
  }
  canvas.classList.remove('empty');
  canvas.width = image.width;
  canvas.height = image.height;
  putPixels(canvas, image);
  const fit = Math.min(THUMB / image.width, THUMB / image.height);
  const scale = fit >= 1 ? Math.floor(fit) : fit;
  // CSSOM, not a style attribute: allowed under the strict style-src policy.
  canvas.style.width = `${Math.max(1, Math.round(image.width * scale))}px`;
  canvas.style.height = `${Math.max(1, Math.round(image.height * scale))}px`;
}

interface RowEls {
  li: HTMLLIElement;
  thumb: HTMLCanvasElement;
  file: HTMLElement;
  status: HTMLElement;
  note: HTMLElement;
  image: RgbaImage | undefined | null;
}

/** Bubbles from a part row's Delete button with the part's name as detail. */
export const DELETE_PART_EVENT = 'adl-delete-part';
/** Bubbles from a part row's Hide or Solo button: { part, kind: 'hide' | 'solo' }. */
export const VIEW_PART_EVENT = 'adl-view-part';

const statusClass = (row: PartRow): string => (!row.used ? 'unused' : row.equipment ? 'equipment' : row.image);

export function mountPanels(ctx: FilesContext, parent: HTMLElement): { update(studio: Studio): void } {
  // Focusable, so the list scrolls from the keyboard too.
  const list = h('ul', { class: 'part-list', 'aria-label': 'Body parts', tabindex: 0 });
  const empty = h('p', { class: 'panel-empty', text: 'No BODYPARTS: this file names no part images.' });
  const parts = h('section', { class: 'side-panel parts-panel', 'aria-label': 'Parts' },
    h('div', { class: 'pane-head' }, h('h2', { text: 'Parts' }), h('span', { class: 'pane-hint', text: 'drop an image on a part to replace it' })),
    list, empty);

  const slotEls = new Map<EquipmentSlot, { el: HTMLElement; thumb: HTMLCanvasElement; name: HTMLElement; clear: HTMLButtonElement; image: RgbaImage | null | undefined }>();
  const slots = h('div', { class: 'slots' });
  for (const slot of EQUIPMENT_SLOTS) {
    const thumb = h('canvas', { class: 'part-thumb', 'aria-hidden': 'true', width: 1, height: 1 });
    const name = h('span', { class: 'slot-file' });
    const clear = h('button', { type: 'button', class: 'tool slot-clear', text: 'Clear', 'aria-label': `Clear ${slot} preview` });
    clear.addEventListener('click', () => {
      const equipment = new Map(ctx.held.equipment);
      equipment.delete(slot);
      ctx.setHeld({ ...ctx.held, equipment });
    });
    const el = h('div', { class: 'slot', role: 'group', 'aria-label': `${slot} slot`, [SLOT_DROP_ATTR]: slot },
      h('div', { class: 'thumb-box' }, thumb),
      h('div', { class: 'part-text' }, h('span', { class: 'part-name', text: slot }), name),
      clear);
    slots.append(el);
    slotEls.set(slot, { el, thumb, name, clear, image: null });
  }
  const layerBox = h('div', { class: 'layers', role: 'group', 'aria-label': 'Layers' });
  const preview = h('section', { class: 'side-panel preview-panel', 'aria-label': 'Preview', title: 'Drop any image on a slot to see it drawn as the game draws equipment; it is not part of the file or of any export.' },
    h('div', { class: 'pane-head' }, h('h2', { text: 'Preview' }), h('span', { class: 'pane-hint', text: 'equipment, not in the file' })),
    slots, layerBox);

  parent.append(parts, preview);
  const portrait = mountPortrait(preview);
  const rows = new Map<string, RowEls>();
  let order = '';

  function rowFor(name: string): RowEls {
    let r = rows.get(name);
    if (r) return r;
    const thumb = h('canvas', { class: 'part-thumb', 'aria-hidden': 'true', width: 1, height: 1 });
    const file = h('span', { class: 'part-file' });
    const status = h('span', { class: 'part-status' });
    const note = h('span', { class: 'part-note', hidden: true });
    // Deleting is the editing layer's (src/app/part-edit.ts): the row only asks for it.
    const del = h('button', { type: 'button', class: 'tool part-delete', 'aria-label': `Delete part ${name}`, title: `Delete ${name}: its BODYPARTS entry, its joint in every skeleton and its moves in every frame`, text: 'Delete' });
    del.addEventListener('click', () => del.dispatchEvent(new CustomEvent(DELETE_PART_EVENT, { bubbles: true, detail: name })));
    // Hide and Solo are view state, kept by part-visibility.ts, which also marks these buttons.
    const view = (kind: 'hide' | 'solo', text: string, title: string) => {
      const b = h('button', { type: 'button', class: 'toggle part-view', 'aria-pressed': 'false', 'aria-label': `${text} ${name}`, 'data-view-part': name, 'data-view': kind, title, text });
      b.addEventListener('click', () => b.dispatchEvent(new CustomEvent(VIEW_PART_EVENT, { bubbles: true, detail: { part: name, kind } })));
      return b;
    };
    const hide = view('hide', 'Hide', `Leave ${name} off the stage (not the file, nor an export)`);
    const solo = view('solo', 'Solo', `Show ${name} alone on the stage (not the file, nor an export)`);
    const li = h('li', { class: 'part-row', [PART_DROP_ATTR]: name, 'data-part': name },
      h('div', { class: 'thumb-box' }, thumb),
      h('div', { class: 'part-text' }, h('span', { class: 'part-name', text: name }), file, note),
      status, h('span', { class: 'part-actions' }, hide, solo, del));
    r = { li, thumb, file, status, note, image: null };
    rows.set(name, r);
    return r;
  }

  function updateLayers() {
    const want = ctx.held.layers.map((l) => `${l.kind}:${l.fileName}:${l.visible}`).join('|');
    if (layerBox.dataset.key === want) return;
    layerBox.dataset.key = want;
    layerBox.replaceChildren();
    setProp(layerBox, 'hidden', ctx.held.layers.length === 0);
    ctx.held.layers.forEach((l, i) => {
      const id = `layer-toggle-${i}`;
      const box = h('input', { type: 'checkbox', id, class: 'layer-toggle' });
      box.checked = l.visible;
      box.addEventListener('change', () => {
        const layers = ctx.held.layers.map((x, k) => (k === i ? { ...x, visible: box.checked } : x));
        ctx.setHeld({ ...ctx.held, layers });
      });
      const label = `Show ${l.kind === 'glow' ? 'glow' : 'emissive'} layer`;
      layerBox.append(h('div', { class: 'layer-row' }, box, h('label', { for: id, text: label }), h('span', { class: 'part-file', text: l.fileName ?? '' })));
    });
  }

  return {
    update(studio) {
      const model = studio.doc.model;
      // Top-most first, as painting programs list layers (part-reorder.ts drags them).
      const rowsByName = new Map(partRows(model, partStates(model, ctx.held)).map((r) => [r.name, r]));
      const list2 = drawOrder([...rowsByName.keys()], paintingSkeleton(model)).map((n) => rowsByName.get(n)!);
      const key = list2.map((r) => r.name).join('\n');
      if (key !== order) {
        order = key;
        const keep = new Set(list2.map((r) => r.name));
        for (const name of [...rows.keys()]) if (!keep.has(name)) rows.delete(name);
        list.replaceChildren(...list2.map((r) => rowFor(r.name).li));
      }
      setProp(empty, 'hidden', list2.length > 0);
      for (const row of list2) {
        const r = rowFor(row.name);
        if (r.file.textContent !== row.expectedFile) r.file.textContent = row.expectedFile;
        setProp(r.file, 'title', row.expectedPath);
        if (r.status.textContent !== row.status) r.status.textContent = row.status;
        setProp(r.li.dataset, 'status', statusClass(row));
        // Where the image came from, when that is not a file of the expected name.
        const noteText = row.warning ?? (row.path && row.image === 'loaded' && baseName(row.path) !== row.expectedFile ? `from ${row.path}` : '');
        setProp(r.note, 'textContent', noteText);
        setProp(r.note, 'hidden', noteText === '');
        r.note.classList.toggle('warn', !!row.warning);
        const image = studio.partImages.get(row.name);
        if (image !== r.image) {
          r.image = image;
          drawThumb(r.thumb, image);
        }
      }
      const present = slotsInModel(model);
      for (const [slot, s] of slotEls) {
        const item = ctx.held.equipment.get(slot);
        setProp(s.name, 'textContent', item ? item.name : present.has(slot) ? 'drop an image here' : `no ${slot} joint in the skeleton`);
        setProp(s.clear, 'hidden', !item);
        setProp(s.el.dataset, 'state', item ? 'set' : present.has(slot) ? 'empty' : 'absent');
        if (item?.image !== s.image) {
          s.image = item?.image;
          drawThumb(s.thumb, item?.image);
        }
      }
      updateLayers();
      portrait.update(studio);
    },
  };
}
