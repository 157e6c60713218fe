// Measures what a user feels: keystroke-to-stage latency (demo and a 5,000-line file), time from
// navigation to the first drawn frame, and the gzipped JavaScript loaded at start. Writes
// bench/editor.json. Figures, not pass/fail: the goals are p95 < 16 ms, < 1 s, < 350 KB.
import { mkdirSync, writeFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { test, type Page } from '@playwright/test';
import { bigAdl, stats } from '../support/bench.ts';
import { editorContent, hook, openStudio, pause, swReady } from '../support/studio.ts';

const results: Record<string, unknown> = { date: new Date().toISOString(), machine: `${process.platform} ${process.arch}, Chromium (software GL)` };

/**
 * Types `count` keystrokes at the cursor (alternating a digit and Backspace) and times each from
 * the key's event time stamp to the stage draw (`latency`, what the user feels, waiting for a busy
 * or descheduled main thread included) and from the start of its handling to the draw (`work`).
 */
async function typeAndTime(page: Page, count: number): Promise<{ latency: number[]; work: number[] }> {
  await page.evaluate(() => {
    const w = window as unknown as { __keyAt: number; __keyStart: number };
    if ((window as unknown as { __keyTimed?: boolean }).__keyTimed) return;
    (window as unknown as { __keyTimed?: boolean }).__keyTimed = true;
    window.addEventListener('keydown', (e) => { w.__keyAt = e.timeStamp; w.__keyStart = performance.now(); }, { capture: true });
  });
  const latency: number[] = [], work: number[] = [];
  for (let i = 0; i < count; i++) {
    const before = await hook(page, 'draws');
    await page.keyboard.press(i % 2 === 0 ? '1' : 'Backspace');
    await page.waitForFunction((b) => (window.__adlStudio?.draws() ?? 0) > b, before);
    const [l, k] = await page.evaluate(() => {
      const w = window as unknown as { __keyAt: number; __keyStart: number };
      const drawn = window.__adlStudio!.lastDrawAt();
      return [drawn - w.__keyAt, drawn - w.__keyStart];
    });
    latency.push(l);
    work.push(k);
  }
  return { latency, work };
}

test('startup: first drawn frame and JavaScript loaded at start', async ({ browser }) => {
  const firsts: number[] = [];
  let js: { url: string; bytes: number; gzip: number }[] = [];
  for (let i = 0; i < 5; i++) {
    const context = await browser.newContext();
    const page = await context.newPage();
    const scripts: Promise<{ url: string; bytes: number; gzip: number }>[] = [];
    page.on('response', (r) => {
      if (r.request().resourceType() === 'script') {
        scripts.push(r.body().then((b) => ({ url: new URL(r.url()).pathname, bytes: b.length, gzip: gzipSync(b, { level: 9 }).length })));
      }
    });
    await page.goto('./');
    await page.waitForFunction(() => (window.__adlStudio?.firstDrawAt() ?? 0) > 0);
    firsts.push(await hook(page, 'firstDrawAt'));
    await page.waitForLoadState('networkidle');
    js = await Promise.all(scripts);
    await context.close();
  }
  results.firstFrameMs = stats(firsts);
  results.startupJs = { files: js.sort((a, b) => b.gzip - a.gzip), totalBytes: js.reduce((a, b) => a + b.bytes, 0), totalGzip: js.reduce((a, b) => a + b.gzip, 0) };
});

test('keystroke to stage on the demo', async ({ page }) => {
  await openStudio(page);
  await swReady(page);
  await pause(page);
  await editorContent(page).locator('.cm-line', { hasText: 'ANIM_IDLE_2=WISP 0,1;TAIL 0,1' }).click();
  await page.keyboard.press('End');
  await typeAndTime(page, 10); // warm-up
  const demo = await typeAndTime(page, 200);
  results.keystrokeDemoMs = stats(demo.latency);
  results.keystrokeDemoWorkMs = stats(demo.work);
});

test('keystroke to stage on a 5,000-line file', async ({ page, context }) => {
  const text = bigAdl(5000);
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await openStudio(page);
  await swReady(page);
  await pause(page);
  await editorContent(page).click();
  // Pasted, as a user would bring a big file in (typing 200 KB would take minutes).
  await page.evaluate((t) => navigator.clipboard.writeText(t), text);
  await page.keyboard.press('Control+a');
  const pasteAt = Date.now();
  await page.keyboard.press('Control+v');
  await page.waitForFunction((n) => window.__adlStudio!.text().length === n, text.length);
  results.paste5000Ms = Date.now() - pasteAt;
  await page.keyboard.press('Control+End');
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('End');
  await typeAndTime(page, 6);
  const big = await typeAndTime(page, 200);
  results.keystroke5000Ms = { lines: text.split('\n').length - 1, ...stats(big.latency) };
  results.keystroke5000WorkMs = stats(big.work);
});

test.afterAll(() => {
  mkdirSync('bench', { recursive: true });
  writeFileSync('bench/editor.json', JSON.stringify(results, null, 2) + '\n');
  console.log(JSON.stringify({ ...results, startupJs: { ...(results.startupJs as object), files: undefined } }, null, 2));
});
