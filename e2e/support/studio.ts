// Shared steps for the editor's end-to-end tests: open the app, watch the console, read the
// stage's pixels from a real screenshot, and act on controls the way a user does.
import { expect, type Locator, type Page } from '@playwright/test';
import { decode } from 'fast-png';
import type { StudioProbe } from '../../src/app/test-probe.ts';
import { driverNoise } from './browsers.ts';

export interface Opened {
  /** Console errors, page errors and CSP violations seen so far. */
  problems: string[];
}

/** Loads the app, waits for the first drawn frame and records anything that reaches the console. */
export async function openStudio(page: Page): Promise<Opened> {
  const problems: string[] = [];
  page.on('console', (m) => {
    // Chromium's software GL reports its own stalls when a screenshot reads pixels back.
    if (m.type() === 'warning' && m.text().includes('GL Driver Message')) return;
    // The context's blocked service worker (playwright.config.ts): Playwright's stub says so.
    if (m.type() === 'warning' && m.text() === 'Service Worker registration blocked by Playwright') return;
    if ((m.type() === 'error' || m.type() === 'warning') && !driverNoise(m.text())) problems.push(`${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => {
    if (!driverNoise(e.message)) problems.push(`pageerror: ${e.message}`);
  });
  // CSP violations reach the console through the shared fixture's init script (support/test.ts).
  await page.goto('./');
  await page.waitForFunction(() => (window.__adlStudio?.draws() ?? 0) > 0 && window.__adlStudio?.frame() !== null);
  return { problems };
}

/**
 * Waits for the service worker to be active: on a first visit it precaches the whole app, which
 * a figure measured meanwhile would count (benchmarks measure the app, not its installation).
 */
export async function swReady(page: Page): Promise<void> {
  // It claims the page once its precache is written (build/offline.ts).
  // Where the context blocks service workers (playwright.config.ts), register is Playwright's stub.
  await page.waitForFunction(() => !('serviceWorker' in navigator) || navigator.serviceWorker.controller !== null
    || String(ServiceWorkerContainer.prototype.register).includes('blocked by Playwright'), undefined, { timeout: 30000 });
}

/** Calls one read-only function of the app's test hook (window.__adlStudio). */
export function hook<K extends keyof StudioProbe>(page: Page, name: K): Promise<ReturnType<StudioProbe[K]>> {
  return page.evaluate((n) => (window.__adlStudio as unknown as Record<string, () => unknown>)[n]!(), name) as Promise<ReturnType<StudioProbe[K]>>;
}

export function stage(page: Page): Locator {
  return page.getByRole('region', { name: 'Character stage' });
}

export function frameCounter(page: Page): Locator {
  return page.getByLabel('Frame', { exact: true });
}

/** Stops playback with the Pause button if the demo is playing. */
export async function pause(page: Page): Promise<void> {
  const b = page.getByRole('button', { name: 'Pause', exact: true });
  if (await b.isVisible()) await b.click();
  await expect(page.getByRole('button', { name: 'Play', exact: true })).toBeVisible();
}

export async function pickAnimation(page: Page, label: string): Promise<void> {
  await page.getByLabel('Animation').selectOption({ label });
}

/** Sets a toolbar toggle (aria-pressed) to the wanted state by clicking it. */
export async function setToggle(page: Page, name: string, on: boolean): Promise<void> {
  const b = page.getByRole('toolbar', { name: 'Stage tools' }).getByRole('button', { name, exact: true })
    .or(page.getByRole('group', { name: 'Onion skin' }).getByRole('button', { name, exact: true }));
  if ((await b.getAttribute('aria-pressed')) !== String(on)) await b.click();
  await expect(b).toHaveAttribute('aria-pressed', String(on));
}

/** Turns off everything drawn over the frame, leaving the frame on a plain backdrop. */
export async function plainStage(page: Page): Promise<void> {
  for (const name of ['Checker', 'Frame', 'Origin', 'Joints', 'Grid']) await setToggle(page, name, false);
}

export async function setZoom(page: Page, level: number): Promise<void> {
  await page.getByLabel('Zoom', { exact: true }).selectOption(String(level));
  await expect.poll(() => hook(page, 'ui').then((u) => (u.camera as { level: number }).level)).toBe(level);
}

export interface Shot {
  width: number;
  height: number;
  data: Uint8Array;
  /** Device pixel of the canvas's top-left corner in the screenshot, and its size. */
  canvasX: number;
  canvasY: number;
  canvasWidth: number;
  canvasHeight: number;
}

function frames(page: Page, n: number): Promise<unknown> {
  return page.evaluate((k) => new Promise((resolve) => {
    const step = (left: number) => (left === 0 ? resolve(null) : requestAnimationFrame(() => step(left - 1)));
    step(k);
  }), n);
}

/**
 * Waits until every change so far is on the stage: a change reaches the stage within a frame or
 * two (a click, a key), then the worker draws it and counts it (draws, renders).
 */
export async function settle(page: Page): Promise<void> {
  await frames(page, 2);
  await page.waitForFunction(() => window.__adlStudio?.stageThread().pending === 0);
}

/**
 * A screenshot of the whole page in device pixels (no clipping, so no resampling), once the
 * stage's worker has drawn every scene posted to it, and the stage looks the same in two shots
 * taken frames apart (the screen may show a worker's picture a frame late).
 */
export async function screenshot(page: Page): Promise<Shot> {
  await settle(page);
  let raw = await shootRaw(page);
  for (let i = 0; i < 8; i++) {
    await frames(page, 2);
    const next = await shootRaw(page);
    // The same PNG bytes are the same pixels: only shots that differ somewhere are decoded to
    // compare their stages (decoding a whole page per shot was much of a pixel test's time).
    const same = sameBox(raw, next) && (raw.png.equals(next.png) || sameStage(toShot(raw), toShot(next)));
    raw = next;
    if (same) break;
  }
  return toShot(raw);
}

/** The stage canvas's device pixels in a shot, as RGB bytes row by row. */
export function stagePixels(s: Shot): number[] {
  const out: number[] = [];
  for (let y = s.canvasY; y < Math.min(s.canvasY + s.canvasHeight, s.height); y++) {
    for (let x = s.canvasX; x < Math.min(s.canvasX + s.canvasWidth, s.width); x++) {
      const i = (y * s.width + x) * 4;
      out.push(s.data[i]!, s.data[i + 1]!, s.data[i + 2]!);
    }
  }
  return out;
}

/** Whether two shots show the same stage canvas. */
function sameStage(a: Shot, b: Shot): boolean {
  if (a.canvasX !== b.canvasX || a.canvasY !== b.canvasY || a.canvasWidth !== b.canvasWidth || a.canvasHeight !== b.canvasHeight) return false;
  const pa = stagePixels(a), pb = stagePixels(b);
  return pa.every((v, i) => v === pb[i]);
}

interface RawShot {
  png: Buffer;
  dpr: number;
  box: { x: number; y: number; width: number; height: number };
}

/** A screenshot's PNG bytes and where the stage canvas was, not yet decoded. */
async function shootRaw(page: Page): Promise<RawShot> {
  const dpr = await page.evaluate(() => devicePixelRatio);
  const box = await page.locator('.stage-canvas canvas').boundingBox();
  if (!box) throw new Error('no stage canvas');
  return { png: await page.screenshot({ animations: 'disabled', caret: 'hide' }), dpr, box };
}

function sameBox(a: RawShot, b: RawShot): boolean {
  return a.dpr === b.dpr && a.box.x === b.box.x && a.box.y === b.box.y && a.box.width === b.box.width && a.box.height === b.box.height;
}

/** One screenshot as the page is now (for a stage that keeps moving, such as a running character). */
export async function shootOnce(page: Page): Promise<Shot> {
  return toShot(await shootRaw(page));
}

function toShot({ png: bytes, dpr, box }: RawShot): Shot {
  const png = decode(bytes);
  const channels = png.channels;
  const src = png.data as Uint8Array;
  const data = new Uint8Array(png.width * png.height * 4);
  for (let i = 0, j = 0; i < data.length; i += 4, j += channels) {
    data[i] = src[j]!;
    data[i + 1] = src[j + 1]!;
    data[i + 2] = src[j + 2]!;
    data[i + 3] = channels === 4 ? src[j + 3]! : 255;
  }
  return {
    width: png.width, height: png.height, data, canvasX: Math.round(box.x * dpr), canvasY: Math.round(box.y * dpr),
    canvasWidth: Math.round(box.width * dpr), canvasHeight: Math.round(box.height * dpr),
  };
}

export function pixel(s: Shot, x: number, y: number): [number, number, number] {
  const i = (y * s.width + x) * 4;
  return [s.data[i]!, s.data[i + 1]!, s.data[i + 2]!];
}

/** Mismatches between the screen and the display image if the canvas sits at (x0, y0) in the shot. */
function mismatches(shot: Shot, t: Transform, display: Image, x0: number, y0: number, limit: number): string[] {
  const bad: string[] = [];
  // The display image is already mirrored when flipped, so its columns run left to right.
  const left = t.flip ? t.offsetX + (2 * t.originX - (display.width - 1)) * t.zoom : t.offsetX;
  for (let row = 0; row < display.height; row++) {
    for (let col = 0; col < display.width; col++) {
      const i = (row * display.width + col) * 4;
      const want = [display.data[i]!, display.data[i + 1]!, display.data[i + 2]!];
      for (let dy = 0; dy < t.zoom; dy++) {
        for (let dx = 0; dx < t.zoom; dx++) {
          const got = pixel(shot, x0 + left + col * t.zoom + dx, y0 + t.offsetY + row * t.zoom + dy);
          if (got.some((v, k) => v !== want[k])) {
            bad.push(`pixel ${col},${row} (+${dx},${dy}): ${got} != ${want}`);
            if (bad.length >= limit) return bad;
          }
        }
      }
    }
  }
  return bad;
}

type Transform = NonNullable<Awaited<ReturnType<typeof hook<'transform'>>>>;
type Image = NonNullable<Awaited<ReturnType<typeof hook<'display'>>>>;

/**
 * Every frame pixel on screen covers zoom × zoom device pixels of exactly its display colour: no
 * blur, no half pixels, at the place the view transform says.
 */
export async function expectStageMatches(page: Page, shot: Shot) {
  const t = (await hook(page, 'transform'))!;
  const display = (await hook(page, 'display'))!;
  expect(mismatches(shot, t, display, shot.canvasX, shot.canvasY, 5)).toEqual([]);
}

/** CSS page position of the centre of a frame pixel, from the app's view transform. */
export async function framePixelOnPage(page: Page, col: number, row: number): Promise<{ x: number; y: number }> {
  const t = await hook(page, 'transform');
  const box = await page.locator('.stage-canvas canvas').boundingBox();
  if (!t || !box) throw new Error('nothing drawn');
  const shown = t.flip ? 2 * t.originX - col : col;
  return { x: box.x + (t.offsetX + shown * t.zoom + t.zoom / 2) / t.dpr, y: box.y + (t.offsetY + row * t.zoom + t.zoom / 2) / t.dpr };
}

/** The editor's text area (inside the editor's shadow root, which locators pierce). */
export function editorContent(page: Page): Locator {
  return page.getByRole('region', { name: 'ADL source' }).locator('.cm-content');
}

/** Puts the cursor at the end of the first line containing `text`, with a real click and End. */
export async function cursorAtEndOf(page: Page, text: string): Promise<void> {
  await editorContent(page).locator('.cm-line', { hasText: text }).first().click();
  await page.keyboard.press('End');
}

/** Puts the cursor at the start of line n with the keyboard (lines off screen are not in the DOM). */
export async function goToLine(page: Page, n: number): Promise<void> {
  await editorContent(page).locator('.cm-line').first().click();
  await page.keyboard.press('Control+Home');
  for (let i = 1; i < n; i++) await page.keyboard.press('ArrowDown');
  await page.keyboard.press('Home');
}

/**
 * Replaces the whole text by pasting it: select all, then a paste event that carries the text
 * (the editor reads event.clipboardData), so no clipboard permission is needed (Firefox's BiDi
 * refuses to grant one once the page has loaded).
 */
export async function pasteText(page: Page, text: string): Promise<void> {
  await editorContent(page).click();
  await page.keyboard.press('Control+a');
  await editorContent(page).evaluate((el, t) => {
    const data = new DataTransfer();
    data.setData('text/plain', t);
    // Set on the event itself: Firefox's ClipboardEvent constructor ignores clipboardData.
    const paste = new ClipboardEvent('paste', { bubbles: true, cancelable: true });
    Object.defineProperty(paste, 'clipboardData', { value: data });
    el.dispatchEvent(paste);
  }, text);
  await expect.poll(() => hook(page, 'text')).toBe(text);
}
