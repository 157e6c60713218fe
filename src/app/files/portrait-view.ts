// The Preview panel's portrait: the game's 48 × 48 "mugshot" (ADL-ENGINE.md §8), built by the
// core from HEAD, HAIR and HAIR_FORE as the text and images are now; visible layers over it.
import { blendOnto } from '../../adl/index.ts';
import { blankImage, type RgbaImage } from '../../adl/index.ts';
import { buildPortrait, PORTRAIT_SIZE } from '../../adl/index.ts';
import { portraitLookup, type Studio } from '../../editor/state.ts';
import { h, putPixels, setProp } from '../dom.ts';

export const PORTRAIT_LABEL = 'Portrait, as the game\'s menus show it';
const SCALE = 2;

/** The portrait of the document with the visible layers' portraits over it, or why there is none. */
export function studioPortrait(studio: Studio): { image: RgbaImage } | { image: null; reason: string } {
  const main = buildPortrait(studio.doc.model, studio.portraitImages);
  if (!main.ok) return { image: null, reason: main.reason };
  let image = main.image;
  for (const layer of studio.assets.preview?.layers ?? []) {
    const over = buildPortrait(layer.model, portraitLookup(layer.model, layer.images, studio.assets.images));
    if (!over.ok) continue;
    if (image === main.image) image = { ...blankImage(PORTRAIT_SIZE, PORTRAIT_SIZE), data: main.image.data.slice() };
    blendOnto(image, over.image, 0, 0);
  }
  return { image };
}

export function mountPortrait(parent: HTMLElement): { update(studio: Studio): void } {
  const canvas = h('canvas', { class: 'portrait-canvas', role: 'img', 'aria-label': PORTRAIT_LABEL, width: PORTRAIT_SIZE, height: PORTRAIT_SIZE });
  // CSSOM, not a style attribute: allowed under the strict style-src policy.
  canvas.style.width = canvas.style.height = `${PORTRAIT_SIZE * SCALE}px`;
  const note = h('p', { class: 'portrait-note', hidden: true });
  const figure = h('figure', { class: 'portrait' }, h('figcaption', { text: PORTRAIT_LABEL }), h('div', { class: 'portrait-box' }, canvas), note);
  parent.append(figure);
  let last: { model: unknown; assets: unknown } | null = null;
  return {
    update(studio) {
      if (last && last.model === studio.doc.model && last.assets === studio.assets) return;
      last = { model: studio.doc.model, assets: studio.assets };
      const p = studioPortrait(studio);
      putPixels(canvas, p.image ?? blankImage(PORTRAIT_SIZE, PORTRAIT_SIZE));
      setProp(canvas.dataset, 'state', p.image ? 'shown' : 'none');
      setProp(note, 'textContent', p.image ? '' : p.reason);
      setProp(note, 'hidden', p.image !== null);
    },
  };
}
