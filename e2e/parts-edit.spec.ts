// Parts panel edits written to the text: Delete a part (asked first) removes its BODYPARTS piece,
// its joint in every skeleton and its moves in every frame, as one undo step; the stage then
// draws the character without it.
import { expect, test } from './support/test.ts';
import type { View } from '../src/adl/index.ts';
import { demoText } from './support/core.ts';
import { expectStageShows, expectText, undoSteps } from './support/drag.ts';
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
