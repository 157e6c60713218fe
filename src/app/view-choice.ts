// Which view the stage shows: the user's pick, kept by name while the text changes, and resolved
// against the current model (a frame number is clamped; a vanished animation resolves to null).
import type { AdlModel } from '../adl/index.ts';
import type { View } from '../adl/index.ts';

export interface Resolved {
  view: View | null;
  /** Frames in the view (1 for a rest pose, 0 when nothing can be shown). */
  count: number;
  delay: number | null;
  /** What the user picked, in words (kept even when it cannot be shown). */
  title: string;
}

export interface ViewOption {
  value: string;
  label: string;
  view: View;
}

export const viewValue = (v: View): string => (v.kind === 'animation' ? `anim:${v.animation}` : `skel:${v.skeleton}`);

/** The select's options: each animation, then each skeleton's rest pose. */
export function viewOptions(model: AdlModel): ViewOption[] {
  const out: ViewOption[] = [];
  for (const a of model.animations.values()) {
    out.push({ value: `anim:${a.name}`, label: a.name, view: { kind: 'animation', animation: a.name, frame: 1 } });
  }
  for (const s of model.skeletons.keys()) {
    out.push({ value: `skel:${s}`, label: `Rest pose: ${s}`, view: { kind: 'skeleton', skeleton: s } });
  }
  return out;
}

/**
 * Whether viewOptions(model) would give these options again (compared without building them, and
 * with forEach, which walks a layered map without an object per entry: this runs on every drag move).
 */
export function sameViews(model: AdlModel, options: readonly ViewOption[]): boolean {
  if (options.length !== model.animations.size + model.skeletons.size) return false;
  let i = 0, same = true;
  model.animations.forEach((a) => {
    const v = options[i++]!.view;
    if (v.kind !== 'animation' || v.animation !== a.name) same = false;
  });
  model.skeletons.forEach((_, name) => {
    const v = options[i++]!.view;
    if (v.kind !== 'skeleton' || v.skeleton !== name) same = false;
  });
  return same;
}

/** Where the editor opens: a running character if there is one, else the first animation. */
export function defaultView(model: AdlModel, prefer = ['ANIM_RUN', 'ANIM_WALK', 'ANIM_IDLE']): View | null {
  const names = [...model.animations.values()].filter((a) => a.frameCount > 0).map((a) => a.name);
  const name = prefer.find((p) => names.includes(p)) ?? names[0];
  if (name) return { kind: 'animation', animation: name, frame: 1 };
  const skel = model.skeletons.keys().next();
  return skel.done ? null : { kind: 'skeleton', skeleton: skel.value };
}

export function resolveView(model: AdlModel, picked: View | null): Resolved {
  if (!picked) return { view: null, count: 0, delay: null, title: 'nothing' };
  if (picked.kind === 'skeleton') {
    const ok = model.skeletons.has(picked.skeleton);
    return { view: ok ? picked : null, count: ok ? 1 : 0, delay: null, title: `Rest pose: ${picked.skeleton}` };
  }
  const anim = model.animations.get(picked.animation);
  if (!anim || anim.frameCount < 1) return { view: null, count: 0, delay: null, title: picked.animation };
  const frame = Math.min(Math.max(1, picked.frame), anim.frameCount);
  const view: View = frame === picked.frame ? picked : { ...picked, frame };
  return { view, count: anim.frameCount, delay: anim.delay, title: anim.name };
}

/** The view of an animation at frame n (or the same rest pose). */
export function withFrame(v: View, frame: number): View {
  return v.kind === 'animation' ? { ...v, frame } : v;
}

/** Whether two views show the same frame or rest pose. */
export function sameView(a: View, b: View): boolean {
  return a.kind === 'animation' ? b.kind === 'animation' && a.animation === b.animation && a.frame === b.frame
    : b.kind === 'skeleton' && a.skeleton === b.skeleton;
}
