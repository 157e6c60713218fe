// Images are never thrown away (issue 17.2): an image that matches no part is kept under "Unused
// images" in the Parts panel with the reason, matched again when SPRITESHEET, EXTENSION or a part's
// name changes (typing, Rename joint, undo), autosaved, and can be used for a part or added as one.
import type { Page } from '@playwright/test';
import { encodeTga } from '../src/adl/index.ts';
import { dropFiles, files, kitText, partRow, partsPanel } from './support/files.ts';
import { cursorAtEndOf, hook, openStudio, pause, screenshot, stage, stagePixels } from './support/studio.ts';
import { expect, test } from './support/test.ts';

test.use({ reducedMotion: 'reduce' });

/** A solid magenta square: no pixel of the demo has this colour. */
function magenta(size = 6): Uint8Array {
  const data = new Uint8Array(size * size * 4);
  for (let i = 0; i < data.length; i += 4) data.set([255, 0, 255, 255], i);
  return encodeTga({ width: size, height: size, data });
}

const unusedList = (page: Page) => partsPanel(page).getByRole('list', { name: 'Unused images' });
const unusedRow = (page: Page, name: string) => unusedList(page).getByRole('listitem').filter({ hasText: name });

/** Magenta pixels on the stage, from a real screenshot (file messages float over the stage: dismissed first). */
async function magentaOnStage(page: Page): Promise<number> {
  const dismiss = page.getByRole('log', { name: 'File messages' }).getByRole('button', { name: 'Dismiss message' });
  // At once, in the page: a good-news message may go by itself between a count and a click.
  await dismiss.evaluateAll((buttons) => { for (const b of buttons) (b as HTMLButtonElement).click(); });
  const px = stagePixels(await screenshot(page));
  let n = 0;
  for (let i = 0; i < px.length; i += 3) if (px[i]! > 240 && px[i + 1]! < 20 && px[i + 2]! > 240) n++;
  return n;
}

async function start(page: Page) {
  const opened = await openStudio(page);
  await pause(page);
  return opened;
}

/** The text is `text`, kit_wing.tga is no longer unused: WING has it, and the stage shows it. */
async function expectWingUsed(page: Page, text: string) {
  await expect.poll(() => hook(page, 'text')).toBe(text);
  await expect(unusedList(page).getByRole('listitem')).toHaveCount(0);
  await expect(partRow(page, 'WING').locator('.part-status')).toHaveText('loaded');
  await expect.poll(() => magentaOnStage(page)).toBeGreaterThan(20);
}

/** Undo on the stage gives back `text`, and kit_wing.tga is unused again, with its reason. */
async function undoToKept(page: Page, text: string) {
  await stage(page).focus();
  await page.keyboard.press('Control+z');
  await expect.poll(() => hook(page, 'text')).toBe(text);
  await expect(unusedRow(page, 'kit_wing.tga')).toContainText('no part named WING in BODYPARTS');
  await expect.poll(() => magentaOnStage(page)).toBe(0);
}

test('an image that matches no part is kept with its reason; Rename joint gives it to the part, undo takes it back to the list, a reload keeps it', { tag: '@display' }, async ({ page }) => {
  await start(page);
  const text = kitText();
  await dropFiles(page, [{ path: 'kit_wing.tga', bytes: magenta() }]);
  await expect(page.getByRole('status').filter({ hasText: 'The image was not used' })).toContainText('kept under Unused images in the Parts panel');
  const row = unusedRow(page, 'kit_wing.tga');
  await expect(row).toContainText('no part named WING in BODYPARTS');
  expect(await files(page, 'unused')).toEqual([{ name: 'kit_wing.tga', width: 6, height: 6 }]);
  expect(await magentaOnStage(page)).toBe(0);

  // TAIL renamed to WING everywhere: the game now looks for kit_wing.tga, and the stage shows it.
  await stage(page).focus();
  await page.keyboard.press('Control+Alt+j');
  const dialog = page.getByRole('dialog', { name: 'Rename joint' });
  await dialog.getByLabel('Joint').selectOption('TAIL');
  await dialog.getByLabel('New name').fill('WING');
  await dialog.getByRole('button', { name: 'Rename' }).click();
  await expectWingUsed(page, text.replace(/TAIL/g, 'WING'));

  // Undo: TAIL is back with the demo's image, and the file is unused again, with its reason.
  await undoToKept(page, text);

  // Autosaved with the session: after a reload it is still listed, and still matched again.
  await files(page, 'flushAutosave');
  await page.reload();
  await page.waitForFunction(() => (window.__adlStudio?.draws() ?? 0) > 0);
  await expect(unusedRow(page, 'kit_wing.tga')).toContainText('no part named WING in BODYPARTS');
  await stage(page).focus();
  await page.keyboard.press('Control+Shift+z');
  await expect.poll(() => hook(page, 'text')).toBe(text.replace(/TAIL/g, 'WING'));
  await expect(unusedList(page).getByRole('listitem')).toHaveCount(0);
  await expect(partRow(page, 'WING').locator('.part-status')).toHaveText('loaded');
});

test('typing a new SPRITESHEET matches a kept image at once', { tag: '@display' }, async ({ page }) => {
  await start(page);
  await dropFiles(page, [{ path: 'bob_head.tga', bytes: magenta(8) }]);
  await expect(unusedRow(page, 'bob_head.tga')).toContainText('HEAD expects kit_head.tga');
  await cursorAtEndOf(page, 'SPRITESHEET=demo/kit/kit_');
  for (let i = 0; i < 4; i++) await page.keyboard.press('Backspace');
  await page.keyboard.type('bob_');
  await expect.poll(() => hook(page, 'text')).toContain('SPRITESHEET=demo/kit/bob_\n');
  await expect(unusedList(page).getByRole('listitem')).toHaveCount(0);
  await expect(partRow(page, 'HEAD').locator('.part-status')).toHaveText('loaded');
  await expect.poll(async () => (await files(page, 'images')).find((i) => i.part === 'HEAD')?.path).toBe('bob_head.tga');
  await expect.poll(() => magentaOnStage(page)).toBeGreaterThan(40);
});

test('Add as a new part writes BODYPARTS and every skeleton as one undo step, and the part shows the image', { tag: '@display' }, async ({ page }) => {
  await start(page);
  const text = kitText();
  await dropFiles(page, [{ path: 'kit_wing.tga', bytes: magenta() }]);
  await unusedRow(page, 'kit_wing.tga').getByRole('button', { name: 'Add as a new part' }).click();
  // Its own line at the end of BODYPARTS (anchor bottom centre of the 6 × 6 image), and first in the
  // skeleton (painted on top), 8 px right of the right-most joint (WISP 13), on the ground.
  const want = text
    .replace('          WISP 3,3\n', '          WISP 3,3;\\\n          WING 3,5\n')
    .replace('SKELETON_STAND=WISP 13,24;\\\n', 'SKELETON_STAND=WING 21,0;\\\n               WISP 13,24;\\\n');
  await expectWingUsed(page, want);
  // One undo step takes it all out; the image is listed again.
  await undoToKept(page, text);
});

test('Use for part … shows the image on the chosen part and says the file needs the name the game looks for', { tag: '@display' }, async ({ page }) => {
  await start(page);
  await dropFiles(page, [{ path: 'bob_head.tga', bytes: magenta(8) }]);
  await unusedRow(page, 'bob_head.tga').getByRole('button', { name: 'Use for part …' }).click();
  const dialog = page.getByRole('dialog', { name: 'Use bob_head.tga for which part?' });
  await expect(dialog).toContainText('rename the file when you copy it to the game');
  await dialog.getByRole('button', { name: /^HEAD the game opens kit_head\.tga/ }).click();
  await expect(dialog).toBeHidden();
  await expect(unusedList(page).getByRole('listitem')).toHaveCount(0);
  await expect(partRow(page, 'HEAD').locator('.part-note')).toHaveText('the game looks for kit_head.tga; rename the file when you copy it to the game');
  await expect.poll(() => magentaOnStage(page)).toBeGreaterThan(40);
  expect((await files(page, 'images')).find((i) => i.part === 'HEAD')).toMatchObject({ path: 'bob_head.tga', state: 'loaded' });
});

test('Remove takes a kept image out of the session; images that cannot be read are not kept', async ({ page }) => {
  await start(page);
  await dropFiles(page, [{ path: 'stray.tga', bytes: magenta() }, { path: 'broken.tga', bytes: magenta().subarray(0, 20) }]);
  await expect(unusedRow(page, 'stray.tga')).toContainText('no body part uses this file name; the game looks for names such as kit_head.tga');
  await expect(page.getByRole('alert').filter({ hasText: 'No image was used' })).toContainText('broken.tga: not kept:');
  await expect(unusedList(page).getByRole('listitem')).toHaveCount(1);
  await unusedRow(page, 'stray.tga').getByRole('button', { name: 'Remove stray.tga' }).click();
  await expect(unusedList(page)).toBeHidden();
  expect(await files(page, 'unused')).toEqual([]);
});
