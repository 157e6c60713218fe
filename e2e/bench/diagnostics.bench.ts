// Typing in a file with about 107,000 diagnostics (a 5 MB paste, issue 21.6): the time from a
// keystroke's keydown to the end of the next frame after it, which covers the core's reading,
// the lint marks, the Problems panel and the stage. Writes bench/diagnostics-LABEL.json; run by
// scripts/bench-diagnostics.mjs against two builds in one run (a baseline and the change).
import { mkdirSync, writeFileSync } from 'node:fs';
import { test } from '@playwright/test';
import { stats } from '../support/bench.ts';
import { demoText } from '../support/core.ts';
import { editorContent, hook, openStudio, pause, swReady } from '../support/studio.ts';

const LINE = 'ANIM_RUN_2=HEAD 1,-1;LEG_FRONT 1,1;TAIL -1,3\n';

/**
 * The demo, then 107,000 copies of one frame line: each copy is a duplicate-key warning. With
 * `commented`, the control: the same lines behind a `#` in place of their first character, so
 * the file has the same size and no problems.
 */
export function manyProblems(commented = false): string {
  return demoText() + (commented ? '#' + LINE.slice(1) : LINE).repeat(107_000);
}

const LABEL = process.env.BENCH_LABEL ?? 'current';
const KEYS = Number(process.env.BENCH_KEYS ?? 40);
const PROFILE = process.env.BENCH_PROFILE;
const TRACE = process.env.BENCH_TRACE;
/** BENCH_TEXT=control: the same size without problems, what a keystroke costs without diagnostics. */
const CONTROL = process.env.BENCH_TEXT === 'control';

test(`keystrokes in a 5 MB file with ${CONTROL ? 'no' : '~107,000'} diagnostics (${LABEL})`, async ({ page, context, browser }) => {
  test.setTimeout(900_000);
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await openStudio(page);
  await swReady(page);
  await pause(page);
  const text = manyProblems(CONTROL);
  await editorContent(page).click();
  await page.keyboard.press('Control+a');
  await page.evaluate((t) => navigator.clipboard.writeText(t), text);
  const pasteStart = Date.now();
  await page.keyboard.press('Control+v');
  // The paste is in when the cursor is at its end (and, with the problems, they are all listed).
  await page.waitForFunction(([end, n]) => window.__adlStudio!.selection().head === end && window.__adlStudio!.diagnostics().length >= n, [text.length, CONTROL ? 0 : 100_000] as const, { timeout: 600_000, polling: 1000 });
  const pasteMs = Date.now() - pasteStart;
  const diagnostics = (await hook(page, 'diagnostics')).length;
  // The cursor at the end of the first line (a comment): every keystroke moves every mark after it.
  await page.keyboard.press('Control+Home');
  await page.keyboard.press('End');
  await page.evaluate(() => {
    const w = window as unknown as { __keyStart: number };
    window.addEventListener('keydown', () => { w.__keyStart = performance.now(); }, { capture: true });
  });
  // BENCH_PROFILE=path: a CPU profile of the keystrokes (CDP, Chromium only), summarised by scripts/profile-top.mjs.
  const cdp = PROFILE ? await context.newCDPSession(page) : null;
  if (cdp) {
    await cdp.send('Profiler.enable');
    await cdp.send('Profiler.setSamplingInterval', { interval: 200 });
    await cdp.send('Profiler.start');
  }
  // BENCH_TRACE=path: a Chromium trace of the keystrokes (rendering included), summarised by scripts/trace-top.mjs.
  if (TRACE) await browser.startTracing(page, { path: TRACE, categories: ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'v8', 'blink'] });
  const ms: number[] = [];
  for (let i = 0; i < KEYS; i++) {
    await page.keyboard.press(i % 2 === 0 ? '1' : 'Backspace');
    ms.push(await page.evaluate(() => new Promise<number>((resolve) => {
      // Resolved in the frame after the keystroke's work: what the user waits for.
      requestAnimationFrame(() => setTimeout(() => resolve(performance.now() - (window as unknown as { __keyStart: number }).__keyStart), 0));
    })));
  }
  if (TRACE) await browser.stopTracing();
  if (cdp) writeFileSync(PROFILE!, JSON.stringify((await cdp.send('Profiler.stop')).profile));
  // The marks drawn in the editor (its content may sit in a shadow root: asked of the element itself).
  const shownMarks = await editorContent(page).evaluate((el) => el.querySelectorAll('.cm-lintRange').length);
  const more = page.getByRole('region', { name: 'Problems' }).locator('.problem-more');
  const summary = await more.count() ? await more.textContent() : null;
  const count = await page.getByRole('region', { name: 'Problems' }).locator('.count').textContent();
  const result = { label: LABEL, date: new Date().toISOString(), bytes: text.length, diagnostics, pasteMs, keystrokeMs: stats(ms), all: ms.map((v) => Math.round(v * 10) / 10), shownMarks, problemsCount: count, problemsSummary: summary };
  mkdirSync('bench', { recursive: true });
  writeFileSync(`bench/diagnostics-${LABEL}.json`, JSON.stringify(result, null, 2) + '\n');
  console.log(JSON.stringify({ ...result, all: undefined }));
});
