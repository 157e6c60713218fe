// Pen and touch on the stage edit exactly as the mouse does; two fingers pinch to zoom and pan the
// stage; a long press opens no menu over it. Chromium only: touch and pen input are sent through
// the DevTools protocol (Input.dispatchTouchEvent, Input.dispatchMouseEvent with pointerType pen).
import { expect, test, type Page } from './support/test.ts';
import type { View } from '../src/adl/index.ts';
import { demoText } from './support/core.ts';
import { expectStageShows, expectText, pixelOf, swap, undoSteps } from './support/drag.ts';
import { framePixelOnPage, hook, openStudio, pause, pickAnimation, setZoom, stage } from './support/studio.ts';

const REST: View = { kind: 'skeleton', skeleton: 'SKELETON_STAND' };
type Point = { x: number; y: number };

async function start(page: Page) {
  const opened = await openStudio(page);
  await pause(page);
  await setZoom(page, 8);
  await pickAnimation(page, 'Rest pose: SKELETON_STAND');
  return opened;
}

/** The page points of HEAD's pixel and of the pixel 3 right and 2 up from it. */
async function headDrag(page: Page): Promise<[Point, Point[]]> {
  const from = pixelOf(demoText(), REST, 'HEAD');
  const a = await framePixelOnPage(page, from[0], from[1]);
  const b = await framePixelOnPage(page, from[0] + 3, from[1] - 2);
  const path = Array.from({ length: 6 }, (_, i) => ({ x: a.x + ((b.x - a.x) * (i + 1)) / 6, y: a.y + ((b.y - a.y) * (i + 1)) / 6 }));
  return [a, path];
}

const MOVED = () => swap(demoText(), 'HEAD 0,17', 'HEAD 3,19');

test('a touch drag on a part moves its joint, as a mouse drag does (one undo step)', { tag: ['@chromium', '@display'] }, async ({ page }) => {
  const { problems } = await start(page);
  const cdp = await page.context().newCDPSession(page);
  const [a, path] = await headDrag(page);
  const undo = await undoSteps(page);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: a.x, y: a.y, id: 1 }] });
  for (const p of path) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: p.x, y: p.y, id: 1 }] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await expectText(page, MOVED());
  await expectStageShows(page, MOVED(), REST);
  expect(await undoSteps(page)).toBe(undo + 1);
  expect(await stage(page).evaluate((el) => getComputedStyle(el.querySelector('canvas')!).touchAction)).toBe('none');
  expect(problems).toEqual([]);
});

test('a pen drag on a part moves its joint, as a mouse drag does', { tag: ['@chromium', '@display'] }, async ({ page }) => {
  const { problems } = await start(page);
  const cdp = await page.context().newCDPSession(page);
  const [a, path] = await headDrag(page);
  const pen = { pointerType: 'pen' as const, force: 0.5 };
  await cdp.send('Input.dispatchMouseEvent', { type: 'mouseMoved', x: a.x, y: a.y, ...pen });
  await cdp.send('Input.dispatchMouseEvent', { type: 'mousePressed', x: a.x, y: a.y, button: 'left', buttons: 1, clickCount: 1, ...pen });
  for (const p of path) await cdp.send('Input.dispatchMouseEvent', { type: 'mouseMoved', x: p.x, y: p.y, button: 'left', buttons: 1, ...pen });
  const last = path[path.length - 1]!;
  await cdp.send('Input.dispatchMouseEvent', { type: 'mouseReleased', x: last.x, y: last.y, button: 'left', buttons: 0, clickCount: 1, ...pen });
  await expectText(page, MOVED());
  await expectStageShows(page, MOVED(), REST);
  expect(problems).toEqual([]);
});

test('two fingers pinch to zoom and pan the stage, and edit nothing', { tag: ['@chromium', '@display'] }, async ({ page }) => {
  const { problems } = await start(page);
  await setZoom(page, 4);
  const cdp = await page.context().newCDPSession(page);
  const box = (await page.locator('.stage-canvas canvas').boundingBox())!;
  const c = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', spread: number, dx = 0) => cdp.send('Input.dispatchTouchEvent', {
    type, touchPoints: type === 'touchEnd' ? [] : [{ x: c.x - spread + dx, y: c.y, id: 1 }, { x: c.x + spread + dx, y: c.y, id: 2 }],
  });
  // Spread from 40 to 80 px apart: twice the zoom.
  await touch('touchStart', 20);
  for (let s = 25; s <= 40; s += 5) await touch('touchMove', s);
  await touch('touchEnd', 40);
  await expect.poll(() => hook(page, 'ui').then((u) => (u.camera as { level: number }).level)).toBe(8);
  expect(await hook(page, 'text')).toBe(demoText());
  // Both fingers 60 px to the right: the frame follows, at the same zoom.
  const before = (await hook(page, 'ui')).camera as { level: number; panX: number };
  await touch('touchStart', 30);
  for (let dx = 15; dx <= 60; dx += 15) await touch('touchMove', 30, dx);
  await touch('touchEnd', 30, 60);
  const dpr = await page.evaluate(() => devicePixelRatio);
  await expect.poll(() => hook(page, 'ui').then((u) => (u.camera as { panX: number }).panX - before.panX)).toBe(Math.round(60 * dpr));
  expect(((await hook(page, 'ui')).camera as { level: number }).level).toBe(8);
  expect(await hook(page, 'text')).toBe(demoText());
  expect(problems).toEqual([]);
});

test('a long press (the context menu event) opens no menu over the stage', { tag: '@chromium' }, async ({ page }) => {
  await start(page);
  const prevented = await page.locator('.stage-canvas canvas').evaluate((canvas) => {
    const e = new PointerEvent('contextmenu', { bubbles: true, cancelable: true, pointerType: 'touch' });
    canvas.dispatchEvent(e);
    return e.defaultPrevented;
  });
  expect(prevented).toBe(true);
  expect(await stage(page).evaluate((el) => getComputedStyle(el).getPropertyValue('-webkit-touch-callout') || 'none')).toBe('none');
});
