// The drag bench's trace reading (e2e/support/trace-cpu.ts): what it counts per thread and per step.
import { describe, expect, it } from 'vitest';
import { dragCpu } from '../e2e/support/trace-cpu.ts';

const meta = (pid: number, tid: number, thread: string, process: string) => [
  { ph: 'M', name: 'thread_name', pid, tid, args: { name: thread } },
  { ph: 'M', name: 'process_name', pid, tid, args: { name: process } },
];
const x = (pid: number, tid: number, name: string, ts: number, dur: number, tdur: number, type?: string) =>
  ({ ph: 'X', pid, tid, name, ts, dur, tdur, args: type ? { data: { type } } : {} });

describe('dragCpu', () => {
  const trace = {
    traceEvents: [
      ...meta(1, 1, 'CrRendererMain', 'Renderer'),
      ...meta(2, 7, 'VizCompositorThread', 'GPU Process'),
      // Two frames of the drag: a move each, its task holding the move and the frame's steps.
      x(1, 1, 'RunTask', 1000, 9000, 6000),
      x(1, 1, 'EventDispatch', 1100, 2000, 1500, 'pointermove'),
      x(1, 1, 'FireAnimationFrame', 3200, 3000, 2000),
      { ...x(1, 1, 'Layout', 3300, 1000, 800), args: { beginData: { partialLayout: true, dirtyObjects: 10 } } },
      x(1, 1, 'Paint', 6500, 2000, 1000),
      x(1, 1, 'Paint', 6600, 500, 400),
      x(1, 1, 'RunTask', 20000, 5000, 4000),
      x(1, 1, 'EventDispatch', 20100, 1000, 500, 'pointermove'),
      { ...x(1, 1, 'Layout', 20150, 300, 300), args: { beginData: { partialLayout: false, dirtyObjects: 20 } } },
      { ...x(1, 1, 'Layout', 20600, 300, 300), args: { beginData: { partialLayout: true, dirtyObjects: 4 } } },
      // Another event type is not a move; the compositor's task overlaps the drag.
      x(1, 1, 'EventDispatch', 20500, 100, 100, 'click'),
      x(2, 7, 'RunTask', 5000, 4000, 3000),
      // Before the first move and after the last: not counted.
      x(2, 7, 'RunTask', 100, 500, 500),
      x(2, 7, 'RunTask', 30000, 500, 500),
    ],
  };
  const r = dragCpu(trace);

  it('counts the moves and the span from the first to the end of the last', () => {
    expect(r.moves).toBe(2);
    expect(r.spanMs).toBe(20);
  });

  it('gives each thread the CPU time of its outermost events per move, busiest first', () => {
    expect(r.threads).toEqual([
      { process: 'Renderer', thread: 'CrRendererMain', cpuMs: 5, wallMs: 7 },
      { process: 'GPU Process', thread: 'VizCompositorThread', cpuMs: 1.5, wallMs: 2 },
    ]);
  });

  it('splits the main thread by step, a step nested in itself counted once', () => {
    expect(r.main['input events']).toBe(1);
    expect(r.main['animation frame callbacks']).toBe(1);
    expect(r.main.layout).toBe(0.7);
    expect(r.main.paint).toBe(0.5);
    expect(r.main.commit).toBe(0);
  });

  it('counts the layouts, those that began at a contained box, and the median objects to lay out', () => {
    expect(r.layouts).toEqual({ runs: 3, partial: 2, dirtyObjects: 10 });
  });

  it('reads a trace without moves as nothing measured', () => {
    expect(dragCpu([])).toEqual({ moves: 0, spanMs: 0, threads: [], main: {}, layouts: { runs: 0, partial: 0, dirtyObjects: 0 } });
  });
});
