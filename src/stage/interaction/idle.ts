// Idle: a press selects what is under it (or clears the selection over empty pixels) and starts
// pointing. Shift+press over empty pixels keeps the selection: it may still drag the whole frame.
import { dragTargetFor } from './target.ts';
import type { InteractionEvent, InteractionState, InteractionStep } from './types.ts';

export function idleStep(state: InteractionState, e: InteractionEvent): InteractionStep {
  if (e.type !== 'down') return { state };
  const target = dragTargetFor(e.hit, e);
  const next: InteractionState = { kind: 'pointing', origin: e.at, grabbed: e.pixel, target, threshold: e.threshold };
  if (e.hit) return { state: next, select: e.hit };
  return e.shift ? { state: next } : { state: next, select: null };
}
