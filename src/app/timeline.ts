// The timeline: which animation (or rest pose), play/pause/step/loop/speed, the frame counter,
// and a strip of frame thumbnails (timeline-strip.ts, redrawn after the stage, off the keystroke path).
import type { AdlModel } from '../adl/index.ts';
import type { View } from '../adl/index.ts';
import { frameSeconds } from '../adl/index.ts';
import type { Studio } from '../editor/state.ts';
import { SPEEDS } from '../stage/playback.ts';
import type { Commands } from './commands.ts';
import { h, icon, ICONS, setAttr, setProp } from './dom.ts';
import { ThumbnailStrip } from './timeline-strip.ts';
import { sameViews, viewOptions, viewValue, type Resolved, type ViewOption } from './view-choice.ts';
import { mountOnion } from './toolbar.ts';
import type { Ui, UiState } from './ui.ts';

type Update = (studio: Studio, s: UiState, res: Resolved) => void;

export function mountTimeline(
  el: HTMLElement, ui: Ui, commands: Commands, onPick: (value: string, model: AdlModel) => void,
  /** A thumbnail was clicked: the text follows (its cursor goes to that frame's line). */
  onThumb?: (view: View) => void,
): Update {
  const views = viewSelect(onPick);
  const transport = transportButtons(commands);
  const settings = playbackSettings(commands);
  const strip = new ThumbnailStrip(ui, onThumb);
  const onionSlot = h('div', { class: 'onion-slot' });
  const updateOnion = mountOnion(onionSlot, ui, commands);

  el.append(
    h('div', { class: 'timeline-bar' },
      h('label', { class: 'field', for: 'anim-select' }, h('span', { class: 'field-label', text: 'Animation' })), views.element,
      transport.element,
      h('div', { class: 'group' }, h('span', { class: 'field-label', 'aria-hidden': 'true', text: 'Frame' }), transport.counter),
    ),
    h('div', { class: 'timeline-body' },
      strip.element,
      h('div', { class: 'timeline-settings' }, ...settings.elements, onionSlot),
    ),
  );

  return (studio, s, res) => {
    views.update(studio, s, res);
    transport.update(studio, s, res);
    settings.update(studio, s, res);
    updateOnion(s);
    strip.update(studio, s, res);
  };
}

/** The animation (or rest pose) choice, listing what the text defines. */
function viewSelect(onPick: (value: string, model: AdlModel) => void): { element: HTMLSelectElement; update: Update } {
  const select = h('select', { id: 'anim-select', class: 'select select-wide' });
  let lastModel: AdlModel | null = null;
  select.addEventListener('change', () => lastModel && onPick(select.value, lastModel));
  let optionsKey = '';
  let opts: ViewOption[] = [];
  let shown: ViewOption[] | null = null;
  const update: Update = (studio, s, res) => {
    const model = lastModel = studio.doc.model;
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
  };
  return { element: select, update };
}

/** Previous, Play / Pause and Next, and the frame counter. */
function transportButtons(commands: Commands): { element: HTMLElement; counter: HTMLOutputElement; update: Update } {
  const btn = (id: string, label: string, path: string, keys: string) => {
    const b = h('button', { type: 'button', class: 'tool transport', title: `${label} (${keys})` }, icon(path), h('span', { class: 'btn-text', text: label }));
    b.addEventListener('click', () => commands.run(id));
    return b;
  };
  const prev = btn('prev-frame', 'Previous frame', ICONS.prev, ',');
  const play = btn('play-pause', 'Play', ICONS.play, 'Space on the stage');
  play.classList.add('primary');
  const next = btn('next-frame', 'Next frame', ICONS.next, '.');
  const counter = h('output', { class: 'frame-counter', 'aria-label': 'Frame', 'aria-live': 'off', text: '– / –' });
  const update: Update = (_studio, s, res) => {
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
  };
  return { element: h('div', { class: 'group transport-group' }, prev, play, next), counter, update };
}

/** How long a frame is held, Loop and Speed. */
function playbackSettings(commands: Commands): { elements: HTMLElement[]; update: Update } {
  const loop = h('button', { type: 'button', class: 'toggle', 'aria-pressed': 'true', title: 'Loop playback' }, icon(ICONS.loop), h('span', { text: 'Loop' }));
  loop.addEventListener('click', () => commands.run('toggle-loop'));
  const speed = h('select', { id: 'speed-select', class: 'select' });
  for (const s of SPEEDS) speed.append(h('option', { value: s, text: `${s}×` }));
  speed.addEventListener('change', () => commands.run(`speed-${speed.value}`));
  const hold = h('span', { class: 'hold', text: '' });
  const update: Update = (_studio, s, res) => {
    setAttr(loop, 'aria-pressed', String(s.loop));
    if (speed.value !== String(s.speed)) speed.value = String(s.speed);
    setProp(hold, 'textContent', res.view?.kind === 'animation'
      ? `${String(+frameSeconds(res.delay).toFixed(4))} s per frame${s.speed !== 1 ? ` at ${s.speed}×` : ''}`
      : res.view ? 'rest pose' : '');
  };
  const group = h('div', { class: 'group' }, loop,
    h('label', { class: 'field', for: 'speed-select' }, h('span', { class: 'field-label', text: 'Speed' })), speed);
  return { elements: [hold, group], update };
}
