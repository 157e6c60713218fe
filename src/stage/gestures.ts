// Panning as a small state machine: middle-drag, or Space held + drag. A Space press with no drag
// is a tap (play/pause). Escape during a drag asks to restore the camera it started from.
import { clampLevel, panBy, zoomAt, type Camera, type Viewport } from './camera.ts';
import type { DevicePoint } from './coords.ts';

export type PanState =
  | { kind: 'idle' }
  | { kind: 'spaceHeld'; panned: boolean }
  | { kind: 'panning'; origin: DevicePoint; space: boolean; panned: boolean };

export type PanEvent =
  | { type: 'spaceDown' }
  | { type: 'spaceUp' }
  | { type: 'down'; button: number; at: DevicePoint }
  | { type: 'move'; at: DevicePoint }
  | { type: 'up' }
  | { type: 'escape' };

export interface PanStep {
  state: PanState;
  /** Move the camera this far (device pixels) from where it was when the drag began. */
  pan?: { dx: number; dy: number };
  /** A drag started: remember the camera, to restore it on escape. */
  began?: boolean;
  /** Put the camera back where the drag began. */
  restore?: boolean;
  /** Space was pressed and released without a drag. */
  tap?: boolean;
}

export const IDLE: PanState = { kind: 'idle' };

export function panStep(state: PanState, e: PanEvent): PanStep {
  switch (e.type) {
    case 'spaceDown':
      if (state.kind === 'idle') return { state: { kind: 'spaceHeld', panned: false } };
      return { state };
    case 'spaceUp':
      if (state.kind === 'spaceHeld') return { state: IDLE, tap: !state.panned };
      if (state.kind === 'panning' && state.space) return { state: { ...state, space: false } };
      return { state };
    case 'down':
      if (state.kind === 'panning') return { state };
      if (e.button === 1) return { state: { kind: 'panning', origin: e.at, space: state.kind === 'spaceHeld', panned: state.kind === 'spaceHeld' && state.panned }, began: true };
      if (e.button === 0 && state.kind === 'spaceHeld') return { state: { kind: 'panning', origin: e.at, space: true, panned: state.panned }, began: true };
      return { state };
    case 'move':
      if (state.kind !== 'panning') return { state };
      // The total since the drag began, so rounding never accumulates.
      return { state: { ...state, panned: true }, pan: { dx: e.at.x - state.origin.x, dy: e.at.y - state.origin.y } };
    case 'up':
      if (state.kind !== 'panning') return { state };
      return { state: state.space ? { kind: 'spaceHeld', panned: true } : IDLE };
    case 'escape':
      if (state.kind !== 'panning') return { state };
      return { state: state.space ? { kind: 'spaceHeld', panned: true } : IDLE, restore: true };
  }
}

/**
 * Two fingers on the stage: the camera the pinch began with, zoomed by how far the fingers spread
 * (about where they began) and panned as far as their midpoint moved.
 */
export function pinchCamera(start: Camera, from: readonly [DevicePoint, DevicePoint], to: readonly [DevicePoint, DevicePoint], viewport: Viewport): Camera {
  const dist = (p: readonly [DevicePoint, DevicePoint]) => Math.hypot(p[1].x - p[0].x, p[1].y - p[0].y);
  const mid = (p: readonly [DevicePoint, DevicePoint]) => ({ x: (p[0].x + p[1].x) / 2, y: (p[0].y + p[1].y) / 2 }) as DevicePoint;
  const d0 = dist(from), d1 = dist(to);
  const level = d0 > 0 ? clampLevel(start.level * (d1 / d0)) : start.level;
  const m0 = mid(from), m1 = mid(to);
  return panBy(zoomAt(start, level, m0, viewport), m1.x - m0.x, m1.y - m0.y);
}
