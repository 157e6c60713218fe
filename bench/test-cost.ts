// npx tsx bench/test-cost.ts [URL] [runs]
// What one browser test costs before it checks anything: a new context, the page load up to the
// first drawn frame (PixiJS on SwiftShader in the stage worker, the demo), with and without the
// service worker and trace recording, and in a context Playwright reuses (reuseContext), reset
// between tests. CPU time of the whole process tree is summed from /proc,
// so a loaded machine shows in wall time but less in CPU time.
// Serve a build first (vite preview --outDir dist-X --port N).
import { chromium, type BrowserContext } from '@playwright/test';
import { readFileSync, readdirSync } from 'node:fs';
import { CHROMIUM_ARGS, chromiumPath } from '../e2e/support/browsers.ts';

const url = process.argv[2] ?? 'http://127.0.0.1:4173/';
const runs = Number(process.argv[3] ?? 5);
const tick = 100; // USER_HZ

/** User + system CPU seconds of every process (this machine is shared: only relative figures). */
function cpuOfTree(root: number): number {
  const kids = new Map<number, number[]>();
  const stat = new Map<number, number>();
  for (const d of readdirSync('/proc')) {
    if (!/^\d+$/.test(d)) continue;
    try {
      const s = readFileSync(`/proc/${d}/stat`, 'utf8');
      const f = s.slice(s.lastIndexOf(')') + 2).split(' ');
      const ppid = Number(f[1]);
      stat.set(Number(d), (Number(f[11]) + Number(f[12]) + Number(f[13]) + Number(f[14])) / tick);
      if (!kids.has(ppid)) kids.set(ppid, []);
      kids.get(ppid)!.push(Number(d));
    } catch { /* gone */ }
  }
  let sum = 0;
  const walk = (p: number): void => { sum += stat.get(p) ?? 0; for (const k of kids.get(p) ?? []) walk(k); };
  walk(root);
  return sum;
}

const browser = await chromium.launch({ executablePath: chromiumPath(), args: CHROMIUM_ARGS });
const variants: Record<string, { serviceWorkers?: 'block' | 'allow'; trace?: { screenshots: boolean; snapshots: boolean }; reuse?: boolean }> = {
  'plain': {},
  'sw blocked': { serviceWorkers: 'block' },
  'sw blocked, reused': { serviceWorkers: 'block', reuse: true },
  'trace on': { trace: { screenshots: true, snapshots: true } },
  'trace, no screencast': { trace: { screenshots: false, snapshots: true } },
  'trace, screencast only': { trace: { screenshots: true, snapshots: false } },
};
const results: Record<string, Record<string, number>[]> = {};
for (let r = 0; r < runs; r++) {
  for (const [name, opt] of Object.entries(variants)) {
    const cpu0 = cpuOfTree(process.pid);
    const t0 = performance.now();
    const options = { viewport: { width: 1280, height: 800 }, serviceWorkers: opt.serviceWorkers ?? 'allow' } as const;
    // Playwright's own context reuse (what `reuseContext: true` does in playwright.config.ts).
    const reusing = browser as unknown as { _newContextForReuse(o: typeof options): Promise<BrowserContext>; _disconnectFromReusedContext(reason: string): Promise<void> };
    const context = opt.reuse ? await reusing._newContextForReuse(options) : await browser.newContext(options);
    if (opt.trace) await context.tracing.start({ ...opt.trace, sources: true });
    const page = (opt.reuse ? context.pages()[0] : undefined) ?? await context.newPage();
    const t1 = performance.now();
    await page.goto(url);
    const drawnAt = await (await page.waitForFunction(() => (window.__adlStudio?.draws() ?? 0) > 0 && window.__adlStudio?.frame() !== null && performance.now())).jsonValue() as number;
    const t2 = performance.now();
    // In the page's clock: the document's scripts ran (DOMContentLoaded), then the first frame was drawn.
    const nav = await page.evaluate(() => (performance.getEntriesByType('navigation')[0] as PerformanceNavigationTiming).domContentLoadedEventEnd);
    if (opt.trace) await context.tracing.stop({ path: '/tmp/test-cost-trace.zip' });
    if (opt.reuse) await reusing._disconnectFromReusedContext('next run');
    else await context.close();
    const t3 = performance.now();
    const cpu = cpuOfTree(process.pid) - cpu0;
    (results[name] ??= []).push({ context: t1 - t0, boot: t2 - t1, dcl: nav, drawn: drawnAt, close: t3 - t2, total: t3 - t0, cpu: cpu * 1000 });
  }
}
await browser.close();
const median = (xs: number[]) => xs.slice().sort((a, b) => a - b)[Math.floor(xs.length / 2)];
console.log(`median of ${runs} runs, ms (load average at the end ${(await import('node:os')).loadavg()[0].toFixed(2)})`);
console.log('variant'.padEnd(24), 'context', 'boot', '(dcl', 'drawn)', 'close', 'total', 'cpu');
for (const [name, rs] of Object.entries(results)) {
  console.log(name.padEnd(24), ...['context', 'boot', 'dcl', 'drawn', 'close', 'total', 'cpu'].map((k) => String(Math.round(median(rs.map((x) => x[k])))).padStart(6)));
}
