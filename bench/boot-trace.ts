// npx tsx bench/boot-trace.ts [URL] [runs]
// Where a test's boot goes: a Chromium trace of a new context loading the app up to its first
// drawn frame (and 2 s on, with the demo playing), summed per thread (busy time) and per event
// kind on each busy thread. Serve a build first (vite preview --outDir dist-X --port N).
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS, chromiumPath } from '../e2e/support/browsers.ts';

const url = process.argv[2] ?? 'http://127.0.0.1:4173/';
const runs = Number(process.argv[3] ?? 3);
const settle = Number(process.env.BOOT_SETTLE ?? 0);
const reduce = process.env.BOOT_REDUCED === '1';
type Ev = { name: string; ph: string; ts: number; dur?: number; pid: number; tid: number; args?: { name?: string } };

const browser = await chromium.launch({ executablePath: chromiumPath(), args: CHROMIUM_ARGS });
const busy = new Map<string, number>();
const kinds = new Map<string, number>();
for (let r = 0; r < runs; r++) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, serviceWorkers: 'block', reducedMotion: reduce ? 'reduce' : 'no-preference' });
  const page = await context.newPage();
  await browser.startTracing(undefined, { categories: ['toplevel', 'devtools.timeline', 'disabled-by-default-devtools.timeline', 'v8', 'blink', 'gpu', 'viz'] });
  await page.goto(url);
  await page.waitForFunction(() => (window.__adlStudio?.draws() ?? 0) > 0 && window.__adlStudio?.frame() !== null);
  if (settle) await page.waitForTimeout(settle);
  const buf = await browser.stopTracing();
  await context.close();
  const events = (JSON.parse(buf.toString()) as { traceEvents: Ev[] }).traceEvents;
  const names = new Map<string, string>();
  const procs = new Map<number, string>();
  for (const e of events) {
    if (e.name === 'thread_name') names.set(`${e.pid}:${e.tid}`, e.args?.name ?? '?');
    if (e.name === 'process_name') procs.set(e.pid, e.args?.name ?? '?');
  }
  // Outermost complete events per thread: busy time, and what the busy time was made of one level down.
  const byThread = new Map<string, Ev[]>();
  for (const e of events) if (e.ph === 'X' && e.dur) (byThread.get(`${e.pid}:${e.tid}`) ?? byThread.set(`${e.pid}:${e.tid}`, []).get(`${e.pid}:${e.tid}`)!).push(e);
  for (const [key, evs] of byThread) {
    evs.sort((a, b) => a.ts - b.ts || (b.dur ?? 0) - (a.dur ?? 0));
    const thread = `${procs.get(Number(key.split(':')[0])) ?? '?'}/${(names.get(key) ?? '?').replace(/\d+$/, '')}`;
    let end = -1;
    const openByName = new Map<string, number>();
    for (const e of evs) {
      if (e.ts >= end) { end = e.ts + e.dur!; busy.set(thread, (busy.get(thread) ?? 0) + e.dur! / 1000 / runs); }
      if (e.name.startsWith('ThreadControllerImpl') || e.name === 'RunTask' || e.name === 'ThreadPool_RunTask') continue;
      if (e.ts < (openByName.get(e.name) ?? -1)) continue;
      openByName.set(e.name, e.ts + e.dur!);
      const k = `${thread} ${e.name}`;
      kinds.set(k, (kinds.get(k) ?? 0) + e.dur! / 1000 / runs);
    }
  }
}
await browser.close();
console.log(`mean of ${runs} boots${settle ? ` + ${settle} ms` : ''}${reduce ? ', reduced motion' : ''}: busy ms per thread`);
for (const [k, v] of [...busy].sort((a, b) => b[1] - a[1]).slice(0, 14)) console.log(`${v.toFixed(0).padStart(7)}  ${k}`);
console.log('event kinds (outermost of each name, may overlap across names)');
for (const [k, v] of [...kinds].sort((a, b) => b[1] - a[1]).slice(0, 40)) console.log(`${v.toFixed(0).padStart(7)}  ${k}`);
