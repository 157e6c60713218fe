// The source pane: problems that jump, completion from the model, joint hover, colouring that
// follows the game's reading of comments, and New with undo.
import { expect, test } from './support/test.ts';
import { demoText } from './support/core.ts';
import { cursorAtEndOf, editorContent, goToLine, hook, openStudio, pause, pickAnimation } from './support/studio.ts';

const lineOf = (start: string) => demoText().split('\n').findIndex((l) => l.startsWith(start)) + 1;

test('clicking a problem puts the editor cursor on it', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  const line = lineOf('               HELD_ITEM');
  const item = page.getByRole('region', { name: 'Problems' }).getByRole('listitem').filter({ hasText: `Line ${line}` });
  await expect(item).toContainText('HELD_ITEM has no BODYPARTS entry');
  // Move the cursor elsewhere first.
  await editorContent(page).locator('.cm-line').first().click();
  await expect(page.getByRole('region', { name: 'ADL source' }).locator('.cm-lineNumbers .cm-activeLineGutter')).toHaveText('1');
  await item.getByRole('button').click();
  await expect(page.getByRole('region', { name: 'ADL source' }).locator('.cm-lineNumbers .cm-activeLineGutter')).toHaveText(String(line));
  await expect(editorContent(page)).toBeFocused();
  // The selection covers the joint name the problem is about.
  await page.keyboard.type('HAND');
  await expect(editorContent(page).locator('.cm-activeLine')).toContainText('HAND 3,9');
});

test('completion offers keys, words, skeleton names and the joints of the frame\'s own skeleton', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  const options = page.locator('.cm-tooltip-autocomplete li');
  // Inside a frame: the joints of SKELETON_STAND.
  await cursorAtEndOf(page, 'ANIM_IDLE_2=WISP 0,1;TAIL 0,1');
  await page.keyboard.type(';LE');
  await expect(options.filter({ hasText: 'LEG_FRONT' })).toBeVisible();
  await expect(options.filter({ hasText: 'LEG_BACK' })).toBeVisible();
  // Picked with the mouse (Enter is ignored for a moment after the list opens, by design).
  await options.filter({ hasText: 'LEG_FRONT' }).click();
  await expect(editorContent(page).locator('.cm-activeLine')).toContainText('TAIL 0,1;LEG_FRONT ');
  await page.keyboard.type('0,1');
  await page.keyboard.press('Escape');
  // A new line: keys.
  await page.keyboard.press('End');
  await page.keyboard.press('Enter');
  await page.keyboard.type('ANIM_I');
  await expect(options.filter({ hasText: 'ANIM_IDLE_5' })).toBeVisible();
  await page.keyboard.press('Escape');
  // In an animation: its words, and skeleton names after SKELETON.
  await page.keyboard.type('DL=DELAY 0.2;R');
  await expect(options.filter({ hasText: 'ROW' })).toBeVisible();
  await page.keyboard.press('Escape');
  await page.keyboard.type('OW 4;SKELETON S');
  await options.filter({ hasText: 'SKELETON_STAND' }).click();
  await expect(editorContent(page).locator('.cm-activeLine')).toHaveText('ANIM_IDL=DELAY 0.2;ROW 4;SKELETON SKELETON_STAND');
});

test('hovering a joint name shows where it sits in the frame on stage', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await pickAnimation(page, 'Rest pose: SKELETON_STAND');
  const head = editorContent(page).locator('.cm-line', { hasText: 'HEAD 0,17' }).locator('.cm-adl-joint', { hasText: 'HEAD' });
  await head.hover();
  const tip = page.locator('.cm-adl-hover');
  await expect(tip).toContainText('HEAD in the rest pose of SKELETON_STAND');
  await expect(tip).toContainText('joint at 0,17 from the origin (y up)');
  await expect(tip).toContainText('frame pixel column 28, row 38');
});

test('colouring follows the game: a # line reached through a continuation is value, not comment', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await goToLine(page, lineOf('ANIM_IDLE_1='));
  await page.keyboard.press('End');
  // "ANIM_IDLE_1=\" then "# not a comment": the second line continues the value.
  await page.keyboard.type('\\');
  await page.keyboard.press('Enter');
  await page.keyboard.type('# 1,2');
  const line = editorContent(page).locator('.cm-line', { hasText: '# 1,2' });
  await expect(line.locator('.cm-adl-comment')).toHaveCount(0);
  await expect(line.locator('.cm-adl-number')).toHaveText(['1', '2']);
  // A real comment line is a comment.
  await expect(editorContent(page).locator('.cm-line').first().locator('.cm-adl-comment')).toHaveCount(1);
  // The core reads the same: "#" is a joint that SKELETON_STAND lacks.
  expect((await hook(page, 'diagnostics')).some((d) => d.code === 'frame-unknown-joint')).toBe(true);
  // Keys, reserved words, joints and numbers each get their colour.
  const config = editorContent(page).locator('.cm-line', { hasText: 'CONFIG=SIZE' });
  await expect(config.locator('.cm-adl-reserved')).toHaveText('CONFIG');
  await expect(config.locator('.cm-adl-word')).toHaveText(['SIZE', 'ORIGINX']);
  await expect(config.locator('.cm-adl-number')).toHaveText(['24', '40', '28']);
});

test('New opens a minimal template the game loads, and undo brings the demo back', async ({ page }) => {
  await openStudio(page);
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await expect(page.locator('.file-name')).toHaveText('untitled.properties');
  await expect(page.locator('.load-state')).toHaveText('Game loads this file');
  expect((await hook(page, 'diagnostics')).filter((d) => d.severity === 'error')).toEqual([]);
  // The template has ANIM_RUN: a player character without it crashes the game (ADL-ENGINE.md §8).
  // A role locator: Firefox 153's content process crashed on getByLabel(...).locator('option').
  await expect(page.getByRole('combobox', { name: 'Animation' }).getByRole('option')).toHaveText(['ANIM_IDLE', 'ANIM_RUN', 'Rest pose: SKELETON_STAND']);
  expect(await hook(page, 'frame')).not.toBeNull();
  await editorContent(page).click();
  await page.keyboard.press('Control+z');
  await expect(editorContent(page).locator('.cm-line').first()).toContainText('Kit');
});
