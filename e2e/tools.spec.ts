// The stage's tool choice: "Drag moves" Joint / Anchor / Whole body decides what a plain drag
// writes, Alt and Shift switch it while held, the hint line names the edit before it happens,
// joint labels can be shown, and the Undo / Redo buttons walk the history.
import { expect, test, type Page } from './support/test.ts';
import type { View } from '../src/adl/index.ts';
import { demoText } from './support/core.ts';
import { dragPixels, expectStageShows, expectText, jointPixel, pixelOf, showFrame, swap, type Pixel } from './support/drag.ts';
import { framePixelOnPage, openStudio, pause, pixel, screenshot, setToggle, setZoom, stagePixels } from './support/studio.ts';

const RUN2: View = { kind: 'animation', animation: 'ANIM_RUN', frame: 2 };
const by = ([c, r]: Pixel, dc: number, dr: number): Pixel => [c + dc, r + dr];
const drag = (page: Page) => page.getByRole('radiogroup', { name: 'Drag moves' });
const hint = (page: Page) => page.locator('#drag-hint');

async function hover(page: Page, at: Pixel) {
  const p = await framePixelOnPage(page, at[0], at[1]);
  await page.mouse.move(p.x, p.y);
}

test('the Drag moves choice decides what a plain drag writes, the hint names it first, and Undo / Redo walk it back', async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  await setZoom(page, 6);
  await showFrame(page, 'ANIM_RUN', 2);
  const text = demoText();
  const joint = drag(page).getByRole('radio', { name: 'Joint' });
  const anchor = drag(page).getByRole('radio', { name: 'Anchor' });
  const whole = drag(page).getByRole('radio', { name: 'Whole body' });
  await expect(joint).toHaveAttribute('aria-checked', 'true');
  await expect(page.getByRole('button', { name: 'Undo', exact: true })).toBeDisabled();

  // Joint: hovering HEAD says what a drag will do before anything is written.
  let from = pixelOf(text, RUN2, 'HEAD');
  await hover(page, from);
  await expect(hint(page)).toHaveText("Drag moves HEAD's joint in ANIM_RUN frame 2");
  await dragPixels(page, from, by(from, 1, 0));
  let want = swap(text, 'ANIM_RUN_2=ALL 0,1;HEAD 1,-1;', 'ANIM_RUN_2=ALL 0,1;HEAD 2,-1;');
  await expectText(page, want);

  // Anchor, chosen with the mouse: the same plain drag moves HEAD's image against its joint.
  await anchor.click();
  await expect(anchor).toHaveAttribute('aria-checked', 'true');
  await expect(joint).toHaveAttribute('aria-checked', 'false');
  from = pixelOf(want, RUN2, 'HEAD');
  await hover(page, from);
  await expect(hint(page)).toHaveText("Drag moves HEAD's anchor in BODYPARTS (every frame)");
  await dragPixels(page, from, by(from, 2, -1));
  want = swap(want, 'BODYPARTS=HEAD 6,13;', 'BODYPARTS=HEAD 4,14;');
  await expectText(page, want);
  await expectStageShows(page, want, RUN2);

  // Whole body: the frame's ALL piece, from any part.
  await whole.click();
  from = pixelOf(want, RUN2, 'TORSO');
  await hover(page, from);
  await expect(hint(page)).toHaveText('Drag moves the whole body (ALL) in ANIM_RUN frame 2');
  await dragPixels(page, from, by(from, 1, 0));
  const all = swap(want, 'ANIM_RUN_2=ALL 0,1;', 'ANIM_RUN_2=ALL 1,1;');
  await expectText(page, all);
  await expectStageShows(page, all, RUN2);

  // Undo three times with the button brings the demo back, step by step; Redo puts one back.
  const undo = page.getByRole('button', { name: 'Undo', exact: true });
  const redo = page.getByRole('button', { name: 'Redo', exact: true });
  await expect(redo).toBeDisabled();
  await undo.click();
  await expectText(page, want);
  await undo.click();
  await undo.click();
  await expectText(page, text);
  await expect(undo).toBeDisabled();
  await redo.click();
  await expectText(page, swap(text, 'ANIM_RUN_2=ALL 0,1;HEAD 1,-1;', 'ANIM_RUN_2=ALL 0,1;HEAD 2,-1;'));
  await expectStageShows(page, swap(text, 'ANIM_RUN_2=ALL 0,1;HEAD 1,-1;', 'ANIM_RUN_2=ALL 0,1;HEAD 2,-1;'), RUN2);
  expect(problems).toEqual([]);
});

test('Alt and Shift switch the tool while held and give it back on release; the choice is one Tab stop with arrow keys', async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  await showFrame(page, 'ANIM_RUN', 2);
  const text = demoText();
  await hover(page, pixelOf(text, RUN2, 'HEAD'));
  const radio = (name: string) => drag(page).getByRole('radio', { name });
  await expect(hint(page)).toHaveText("Drag moves HEAD's joint in ANIM_RUN frame 2");

  await page.keyboard.down('Alt');
  await expect(radio('Anchor')).toHaveAttribute('aria-checked', 'true');
  await expect(radio('Joint')).toHaveAttribute('aria-checked', 'false');
  await expect(hint(page)).toHaveText("Drag moves HEAD's anchor in BODYPARTS (every frame)");
  await page.keyboard.up('Alt');
  await expect(radio('Joint')).toHaveAttribute('aria-checked', 'true');
  await expect(hint(page)).toHaveText("Drag moves HEAD's joint in ANIM_RUN frame 2");

  await page.keyboard.down('Shift');
  await expect(radio('Whole body')).toHaveAttribute('aria-checked', 'true');
  await expect(hint(page)).toHaveText('Drag moves the whole body (ALL) in ANIM_RUN frame 2');
  await page.keyboard.up('Shift');
  await expect(radio('Joint')).toHaveAttribute('aria-checked', 'true');

  // Keyboard: focus the checked radio, the arrows move the choice (and the one Tab stop).
  await radio('Joint').focus();
  await page.keyboard.press('ArrowRight');
  await expect(radio('Anchor')).toHaveAttribute('aria-checked', 'true');
  await expect(radio('Anchor')).toBeFocused();
  await expect(radio('Joint')).toHaveAttribute('tabindex', '-1');
  await page.keyboard.press('ArrowRight');
  await expect(radio('Whole body')).toHaveAttribute('aria-checked', 'true');
  await page.keyboard.press('ArrowRight');
  await expect(radio('Joint')).toHaveAttribute('aria-checked', 'true');

  // In the rest pose the hint names the skeleton.
  await page.getByLabel('Animation').selectOption({ label: 'Rest pose: SKELETON_STAND' });
  await hover(page, pixelOf(text, { kind: 'skeleton', skeleton: 'SKELETON_STAND' }, 'TORSO'));
  await expect(hint(page)).toHaveText("Drag moves TORSO's joint in SKELETON_STAND");
  expect(problems).toEqual([]);
});

test('Labels shows each joint\'s name beside it on the stage, and only while on', { tag: '@display' }, async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  await setZoom(page, 6);
  await showFrame(page, 'ANIM_RUN', 2);
  const text = demoText();
  const [col, row] = jointPixel(text, RUN2, 'HEAD');
  const at = await framePixelOnPage(page, col, row);
  const dpr = await page.evaluate(() => devicePixelRatio);
  const before = await screenshot(page);
  await setToggle(page, 'Labels', true);
  const label = page.locator('.joint-label', { hasText: /^HEAD$/ });
  await expect(label).toBeVisible();
  const box = (await label.boundingBox())!;
  // The label starts just right of the joint, centred on its row.
  expect(box.x).toBeGreaterThan(at.x);
  expect(box.x).toBeLessThan(at.x + 20);
  expect(Math.abs(box.y + box.height / 2 - at.y)).toBeLessThan(2);
  const on = await screenshot(page);
  // The label's pixels changed on screen (its dark box and white text).
  let changed = 0;
  for (let y = Math.round(box.y * dpr); y < Math.round((box.y + box.height) * dpr); y++) {
    for (let x = Math.round(box.x * dpr); x < Math.round((box.x + box.width) * dpr); x++) {
      if (pixel(before, x, y).some((v, i) => v !== pixel(on, x, y)[i])) changed++;
    }
  }
  expect(changed).toBeGreaterThan(box.width * box.height * dpr * dpr * 0.3);
  await expect(page.locator('.joint-label')).toHaveCount(new Set(text.match(/^SKELETON_STAND=[^]*?SHADOW 0,0/m)![0].match(/[A-Z_]+(?= -?\d)/g)).size);
  await setToggle(page, 'Labels', false);
  await expect(page.locator('.joint-label')).toHaveCount(0);
  const off = await screenshot(page);
  // The stage is exactly as before (the toolbar's own button looks pressed, so only the stage counts).
  expect(stagePixels(off)).toEqual(stagePixels(before));
  expect(problems).toEqual([]);
});
