// Playback timing as the game does it: each frame is held max(DELAY, 1/16) seconds, frames cycle
// 1..count. Pure, so it is tested without a browser and driven by any clock.
import { frameSeconds } from '../adl/index.ts';

export interface PlaybackRun {
  /** Clock time (ms) when this run started, and the frame shown then. */
  startedAt: number;
  startFrame: number;
}

export interface PlaybackStep {
  frame: number;
  /** True when not looping and the last frame's hold has ended. */
  ended: boolean;
}

/**
 * The frame shown `now` for a run started at `run.startedAt` on `run.startFrame`.
 * `speed` scales time (2 plays twice as fast); `delay` is the animation's DELAY.
 */
export function frameAt(run: PlaybackRun, now: number, delay: number | null, speed: number, count: number, loop: boolean): PlaybackStep {
  if (count <= 0) return { frame: 1, ended: true };
  const holdMs = frameSeconds(delay) * 1000;
  const elapsed = Math.max(0, now - run.startedAt) * Math.max(speed, 0);
  // A tiny epsilon keeps exact multiples (1000 ms at 0.1 s) on the later frame despite float error.
  const steps = Math.floor(elapsed / holdMs + 1e-9);
  const start = Math.min(Math.max(run.startFrame, 1), count);
  const raw = start - 1 + steps;
  if (loop) return { frame: (raw % count) + 1, ended: false };
  if (raw >= count) return { frame: count, ended: true };
  return { frame: raw + 1, ended: false };
}

/** The frame after (step 1) or before (step -1) n, wrapping around 1..count. */
export function stepFrame(n: number, step: number, count: number): number {
  if (count <= 0) return 1;
  return ((((n - 1 + step) % count) + count) % count) + 1;
}

export const SPEEDS = [0.25, 0.5, 1, 2] as const;
