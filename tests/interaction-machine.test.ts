// The stage's editing interaction driven by synthetic pointer events: the state path
// (Idle → Pointing → Dragging → Idle), the threshold, the total delta in whole frame pixels
// (y up, mirrored through a flipped transform), and Escape cancelling.
import { describe, expect, it } from 'vitest';
import { devicePoint, deviceToFrame, type ViewTransform } from '../src/stage/coords.ts';
import { dragTargetFor, IDLE, interact, type InteractionEvent, type InteractionState, type InteractionStep } from '../src/stage/interaction/index.ts';

const T: ViewTransform = { zoom: 6, offsetX: 100, offsetY: 40, flip: false, originX: 28 };

/** A little driver: feeds events through the machine, records the state path and the outputs. */
function driver(t: ViewTransform = T) {
  let state: InteractionState = IDLE;
  const path: string[] = [state.kind];
  const out: Omit<InteractionStep, 'state'>[] = [];
  const feed = (e: InteractionEvent) => {
    const { state: next, ...rest } = interact(state, e);
    state = next;
    if (path[path.length - 1] !== next.kind) path.push(next.kind);
    out.push(rest);
    return rest;
  };
  const at = (x: number, y: number) => devicePoint(x, y);
  return {
    path, out,
    get state() { return state; },
    down: (x: number, y: number, hit: string | null, mods: { shift?: boolean; alt?: boolean } = {}) =>
      feed({ type: 'down', at: at(x, y), pixel: deviceToFrame(at(x, y), t), hit, threshold: 4, shift: !!mods.shift, alt: !!mods.alt }),
    move: (x: number, y: number) => feed({ type: 'move', at: at(x, y), pixel: deviceToFrame(at(x, y), t) }),
    up: () => feed({ type: 'up' }),
    escape: () => feed({ type: 'escape' }),
  };
}

describe('the interaction machine', () => {
  it('a press selects, a move past the threshold starts the drag with a snapshot, and release commits', () => {
    const d = driver();
    expect(d.down(100 + 6 * 30 + 1, 40 + 6 * 20 + 1, 'HEAD')).toEqual({ select: 'HEAD' });
    expect(d.state).toMatchObject({ kind: 'pointing', grabbed: { col: 30, row: 20 }, target: { kind: 'joint', joint: 'HEAD' } });
    // 3 device pixels: still pointing, nothing written.
    expect(d.move(100 + 6 * 30 + 4, 40 + 6 * 20 + 1)).toEqual({});
    // Past the threshold, one frame pixel right: begin and the first move in one step.
    expect(d.move(100 + 6 * 31 + 1, 40 + 6 * 20 + 1)).toEqual({ begin: { kind: 'joint', joint: 'HEAD' }, drag: { dx: 1, dy: 0 } });
    // Two pixels up is +2 in ADL (y up); moves inside the same pixel write nothing new.
    expect(d.move(100 + 6 * 31 + 3, 40 + 6 * 18 + 5)).toEqual({ drag: { dx: 1, dy: 2 } });
    expect(d.move(100 + 6 * 31 + 4, 40 + 6 * 18 + 2)).toEqual({});
    expect(d.up()).toEqual({ commit: true });
    expect(d.path).toEqual(['idle', 'pointing', 'dragging', 'idle']);
  });

  it('each move is the total from the press, so it never drifts: back to the start is 0,0', () => {
    const d = driver();
    d.down(400, 300, 'TORSO');
    d.move(460, 300);
    d.move(520, 240);
    expect(d.move(401, 301)).toEqual({ drag: { dx: 0, dy: 0 } });
  });

  it('a click (no move past the threshold) only selects; a click on empty pixels clears the selection', () => {
    const d = driver();
    expect(d.down(300, 200, null)).toEqual({ select: null });
    d.move(320, 220);
    expect(d.up()).toEqual({});
    expect(d.path).toEqual(['idle', 'pointing', 'idle']);
  });

  it('Escape during a drag cancels it and is used up; during pointing it just ends the press', () => {
    const d = driver();
    d.down(300, 200, 'HEAD');
    d.move(330, 200);
    expect(d.escape()).toEqual({ cancel: true, consumed: true });
    expect(d.state).toBe(IDLE);
    // After the cancel, moving and releasing does nothing.
    expect(d.move(360, 200)).toEqual({});
    expect(d.up()).toEqual({});
    const p = driver();
    p.down(300, 200, 'HEAD');
    expect(p.escape()).toEqual({ consumed: true });
    expect(p.path).toEqual(['idle', 'pointing', 'idle']);
  });

  it('on a flipped stage a move to the right is a move left in the frame', () => {
    const d = driver({ ...T, flip: true });
    d.down(300, 200, 'HEAD');
    expect(d.move(312, 200)).toEqual({ begin: { kind: 'joint', joint: 'HEAD' }, drag: { dx: -2, dy: 0 } });
  });

  it('Shift drags the whole frame (ALL), even from empty pixels, without changing the selection; Alt the part\'s anchor', () => {
    const d = driver();
    expect(d.down(300, 200, null, { shift: true })).toEqual({});
    expect(d.move(306, 200)).toEqual({ begin: { kind: 'all' }, drag: { dx: 1, dy: 0 } });
    const a = driver();
    a.down(300, 200, 'HEAD', { alt: true });
    expect(a.move(300, 212)).toEqual({ begin: { kind: 'anchor', part: 'HEAD' }, drag: { dx: 0, dy: -2 } });
    // Alt over nothing has nothing to move.
    const n = driver();
    n.down(300, 200, null, { alt: true });
    expect(n.move(400, 200)).toEqual({});
    expect(n.path).toEqual(['idle', 'pointing']);
  });

  it('chooses targets from the modifiers', () => {
    expect(dragTargetFor('HEAD', { shift: false, alt: false })).toEqual({ kind: 'joint', joint: 'HEAD' });
    expect(dragTargetFor('HEAD', { shift: true, alt: false })).toEqual({ kind: 'all' });
    expect(dragTargetFor('HEAD', { shift: true, alt: true })).toEqual({ kind: 'anchor', part: 'HEAD' });
    expect(dragTargetFor(null, { shift: false, alt: false })).toBeNull();
  });
});
