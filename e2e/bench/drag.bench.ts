// Drag frame rate: a scripted mouse drag of 120 moves (one frame pixel each, so every move
// rewrites the text), on the demo and on a 5,000-line file, in the rest pose (the SKELETON entry)
// and in a frame (its own piece). In the page, a requestAnimationFrame loop records frame times
// during the drag, and listeners on the window around the app's record how long each move took
// to handle (text edit, re-parse, compose, draw). Each page is measured twice: its first drag, and
// a steady one after two more. Each runs five times on a fresh page and the median run is kept.
// Writes bench/drag.json. Figures, not pass/fail: the goal is 60 fps with
// no dropped frames. Run: npx vite build --mode e2e && npx playwright test -c e2e/bench/playwright.config.ts drag
import { mkdirSync, writeFileSync } from 'node:fs';
import { cpus, loadavg } from 'node:os';
import { test, type CDPSession, type Page } from '@playwright/test';
import type { View } from '../../src/adl/index.ts';
import { bigAdl, stats } from '../support/bench.ts';
import { demoText } from '../support/core.ts';
import { cancelledDrag, DRAG_FRAME, DRAG_REST, openForDrag, pixelOf, squarePath } from '../support/drag.ts';
import { framePixelOnPage, hook } from '../support/studio.ts';

const MOVES = 120;
/** A frame at 60 Hz; a gap longer than 1.5 of these is a dropped frame. */
const FRAME_MS = 1000 / 60;

const results: Record<string, unknown> = {
  date: new Date().toISOString(), machine: `${process.platform} ${process.arch}, ${cpus().length} cores, Chromium (software GL)`, moves: MOVES,
};
/** The 1-minute load average: on a shared machine the figures only mean something next to it. */
const load = () => Math.round(loadavg()[0]! * 100) / 100;

/** Frames missed in a list of gaps between frames. */
function dropped(gaps: number[]): number {
  return gaps.reduce((n, g) => n + Math.max(0, Math.round(g / FRAME_MS) - 1), 0);
}

/** The drag's path: 30 pixels right, 30 up, 30 left, 30 down — every move a new pixel. */
const path = (from: readonly [number, number]) => squarePath(from, MOVES);

/** A long animation frame (Chrome's LoAF entry, 50 ms or more), with what ran in it. */
interface LongFrame {
  ms: number;
  blockingMs: number;
  /** From the frame's start to its rendering, and to its style and layout. */
  renderAtMs: number;
  layoutAtMs: number;
  scripts: string[];
}

interface Measured {
  long: LongFrame[];
  frames: number[];
  /** Per frame, the main thread's work for it: the move's handling, callbacks and rendering. */
  busy: number[];
  handled: number[];
  /** From the event's time stamp (the input's arrival) to handled: waiting for the frame included. */
  latency: number[];
  texts: number;
}

/** Drags with the real mouse along the path while the page records frames and move handling. */
async function measureDrag(page: Page, from: readonly [number, number]): Promise<Record<string, unknown> & { fps: number }> {
  const points = await Promise.all(path(from).map(([c, r]) => framePixelOnPage(page, c, r)));
  const start = await framePixelOnPage(page, from[0], from[1]);
  await page.evaluate(() => {
    const w = window as unknown as { __drag: Measured & { on: boolean; last: number; stop: () => void } };
    // A page is measured more than once: each measurement removes what it installed.
    const listening = new AbortController();
    let observer: PerformanceObserver | null = null;
    const stop = () => { listening.abort(); observer?.disconnect(); };
    w.__drag = { long: [], frames: [], busy: [], handled: [], latency: [], texts: 0, on: true, last: window.__adlStudio!.draws(), stop };
    // What the browser saw in a frame of 50 ms or more: scripts (by function) and when it rendered.
    type Loaf = PerformanceEntry & { blockingDuration: number; renderStart: number; styleAndLayoutStart: number; scripts: (PerformanceEntry & { invoker: string; sourceFunctionName: string })[] };
    if (PerformanceObserver.supportedEntryTypes.includes('long-animation-frame')) {
      observer = new PerformanceObserver((list) => {
        if (!w.__drag.on) return;
        for (const e of list.getEntries() as Loaf[]) {
          const at = (t: number) => Math.round((t > 0 ? t - e.startTime : 0) * 10) / 10;
          w.__drag.long.push({
            ms: Math.round(e.duration), blockingMs: Math.round(e.blockingDuration), renderAtMs: at(e.renderStart), layoutAtMs: at(e.styleAndLayoutStart),
            scripts: e.scripts.map((x) => `${x.invoker} ${x.sourceFunctionName || ''} ${Math.round(x.duration)} ms`.trim()),
          });
        }
      });
      observer.observe({ type: 'long-animation-frame', buffered: false });
    }
    // A message posted from a frame's callback arrives once the frame is rendered (style, layout,
    // paint, commit): from the move's handler (or the callback) to then is the frame's main-thread work.
    const channel = new MessageChannel();
    let frameBegan = 0;
    channel.port1.onmessage = () => { w.__drag.busy.push(performance.now() - frameBegan); };
    let moveBegan = -1;
    const mine = w.__drag;
    const loop = (t: number) => {
      if (!mine.on) return;
      w.__drag.frames.push(t);
      frameBegan = moveBegan >= 0 ? moveBegan : performance.now();
      moveBegan = -1;
      channel.port2.postMessage(0);
      requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
    // Capture on the window runs before the app's canvas listener, bubbling on the window after
    // it: the difference is the time the move took to handle (text edit, re-parse, compose, draw).
    let began = 0;
    window.addEventListener('pointermove', () => {
      began = performance.now();
      if (moveBegan < 0) moveBegan = began;
    }, { capture: true, signal: listening.signal });
    window.addEventListener('pointermove', (e) => {
      if (!w.__drag.on) return;
      const now = performance.now();
      w.__drag.handled.push(now - began);
      w.__drag.latency.push(now - e.timeStamp);
      const draws = window.__adlStudio!.draws();
      if (draws !== w.__drag.last) w.__drag.texts++;
      w.__drag.last = draws;
    }, { signal: listening.signal });
  });
  const before = await hook(page, 'history');
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  for (const p of points) await page.mouse.move(p.x, p.y);
  await page.mouse.up();
  const m = await page.evaluate(() => {
    const w = window as unknown as { __drag: Measured & { on: boolean; stop: () => void } };
    w.__drag.on = false;
    w.__drag.stop();
    return { long: w.__drag.long, frames: w.__drag.frames, busy: w.__drag.busy, handled: w.__drag.handled, latency: w.__drag.latency, texts: w.__drag.texts };
  });
  const after = await hook(page, 'history');
  // The worker's side: from each scene posted to its picture on the canvas.
  const stageThread = await hook(page, 'stageThread');
  const gaps = m.frames.slice(1).map((t, i) => t - m.frames[i]!);
  const span = m.frames[m.frames.length - 1]! - m.frames[0]!;
  return {
    durationMs: Math.round(span),
    frames: m.frames.length,
    fps: Math.round(((m.frames.length - 1) / span) * 1000 * 10) / 10,
    droppedFrames: dropped(gaps),
    // A frame dropped after a frame whose own work overran the budget is the page's doing; the
    // others came while its main thread had nothing to do (on two shared cores the software GPU
    // process, the display compositor and the test runner take turns).
    droppedAfterBusyFrame: dropped(gaps.filter((_, i) => (m.busy[i] ?? 0) > FRAME_MS)),
    droppedWhileIdle: dropped(gaps.filter((_, i) => (m.busy[i] ?? 0) <= FRAME_MS)),
    framesOverBudget: m.busy.filter((b) => b > FRAME_MS).length,
    frameWorkMs: stats(m.busy),
    longestFrameMs: Math.round(Math.max(...gaps) * 10) / 10,
    frameMs: stats(gaps),
    moveHandledMs: stats(m.handled),
    longFrames: [...m.long].sort((a, b) => b.ms - a.ms).slice(0, 3),
    slowestMoves: m.handled.map((ms, i) => ({ move: i, ms: Math.round(ms * 10) / 10 })).sort((a, b) => b.ms - a.ms).slice(0, 3),
    moveLatencyMs: stats(m.latency),
    stageDrawnBy: stageThread.by,
    stageLagMs: stats(stageThread.lags.slice(-MOVES)),
    movesHandled: m.handled.length,
    redraws: m.texts,
    undoStepsAdded: after.undo - before.undo,
  };
}

test.use({ permissions: ['clipboard-read', 'clipboard-write'] });

/**
 * Runs are repeated and the median one (by frame rate) is kept, with every run's rate beside it:
 * on a shared two-core machine one run can lose a dozen frames to other processes.
 */
const REPEATS = 5;

type Run = Record<string, unknown> & { fps: number };

function median(runs: Run[]): Run {
  const sorted = [...runs].sort((a, b) => a.fps - b.fps);
  return { ...sorted[Math.floor(sorted.length / 2)]!, runsFps: runs.map((r) => r.fps) };
}

/**
 * Drags done (and cancelled with Escape) between the first measured drag and the steady one. A
 * fresh page runs the drag's code in V8's interpreter and baseline tiers at first, and compiles it
 * on the two cores meanwhile (traces of a first drag: 0.35 s of Maglev and TurboFan work); an
 * artist's later drags run compiled code.
 */
const SETTLING_DRAGS = 2;

/**
 * DRAG_CPU_SLOWDOWN=2.5 runs the page's main thread that many times slower (Chrome's CPU
 * throttling): what the drags would do on a slower machine than this one.
 */
const SLOWDOWN = Number(process.env.DRAG_CPU_SLOWDOWN ?? 1);
if (SLOWDOWN > 1) results.cpuSlowdown = SLOWDOWN;

/** One DevTools session per page: the throttling holds while it is attached, across reloads. */
const sessions = new WeakMap<Page, CDPSession>();

async function slowDown(page: Page): Promise<void> {
  if (SLOWDOWN <= 1) return;
  let cdp = sessions.get(page);
  if (!cdp) sessions.set(page, (cdp = await page.context().newCDPSession(page)));
  await cdp.send('Emulation.setCPUThrottlingRate', { rate: SLOWDOWN });
}

/**
 * A fresh page on `view`, a short drag cancelled (warm-up), the measured first drag, then after
 * SETTLING_DRAGS more the measured steady drag.
 */
async function oneDrag(page: Page, text: string, big: boolean, view: View): Promise<{ first: Run; steady: Run }> {
  await openForDrag(page, big ? text : null, view);
  await slowDown(page);
  const from = pixelOf(text, view, 'HEAD');
  await page.mouse.move(0, 0);
  const short = await Promise.all([0, 1, 2, 3, 4, 5, 6, 7, 8].map((i) => framePixelOnPage(page, from[0] + i, from[1])));
  await cancelledDrag(page, short);
  const measured = async (): Promise<Run> => {
    const loadBefore = load();
    const r = await measureDrag(page, from);
    return { ...r, fps: r.fps as number, loadBefore, loadAfter: load() };
  };
  const first = await measured();
  const loop = await Promise.all([from, ...path(from)].map(([c, r]) => framePixelOnPage(page, c, r)));
  for (let k = 0; k < SETTLING_DRAGS; k++) await cancelledDrag(page, loop);
  return { first, steady: await measured() };
}

for (const [name, big] of [['demo', false], ['lines5000', true]] as const) {
  test(`drag frame rate on ${big ? 'a 5,000-line file' : 'the demo'}`, async ({ page }) => {
    test.setTimeout(600000);
    const text = big ? bigAdl(5000) : demoText();
    const out: Record<string, unknown> = { lines: text.split('\n').length - 1 };
    for (const [label, view] of [['restPose', DRAG_REST], ['frame', DRAG_FRAME]] as const) {
      const runs: { first: Run; steady: Run }[] = [];
      for (let k = 0; k < REPEATS; k++) runs.push(await oneDrag(page, text, big, view));
      out[label] = median(runs.map((r) => r.steady));
      out[`${label}FirstDrag`] = median(runs.map((r) => r.first));
    }
    results[name] = out;
    if (big) {
      const r = out.restPose as { fps: number }, f = out.frame as { fps: number };
      results.fps5000 = Math.min(r.fps, f.fps);
    }
  });
}

// The control: the same scripted drag over the stage with its canvas hidden, so no move reaches
// the app. What it drops, this machine and the scripted input drop with nothing to do.
test('frame rate of the same mouse path when the app does nothing (control)', async ({ page }) => {
  const runs: Run[] = [];
  for (let k = 0; k < REPEATS; k++) {
    await openForDrag(page, null, DRAG_FRAME);
    await slowDown(page);
    const from = pixelOf(demoText(), DRAG_FRAME, 'HEAD');
    await page.locator('.stage-canvas canvas').evaluate((c) => { (c as HTMLElement).style.visibility = 'hidden'; });
    const loadBefore = load();
    const r = await measureDrag(page, from);
    runs.push({ fps: r.fps as number, droppedFrames: r.droppedFrames, longestFrameMs: r.longestFrameMs, frameWorkMs: r.frameWorkMs, movesHandled: r.movesHandled, redraws: r.redraws, loadBefore, loadAfter: load() });
  }
  results.control = median(runs);
});

test.afterAll(() => {
  const demo = results.demo as { restPose?: { fps: number }; frame?: { fps: number } } | undefined;
  if (demo?.restPose && demo.frame) (results.demo as Record<string, unknown>).fps = Math.min(demo.restPose.fps, demo.frame.fps);
  mkdirSync('bench', { recursive: true });
  writeFileSync('bench/drag.json', JSON.stringify(results, null, 2) + '\n');
  console.log(JSON.stringify(results, null, 2));
});
