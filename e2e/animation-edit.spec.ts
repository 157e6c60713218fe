// Animation edits with the mouse and keyboard: the timeline's Delay field (seconds, the game's
// 1/16 s minimum said when it applies), Delete animation (asked first, one undo step), and a
// pose copied with Ctrl+C on the stage and pasted with Ctrl+V into another frame.
import { expect, test, type Locator, type Page } from './support/test.ts';
import type { View } from '../src/adl/index.ts';
import { demoText } from './support/core.ts';
import { clickPixel, expectStageShows, expectText, pixelOf, showFrame, swap, swapLine, undoSteps } from './support/drag.ts';
import { openStudio, pause, pickAnimation, setZoom, stage } from './support/studio.ts';

test.use({ permissions: ['clipboard-read', 'clipboard-write'] });

const line = (text: string, key: string) => text.split('\n').find((l) => l.startsWith(key + '='))!;
/** Focuses the stage with a click on its empty corner (which also clears the selection). */
const focusStage = (page: Page) => stage(page).click({ position: { x: 4, y: 4 } });
/**
 * Types a value into a field as an artist does (select all, type). Not locator.fill: over
 * WebDriver BiDi, Playwright's fill leaves a number field empty in Firefox and fires no change.
 */
async function typeValue(field: Locator, value: string): Promise<void> {
  await field.click();
  await field.press('Control+a');
  await field.pressSequentially(value);
}

test('Delay in the timeline writes DELAY in seconds, says when the 1/16 s minimum applies, and is one undo step', async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  await pickAnimation(page, 'ANIM_RUN');
  const text = demoText();
  const delay = page.getByLabel('Delay', { exact: true });
  await expect(delay).toHaveValue('0.08');
  const note = page.locator('#delay-note');
  await expect(note).toBeHidden();
  const before = await undoSteps(page);
  await typeValue(delay, '0.05');
  await delay.press('Enter');
  let want = swap(text, 'ANIM_RUN=DELAY 0.08;', 'ANIM_RUN=DELAY 0.05;');
  await expectText(page, want);
  await expect(note).toHaveText('the game shows each frame 0.0625 s (1/16 s, its minimum)');
  expect(await undoSteps(page)).toBe(before + 1);
  // The text is the truth: typing there moves the field.
  await pickAnimation(page, 'ANIM_IDLE');
  await expect(delay).toHaveValue('0.3');
  await typeValue(delay, '0.25');
  await delay.press('Tab');
  want = swap(want, 'ANIM_IDLE=DELAY 0.3;', 'ANIM_IDLE=DELAY 0.25;');
  await expectText(page, want);
  await expect(note).toBeHidden();
  // A rest pose has no DELAY.
  await pickAnimation(page, 'Rest pose: SKELETON_STAND');
  await expect(delay).toBeDisabled();
  await page.getByRole('button', { name: 'Undo', exact: true }).click();
  await page.getByRole('button', { name: 'Undo', exact: true }).click();
  await expectText(page, text);
  expect(problems).toEqual([]);
});

test('Delete animation asks first, removes the animation and all its frames as one undo step', async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  await pickAnimation(page, 'ANIM_WALK');
  const text = demoText();
  const del = page.getByRole('button', { name: 'Delete animation…' });
  await del.click();
  const ask = page.getByRole('dialog', { name: 'Delete ANIM_WALK?' });
  await expect(ask).toContainText('ANIM_WALK and its 8 frames');
  // Cancel leaves everything.
  await ask.getByRole('button', { name: 'Cancel' }).click();
  await expect(ask).toBeHidden();
  await expectText(page, text);
  await del.click();
  await ask.getByRole('button', { name: 'Delete' }).click();
  const walk = text.slice(text.indexOf('ANIM_WALK='), text.indexOf('ANIM_WALK_8=')) + line(text, 'ANIM_WALK_8') + '\n';
  const want = swap(text, walk, '');
  await expectText(page, want);
  expect(want).not.toContain('ANIM_WALK');
  await expect(page.getByLabel('Animation', { exact: true }).locator('option', { hasText: 'ANIM_WALK' })).toHaveCount(0);
  await expect(page.locator('.load-state')).toHaveText('Game loads this file');
  await page.keyboard.press('Control+z');
  await expectText(page, text);
  expect(problems).toEqual([]);
});

test('Ctrl+C on the stage copies the frame\'s pose (or the selected part\'s move); Ctrl+V pastes it into the frame shown', async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  await setZoom(page, 4);
  const text = demoText();
  await showFrame(page, 'ANIM_RUN', 2);
  await focusStage(page);
  await page.keyboard.press('Control+c');
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe('ALL 0,1;HEAD 1,-1;LEG_FRONT 1,1;LEG_BACK -1,-1;TAIL -1,3;WISP -1,1');

  // Into ANIM_IDLE frame 2 (WISP 0,1;TAIL 0,1): it takes ANIM_RUN 2's pose exactly.
  await showFrame(page, 'ANIM_IDLE', 2);
  await focusStage(page);
  await page.keyboard.press('Control+v');
  const idle2: View = { kind: 'animation', animation: 'ANIM_IDLE', frame: 2 };
  let want = swapLine(text, 'ANIM_IDLE_2=', 'ANIM_IDLE_2=WISP -1,1;TAIL -1,3;ALL 0,1;HEAD 1,-1;LEG_FRONT 1,1;LEG_BACK -1,-1');
  await expectText(page, want);
  await expectStageShows(page, want, idle2);
  const { undo } = await page.evaluate(() => window.__adlStudio!.history());

  // One part: click HEAD in ANIM_RUN 1, copy, paste into ANIM_WALK 1 (which has no HEAD move).
  await showFrame(page, 'ANIM_RUN', 1);
  const run1: View = { kind: 'animation', animation: 'ANIM_RUN', frame: 1 };
  await clickPixel(page, pixelOf(want, run1, 'HEAD'));
  await page.keyboard.press('Control+c');
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe('HEAD 1,-1');
  await showFrame(page, 'ANIM_WALK', 1);
  await stage(page).focus();
  await page.keyboard.press('Control+v');
  want = swapLine(want, 'ANIM_WALK_1=', `${line(text, 'ANIM_WALK_1')};HEAD 1,-1`);
  await expectText(page, want);
  await expectStageShows(page, want, { kind: 'animation', animation: 'ANIM_WALK', frame: 1 });
  expect((await page.evaluate(() => window.__adlStudio!.history())).undo).toBe(undo + 1);
  expect(problems).toEqual([]);
});
