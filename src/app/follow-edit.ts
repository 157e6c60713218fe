// An edit inside an animation's frame brings that animation (and, paused, that frame) on stage.
import type { ViewUpdate } from '@codemirror/view';
import { studioOf } from '../editor/index.ts';
import { entryAt, entryKind, frameAnimation } from '../editor/entry-at.ts';
import type { Ui } from './ui.ts';

export function followEdit(u: ViewUpdate, ui: Ui): void {
  if (!u.docChanged || !u.transactions.some((t) => t.isUserEvent('input') || t.isUserEvent('delete'))) return;
  if (u.transactions.some((t) => t.isUserEvent('input.replace'))) return;
  const doc = studioOf(u.state).doc;
  const entry = entryAt(doc, u.state.selection.main.head);
  if (!entry) return;
  const s = ui.get();
  const kind = entryKind(doc, entry);
  const animName = kind === 'frame' ? frameAnimation(entry.key) : kind === 'animation' ? entry.key.toUpperCase() : null;
  const anim = animName ? doc.model.animations.get(animName) : undefined;
  if (!anim || anim.frameCount < 1) return;
  const frameNo = kind === 'frame' ? Number(entry.key.slice(entry.key.lastIndexOf('_') + 1)) : 1;
  const same = s.picked?.kind === 'animation' && s.picked.animation === anim.name;
  if (same && (s.playing || kind === 'animation')) return;
  const frame = s.playing ? 1 : Math.min(Math.max(1, frameNo), anim.frameCount);
  ui.set({ picked: { kind: 'animation', animation: anim.name, frame }, run: s.playing ? { startedAt: performance.now(), startFrame: frame } : null });
}
