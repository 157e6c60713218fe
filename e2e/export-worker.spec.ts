// Large exports run in a worker (issue 21.7): the page keeps drawing while a sheet of several
// thousand pixels is encoded, a labelled progress line says so, and Cancel ends the export with
// no download. The page's longest task during the export is printed for the figures.
import type { Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { decodeImage, encodePng } from '../src/adl/index.ts';
import { dropFiles, expect, test } from './support/files.ts';
import { openStudio, pause } from './support/studio.ts';

test.use({ reducedMotion: 'reduce' });
test.beforeEach(() => test.slow());

const FRAMES = 14;
const ANIMS = ['RUN', 'IDLE', 'WALK', 'JUMP'];

/** A character of 512 × 512 frames, 14 frames in each of 4 rows: a sheet of about 7600 × 2100. */
function bigText(): string {
  const lines = ['SPRITESHEET=big/big_', 'EXTENSION=.png', 'CONFIG=SIZE 512,512;ORIGINX 256', 'BODYPARTS=BODY 128,0;HEAD 64,64', 'SKELETON_STAND=BODY 0,0;HEAD 0,250'];
  ANIMS.forEach((a, row) => {
    lines.push(`ANIM_${a}=DELAY 0.1;ROW ${row + 1};SKELETON SKELETON_STAND`);
    for (let f = 1; f <= FRAMES; f++) lines.push(`ANIM_${a}_${f}=HEAD ${f - 4},${row};BODY ${4 - f},0`);
  });
  return lines.join('\n') + '\n';
}

/** Noise, so the PNG encoder has real work. */
function noise(w: number, h: number, seed: number): Uint8Array {
  const data = new Uint8Array(w * h * 4);
  for (let i = 0; i < data.length; i++) data[i] = (i & 3) === 3 ? 255 : (Math.imul(i + seed, 2654435761) >>> 13) & 255;
  return encodePng({ width: w, height: h, data });
}

async function openBig(page: Page) {
  await openStudio(page);
  await pause(page);
  await dropFiles(page, [{ path: 'big.properties', bytes: bigText() }, { path: 'big_body.png', bytes: noise(256, 400, 1) }, { path: 'big_head.png', bytes: noise(128, 128, 2) }]);
  await expect(page.locator('.file-name')).toHaveText('big.properties');
  // Frames drawn and the longest task, counted from now.
  await page.evaluate(() => {
    const w = window as unknown as { __frames: number; __longest: number };
    w.__frames = 0;
    w.__longest = 0;
    const tick = () => { w.__frames++; requestAnimationFrame(tick); };
    requestAnimationFrame(tick);
    new PerformanceObserver((l) => { for (const e of l.getEntries()) w.__longest = Math.max(w.__longest, e.duration); }).observe({ type: 'longtask' });
  });
}

const frames = (page: Page) => page.evaluate(() => (window as unknown as { __frames: number }).__frames);

async function startSheetPng(page: Page) {
  await page.locator('.export-menu > summary').click();
  await page.getByRole('button', { name: 'Export sheet as PNG', exact: true }).click();
}

test('a large sheet exports in a worker: the page draws on and the progress shows', { tag: '@chromium' /* longtask entries are Chromium's */ }, async ({ page }) => {
  await openBig(page);
  const download = page.waitForEvent('download', { timeout: 120_000 });
  const t0 = Date.now();
  await startSheetPng(page);
  const progress = page.getByRole('progressbar', { name: 'Exporting sheet' });
  // The bar shows while the worker encodes (several seconds for this sheet); asked once at
  // the click, a busy machine could answer before the page has drawn it.
  await expect(progress).toBeVisible();
  const before = await frames(page);
  await page.waitForTimeout(300);
  const during = await frames(page);
  const d = await download;
  const took = Date.now() - t0;
  const longest = await page.evaluate(() => (window as unknown as { __longest: number }).__longest);
  console.log(`[export-worker] sheet PNG export: ${took} ms, longest task ${Math.round(longest)} ms`);
  const sheet = decodeImage(new Uint8Array(readFileSync(await d.path())), 'sheet');
  if (!sheet.ok) throw new Error(sheet.error);
  expect(sheet.image.width * sheet.image.height).toBeGreaterThanOrEqual(7000 * 2000);
  expect(during).toBeGreaterThan(before);
  await expect(progress).toBeHidden();
});

test('the progress bar shows a percentage that rises while a large sheet is encoded', async ({ page }) => {
  await openBig(page);
  // Every value the bar takes, seen by the page itself (a poll from here could miss the short export).
  await page.evaluate(() => {
    const w = window as unknown as { __values: number[] };
    w.__values = [];
    new MutationObserver(() => {
      const bar = document.querySelector<HTMLProgressElement>('progress.export-progress');
      if (bar && bar.hasAttribute('value')) w.__values.push(bar.value / bar.max);
    }).observe(document.body, { subtree: true, childList: true, attributes: true, attributeFilter: ['value', 'aria-valuetext'] });
  });
  const download = page.waitForEvent('download', { timeout: 120_000 });
  await startSheetPng(page);
  const progress = page.getByRole('progressbar', { name: 'Exporting sheet' });
  // A real percentage while it runs: more than zero, less than all.
  await expect(progress).toHaveAttribute('aria-valuetext', /^([1-9]|[1-9][0-9])%$/, { timeout: 60_000 });
  await download;
  const values = await page.evaluate(() => (window as unknown as { __values: number[] }).__values);
  console.log(`[export-worker] progress values seen: ${values.length}, from ${values[0]} to ${values[values.length - 1]}`);
  const between = values.filter((v) => v > 0 && v < 1);
  expect(new Set(between).size).toBeGreaterThanOrEqual(3);
  for (let i = 1; i < values.length; i++) expect(values[i]).toBeGreaterThanOrEqual(values[i - 1]!);
  await expect(progress).toBeHidden();
});

test('Cancel ends the export: no download, and the user is told', async ({ page }) => {
  await openBig(page);
  let downloads = 0;
  page.on('download', () => { downloads++; });
  await startSheetPng(page);
  await page.locator('.file-notice', { hasText: 'Exporting sheet' }).getByRole('button', { name: 'Cancel' }).click();
  await expect(page.locator('.file-notice', { hasText: 'Export sheet as PNG: cancelled' })).toBeVisible();
  await expect(page.getByRole('progressbar', { name: 'Exporting sheet' })).toBeHidden();
  // Longer than the export takes here (see the test above).
  await page.waitForTimeout(8000);
  expect(downloads).toBe(0);
});
