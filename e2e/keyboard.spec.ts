// Keyboard access: Tab reaches every control on the page, in turn, and each one shows that it has
// the focus (pixels around it change on screen, whatever draws the indicator: an outline, a box
// shadow, the label of a hidden file input, the editor's own focus ring).
import { decode } from 'fast-png';
import { expect, test, type Page } from './support/test.ts';
import { openStudio, pause, shootOnce, type Shot } from './support/studio.ts';

// The demo does not start playing: a still page, so only focus changes what is on screen.
test.use({ reducedMotion: 'reduce' });

interface Stop {
  /** Index in the page's list of controls (-1: not one of them, such as the body). */
  index: number;
  name: string;
  /** The control and its labels, in CSS pixels, grown by the focus ring's room. */
  box: { x: number; y: number; width: number; height: number };
}

/** Lists the page's controls in window.__controls: what Tab should reach. */
async function listControls(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const focusable = [...document.querySelectorAll<HTMLElement>('button, select, input, textarea, summary, a[href], [tabindex]')]
      .filter((e) => e.tabIndex >= 0 && !(e as HTMLButtonElement).disabled && e.checkVisibility());
    // The editor lives in a shadow root: its host holds the focus as far as the page can see.
    const hosts = [...document.querySelectorAll<HTMLElement>('*')].filter((e) => e.shadowRoot?.querySelector('[contenteditable="true"]'));
    const controls = [...focusable, ...hosts];
    (window as unknown as { __controls: HTMLElement[] }).__controls = controls;
    return controls.map((e) => e.getAttribute('aria-label') ?? e.textContent?.trim() ?? e.tagName);
  });
}

/** Where the focus is after a Tab; given an index, that control as if it had the focus. */
async function focused(page: Page, index?: number): Promise<Stop> {
  return page.evaluate((k) => {
    const e = k === undefined ? document.activeElement as HTMLElement : (window as unknown as { __controls: HTMLElement[] }).__controls[k]!;
    const rects = [e, ...((e as HTMLInputElement).labels ?? [])].map((x) => x.getBoundingClientRect());
    const pad = 4;
    const left = Math.max(0, Math.min(...rects.map((r) => r.left)) - pad), top = Math.max(0, Math.min(...rects.map((r) => r.top)) - pad);
    const right = Math.min(innerWidth, Math.max(...rects.map((r) => r.right)) + pad), bottom = Math.min(innerHeight, Math.max(...rects.map((r) => r.bottom)) + pad);
    return {
      index: (window as unknown as { __controls: HTMLElement[] }).__controls.indexOf(e),
      name: e.getAttribute('aria-label') ?? e.textContent?.trim().slice(0, 40) ?? e.tagName,
      box: { x: left, y: top, width: right - left, height: bottom - top },
    };
  }, index);
}

/** The device pixels a CSS box covers. */
function devicePixels(a: Shot, box: Stop['box'], dpr: number) {
  const x0 = Math.floor(box.x * dpr), y0 = Math.floor(box.y * dpr);
  const x1 = Math.min(a.width, Math.ceil((box.x + box.width) * dpr)), y1 = Math.min(a.height, Math.ceil((box.y + box.height) * dpr));
  return { x0, y0, width: x1 - x0, height: y1 - y0 };
}

/**
 * A CSS box grown to whole CSS pixels that are also whole device pixels (at 1.5, even CSS
 * pixels), so a shot of it lines up with the whole-page shot: screenshots clip in CSS pixels.
 */
function aligned(a: Shot, box: Stop['box'], dpr: number) {
  let step = 1;
  while (step < 8 && !Number.isInteger(step * dpr)) step++;
  const x = Math.floor(box.x / step) * step, y = Math.floor(box.y / step) * step;
  const right = Math.min(a.width / dpr, Math.ceil((box.x + box.width) / step) * step);
  const bottom = Math.min(a.height / dpr, Math.ceil((box.y + box.height) / step) * step);
  return { css: { x, y, width: right - x, height: bottom - y }, x0: x * dpr, y0: y * dpr, width: (right - x) * dpr, height: (bottom - y) * dpr };
}

/**
 * Device pixels inside a CSS box that differ between the whole-page shot without focus and the
 * screen now. `clip`: only the box is shot (a whole page per control makes this walk slow).
 */
async function changed(page: Page, unfocused: Shot, box: Stop['box'], dpr: number, clip: boolean): Promise<number> {
  const grown = aligned(unfocused, box, dpr);
  const r = clip ? grown : devicePixels(unfocused, box, dpr);
  if (r.width <= 0 || r.height <= 0) return 0;
  let now: { width: number; data: ArrayLike<number>; channels: number; x0: number; y0: number };
  if (clip) {
    const png = decode(await page.screenshot({ clip: grown.css, animations: 'disabled', caret: 'hide' }));
    expect([png.width, png.height], 'a shot of the box in whole device pixels').toEqual([r.width, r.height]);
    now = { width: png.width, data: png.data, channels: png.channels, x0: r.x0, y0: r.y0 };
  } else {
    const shot = await shootOnce(page);
    now = { width: shot.width, data: shot.data, channels: 4, x0: 0, y0: 0 };
  }
  let n = 0;
  for (let y = r.y0; y < r.y0 + r.height; y++) {
    for (let x = r.x0; x < r.x0 + r.width; x++) {
      const i = (y * unfocused.width + x) * 4, j = ((y - now.y0) * now.width + x - now.x0) * now.channels;
      if (unfocused.data[i] !== now.data[j] || unfocused.data[i + 1] !== now.data[j + 1] || unfocused.data[i + 2] !== now.data[j + 2]) n++;
    }
  }
  return n;
}

test('Tab reaches every control in turn, and each shows its focus', { tag: '@display' }, async ({ page }) => {
  // One screenshot per control: the Parts rows alone hold three buttons each (Hide, Solo, Delete).
  test.setTimeout(240000);
  await openStudio(page);
  await pause(page);
  await page.mouse.move(0, 0);
  const controls = await listControls(page);
  expect(controls.length).toBeGreaterThan(30);
  // The walk starts at the top of the page: a click on the app's name (not a control) takes the
  // focus from Play and puts the start of Tab's order there. After blur(), Firefox's next Tab
  // went on from Play, so the walk left for the browser's toolbar before the page's first controls.
  await page.locator('.brand').click();
  await page.mouse.move(0, 0);
  await expect.poll(() => page.evaluate(() => document.activeElement === document.body)).toBe(true);
  const dpr = await page.evaluate(() => devicePixelRatio);
  const unfocused = await shootOnce(page);
  // Boxes are shot alone where such a shot lines up with the whole-page shot (without focus,
  // nothing in it differs); where it does not (Chromium at 1.5 draws a clipped shot afresh), the
  // whole page is shot for each control.
  let clip = true;
  for (let k = 0; k < controls.length && clip; k += 7) {
    if (await changed(page, unfocused, (await focused(page, k)).box, dpr, true) !== 0) clip = false;
  }

  const reached = new Set<number>();
  const unseen: string[] = [];
  for (let i = 0; i < controls.length * 2 + 4; i++) {
    await page.keyboard.press('Tab');
    const stop = await focused(page);
    // A stock Firefox moves the focus from the page's last control into its own toolbar (the
    // browser's, not the page's): one round of the page is then over.
    if (stop.index < 0 && reached.size > 0 && !(await page.evaluate(() => document.hasFocus()))) break;
    if (stop.index < 0) continue;
    if (reached.has(stop.index)) break; // round the page once
    reached.add(stop.index);
    // At least a one-pixel ring's worth of the box changes when it has the focus.
    const ring = (stop.box.width + stop.box.height) * dpr;
    if (await changed(page, unfocused, stop.box, dpr, clip) < ring) unseen.push(stop.name);
  }
  expect(controls.filter((_, i) => !reached.has(i)), 'controls Tab never reached').toEqual([]);
  expect(unseen, 'controls that show no focus').toEqual([]);
});
