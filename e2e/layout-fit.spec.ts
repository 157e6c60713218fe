// First-session layout and look: thumbnails of a frame that cannot be built keep their size and
// say why; a pressed toggle looks pressed under the pointer; the stage re-fits on resize until the
// user zooms; notices take no panel's space; the status bar never shows a name half typed; empty
// equipment slots are normal; onion-skin ghosts read at a glance, earlier and later apart.
import { expect, test, type Locator, type Page } from './support/test.ts';
import { demoText } from './support/core.ts';
import { partRow, partsPanel } from './support/files.ts';
import { pasteText, swap } from './support/drag.ts';
import { editorContent, hook, openStudio, pause, pickAnimation, plainStage, setToggle, setZoom } from './support/studio.ts';

const demo = demoText();
const level = (page: Page) => hook(page, 'ui').then((u) => (u.camera as { level: number }).level);
const thumbs = (page: Page) => page.getByRole('region', { name: 'Timeline' }).getByRole('group', { name: 'Thumbnails' }).getByRole('button');

/** The box of an element that may be redrawn (the thumbnails are rebuilt as their pictures arrive). */
async function boxOf(l: Locator) {
  let box: Awaited<ReturnType<Locator['boundingBox']>> = null;
  await expect.poll(async () => (box = await l.boundingBox()) !== null).toBe(true);
  return box!;
}

async function withText(page: Page, text: string) {
  const opened = await openStudio(page);
  await pause(page);
  await pasteText(page, text);
  return opened;
}

test('a missing skeleton: thumbnails keep their size and say why they are empty; the stage keeps its zoom', { tag: '@display' }, async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  await pickAnimation(page, 'ANIM_WALK');
  const normal = await boxOf(thumbs(page).first());
  const timeline = (await page.getByRole('region', { name: 'Timeline' }).boundingBox())!;
  const zoom = await level(page);
  await pasteText(page, swap(demo, 'ANIM_WALK=DELAY 0.1;ROW 2;SKELETON SKELETON_STAND', 'ANIM_WALK=DELAY 0.1;ROW 2;SKELETON SKELETON_WALK'));
  await pickAnimation(page, 'ANIM_WALK');
  await expect(thumbs(page)).toHaveCount(8);
  await expect(thumbs(page).first()).toContainText('No skeleton SKELETON_WALK');
  const broken = await boxOf(thumbs(page).first());
  expect(Math.abs(broken.height - normal.height)).toBeLessThanOrEqual(1);
  expect(Math.abs(broken.width - normal.width)).toBeLessThanOrEqual(1);
  const after = (await page.getByRole('region', { name: 'Timeline' }).boundingBox())!;
  expect(Math.abs(after.height - timeline.height)).toBeLessThanOrEqual(1);
  expect(await level(page)).toBe(zoom);
  expect(problems.filter((p) => !p.includes('SKELETON_WALK'))).toEqual([]);
});

test('a toggle clicked and still under the pointer shows the pressed colour', async ({ page }) => {
  await openStudio(page);
  const tools = page.getByRole('toolbar', { name: 'Stage tools' });
  const grid = tools.getByRole('button', { name: 'Grid', exact: true });
  await setToggle(page, 'Grid', false);
  await grid.hover();
  const hoveredOff = await grid.evaluate((el) => getComputedStyle(el).backgroundColor);
  await grid.click();
  await expect(grid).toHaveAttribute('aria-pressed', 'true');
  const hoveredOn = await grid.evaluate((el) => getComputedStyle(el).backgroundColor);
  await page.mouse.move(2, 2);
  await expect.poll(() => grid.evaluate((el) => getComputedStyle(el).backgroundColor)).not.toBe(hoveredOff);
  const pressed = await grid.evaluate((el) => getComputedStyle(el).backgroundColor);
  expect(hoveredOn).toBe(pressed);
  expect(hoveredOn).not.toBe(hoveredOff);
});

test('the stage re-fits when the window is resized, until the user zooms by hand', { tag: '@display' }, async ({ page }) => {
  await page.setViewportSize({ width: 1400, height: 900 });
  await openStudio(page);
  await pause(page);
  const big = await level(page);
  await page.setViewportSize({ width: 1024, height: 640 });
  await expect.poll(() => level(page)).toBeLessThan(big);
  await page.setViewportSize({ width: 1400, height: 900 });
  await expect.poll(() => level(page)).toBe(big);
  await setZoom(page, 3);
  await page.setViewportSize({ width: 1024, height: 640 });
  await page.waitForTimeout(300);
  expect(await level(page)).toBe(3);
  // Fit (0) gives the automatic fit back.
  await page.getByRole('button', { name: /^Fit/ }).first().click();
  await page.setViewportSize({ width: 1400, height: 900 });
  await expect.poll(() => level(page)).toBe(big);
});

test('the stage re-fits when the splitter resizes its pane', { tag: '@display' }, async ({ page }) => {
  await page.setViewportSize({ width: 1400, height: 900 });
  await openStudio(page);
  await pause(page);
  const before = await level(page);
  const splitter = page.getByRole('separator', { name: 'Resize source and stage' });
  await splitter.focus();
  for (let i = 0; i < 12; i++) await page.keyboard.press('ArrowRight');
  await expect.poll(() => level(page)).toBeLessThan(before);
});

test('at 1024 × 700 an open notice leaves the Parts list its space', { tag: '@display' }, async ({ page }) => {
  await page.setViewportSize({ width: 1024, height: 700 });
  await openStudio(page);
  const list = partsPanel(page).getByRole('list', { name: 'Body parts' });
  const before = (await list.boundingBox())!;
  // Three plain rows at least (it was 1.5 with a notice open).
  const row = Math.min(...await list.getByRole('listitem').evaluateAll((els) => els.map((e) => e.getBoundingClientRect().height)));
  expect(before.height).toBeGreaterThan(row * 3);
  await page.getByLabel('Import files', { exact: true }).setInputFiles([{ name: 'stray.tga', mimeType: 'image/x-tga', buffer: Buffer.from('x') }]);
  await expect(page.locator('.file-notice')).toHaveCount(1);
  const after = (await list.boundingBox())!;
  expect(after.height).toBe(before.height);
  // The notice covers none of the Parts column.
  const notice = (await page.locator('.file-notice').boundingBox())!;
  const side = (await page.locator('.side-column').boundingBox())!;
  expect(notice.x + notice.width).toBeLessThanOrEqual(side.x);
});

test('the status bar\'s Part field names the selected part or "none", never text being typed', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  const part = page.getByLabel('Selected part');
  await expect(part).toHaveText('none');
  // To the end of ANIM_RUN_2's line with the keyboard, through the starts of the lines below it:
  // a click there could fall on a joint's name, which rightly selects it (in Firefox the line's
  // middle was WISP).
  await editorContent(page).locator('.cm-line').first().click();
  await page.keyboard.press('Control+End');
  await page.keyboard.press('Home');
  const lines = demo.split('\n');
  for (let i = lines.findIndex((l) => l.startsWith('ANIM_RUN_2=')); i < lines.length - 1; i++) await page.keyboard.press('ArrowUp');
  await page.keyboard.press('End');
  await page.keyboard.type(';AL');
  await expect.poll(() => hook(page, 'text')).toContain('WISP -1,1;AL');
  await expect(part).toHaveText('none');
  await page.keyboard.type('L 0,1;LEG_RIHGT');
  await expect(part).toHaveText('none');
  // Moving the cursor onto a real joint's name selects it.
  await page.keyboard.press('Control+Home');
  await editorContent(page).locator('.cm-line', { hasText: 'SKELETON_STAND=' }).click();
  await page.keyboard.press('Home');
  for (let i = 0; i < 'SKELETON_STAND=W'.length; i++) await page.keyboard.press('ArrowRight');
  await expect(part).toHaveText('WISP');
});

test('HELD_ITEM in BODYPARTS without an image is an info, and the Parts panel says "filled by equipment"', async ({ page }) => {
  const text = swap(demo, 'WISP 3,3\n', 'WISP 3,3;\\\n          HELD_ITEM 0,0\n');
  await withText(page, text);
  await expect.poll(async () => (await hook(page, 'diagnostics')).filter((d) => d.code === 'equipment-slot-empty').map((d) => d.severity)).toEqual(['info']);
  expect((await hook(page, 'diagnostics')).filter((d) => d.code === 'part-image-missing')).toEqual([]);
  const status = partRow(page, 'HELD_ITEM').locator('.part-status');
  await expect(status).toHaveText('filled by equipment');
  const colour = await status.evaluate((el) => getComputedStyle(el).color);
  const warning = await page.evaluate(() => {
    const probe = document.createElement('span');
    probe.style.color = 'var(--warning)';
    document.body.append(probe);
    const c = getComputedStyle(probe).color;
    probe.remove();
    return c;
  });
  expect(colour).not.toBe(warning);
  await expect(page.locator('.load-state')).toHaveText('Game loads this file');
});

test('onion skin: earlier frames and later ones stay apart even when they are the same frame, and read at a glance', { tag: '@display' }, async ({ page }) => {
  // A three-frame run whose frames 1 and 3 are the same: on frame 2 both ghosts are one picture.
  const run1 = demo.split('\n').find((l) => l.startsWith('ANIM_RUN_1='))!;
  const run3 = demo.split('\n').find((l) => l.startsWith('ANIM_RUN_3='))!;
  const run4 = demo.split('\n').find((l) => l.startsWith('ANIM_RUN_4='))!;
  const text = swap(swap(demo, run3, run1.replace('ANIM_RUN_1=', 'ANIM_RUN_3=')), `${run4}\n`, '');
  await withText(page, text);
  await pickAnimation(page, 'ANIM_RUN');
  await page.getByRole('button', { name: 'Next frame' }).click();
  await plainStage(page);
  const frame = (await hook(page, 'frame'))!;
  const plain = (await hook(page, 'display'))!;
  await setToggle(page, 'Onion', true);
  const on = (await hook(page, 'display'))!;
  let warm = 0, cool = 0, strong = 0;
  for (let i = 0; i < on.data.length; i += 4) {
    if (frame.data[i + 3] === 255) continue;
    const [r, g, b] = [on.data[i]!, on.data[i + 1]!, on.data[i + 2]!];
    const d = Math.abs(r - plain.data[i]!) + Math.abs(g - plain.data[i + 1]!) + Math.abs(b - plain.data[i + 2]!);
    if (d === 0) continue;
    if (d >= 120) strong++;
    if (r - b >= 60) warm++;
    if (b - r >= 60) cool++;
  }
  expect(warm, 'previous-frame pixels read as warm').toBeGreaterThan(20);
  expect(cool, 'next-frame pixels read as cool').toBeGreaterThan(20);
  expect(strong, 'ghost pixels stand out from the backdrop').toBeGreaterThan(40);
});

test('the header keeps every control on one row at any width, the file name whole from 1280 px, and the drag hint whole beside the first-visit tip', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await expect(page.locator('.load-state')).toHaveText('Game loads this file');
  await expect(page.getByRole('note', { name: 'Tip' })).toBeVisible();
  for (const width of [1024, 1201, 1280, 1400, 1501, 1920]) {
    await page.setViewportSize({ width, height: 800 });
    await expect.poll(() => page.evaluate(() => window.innerWidth)).toBe(width);
    const m = await page.evaluate(() => {
      const bar = document.querySelector('.topbar')!.getBoundingClientRect();
      const items = [...document.querySelectorAll<HTMLElement>('.topbar .brand, .topbar .file, .topbar .tool, .topbar .menu > summary, .topbar .load-state')]
        .filter((e) => e.getClientRects().length > 0)
        .map((e) => ({ name: e.textContent!.trim() || e.getAttribute('aria-label') || e.className, r: e.getBoundingClientRect() }));
      const over = (s: string) => { const e = document.querySelector<HTMLElement>(s)!; return e.scrollWidth - e.clientWidth; };
      return {
        overflow: over('.topbar'), fileCut: over('.file-name'), hintCut: over('.drag-hint'),
        // One row: nothing wraps to a second line or pokes out of the header.
        tall: items.filter((i) => i.r.height > 30 || i.r.top < bar.top || i.r.bottom > bar.bottom).map((i) => i.name),
      };
    });
    expect(m.overflow, `header at ${width} px`).toBeLessThanOrEqual(0);
    expect(m.tall, `header at ${width} px`).toEqual([]);
    if (width >= 1280) expect(m.fileCut, `file name at ${width} px`).toBeLessThanOrEqual(0);
    expect(m.hintCut, `drag hint at ${width} px`).toBeLessThanOrEqual(0);
  }
});
