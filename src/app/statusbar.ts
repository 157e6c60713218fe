// The status bar: frame and sheet size, the pixel under the pointer in ADL coordinates
// (origin-relative, y up), the selected part, zoom, and whether the game would load the file.
import { isKnownJoint } from '../editor/selection-sync.ts';
import type { Studio } from '../editor/state.ts';
import { deviceZoom } from '../stage/camera.ts';
import { frameToAdl } from '../stage/coords.ts';
import { h, setProp } from './dom.ts';
import { geometryOf } from './frames.ts';
import type { UiState } from './ui.ts';

export function mountStatusBar(el: HTMLElement) {
  const item = (label: string, value: HTMLElement) => h('div', { class: 'status-item' }, h('span', { class: 'status-label', text: label }), value);
  const frame = h('span', { class: 'status-value', text: '–' });
  const sheet = h('span', { class: 'status-value', text: '–' });
  const cursor = h('output', { class: 'status-value mono', 'aria-label': 'Cursor position', 'aria-live': 'off', text: '' });
  const part = h('output', { class: 'status-value', 'aria-label': 'Selected part', 'aria-live': 'off', text: 'none' });
  const zoom = h('span', { class: 'status-value', text: '' });
  const counts = h('div', { class: 'status-counts' });
  el.append(item('Frame size', frame), item('Sheet', sheet), item('Cursor', cursor), item('Part', part), item('Zoom', zoom), counts);

  return (studio: Studio, s: UiState) => {
    const m = studio.doc.model;
    const g = geometryOf(m);
    setProp(frame, 'textContent', g ? `${g.frameWidth} × ${g.frameHeight}` : 'unknown');
    setProp(frame, 'title', g ? `SIZE ${g.sizeW},${g.sizeH} plus 32 columns and 16 rows of headroom` : '');
    setProp(sheet, 'textContent', g && m.cols > 0 && m.rows > 0 ? `${m.cols * g.frameWidth} × ${m.rows * g.frameHeight}` : 'none');
    setProp(sheet, 'title', g && m.cols > 0 ? `${m.cols} columns × ${m.rows} rows of frames` : '');
    if (g && s.pointer) {
      const p = frameToAdl(s.pointer, g);
      setProp(cursor, 'textContent', `${p.x}, ${p.y}`);
    } else cursor.textContent = '–';
    // Only a part the text defines: never a name half typed.
    setProp(part, 'textContent', s.selectedPart && isKnownJoint(studio.doc, s.selectedPart) ? s.selectedPart : 'none');
    setProp(zoom, 'textContent', `${s.camera.level}× (${deviceZoom(s.camera.level, devicePixelRatio || 1)} device px)`);
    const m2 = studio.doc.model;
    setProp(counts, 'textContent', `${m2.animations.size} animation${m2.animations.size === 1 ? '' : 's'} · ${m2.skeletons.size} skeleton${m2.skeletons.size === 1 ? '' : 's'} · ${m2.parts.length} parts`);
  };
}
