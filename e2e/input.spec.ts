// The stage under the mouse and keyboard: the pixel under the pointer in ADL coordinates, part
// selection, pan (middle drag, Space + drag), zoom by wheel, buttons and keys, and the split.
import { expect, test } from './support/test.ts';
import { framePixelOnPage, hook, openStudio, pause, pickAnimation, setZoom, stage } from './support/studio.ts';

const camera = async (page: import('./support/test.ts').Page) => (await hook(page, 'ui')).camera as { level: number; panX: number; panY: number };

test('the cursor position reads the pixel under the pointer in ADL coordinates (origin-relative, y up)', { tag: '@display' }, async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await setZoom(page, 6);
  const out = page.getByLabel('Cursor position');
  for (const [col, row] of [[28, 55], [0, 0], [40, 30], [55, 55]] as const) {
    const p = await framePixelOnPage(page, col, row);
    await page.mouse.move(p.x, p.y);
    await expect(out).toHaveText(`${col - 28}, ${56 - 1 - row}`);
  }
  // It follows the flip: the pixel shown right of the origin is left of it in the frame.
  await page.getByRole('button', { name: 'Flip', exact: true }).click();
  const p = await framePixelOnPage(page, 20, 10);
  await page.mouse.move(p.x, p.y);
  await expect(out).toHaveText('-8, 45');
});

test('clicking a part selects it and the status bar names it', { tag: '@display' }, async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await pickAnimation(page, 'Rest pose: SKELETON_STAND');
  // HEAD's anchor pixel sits on its joint 0,17: frame pixel 28, 38.
  const p = await framePixelOnPage(page, 28, 38);
  await page.mouse.click(p.x, p.y);
  await expect(page.getByLabel('Selected part')).toHaveText('HEAD');
  const empty = await framePixelOnPage(page, 2, 2);
  await page.mouse.click(empty.x, empty.y);
  await expect(page.getByLabel('Selected part')).toHaveText('none');
});

test('pans with the middle button and with Space held, and Space + drag does not toggle playback', { tag: '@display' }, async ({ page }) => {
  await openStudio(page);
  await pause(page);
  const box = (await stage(page).boundingBox())!;
  const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
  const start = await camera(page);
  await page.mouse.move(cx, cy);
  await page.mouse.down({ button: 'middle' });
  await page.mouse.move(cx + 40, cy + 25, { steps: 4 });
  await page.mouse.up({ button: 'middle' });
  // The camera pans in whole device pixels, so at a fractional ratio a move may round by one.
  const dpr = await page.evaluate(() => devicePixelRatio);
  const panned = (c: { panX: number; panY: number }, x: number, y: number) =>
    Math.max(Math.abs(c.panX - start.panX - x * dpr), Math.abs(c.panY - start.panY - y * dpr));
  let cam = await camera(page);
  expect(panned(cam, 40, 25)).toBeLessThanOrEqual(dpr % 1 === 0 ? 0 : 1);
  // Space + drag pans too, and does not toggle playback.
  await stage(page).focus();
  await page.keyboard.down('Space');
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(cx - 30, cy - 10, { steps: 3 });
  await page.mouse.up();
  await page.keyboard.up('Space');
  cam = await camera(page);
  expect(panned(cam, 10, 15)).toBeLessThanOrEqual(dpr % 1 === 0 ? 0 : 1);
  await expect(page.getByRole('button', { name: 'Play', exact: true })).toBeVisible();
  // The Fit key centres again.
  await page.keyboard.press('0');
  await expect.poll(async () => (await camera(page)).panX).toBe(0);
});

test('zooms with the wheel about the pointer, with the buttons and with + - 0', { tag: '@display' }, async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await setZoom(page, 4);
  const p = await framePixelOnPage(page, 30, 40);
  await page.mouse.move(p.x, p.y);
  await page.mouse.wheel(0, -100);
  await expect.poll(async () => (await camera(page)).level).toBe(5);
  // The pixel under the pointer is still under it.
  await expect(page.getByLabel('Cursor position')).toHaveText(`${30 - 28}, ${56 - 1 - 40}`);
  const q = await framePixelOnPage(page, 30, 40);
  expect(Math.abs(q.x - p.x)).toBeLessThan(5);
  expect(Math.abs(q.y - p.y)).toBeLessThan(5);
  await page.mouse.wheel(0, 100);
  await expect.poll(async () => (await camera(page)).level).toBe(4);
  await page.getByRole('button', { name: 'In', exact: true }).click();
  await expect(page.getByLabel('Zoom', { exact: true })).toHaveValue('5');
  await page.getByRole('button', { name: 'Out', exact: true }).click();
  await expect(page.getByLabel('Zoom', { exact: true })).toHaveValue('4');
  await stage(page).focus();
  await page.keyboard.press('+');
  await expect(page.getByLabel('Zoom', { exact: true })).toHaveValue('5');
  await page.keyboard.press('-');
  await page.keyboard.press('-');
  await expect(page.getByLabel('Zoom', { exact: true })).toHaveValue('3');
  await page.keyboard.press('0');
  const fit = Number(await page.getByLabel('Zoom', { exact: true }).inputValue());
  expect(fit).toBeGreaterThan(3);
  // The fitted frame is inside the canvas.
  const t = (await hook(page, 'transform'))!;
  expect(t.offsetX).toBeGreaterThanOrEqual(0);
  expect(t.offsetX + 56 * t.zoom).toBeLessThanOrEqual(t.width);
  // Keys typed in the editor stay text.
  await page.getByRole('region', { name: 'ADL source' }).locator('.cm-line').first().click();
  await page.keyboard.press('End');
  await page.keyboard.type('+');
  await expect(page.getByLabel('Zoom', { exact: true })).toHaveValue(String(fit));
});

test('the splitter resizes the panes by mouse and keyboard, and the stage stays crisp-sized', { tag: '@display' }, async ({ page }) => {
  await openStudio(page);
  const splitter = page.getByRole('separator', { name: 'Resize source and stage' });
  const before = (await stage(page).boundingBox())!.width;
  const sb = (await splitter.boundingBox())!;
  await page.mouse.move(sb.x + sb.width / 2, sb.y + 200);
  await page.mouse.down();
  await page.mouse.move(sb.x - 150, sb.y + 200, { steps: 5 });
  await page.mouse.up();
  await expect.poll(async () => (await stage(page).boundingBox())!.width).toBeGreaterThan(before + 100);
  await splitter.focus();
  await page.keyboard.press('End');
  await expect(splitter).toHaveAttribute('aria-valuenow', '80');
  await expect.poll(async () => { const t = (await hook(page, 'transform'))!; return t.width / t.dpr; }).toBeLessThan(300);
});
