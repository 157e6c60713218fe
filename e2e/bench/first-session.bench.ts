// Issue 18's figures, with the page's CPU slowed (Chrome's CPU throttling, FIRST_CPU_SLOWDOWN,
// 4 unless told): on the demo and on a 5,000-line file, the time from a keystroke to its lint
// marker drawn (and, as the browser reports it, to the next paint), the frame rate of a steady
// drag, and the longest task while the animation plays.
// Goals: p95 under 16 ms, 60 fps, no long task over 50 ms. Writes bench/first-session-LABEL.json;
// run by scripts/bench-first-session.mjs against two builds in one run (a baseline and the change).
import { mkdirSync, writeFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { test, type Page } from '@playwright/test';
import { bigAdl, stats } from '../support/bench.ts';
import { cancelledDrag, DRAG_FRAME, openForDrag, pixelOf, showFrame, squarePath } from '../support/drag.ts';
import { demoText } from '../support/core.ts';
import { cursorAtEndOf, editorContent, framePixelOnPage } from '../support/studio.ts';

const LABEL = process.env.BENCH_LABEL ?? 'current';
const SLOWDOWN = Number(process.env.FIRST_CPU_SLOWDOWN ?? 4);
const KEYS = Number(process.env.BENCH_KEYS ?? 20);
/** Moves of the measured drag (one frame pixel each); slowed 4× on a shared machine, 120 took minutes. */
const MOVES = Number(process.env.BENCH_MOVES ?? 60);
const PLAY_MS = Number(process.env.BENCH_PLAY_MS ?? 5000);

const results: Record<string, unknown> = { label: LABEL, date: new Date().toISOString(), cpuSlowdown: SLOWDOWN };
const load = () => Math.round(loadavg()[0]! * 100) / 100;

async function slowDown(page: Page): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Emulation.setCPUThrottlingRate', { rate: SLOWDOWN });
}

/**
 * Types `count` keystrokes at the cursor, alternating `x` (a broken number: a new lint mark) and
 * Backspace (the mark gone), and times each from the key's event time stamp (its arrival) to the
 * end of the frame that first shows the marks changed.
 */
async function keyToMarker(page: Page, count: number): Promise<{ ms: number[]; missed: number; painted: number[] }> {
  await page.evaluate(() => {
    const w = window as unknown as { __keyAt: number; __hooked?: boolean; __painted: Map<number, number> };
    if (w.__hooked) return;
    w.__hooked = true;
    window.addEventListener('keydown', (e) => { w.__keyAt = e.timeStamp; }, { capture: true });
    // The browser's own figure (Event Timing, as INP): from the key's arrival to the next paint
    // after its handlers, by the key's time stamp. Keys under 16 ms are not reported.
    w.__painted = new Map();
    new PerformanceObserver((l) => {
      for (const e of l.getEntries()) if (e.name === 'keydown') w.__painted.set(Math.round(e.startTime), e.duration);
    }).observe({ type: 'event', durationThreshold: 16 } as PerformanceObserverInit);
  });
  const ms: number[] = [];
  const painted: number[] = [];
  let missed = 0;
  // The editor's content element (it may sit in a shadow root, out of document.querySelector's reach).
  const content = (await editorContent(page).elementHandle())!;
  for (let i = 0; i < count; i++) {
    const before = await content.evaluate((el) => el.querySelectorAll('.cm-lintRange').length);
    // The observer is in place before the key is sent; the key's time is read when the marks change.
    await content.evaluate((el, b) => {
      const w = window as unknown as { __marked: Promise<number> };
      w.__marked = new Promise<number>((resolve) => {
        const count = () => el.querySelectorAll('.cm-lintRange').length;
        const done = () => requestAnimationFrame(() => setTimeout(() => resolve(performance.now() - (window as unknown as { __keyAt: number }).__keyAt), 0));
        const give = setTimeout(() => { observer.disconnect(); resolve(-1); }, 10000);
        const observer = new MutationObserver(() => {
          if (count() === b) return;
          observer.disconnect();
          clearTimeout(give);
          done();
        });
        observer.observe(el, { subtree: true, childList: true, attributes: true });
      });
    }, before);
    await page.keyboard.press(i % 2 === 0 ? 'x' : 'Backspace');
    const t = await page.evaluate(() => (window as unknown as { __marked: Promise<number> }).__marked);
    if (t < 0) missed++;
    else ms.push(t);
    // Entries come after the paint; a key without one within 200 ms took under 16 ms (counted as 16).
    painted.push(await page.evaluate(() => new Promise<number>((resolve) => {
      const w = window as unknown as { __keyAt: number; __painted: Map<number, number> };
      const at = Math.round(w.__keyAt), start = performance.now();
      const look = () => {
        const d = w.__painted.get(at) ?? w.__painted.get(at - 1) ?? w.__painted.get(at + 1);
        if (d !== undefined || performance.now() - start > 200) resolve(d ?? 16);
        else setTimeout(look, 10);
      };
      look();
    })));
  }
  return { ms, missed, painted };
}

/** A drag in a frame (after a cancelled one, so its code is compiled), with the frames the page drew during it. */
async function dragFps(page: Page, text: string): Promise<Record<string, unknown>> {
  const from = pixelOf(text, DRAG_FRAME, 'HEAD');
  const points = await Promise.all([from, ...squarePath(from, MOVES)].map(([c, r]) => framePixelOnPage(page, c, r)));
  await cancelledDrag(page, points.slice(0, 12));
  await page.mouse.move(points[0]!.x, points[0]!.y);
  await page.mouse.down();
  await page.evaluate(() => {
    const w = window as unknown as { __frames: number[]; __run: boolean };
    w.__frames = [];
    w.__run = true;
    const tick = (t: number) => { w.__frames.push(t); if (w.__run) requestAnimationFrame(tick); };
    requestAnimationFrame(tick);
  });
  for (const p of points.slice(1)) await page.mouse.move(p.x, p.y);
  const frames = await page.evaluate(() => {
    const w = window as unknown as { __frames: number[]; __run: boolean };
    w.__run = false;
    return w.__frames;
  });
  await page.keyboard.press('Escape');
  await page.mouse.up();
  const gaps = frames.slice(1).map((t, i) => t - frames[i]!);
  const seconds = (frames[frames.length - 1]! - frames[0]!) / 1000;
  return { fps: Math.round(((frames.length - 1) / seconds) * 10) / 10, frameGapMs: stats(gaps), seconds: Math.round(seconds * 100) / 100 };
}

/** Plays the animation for PLAY_MS with a long-task observer: the longest, how many, and the frame rate. */
async function playback(page: Page): Promise<Record<string, unknown>> {
  await page.getByRole('button', { name: 'Play', exact: true }).click({ timeout: 30_000 });
  const r = await page.evaluate((ms) => new Promise<{ long: number[]; frames: number }>((resolve) => {
    const long: number[] = [];
    let frames = 0;
    const observer = new PerformanceObserver((l) => { for (const e of l.getEntries()) long.push(e.duration); });
    observer.observe({ type: 'longtask' });
    const tick = () => { frames++; if (!stop) requestAnimationFrame(tick); };
    let stop = false;
    requestAnimationFrame(tick);
    setTimeout(() => { stop = true; observer.disconnect(); resolve({ long, frames }); }, ms);
  }), PLAY_MS);
  await page.getByRole('button', { name: 'Pause', exact: true }).click({ timeout: 30_000 });
  return { longTasks: r.long.length, longestTaskMs: Math.round(Math.max(0, ...r.long)), fps: Math.round((r.frames / (PLAY_MS / 1000)) * 10) / 10 };
}

for (const [name, big] of [['demo', false], ['lines5000', true]] as const) {
  test(`first-session figures at ${SLOWDOWN}× CPU on ${big ? 'a 5,000-line file' : 'the demo'} (${LABEL})`, async ({ page, context }) => {
    test.setTimeout(900_000);
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const text = big ? bigAdl(5000) : demoText();
    await openForDrag(page, big ? text : null, DRAG_FRAME);
    await slowDown(page);
    const loadBefore = load();
    const out: Record<string, unknown> = { lines: text.split('\n').length - 1 };
    if (big) {
      await editorContent(page).click();
      await page.keyboard.press('Control+End');
      await page.keyboard.press('ArrowUp');
      await page.keyboard.press('End');
    } else await cursorAtEndOf(page, 'ANIM_IDLE_2=WISP 0,1;TAIL 0,1');
    await keyToMarker(page, 4); // warm-up
    const keys = await keyToMarker(page, KEYS);
    console.log(`[first-session] ${name}: ${keys.ms.length} keystrokes timed, ${keys.missed} missed`);
    out.keyToMarkerMs = stats(keys.ms);
    out.keyToPaintMs = stats(keys.painted);
    out.keysUnder16 = keys.painted.filter((v) => v <= 16).length;
    out.keysMissed = keys.missed;
    // The cursor's line chose its own frame for the stage: back to the drag's (ANIM_RUN, frame 2).
    await showFrame(page, 'ANIM_RUN', 2);
    out.drag = await dragFps(page, text);
    console.log(`[first-session] ${name}: drag measured`);
    // Bounded: a page slowed this much on a loaded machine may not answer; the figure then says so.
    out.playback = await Promise.race([playback(page), new Promise<string>((r) => setTimeout(() => r('not measured (no answer within 60 s)'), 60_000))]);
    out.load = [loadBefore, load()];
    results[name] = out;
  });
}

test.afterAll(() => {
  mkdirSync('bench', { recursive: true });
  writeFileSync(`bench/first-session-${LABEL}.json`, JSON.stringify(results, null, 2) + '\n');
  console.log(JSON.stringify(results));
});
