// Parts panel edits written to the text: Delete a part (asked first) removes its BODYPARTS piece,
// its joint in every skeleton and its moves in every frame, as one undo step; the stage then
// draws the character without it.
import { expect, test } from './support/test.ts';
import type { View } from '../src/adl/index.ts';
import { demoText } from './support/core.ts';
import { clickPixel, expectStageShows, expectText, pixelsIn, selectedPart, topPartAt, undoSteps } from './support/drag.ts';
import { partRow, partsPanel } from './support/files.ts';
import { openStudio, pause, pickAnimation } from './support/studio.ts';

test('Delete on a part row asks, then removes the part from BODYPARTS, every skeleton and every frame in one undo step', async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  const text = demoText();
  await pickAnimation(page, 'ANIM_IDLE');
  const del = partsPanel(page).getByRole('button', { name: 'Delete part TAIL' });
  await del.click();
  const ask = page.getByRole('dialog', { name: 'Delete TAIL?' });
  await expect(ask).toContainText('from 1 skeleton and from the moves of');
  await ask.getByRole('button', { name: 'Cancel' }).click();
  await expectText(page, text);
  const before = await undoSteps(page);
  await del.click();
  await ask.getByRole('button', { name: 'Delete' }).click();
  // Every "TAIL x,y" piece goes with one of its ";" (and its continuation line in BODYPARTS).
  const want = text
    .replace('          TAIL 10,4;\\\n', '')
    .replace('               TAIL -3,8;\\\n', '')
    .replace(/;TAIL -?\d+,-?\d+/g, '')
    .replace(/(ANIM_[A-Z]+_\d+=)TAIL -?\d+,-?\d+;/g, '$1');
  expect(want).not.toMatch(/TAIL/);
  await expectText(page, want);
  expect(await undoSteps(page)).toBe(before + 1);
  await expect(partRow(page, 'TAIL')).toHaveCount(0);
  await expect(page.locator('.load-state')).toHaveText('Game loads this file');
  const idle3: View = { kind: 'animation', animation: 'ANIM_IDLE', frame: 1 };
  await expectStageShows(page, want, idle3);
  // Undo brings it all back, the row too.
  await page.getByRole('button', { name: 'Undo', exact: true }).click();
  await expectText(page, text);
  await expect(partRow(page, 'TAIL')).toHaveCount(1);
  expect(problems).toEqual([]);
});

test('Hide and Solo leave parts off the stage only, marked on the stage and in the list, and Show all parts brings them back', { tag: '@display' }, async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  const text = demoText();
  await pickAnimation(page, 'ANIM_IDLE');
  const view: View = { kind: 'animation', animation: 'ANIM_IDLE', frame: 1 };
  const badge = page.getByRole('region', { name: 'Character stage' }).locator('.view-filter');
  await expect(badge).toBeHidden();
  const bodyparts = text.slice(text.indexOf('BODYPARTS='), text.indexOf('WISP 3,3') + 'WISP 3,3'.length);

  const hide = partsPanel(page).getByRole('button', { name: 'Hide TAIL' });
  await hide.click();
  await expect(hide).toHaveAttribute('aria-pressed', 'true');
  await expect(badge).toHaveText(/Hidden: TAIL/);
  await expect(partRow(page, 'TAIL')).toHaveClass(/part-off-stage/);
  // The stage draws the character as if TAIL had no image; the text is untouched.
  await expectStageShows(page, text.replace('          TAIL 10,4;\\\n', ''), view);
  await expectText(page, text);

  const solo = partsPanel(page).getByRole('button', { name: 'Solo HEAD' });
  await solo.click();
  await expect(badge).toHaveText(/Solo: HEAD/);
  await expectStageShows(page, text.replace(bodyparts, 'BODYPARTS=HEAD 6,13'), view);
  await expectText(page, text);

  await badge.getByRole('button', { name: 'Show all parts' }).click();
  await expect(badge).toBeHidden();
  await expect(hide).toHaveAttribute('aria-pressed', 'false');
  await expect(solo).toHaveAttribute('aria-pressed', 'false');
  await expectStageShows(page, text, view);
  expect(problems).toEqual([]);
});

test('a hidden part is not picked on the stage: a click where it was selects what is drawn there, or nothing', { tag: '@display' }, async ({ page }) => {
  await openStudio(page);
  await pause(page);
  const text = demoText();
  await pickAnimation(page, 'ANIM_IDLE');
  const view: View = { kind: 'animation', animation: 'ANIM_IDLE', frame: 1 };
  // The stage without TORSO draws as if TORSO had no image.
  const torsoless = text.replace('          TORSO 4,9;\\\n', '');
  expect(torsoless).not.toBe(text);
  const over = pixelsIn(text, view, 'TORSO', (top) => top === 'TORSO');
  const onOther = over.find((px) => topPartAt(torsoless, view, px) !== null);
  const onNothing = over.find((px) => topPartAt(torsoless, view, px) === null);
  if (!onOther || !onNothing) throw new Error('the demo torso covers no other part, or covers parts only');
  await clickPixel(page, onNothing);
  await expect(selectedPart(page)).toHaveText('TORSO');
  await page.keyboard.press('Escape');
  await expect(selectedPart(page)).toHaveText('none');
  await partsPanel(page).getByRole('button', { name: 'Hide TORSO' }).click();
  await expectStageShows(page, torsoless, view);
  await clickPixel(page, onOther);
  await expect(selectedPart(page)).toHaveText(topPartAt(torsoless, view, onOther)!);
  await page.keyboard.press('Escape');
  await clickPixel(page, onNothing);
  await expect(selectedPart(page)).toHaveText('none');
});

// Draw order: the Parts list shows the top-most part first; the demo's SKELETON_STAND lists
// WISP, ARM_FRONT, HELD_ITEM, HEAD, TORSO, LEG_FRONT, LEG_BACK, ARM_BACK, TAIL, SHADOW (first on top).
const STAND = ['WISP 13,24', 'ARM_FRONT 2,15', 'HELD_ITEM 3,9', 'HEAD 0,17', 'TORSO 0,7', 'LEG_FRONT 1,7', 'LEG_BACK -1,7', 'ARM_BACK -2,15', 'TAIL -3,8', 'SHADOW 0,0'];
const standText = (joints: string[]) => 'SKELETON_STAND=' + joints.join(';\\\n               ') + '\n';
const listed = (page: import('@playwright/test').Page) => partsPanel(page).locator('li[data-part]').evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.part));

/** Presses on HEAD's row name and holds it over the top half of ARM_FRONT's row (the drop mark shows). */
async function holdHeadOverArmFront(page: import('@playwright/test').Page) {
  const from = await partRow(page, 'HEAD').locator('.part-name').boundingBox();
  const to = await partRow(page, 'ARM_FRONT').boundingBox();
  await page.mouse.move(from!.x + 5, from!.y + from!.height / 2);
  await page.mouse.down();
  await page.mouse.move(from!.x + 5, from!.y - 20, { steps: 4 });
  await page.mouse.move(to!.x + 20, to!.y + to!.height * 0.25, { steps: 6 });
  await expect(partRow(page, 'ARM_FRONT')).toHaveClass(/drop-above/);
}

test('Dragging a part row above another rewrites SKELETON_STAND in paint order as one undo step, and the stage paints it so', async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  const text = demoText();
  expect(text).toContain(standText(STAND));
  await pickAnimation(page, 'ANIM_IDLE');
  // Top-most first: the skeleton's order without HELD_ITEM (no BODYPARTS entry).
  expect(await listed(page)).toEqual(['WISP', 'ARM_FRONT', 'HEAD', 'TORSO', 'LEG_FRONT', 'LEG_BACK', 'ARM_BACK', 'TAIL', 'SHADOW']);
  const before = await undoSteps(page);
  // Press on HEAD's name, drag up to the top half of ARM_FRONT's row, let go.
  await holdHeadOverArmFront(page);
  await expect(partRow(page, 'HEAD')).toHaveClass(/dragging/);
  await page.mouse.up();
  const want = text.replace(standText(STAND), standText(['WISP 13,24', 'HEAD 0,17', 'ARM_FRONT 2,15', 'HELD_ITEM 3,9', 'TORSO 0,7', 'LEG_FRONT 1,7', 'LEG_BACK -1,7', 'ARM_BACK -2,15', 'TAIL -3,8', 'SHADOW 0,0']));
  expect(want).not.toBe(text);
  await expectText(page, want);
  expect(await undoSteps(page)).toBe(before + 1);
  expect(await listed(page)).toEqual(['WISP', 'HEAD', 'ARM_FRONT', 'TORSO', 'LEG_FRONT', 'LEG_BACK', 'ARM_BACK', 'TAIL', 'SHADOW']);
  await expect(partsPanel(page).locator('.drop-above, .drop-below, .dragging')).toHaveCount(0);
  const view: View = { kind: 'animation', animation: 'ANIM_IDLE', frame: 1 };
  await expectStageShows(page, want, view);
  // One Ctrl+Z puts the whole order back.
  await page.keyboard.press('Control+z');
  await expectText(page, text);
  expect(await listed(page)).toEqual(['WISP', 'ARM_FRONT', 'HEAD', 'TORSO', 'LEG_FRONT', 'LEG_BACK', 'ARM_BACK', 'TAIL', 'SHADOW']);
  expect(problems).toEqual([]);
});

test('Escape during a part row drag cancels it: the release writes nothing and the marks go', async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  const text = demoText();
  await pickAnimation(page, 'ANIM_IDLE');
  const before = await undoSteps(page);
  await holdHeadOverArmFront(page);
  await page.keyboard.press('Escape');
  await expect(partsPanel(page).locator('.drop-above, .drop-below, .dragging')).toHaveCount(0);
  await page.mouse.up();
  await expectText(page, text);
  expect(await undoSteps(page)).toBe(before);
  expect((await listed(page)).slice(0, 3)).toEqual(['WISP', 'ARM_FRONT', 'HEAD']);
  expect(problems).toEqual([]);
});

test('Alt+ArrowUp and Alt+ArrowDown on a part row move it one place in the draw order, keeping the focus', async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  const text = demoText();
  const hide = partsPanel(page).getByRole('button', { name: 'Hide TAIL' });
  await hide.focus();
  await page.keyboard.press('Alt+ArrowUp');
  const up = text.replace(standText(STAND), standText([...STAND.slice(0, 7), 'TAIL -3,8', 'ARM_BACK -2,15', 'SHADOW 0,0']));
  await expectText(page, up);
  await expect(hide).toBeFocused();
  expect((await listed(page)).slice(-3)).toEqual(['TAIL', 'ARM_BACK', 'SHADOW']);
  await page.keyboard.press('Alt+ArrowDown');
  await page.keyboard.press('Alt+ArrowDown');
  await expectText(page, text.replace(standText(STAND), standText([...STAND.slice(0, 8), 'SHADOW 0,0', 'TAIL -3,8'])));
  expect((await listed(page)).slice(-2)).toEqual(['SHADOW', 'TAIL']);
  // The bottom row goes no further.
  await page.keyboard.press('Alt+ArrowDown');
  await expect(hide).toBeFocused();
  expect((await listed(page)).slice(-2)).toEqual(['SHADOW', 'TAIL']);
  // The Help sheet names both ways.
  await page.getByRole('button', { name: 'Help', exact: true }).click();
  const sheet = page.getByRole('dialog', { name: 'Keyboard and mouse' });
  await expect(sheet.getByRole('rowheader', { name: 'Alt+ArrowUp / Alt+ArrowDown on a part row', exact: true })).toBeVisible();
  await expect(sheet.getByRole('rowheader', { name: 'Drag a part row', exact: true })).toBeVisible();
  expect(problems).toEqual([]);
});
