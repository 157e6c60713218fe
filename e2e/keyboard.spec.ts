// Keyboard access: Tab reaches every control on the page, in turn, and each one shows that it has
// the focus (pixels around it change on screen, whatever draws the indicator: an outline, a box
// shadow, the label of a hidden file input, the editor's own focus ring).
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

/** Where the focus is after a Tab. */
async function focused(page: Page): Promise<Stop> {
  return page.evaluate(() => {
    const e = document.activeElement as HTMLElement;
    const rects = [e, ...((e as HTMLInputElement).labels ?? [])].map((x) => x.getBoundingClientRect());
    const pad = 4;
    const left = Math.max(0, Math.min(...rects.map((r) => r.left)) - pad), top = Math.max(0, Math.min(...rects.map((r) => r.top)) - pad);
    const right = Math.min(innerWidth, Math.max(...rects.map((r) => r.right)) + pad), bottom = Math.min(innerHeight, Math.max(...rects.map((r) => r.bottom)) + pad);
    return {
      index: (window as unknown as { __controls: HTMLElement[] }).__controls.indexOf(e),
      name: e.getAttribute('aria-label') ?? e.textContent?.trim().slice(0, 40) ?? e.tagName,
      box: { x: left, y: top, width: right - left, height: bottom - top },
    };
  });
}

/** Device pixels inside a CSS box that differ between two shots. */
function changed(a: Shot, b: Shot, box: Stop['box'], dpr: number): number {
  let n = 0;
  const x0 = Math.floor(box.x * dpr), y0 = Math.floor(box.y * dpr);
  const x1 = Math.min(a.width, Math.ceil((box.x + box.width) * dpr)), y1 = Math.min(a.height, Math.ceil((box.y + box.height) * dpr));
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * a.width + x) * 4;
      if (a.data[i] !== b.data[i] || a.data[i + 1] !== b.data[i + 1] || a.data[i + 2] !== b.data[i + 2]) n++;
    }
  }
  return n;
}

test('Tab reaches every control in turn, and each shows its focus', { tag: '@display' }, async ({ page }) => {
  // One screenshot per control: the Parts rows alone hold three buttons each (Hide, Solo, Delete).
  test.setTimeout(480000);
  await openStudio(page);
  await pause(page);
  await page.mouse.move(0, 0);
  const controls = await listControls(page);
  expect(controls.length).toBeGreaterThan(30);
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  const dpr = await page.evaluate(() => devicePixelRatio);
  const unfocused = await shootOnce(page);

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
    if (changed(unfocused, await shootOnce(page), stop.box, dpr) < ring) unseen.push(stop.name);
  }
  expect(controls.filter((_, i) => !reached.has(i)), 'controls Tab never reached').toEqual([]);
  expect(unseen, 'controls that show no focus').toEqual([]);
});
