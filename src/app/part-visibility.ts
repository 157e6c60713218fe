// Hide and solo parts on the stage: view state only. The stage composes with the images of the
// visible parts (a part without an image is skipped, as the game skips it), so nothing reaches
// the text, an export or the thumbnails; a badge on the stage says what is left out.
import type { RgbaImage } from '../adl/index.ts';
import { h, setProp } from './dom.ts';
import { VIEW_PART_EVENT } from './files/panel.ts';
import type { Ui, UiState } from './ui.ts';

let memo: { images: ReadonlyMap<string, RgbaImage>; hidden: readonly string[]; solo: string | null; out: ReadonlyMap<string, RgbaImage> } | null = null;

/** The part images the stage draws: all of them, less the hidden ones, or only the solo part. */
export function visibleImages(images: ReadonlyMap<string, RgbaImage>, s: Pick<UiState, 'hiddenParts' | 'soloPart'>): ReadonlyMap<string, RgbaImage> {
  if (s.hiddenParts.length === 0 && s.soloPart === null) return images;
  if (memo && memo.images === images && memo.hidden === s.hiddenParts && memo.solo === s.soloPart) return memo.out;
  const out = new Map<string, RgbaImage>();
  for (const [name, img] of images) {
    if (s.soloPart !== null ? name === s.soloPart : !s.hiddenParts.includes(name)) out.set(name, img);
  }
  memo = { images, hidden: s.hiddenParts, solo: s.soloPart, out };
  return out;
}

/** What the badge says, or '' when every part is shown. */
export function visibilityText(s: Pick<UiState, 'hiddenParts' | 'soloPart'>): string {
  if (s.soloPart !== null) return `Solo: ${s.soloPart}`;
  return s.hiddenParts.length > 0 ? `Hidden: ${s.hiddenParts.join(', ')}` : '';
}

export function installPartVisibility(root: HTMLElement, stage: HTMLElement, ui: Ui): () => void {
  root.addEventListener(VIEW_PART_EVENT, (e) => {
    const { part, kind } = (e as CustomEvent<{ part: string; kind: 'hide' | 'solo' }>).detail;
    const s = ui.get();
    if (kind === 'solo') ui.set({ soloPart: s.soloPart === part ? null : part });
    else ui.set({ hiddenParts: s.hiddenParts.includes(part) ? s.hiddenParts.filter((p) => p !== part) : [...s.hiddenParts, part] });
  });
  const text = h('span', { class: 'view-filter-text' });
  const all = h('button', { type: 'button', class: 'tool view-filter-clear', text: 'Show all parts' });
  all.addEventListener('click', () => ui.set({ hiddenParts: [], soloPart: null }));
  const badge = h('div', { class: 'view-filter', role: 'status', hidden: true }, text, all);
  stage.append(badge);
  const sync = () => {
    const s = ui.get();
    const said = visibilityText(s);
    setProp(text, 'textContent', said);
    setProp(badge, 'hidden', said === '');
    for (const b of root.querySelectorAll<HTMLButtonElement>('button[data-view-part]')) {
      const part = b.dataset.viewPart!;
      const on = b.dataset.view === 'solo' ? s.soloPart === part : s.hiddenParts.includes(part);
      if (b.getAttribute('aria-pressed') !== String(on)) b.setAttribute('aria-pressed', String(on));
      b.closest('li')?.classList.toggle('part-off-stage', s.soloPart !== null ? s.soloPart !== part : s.hiddenParts.includes(part));
    }
  };
  ui.subscribe((s, prev) => {
    if (s.hiddenParts !== prev.hiddenParts || s.soloPart !== prev.soloPart) sync();
  });
  return sync;
}
