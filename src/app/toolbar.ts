// The stage toolbar: zoom (buttons and the Zoom control), overlay toggles, onion-skin settings.
import { MAX_ZOOM, MIN_ZOOM } from '../stage/camera.ts';
import type { Commands } from './commands.ts';
import { h, icon, ICONS, setAttr, setProp } from './dom.ts';
import type { Ui, UiState } from './ui.ts';

type Toggle = { id: string; key: keyof UiState; label: string; title: string };

export const TOGGLES: Toggle[] = [
  { id: 'toggle-checker', key: 'checker', label: 'Checker', title: 'Checkerboard behind transparent pixels' },
  { id: 'toggle-frame-box', key: 'frameBox', label: 'Frame', title: 'Frame rectangle; headroom shaded apart from the SIZE area' },
  { id: 'toggle-origin', key: 'origin', label: 'Origin', title: 'Origin marker (ORIGINX, bottom row)' },
  { id: 'toggle-joints', key: 'joints', label: 'Joints', title: 'Joint markers' },
  { id: 'toggle-labels', key: 'labels', label: 'Labels', title: 'Joint names on the stage' },
  { id: 'toggle-grid', key: 'grid', label: 'Grid', title: 'Pixel grid (from 6× zoom)' },
  { id: 'toggle-onion', key: 'onion', label: 'Onion', title: 'Onion skin: previous frames filled red, next frames outlined blue' },
  { id: 'toggle-flip', key: 'flip', label: 'Flip', title: 'Mirror about the origin column, as the game does facing left' },
];

export function mountToolbar(el: HTMLElement, commands: Commands, onZoom: (level: number) => void): (s: UiState) => void {
  // Names come from the visible text (no aria-label), so "Zoom" labels exactly one control.
  const button = (id: string, text: string, title: string, path: string) => {
    const b = h('button', { type: 'button', class: 'tool', title }, icon(path), h('span', { text }));
    b.addEventListener('click', () => commands.run(id));
    return b;
  };
  const zoomSelect = h('select', { id: 'zoom-select', class: 'select' });
  for (let z = MIN_ZOOM; z <= MAX_ZOOM; z++) zoomSelect.append(h('option', { value: z, text: `${z}×` }));
  zoomSelect.addEventListener('change', () => onZoom(Number(zoomSelect.value)));
  const zoomGroup = h('div', { class: 'group' },
    h('label', { class: 'field', for: 'zoom-select' }, h('span', { class: 'field-label', text: 'Zoom' })),
    button('zoom-out', 'Out', 'Zoom out (-)', ICONS.zoomOut),
    zoomSelect,
    button('zoom-in', 'In', 'Zoom in (+)', ICONS.zoomIn),
    button('zoom-fit', 'Fit', 'Fit the frame in the stage (0)', ICONS.fit),
  );
  const toggles = TOGGLES.filter((t) => t.key !== 'onion').map((t) => {
    const b = h('button', { type: 'button', class: 'toggle', 'aria-pressed': 'false', title: t.title, text: t.label });
    b.addEventListener('click', () => commands.run(t.id));
    return { t, b };
  });
  const flip = toggles.pop()!;
  const showGroup = h('div', { class: 'group', role: 'group', 'aria-label': 'Show' },
    h('span', { class: 'group-label', 'aria-hidden': 'true', text: 'Show' }), ...toggles.map((x) => x.b));
  el.append(zoomGroup, showGroup, h('div', { class: 'group' }, flip.b));
  toggles.push(flip);

  return (s) => {
    if (zoomSelect.value !== String(s.camera.level)) zoomSelect.value = String(s.camera.level);
    for (const { t, b } of toggles) setAttr(b, 'aria-pressed', String(Boolean(s[t.key])));
  };
}

/** The onion-skin controls (shown in the timeline, next to the frames they ghost). */
export function mountOnion(el: HTMLElement, ui: Ui, commands: Commands): (s: UiState) => void {
  const t = TOGGLES.find((x) => x.key === 'onion')!;
  const toggle = h('button', { type: 'button', class: 'toggle', 'aria-pressed': 'false', title: t.title, text: t.label });
  toggle.addEventListener('click', () => commands.run(t.id));
  const opacity = h('input', { id: 'onion-opacity', type: 'range', min: 10, max: 90, step: 5, class: 'range', 'aria-label': 'Onion opacity' });
  opacity.addEventListener('input', () => ui.set({ onionOpacity: Number(opacity.value) / 100 }));
  const range = h('select', { id: 'onion-range', class: 'select', 'aria-label': 'Onion range' });
  for (const n of [1, 2, 3]) range.append(h('option', { value: n, text: `±${n}` }));
  range.addEventListener('change', () => ui.set({ onionRange: Number(range.value) }));
  el.append(h('div', { class: 'group onion-group', role: 'group', 'aria-label': 'Onion skin' },
    toggle,
    h('label', { class: 'field', for: 'onion-opacity' }, h('span', { class: 'field-label', text: 'Opacity' })), opacity,
    h('label', { class: 'field', for: 'onion-range' }, h('span', { class: 'field-label', text: 'Range' })), range,
  ));
  return (s) => {
    setAttr(toggle, 'aria-pressed', String(s.onion));
    const pct = String(Math.round(s.onionOpacity * 100));
    if (opacity.value !== pct) opacity.value = pct;
    if (range.value !== String(s.onionRange)) range.value = String(s.onionRange);
    setProp(opacity, 'disabled', !s.onion);
    setProp(range, 'disabled', !s.onion);
  };
}
