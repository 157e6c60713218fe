// Where a drag move's CPU time goes, across the browser's processes: a steady drag of 120 moves
// on the 5,000-line file (in a frame), traced, read by process and thread, and the page's main
// thread by step. Not a frame rate (tracing slows everything): it says which thread a frame of
// the drag waits for on this machine. Writes bench/drag-cpu.json.
// Run: npx vite build --mode e2e && npx playwright test -c e2e/bench/playwright.config.ts drag-cpu
import { mkdirSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { test } from '@playwright/test';
import { bigAdl } from '../support/bench.ts';
import { cancelledDrag, DRAG_FRAME, heldDrag, openForDrag, pixelOf, squarePath } from '../support/drag.ts';
import { framePixelOnPage } from '../support/studio.ts';
import { dragCpu } from '../support/trace-cpu.ts';

const MOVES = 120;
/** What Chrome's performance panel records, with the compositor, GPU and display threads. */
const CATEGORIES = ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'disabled-by-default-devtools.timeline.frame', 'toplevel', 'blink', 'cc', 'gpu', 'viz', 'v8', 'input'];

test.use({ permissions: ['clipboard-read', 'clipboard-write'] });

test('where a drag move\'s CPU time goes (5,000 lines, traced)', async ({ page, browser }) => {
  test.setTimeout(300000);
  const text = bigAdl(5000);
  await openForDrag(page, text, DRAG_FRAME);
  const from = pixelOf(text, DRAG_FRAME, 'HEAD');
  const points = await Promise.all([from, ...squarePath(from, MOVES)].map(([c, r]) => framePixelOnPage(page, c, r)));
  // Compiled code, as for the drag bench's steady drag.
  for (let k = 0; k < 3; k++) await cancelledDrag(page, points);
  await page.mouse.move(points[0]!.x, points[0]!.y);
  await browser.startTracing(undefined, { categories: CATEGORIES });
  // The traced drag: exactly its moves (the pointer is already at its start), cancelled like the others.
  await heldDrag(page, points.slice(1));
  const trace = JSON.parse((await browser.stopTracing()).toString('utf8')) as Parameters<typeof dragCpu>[0];
  const result = { date: new Date().toISOString(), machine: `${process.platform} ${process.arch}, ${cpus().length} cores, Chromium (software GL)`, ...dragCpu(trace) };
  mkdirSync('bench', { recursive: true });
  writeFileSync('bench/drag-cpu.json', JSON.stringify(result, null, 2) + '\n');
  console.log(JSON.stringify(result, null, 2));
  test.expect(result.moves).toBe(MOVES);
});
