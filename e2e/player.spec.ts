// What a player character needs beyond loading (ADL-ENGINE.md §8), as the editor shows it: a
// main file without ANIM_RUN is an error the header tells apart from "refused", its quick fix adds
// the animation in one undo step, and a layer file's name makes the same gaps warnings.
import { expect, test } from './support/test.ts';
import { demoText } from './support/core.ts';
import { expectText, pasteText } from './support/drag.ts';
import { dropFiles, foxText, kitImages, lastNotice } from './support/files.ts';
import { editorContent, openStudio, pause } from './support/studio.ts';

const demo = demoText();
/** The demo with its ANIM_RUN renamed ANIM_DASH: it loads, but the game crashes when the player walks. */
const noRun = demo.replace(/^ANIM_RUN/gm, 'ANIM_DASH');
const MESSAGE = 'crashes as soon as the player walks';

test.use({ permissions: ['clipboard-read', 'clipboard-write'] });

test('no ANIM_RUN: an error, "loads, but crashes when the player walks" in the header, and a quick fix that adds it', async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  const badge = page.locator('.load-state');
  await expect(badge).toHaveText('Game loads this file');
  await pasteText(page, noRun);
  await expect(badge).toHaveText('Game loads this file, but crashes when the player walks');
  await expect(badge).toHaveClass(/crashes/);
  const problemsPanel = page.getByRole('region', { name: 'Problems' });
  const item = problemsPanel.getByRole('listitem').filter({ hasText: MESSAGE });
  await expect(item).toHaveCount(1);
  await expect(item).toContainText('Error');
  // Still drawn and still exportable: the game loads it.
  await expect(page.getByLabel('Animation').locator('option')).toContainText(['ANIM_DASH']);
  await item.getByRole('button').first().click();
  await editorContent(page).locator('.cm-lintRange-error').first().hover();
  const tip = page.locator('.cm-tooltip-lint').filter({ hasText: MESSAGE });
  await tip.getByRole('button', { name: 'Action: Add ANIM_RUN (one frame of SKELETON_STAND)' }).click();
  const fixed = noRun + 'ANIM_RUN=DELAY 0.2;ROW 4;SKELETON SKELETON_STAND\nANIM_RUN_1=\n';
  await expectText(page, fixed);
  await expect(badge).toHaveText('Game loads this file');
  await expect(problemsPanel.getByRole('listitem').filter({ hasText: MESSAGE })).toHaveCount(0);
  // The fix was one transaction: one undo brings the file without ANIM_RUN back.
  await editorContent(page).focus();
  await page.keyboard.press('Control+z');
  await expectText(page, noRun);
  await expect(badge).toHaveText('Game loads this file, but crashes when the player walks');
  expect(problems).toEqual([]);
});

test('a refused file is still "Game would refuse", not "crashes"', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await pasteText(page, noRun.replace('HEAD 6,13', 'HEAD 6, 13'));
  await expect(page.locator('.load-state')).toHaveText(/^Game would refuse · \d+ errors?$/);
  await expect(page.locator('.load-state')).toHaveClass(/refused/);
});

test('no ANIM_IDLE: a warning that nothing is drawn while the player stands; the file still loads', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await pasteText(page, demo.replace(/^ANIM_IDLE/gm, 'ANIM_REST'));
  await expect(page.locator('.load-state')).toHaveText('Game loads this file');
  const item = page.getByRole('region', { name: 'Problems' }).getByRole('listitem').filter({ hasText: 'nothing is drawn while the player stands' });
  await expect(item).toContainText('Warning');
});

test('a file named as a glow layer: no ANIM_RUN is only a warning, the layer vanishes while walking', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await dropFiles(page, [{ path: 'fox_glow.properties', bytes: foxText(noRun) }, ...kitImages('fox_')]);
  await expect(page.locator('.file-name')).toHaveText('fox_glow.properties');
  await expect(lastNotice(page)).toBeVisible();
  await expect(page.locator('.load-state')).toHaveText('Game loads this file');
  const item = page.getByRole('region', { name: 'Problems' }).getByRole('listitem').filter({ hasText: 'glow layer vanishes while the player walks' });
  await expect(item).toContainText('Warning');
  await expect(page.getByRole('region', { name: 'Problems' }).getByRole('listitem').filter({ hasText: MESSAGE })).toHaveCount(0);
});
