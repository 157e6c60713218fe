// The timeline's strip of frame thumbnails: drawn on the next animation frame after a change (so
// typing never waits for it), repainted in place while its shape stays (a drag changes pictures
// on every move), a click on one shows that frame.
import type { AdlModel, View } from '../adl/index.ts';
import type { Studio } from '../editor/state.ts';
import { h, putPixels, setAttr } from './dom.ts';
import { composeForDisplay, pictureKey } from './frames.ts';
import { viewValue, withFrame, type Resolved } from './view-choice.ts';
import type { Ui, UiState } from './ui.ts';

const THUMB_HEIGHT = 60;
/** Thumbnails drawn at most; a long animation gets a note for the rest. */
const MAX_THUMBS = 48;

type Composed = ReturnType<typeof composeForDisplay>;

export class ThumbnailStrip {
  readonly element = h('div', { class: 'strip', role: 'group', 'aria-label': 'Thumbnails' });
  /** What the strip was last asked to show, and its pending drawing. */
  private key = '';
  private job = 0;
  private readonly thumbs: HTMLButtonElement[] = [];
  /** What the strip's elements depend on: while it stays the same, only the pictures are repainted. */
  private shape = '';
  /** Per thumbnail, what its picture was drawn from (pictureKey and the display options). */
  private pictureKeys: string[] = [];

  /** `onThumb`: a thumbnail was clicked (the text follows to that frame's line). */
  constructor(private readonly ui: Ui, private readonly onThumb?: (view: View) => void) {}

  update(studio: Studio, s: UiState, res: Resolved): void {
    const view = res.view;
    const key = view ? `${studio.version}|${viewValue(view)}|${res.count}|${s.checker}|${s.flip}` : 'none';
    if (key !== this.key) {
      this.key = key;
      cancelAnimationFrame(this.job);
      this.job = requestAnimationFrame(() => this.draw(studio, s, res));
    }
    this.thumbs.forEach((b, i) => setAttr(b, 'aria-pressed', String(view?.kind === 'animation' ? view.frame === i + 1 : i === 0)));
  }

  private draw(studio: Studio, s: UiState, res: Resolved) {
    const view = res.view;
    if (!view) {
      this.thumbs.length = 0;
      this.shape = '';
      this.element.replaceChildren(h('span', { class: 'strip-empty', text: 'No frames to show.' }));
      return;
    }
    const model = studio.doc.model;
    const count = Math.min(res.count, MAX_THUMBS);
    const compose = (n: number) => composeForDisplay(model, withFrame(view, n), studio.partImages, { checker: s.checker, headroom: false, cell: 4 }, { flip: s.flip, onion: null, count: res.count });
    const shape = `${viewValue(view)}|${res.count}|${model.frameWidth}x${model.frameHeight}`;
    const keys = Array.from({ length: count }, (_, i) => `${s.checker}|${s.flip}|${pictureKey(model, withFrame(view, i + 1), studio.partImages)}`);
    if (shape === this.shape && this.thumbs.length === count && this.repaint(keys, compose)) return;
    this.pictureKeys = keys;
    this.shape = shape;
    this.rebuild(model, view, res.count, compose);
  }

  /**
   * Repaints in place the pictures whose key changed: no new elements, so the page needs no new
   * style or layout for them. False (nothing done) when a picture's size changed.
   */
  private repaint(keys: string[], compose: (n: number) => Composed): boolean {
    const canvases = this.thumbs.map((b) => b.querySelector('canvas')!);
    const stale = keys.flatMap((k, i) => (k === this.pictureKeys[i] ? [] : [{ canvas: canvases[i]!, c: compose(i + 1) }]));
    if (!stale.every(({ canvas, c }) => c && c.display.width === canvas.width && c.display.height === canvas.height)) return false;
    for (const { canvas, c } of stale) putPixels(canvas, c!.display);
    this.pictureKeys = keys;
    return true;
  }

  private rebuild(model: AdlModel, view: View, total: number, compose: (n: number) => Composed) {
    this.thumbs.length = 0;
    const items: HTMLElement[] = [];
    for (let n = 1; n <= Math.min(total, MAX_THUMBS); n++) {
      const b = this.thumbnail(model, view, n, compose(n));
      this.thumbs.push(b);
      items.push(b);
    }
    if (total > MAX_THUMBS) items.push(h('span', { class: 'strip-empty', text: `+${total - MAX_THUMBS} more frames (step with , and .)` }));
    this.element.replaceChildren(...items);
  }

  /** Frame n's button: its picture (or why there is none), its number. */
  private thumbnail(model: AdlModel, view: View, n: number, c: Composed): HTMLButtonElement {
    const canvas = h('canvas', { class: 'thumb', 'aria-hidden': 'true' });
    // A frame that cannot be built keeps a thumbnail's size and says why it is empty.
    const w = c ? c.display.width : Math.max(1, model.frameWidth), ht = c ? c.display.height : Math.max(1, model.frameHeight);
    const scale = ht <= THUMB_HEIGHT ? Math.max(1, Math.floor(THUMB_HEIGHT / ht)) : THUMB_HEIGHT / ht;
    const cssW = `${Math.min(w * scale, THUMB_HEIGHT * 3)}px`, cssH = `${Math.min(ht * scale, THUMB_HEIGHT)}px`;
    let picture: HTMLElement = canvas;
    if (c) {
      canvas.width = c.display.width;
      canvas.height = c.display.height;
      canvas.style.width = cssW;
      canvas.style.height = cssH;
      putPixels(canvas, c.display);
    } else {
      canvas.width = canvas.height = 1;
      canvas.hidden = true;
      picture = h('span', { class: 'thumb thumb-empty', text: whyEmpty(model, view) });
      picture.style.width = cssW;
      picture.style.height = cssH;
    }
    const current = view.kind === 'animation' ? view.frame === n : true;
    // Named by its number only, so "Frame" labels exactly one element (the counter).
    const b = h('button', { type: 'button', class: 'thumb-button', title: `Show frame ${n}`, 'aria-pressed': String(current) },
      canvas, ...(picture === canvas ? [] : [picture]), h('span', { class: 'thumb-number', text: String(n) }));
    // A click leaves the focus where it was (the stage keeps its keys); Tab still reaches it.
    b.addEventListener('mousedown', (e) => e.preventDefault());
    b.addEventListener('click', () => {
      const p = this.ui.get().picked;
      if (!p) return;
      this.ui.set({ picked: withFrame(p, n), playing: false, run: null });
      this.onThumb?.(withFrame(p, n));
    });
    return b;
  }
}

/** Why a frame of a view cannot be drawn, in a few words (for its empty thumbnail). */
function whyEmpty(model: AdlModel, view: View): string {
  if (model.frameWidth <= 0 || model.frameHeight <= 0) return 'No frame size';
  if (view.kind === 'skeleton') return `No skeleton ${view.skeleton}`;
  const anim = model.animations.get(view.animation);
  if (anim?.skeleton && model.skeletons.has(anim.skeleton)) return 'Cannot be drawn';
  // The model keeps no name it could not find: the SKELETON piece as written says it.
  const named = model.table.get(view.animation)?.pieces.find((p) => p.name.toUpperCase() === 'SKELETON')?.input?.trim();
  return named ? `No skeleton ${named}` : 'No SKELETON named';
}
