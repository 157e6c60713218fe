// The Parts panel's "Unused images" list: each kept image with its thumbnail, file name and why
// no part uses it, and its actions. File names only reach textContent and attributes.
import type { UnusedItem } from '../../io/unused.ts';
import { h, setProp } from '../dom.ts';
import { drawThumb } from './panel.ts';
import type { UnusedImages } from './unused.ts';
import './unused.css';

interface Row {
  li: HTMLLIElement;
  reason: HTMLElement;
  item: UnusedItem;
}

let counter = 0;

export function mountUnusedList(parent: HTMLElement, unused: UnusedImages): { update(): void } {
  const headId = `unused-images-${++counter}`;
  const list = h('ul', { class: 'unused-list', 'aria-labelledby': headId });
  const box = h('div', { class: 'unused-images', hidden: true },
    h('h3', { id: headId, class: 'unused-head', text: 'Unused images' }),
    h('p', { class: 'unused-hint', text: 'Matched again when SPRITESHEET, EXTENSION or a part\'s name changes' }),
    list);
  parent.append(box);
  const rows = new Map<string, Row>();
  let made = 0;

  function rowFor(item: UnusedItem): Row {
    const had = rows.get(item.key);
    if (had && had.item.image === item.image && had.item.name === item.name) {
      had.item = item;
      return had;
    }
    const id = `${headId}-${++made}`;
    const thumb = h('canvas', { class: 'part-thumb', 'aria-hidden': 'true', width: 1, height: 1 });
    drawThumb(thumb, item.image);
    const name = h('span', { id: `${id}-name`, class: 'part-name unused-name', text: item.name, title: item.name });
    const reason = h('span', { id: `${id}-reason`, class: 'unused-reason' });
    const row: Row = { li: h('li'), reason, item };
    const button = (text: string, title: string, run: () => void, label?: string) => {
      const b = h('button', { type: 'button', class: 'tool unused-action', text, title, 'aria-describedby': `${id}-name ${id}-reason`, 'aria-label': label });
      b.addEventListener('click', run);
      return b;
    };
    const use = button('Use for part …', 'Show this image on a part of your choice', () => void unused.useForPart(row.item));
    const add = button('Add as a new part', 'Add a BODYPARTS entry for this image and its joint to every skeleton (one undo step)', () => unused.addAsPart(row.item));
    const remove = button('Remove', 'Take this image out of the session', () => unused.remove(row.item), `Remove ${item.name}`);
    row.li = h('li', { class: 'unused-row', 'data-unused': item.name },
      h('div', { class: 'thumb-box' }, thumb),
      h('div', { class: 'part-text' }, name, reason),
      h('div', { class: 'unused-actions' }, use, add, remove));
    rows.set(item.key, row);
    return row;
  }

  return {
    update() {
      const items = unused.items();
      const list2 = items.map(rowFor);
      if (list.children.length !== list2.length || list2.some((r, i) => list.children[i] !== r.li)) {
        const keep = new Set(items.map((i) => i.key));
        for (const k of [...rows.keys()]) if (!keep.has(k)) rows.delete(k);
        list.replaceChildren(...list2.map((r) => r.li));
      }
      for (const r of list2) setProp(r.reason, 'textContent', r.item.reason);
      setProp(box, 'hidden', items.length === 0);
    },
  };
}
