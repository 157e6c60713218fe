// Where a traced drag's CPU time went, by process and thread, from a Chrome trace (the JSON of
// browser.stopTracing). A thread's time is the CPU time (tdur) of its outermost events while the
// drag's moves were dispatched (the events overlapping that time); nested events are inside them
// and are not counted again.

interface TraceEvent {
  ph?: string;
  name?: string;
  pid?: number;
  tid?: number;
  ts?: number;
  dur?: number;
  tdur?: number;
  args?: { name?: string; data?: { type?: string }; beginData?: { partialLayout?: boolean; dirtyObjects?: number } };
}

export interface ThreadCpu {
  process: string;
  thread: string;
  /** CPU time per move, in ms. */
  cpuMs: number;
  /** Time the thread was running a task per move (CPU time plus time waiting for a core), in ms. */
  wallMs: number;
}

export interface DragCpu {
  moves: number;
  /** From the first move dispatched to the last. */
  spanMs: number;
  /** Busiest first. */
  threads: ThreadCpu[];
  /** The page's main thread, per move: its steps by the names Chrome gives them (CPU ms). */
  main: Record<string, number>;
  /**
   * The page's layouts in the drag: how many, how many began below the document (at a box whose
   * size and layout are contained), and the median count of objects marked for layout.
   */
  layouts: { runs: number; partial: number; dirtyObjects: number };
}

/** The page's main-thread steps reported, by trace event name. */
const MAIN_STEPS: Record<string, string> = {
  EventDispatch: 'input events',
  FireAnimationFrame: 'animation frame callbacks',
  UpdateLayoutTree: 'style',
  Layout: 'layout',
  PrePaint: 'pre-paint',
  Paint: 'paint',
  Layerize: 'layerize',
  Commit: 'commit',
};

const key = (e: TraceEvent) => `${e.pid}:${e.tid}`;

/** Outermost events of one thread (sorted by start): an event inside another is left out. */
function outermost(events: TraceEvent[]): TraceEvent[] {
  const sorted = [...events].sort((a, b) => a.ts! - b.ts! || b.dur! - a.dur!);
  const out: TraceEvent[] = [];
  let end = -Infinity;
  for (const e of sorted) {
    if (e.ts! >= end) {
      out.push(e);
      end = e.ts! + e.dur!;
    }
  }
  return out;
}

export function dragCpu(trace: { traceEvents?: TraceEvent[] } | TraceEvent[]): DragCpu {
  const events = Array.isArray(trace) ? trace : trace.traceEvents ?? [];
  const threadNames = new Map<string, string>(), processNames = new Map<number, string>();
  for (const e of events) {
    if (e.ph !== 'M') continue;
    if (e.name === 'thread_name') threadNames.set(key(e), e.args?.name ?? '?');
    if (e.name === 'process_name') processNames.set(e.pid!, e.args?.name ?? '?');
  }
  const complete = events.filter((e) => e.ph === 'X' && typeof e.dur === 'number' && typeof e.ts === 'number');
  const moves = complete.filter((e) => e.name === 'EventDispatch' && e.args?.data?.type === 'pointermove');
  if (moves.length === 0) return { moves: 0, spanMs: 0, threads: [], main: {}, layouts: { runs: 0, partial: 0, dirtyObjects: 0 } };
  const from = Math.min(...moves.map((e) => e.ts!)), to = Math.max(...moves.map((e) => e.ts! + e.dur!));
  const byThread = new Map<string, TraceEvent[]>();
  for (const e of complete) {
    // The task that dispatched the first move began before it: events overlapping the drag count.
    if (e.ts! + e.dur! <= from || e.ts! >= to) continue;
    const list = byThread.get(key(e));
    if (list) list.push(e);
    else byThread.set(key(e), [e]);
  }
  const n = moves.length;
  const perMove = (us: number) => Math.round((us / 1000 / n) * 100) / 100;
  const threads: ThreadCpu[] = [];
  for (const [k, list] of byThread) {
    const top = outermost(list);
    const cpu = top.reduce((s, e) => s + (e.tdur ?? 0), 0), wall = top.reduce((s, e) => s + e.dur!, 0);
    threads.push({ process: processNames.get(Number(k.split(':')[0])) ?? '?', thread: threadNames.get(k) ?? '?', cpuMs: perMove(cpu), wallMs: perMove(wall) });
  }
  threads.sort((a, b) => b.cpuMs - a.cpuMs);
  const mainKey = key(moves[0]!);
  const main: Record<string, number> = {};
  const mainEvents = byThread.get(mainKey) ?? [];
  for (const [name, label] of Object.entries(MAIN_STEPS)) {
    // A step can nest in itself (a paint inside a paint): only its outermost run counts.
    const top = outermost(mainEvents.filter((e) => e.name === name));
    main[label] = perMove(top.reduce((s, e) => s + (e.tdur ?? 0), 0));
  }
  const layouts = outermost(mainEvents.filter((e) => e.name === 'Layout')).map((e) => e.args?.beginData ?? {});
  const dirty = layouts.map((b) => b.dirtyObjects ?? 0).sort((a, b) => a - b);
  return {
    moves: n, spanMs: Math.round((to - from) / 100) / 10, threads: threads.filter((t) => t.cpuMs >= 0.05), main,
    layouts: { runs: layouts.length, partial: layouts.filter((b) => b.partialLayout === true).length, dirtyObjects: dirty[dirty.length >> 1] ?? 0 },
  };
}
