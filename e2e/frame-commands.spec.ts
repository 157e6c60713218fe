// The editing commands from the Edit toolbar and their shortcuts: frames (add after, duplicate,
// delete, move left/right, the later ANIM_X_N keys renumbered in place), animations (new on the
// next free ROW, duplicate, rename) and renaming a joint everywhere, through an accessible dialog.
// After each, the whole text is exactly as expected and the stage shows what the core makes of it.
import { expect, test, type Page } from './support/test.ts';
import type { View } from '../src/adl/index.ts';
import { demoText } from './support/core.ts';
import { expectStageShows, expectText, showFrame, swap } from './support/drag.ts';
import { editorContent, hook, openStudio, pause, stage } from './support/studio.ts';

const IDLE = {
  1: 'ANIM_IDLE_1=',
  2: 'ANIM_IDLE_2=WISP 0,1;TAIL 0,1',
  3: 'ANIM_IDLE_3=HEAD 0,-1;TORSO 0,-1;ARM_FRONT 0,-1;ARM_BACK 0,-1;HELD_ITEM 0,-1;WISP 0,2;TAIL -1,1',
  4: 'ANIM_IDLE_4=HEAD 0,-1;ARM_FRONT 0,-1;ARM_BACK 0,-1;HELD_ITEM 0,-1;WISP 0,1;TAIL -1,0',
};
const IDLE_FRAMES = [IDLE[1], IDLE[2], IDLE[3], IDLE[4]].join('\n');
/** Frame line `line` renumbered as frame n. */
const as = (line: string, n: number) => line.replace(/^ANIM_IDLE_\d+/, `ANIM_IDLE_${n}`);
const idle = (n: number): View => ({ kind: 'animation', animation: 'ANIM_IDLE', frame: n });

const edit = (page: Page) => page.getByRole('toolbar', { name: 'Edit' });
const button = (page: Page, name: string) => edit(page).getByRole('button', { name, exact: true });
const counter = (page: Page) => page.getByLabel('Frame', { exact: true });

async function start(page: Page) {
  const opened = await openStudio(page);
  await pause(page);
  return opened;
}

test('Add frame inserts an empty frame after the one shown and renumbers the later ones; one undo step', async ({ page }) => {
  const { problems } = await start(page);
  await showFrame(page, 'ANIM_IDLE', 2);
  const text = demoText();
  await button(page, 'Add frame').click();
  const want = swap(text, IDLE_FRAMES, [IDLE[1], IDLE[2], 'ANIM_IDLE_3=', as(IDLE[3], 4), as(IDLE[4], 5)].join('\n'));
  await expectText(page, want);
  await expect(counter(page)).toHaveText('3 / 5');
  await expectStageShows(page, want, idle(3));
  await stage(page).focus();
  await page.keyboard.press('Control+z');
  await expectText(page, text);
  expect(problems).toEqual([]);
});

test('Duplicate frame (Ctrl+Alt+D) copies the frame after itself; Delete frame (Ctrl+Alt+X) removes it and renumbers', async ({ page }) => {
  await start(page);
  await showFrame(page, 'ANIM_IDLE', 2);
  const text = demoText();
  await stage(page).focus();
  await page.keyboard.press('Control+Alt+d');
  let want = swap(text, IDLE_FRAMES, [IDLE[1], IDLE[2], as(IDLE[2], 3), as(IDLE[3], 4), as(IDLE[4], 5)].join('\n'));
  await expectText(page, want);
  await expect(counter(page)).toHaveText('3 / 5');
  await expectStageShows(page, want, idle(3));
  // Delete frame 1: every later frame moves down one.
  await showFrame(page, 'ANIM_IDLE', 1);
  await page.keyboard.press('Control+Alt+x');
  want = swap(text, IDLE_FRAMES, [as(IDLE[2], 1), as(IDLE[2], 2), as(IDLE[3], 3), as(IDLE[4], 4)].join('\n'));
  await expectText(page, want);
  await expect(counter(page)).toHaveText('1 / 4');
  await expectStageShows(page, want, idle(1));
  // And with the button, on the last frame.
  await showFrame(page, 'ANIM_IDLE', 4);
  await button(page, 'Delete frame').click();
  want = swap(text, IDLE_FRAMES, [as(IDLE[2], 1), as(IDLE[2], 2), as(IDLE[3], 3)].join('\n'));
  await expectText(page, want);
  await expect(counter(page)).toHaveText('3 / 3');
});

test('Move frame left and right swap the frame numbers in place; the text order stays', async ({ page }) => {
  await start(page);
  await showFrame(page, 'ANIM_IDLE', 3);
  const text = demoText();
  await button(page, 'Move frame left').click();
  const want = swap(text, IDLE_FRAMES, [IDLE[1], as(IDLE[2], 3), as(IDLE[3], 2), IDLE[4]].join('\n'));
  await expectText(page, want);
  await expect(counter(page)).toHaveText('2 / 4');
  await expectStageShows(page, want, idle(2));
  await expect(button(page, 'Move frame left')).toBeEnabled();
  // Ctrl+Alt+. moves it right again, back to the text we started from.
  await stage(page).focus();
  await page.keyboard.press('Control+Alt+.');
  await expectText(page, text);
  await expect(counter(page)).toHaveText('3 / 4');
  // At the ends the buttons are off.
  await showFrame(page, 'ANIM_IDLE', 4);
  await expect(button(page, 'Move frame right')).toBeDisabled();
  await showFrame(page, 'ANIM_IDLE', 1);
  await expect(button(page, 'Move frame left')).toBeDisabled();
});

test('New animation goes on the next free ROW with the first skeleton; Duplicate animation copies every frame', async ({ page }) => {
  await start(page);
  await showFrame(page, 'ANIM_IDLE', 2);
  const text = demoText();
  await button(page, 'New animation').click();
  let want = text + 'ANIM_NEW=DELAY 0.2;ROW 4;SKELETON SKELETON_STAND\nANIM_NEW_1=\n';
  await expectText(page, want);
  await expect(page.getByLabel('Animation', { exact: true }).locator('option:checked')).toHaveText('ANIM_NEW');
  await expectStageShows(page, want, { kind: 'animation', animation: 'ANIM_NEW', frame: 1 });

  await showFrame(page, 'ANIM_IDLE', 2);
  await button(page, 'Duplicate animation').click();
  const copy = ['ANIM_IDLECOPY=DELAY 0.3;ROW 5;SKELETON SKELETON_STAND', ...[IDLE[1], IDLE[2], IDLE[3], IDLE[4]].map((l) => l.replace('ANIM_IDLE_', 'ANIM_IDLECOPY_'))];
  want = swap(want, IDLE[4] + '\n', [IDLE[4], ...copy].join('\n') + '\n');
  await expectText(page, want);
  await expect(page.getByLabel('Animation', { exact: true }).locator('option:checked')).toHaveText('ANIM_IDLECOPY');
  await expect(counter(page)).toHaveText('2 / 4');
  await expectStageShows(page, want, { kind: 'animation', animation: 'ANIM_IDLECOPY', frame: 2 });
});

test('Rename animation… renames its key and every frame key through a labelled dialog; a bad name is explained there', async ({ page }) => {
  await start(page);
  await showFrame(page, 'ANIM_IDLE', 2);
  const text = demoText();
  await button(page, 'Rename animation…').click();
  const dialog = page.getByRole('dialog', { name: 'Rename ANIM_IDLE' });
  await expect(dialog).toBeVisible();
  const name = dialog.getByLabel('New name');
  await expect(name).toBeFocused();
  await expect(name).toHaveValue('ANIM_IDLE');
  // A digit: the game would never find its frames.
  await name.fill('ANIM_IDLE2');
  await page.keyboard.press('Enter');
  await expect(dialog.getByRole('alert')).toContainText('cannot name an animation');
  await expectText(page, text);
  // Escape leaves it.
  await page.keyboard.press('Escape');
  await expect(dialog).toBeHidden();
  await expectText(page, text);
  // With the shortcut from the editor, then Enter. The click is on the frame's own line: a click
  // elsewhere moves the stage to that line's pose, where there is no animation to rename. It is on
  // the line's key: the line is wider than the editor, and in Firefox the editor was scrolled to
  // the lines' ends at the click, where a spot near the line's start is under the gutter.
  await editorContent(page).locator('.cm-line', { hasText: /^ANIM_IDLE_2=/ }).locator('[class*="cm-adl-"]').first().click();
  await expect(counter(page)).toHaveText('2 / 4');
  await page.keyboard.press('Control+Alt+r');
  await expect(name).toBeFocused();
  await name.fill('ANIM_REST');
  await page.keyboard.press('Enter');
  await expect(dialog).toBeHidden();
  const want = text.replace(/^ANIM_IDLE/gm, 'ANIM_REST');
  expect(want.match(/^ANIM_REST/gm)).toHaveLength(5);
  await expectText(page, want);
  await expect(page.getByLabel('Animation', { exact: true }).locator('option:checked')).toHaveText('ANIM_REST');
  await expectStageShows(page, want, { kind: 'animation', animation: 'ANIM_REST', frame: 2 });
});

test('Rename joint… renames it in BODYPARTS, the skeleton and every frame, and says the image file needs renaming too', async ({ page }) => {
  await start(page);
  await showFrame(page, 'ANIM_IDLE', 3);
  const text = demoText();
  await stage(page).focus();
  await page.keyboard.press('Control+Alt+j');
  const dialog = page.getByRole('dialog', { name: 'Rename joint' });
  await dialog.getByLabel('Joint').selectOption('TAIL');
  await expect(dialog.getByLabel('New name')).toHaveValue('TAIL');
  // A name already in use is refused, in the dialog.
  await dialog.getByLabel('New name').fill('head');
  await dialog.getByRole('button', { name: 'Rename' }).click();
  await expect(dialog.getByRole('alert')).toContainText('HEAD is already a joint');
  await dialog.getByLabel('New name').fill('brush');
  await dialog.getByRole('button', { name: 'Rename' }).click();
  await expect(dialog).toBeHidden();
  // Upper case, everywhere it is used: 1 part, 1 skeleton joint, 9 frame pieces.
  expect(text.match(/TAIL/g)).toHaveLength(11);
  const want = text.replace(/TAIL/g, 'BRUSH');
  await expectText(page, want);
  await expect(page.getByRole('status').filter({ hasText: 'kit_brush.tga' })).toContainText('rename the image file too');
  await expectStageShows(page, want, idle(3));
  // One undo step brings every use back.
  await stage(page).focus();
  await page.keyboard.press('Control+z');
  await expectText(page, text);
  expect((await hook(page, 'commands'))).toEqual(expect.arrayContaining(['add-frame', 'duplicate-frame', 'delete-frame', 'move-frame-left', 'move-frame-right', 'new-animation', 'duplicate-animation', 'rename-animation', 'rename-joint']));
});
