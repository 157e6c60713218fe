// The timeline: which animation (or rest pose), play/pause/step/loop/speed, the frame counter,
// and a strip of frame thumbnails (redrawn after the stage, off the keystroke path).
import type { AdlModel } from '../adl/index.ts';
import type { View } from '../adl/index.ts';
import { frameSeconds } from '../adl/index.ts';
import type { Studio } from '../editor/state.ts';
import { SPEEDS } from '../stage/playback.ts';
import type { Commands } from './commands.ts';
import { h, icon, ICONS, putPixels, setAttr, setProp } from './dom.ts';
import { composeForDisplay, pictureKey } from './frames.ts';
import { sameViews, viewOptions, viewValue, withFrame, type Resolved, type ViewOption } from './view-choice.ts';
import { mountOnion } from './toolbar.ts';
import type { Ui, UiState } from './ui.ts';

const THUMB_HEIGHT = 60;
/** Thumbnails drawn at most; a long animation gets a note for the rest. */
const MAX_THUMBS = 48;

export function mountTimeline(
  el: HTMLElement, ui: Ui, commands: Commands, onPick: (value: string, model: AdlModel) => void,
  /** A thumbnail was clicked: the text follows (its cursor goes to that frame's line). */
  onThumb?: (view: View) => void,
) {
  const select = h('select', { id: 'anim-select', class: 'select select-wide' });
  let lastModel: AdlModel | null = null;
  select.addEventListener('change', () => lastModel && onPick(select.value, lastModel));
  const btn = (id: string, label: string, path: string, keys: string) => {
    const b = h('button', { type: 'button', class: 'tool transport', title: `${label} (${keys})` }, icon(path), h('span', { class: 'btn-text', text: label }));
    b.addEventListener('click', () => commands.run(id));
    return b;
  };
  const prev = btn('prev-frame', 'Previous frame', ICONS.prev, ',');
  const play = btn('play-pause', 'Play', ICONS.play, 'Space on the stage');
  play.classList.add('primary');
  const next = btn('next-frame', 'Next frame', ICONS.next, '.');
  const loop = h('button', { type: 'button', class: 'toggle', 'aria-pressed': 'true', title: 'Loop playback' }, icon(ICONS.loop), h('span', { text: 'Loop' }));
  loop.addEventListener('click', () => commands.run('toggle-loop'));
  const speed = h('select', { id: 'speed-select', class: 'select' });
  for (const s of SPEEDS) speed.append(h('option', { value: s, text: `${s}×` }));
  speed.addEventListener('change', () => commands.run(`speed-${speed.value}`));
  const counter = h('output', { class: 'frame-counter', 'aria-label': 'Frame', 'aria-live': 'off', text: '– / –' });
  const hold = h('span', { class: 'hold', text: '' });
  const strip = h('div', { class: 'strip', role: 'group', 'aria-label': 'Thumbnails' });
  const onionSlot = h('div', { class: 'onion-slot' });
  const updateOnion = mountOnion(onionSlot, ui, commands);

  el.append(
    h('div', { class: 'timeline-bar' },
      h('label', { class: 'field', for: 'anim-select' }, h('span', { class: 'field-label', text: 'Animation' })), select,
      h('div', { class: 'group transport-group' }, prev, play, next),
      h('div', { class: 'group' }, h('span', { class: 'field-label', 'aria-hidden': 'true', text: 'Frame' }), counter),
    ),
    h('div', { class: 'timeline-body' },
      strip,
      h('div', { class: 'timeline-settings' },
        hold,
        h('div', { class: 'group' }, loop,
          h('label', { class: 'field', for: 'speed-select' }, h('span', { class: 'field-label', text: 'Speed' })), speed),
        onionSlot,
      ),
    ),
  );

  let optionsKey = '';
  let stripKey = '';
  let stripJob = 0;
  const thumbs: HTMLButtonElement[] = [];

  let opts: ViewOption[] = [];
  let shown: ViewOption[] | null = null;

  function fillOptions(model: AdlModel, s: UiState, res: Resolved) {
    // Built again only when the names changed: most keystrokes and every drag move keep them.
    if (!sameViews(model, opts)) opts = viewOptions(model);
    const picked = s.picked ? viewValue(s.picked) : '';
    const missing = picked !== '' && !opts.some((o) => o.value === picked);
    const key = missing ? `!${picked}` : '';
    if (opts !== shown || key !== optionsKey) {
      shown = opts;
      optionsKey = key;
      select.replaceChildren(...opts.map((o) => h('option', { value: o.value, text: o.label })));
      if (missing) select.append(h('option', { value: picked, disabled: true, text: `${res.title} (not in the file)` }));
    }
    if (select.value !== picked) select.value = picked;
    setProp(select, 'disabled', opts.length === 0);
  }

  function fillStrip(studio: Studio, s: UiState, res: Resolved) {
    const view = res.view;
    const key = view ? `${studio.version}|${viewValue(view)}|${res.count}|${s.checker}|${s.flip}` : 'none';
    if (key !== stripKey) {
      stripKey = key;
      cancelAnimationFrame(stripJob);
      // Thumbnails are drawn on the next frame so typing never waits for them.
      stripJob = requestAnimationFrame(() => drawStrip(studio, s, res));
    }
    thumbs.forEach((b, i) => setAttr(b, 'aria-pressed', String(view?.kind === 'animation' ? view.frame === i + 1 : i === 0)));
  }

  /** What the strip's elements depend on: while it stays the same, only the pictures are repainted. */
  let stripShape = '';
  /** Per thumbnail, what its picture was drawn from (pictureKey and the display options). */
  let pictureKeys: string[] = [];

  function drawStrip(studio: Studio, s: UiState, res: Resolved) {
    const view = res.view;
    if (!view) {
      thumbs.length = 0;
      stripShape = '';
      strip.replaceChildren(h('span', { class: 'strip-empty', text: 'No frames to show.' }));
      return;
    }
    const model = studio.doc.model;
    const count = Math.min(res.count, MAX_THUMBS);
    const compose = (n: number) => composeForDisplay(model, withFrame(view, n), studio.partImages, { checker: s.checker, headroom: false, cell: 4 }, { flip: s.flip, onion: null, count: res.count });
    const shape = `${viewValue(view)}|${res.count}|${model.frameWidth}x${model.frameHeight}`;
    const keys = Array.from({ length: count }, (_, i) => `${s.checker}|${s.flip}|${pictureKey(model, withFrame(view, i + 1), studio.partImages)}`);
    if (shape === stripShape && thumbs.length === count) {
      // Repainted in place (a drag changes the pictures on every move): no new elements, so the
      // page needs no new style or layout for them; only pictures whose key changed are composed.
      // A picture of another size rebuilds the strip.
      const canvases = thumbs.map((b) => b.querySelector('canvas')!);
      const stale = keys.flatMap((k, i) => (k === pictureKeys[i] ? [] : [{ canvas: canvases[i]!, c: compose(i + 1) }]));
      if (stale.every(({ canvas, c }) => c && c.display.width === canvas.width && c.display.height === canvas.height)) {
        for (const { canvas, c } of stale) putPixels(canvas, c!.display);
        pictureKeys = keys;
        return;
      }
    }
    pictureKeys = keys;
    stripShape = shape;
    thumbs.length = 0;
    const items: HTMLElement[] = [];
    for (let n = 1; n <= count; n++) {
      const c = compose(n);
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
        const p = ui.get().picked;
        if (!p) return;
        ui.set({ picked: withFrame(p, n), playing: false, run: null });
        onThumb?.(withFrame(p, n));
      });
      thumbs.push(b);
      items.push(b);
    }
    if (res.count > MAX_THUMBS) items.push(h('span', { class: 'strip-empty', text: `+${res.count - MAX_THUMBS} more frames (step with , and .)` }));
    strip.replaceChildren(...items);
  }

  return (studio: Studio, s: UiState, res: Resolved) => {
    lastModel = studio.doc.model;
    fillOptions(studio.doc.model, s, res);
    const frame = res.view?.kind === 'animation' ? res.view.frame : res.view ? 1 : 0;
    setProp(counter, 'textContent', res.count > 0 ? `${frame} / ${res.count}` : '– / –');
    const label = s.playing ? 'Pause' : 'Play';
    const text = play.querySelector('.btn-text')!;
    if (text.textContent !== label) {
      setProp(text, 'textContent', label);
      play.replaceChild(icon(s.playing ? ICONS.pause : ICONS.play), play.querySelector('svg')!);
    }
    setAttr(play, 'aria-keyshortcuts', 'Space');
    const canPlay = res.view?.kind === 'animation' && res.count > 1;
    setProp(play, 'disabled', !canPlay && !s.playing);
    setProp(prev, 'disabled', !canPlay);
    setProp(next, 'disabled', !canPlay);
    setAttr(loop, 'aria-pressed', String(s.loop));
    if (speed.value !== String(s.speed)) speed.value = String(s.speed);
    setProp(hold, 'textContent', res.view?.kind === 'animation'
      ? `${String(+frameSeconds(res.delay).toFixed(4))} s per frame${s.speed !== 1 ? ` at ${s.speed}×` : ''}`
      : res.view ? 'rest pose' : '');
    updateOnion(s);
    fillStrip(studio, s, res);
  };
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
