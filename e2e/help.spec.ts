// Help: `?` and the Help button open the "Keyboard and mouse" sheet, built from the command
// registry (so each key it lists does what it says) with the stage's mouse gestures; the demo's
// first-visit tip goes for good with one click.
import { expect, test, type Page } from './support/test.ts';
import { frameCounter, hook, openStudio, pause, stage } from './support/studio.ts';

const sheet = (page: Page) => page.getByRole('dialog', { name: 'Keyboard and mouse' });
/** The text the sheet gives for a key, e.g. "." → "Next frame". */
const does = (page: Page, keys: string) => sheet(page).getByRole('row').filter({ has: page.getByRole('rowheader', { name: keys, exact: true }) }).getByRole('cell');

test('? opens the Keyboard and mouse sheet; what it lists for a key is what the key does', async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  await stage(page).click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('?');
  await expect(sheet(page)).toBeVisible();
  // Keys from the registry, stage gestures and the edit shortcuts are all there.
  await expect(does(page, 'Space')).toHaveText('Play / Pause (stage focused)');
  await expect(does(page, 'Ctrl+Alt+N')).toHaveText('Add frame');
  await expect(does(page, 'Ctrl+Z')).toHaveText('Undo');
  await expect(does(page, 'Alt+drag a part')).toHaveText("Move the part's image against its joint (its BODYPARTS anchor)");
  await expect(does(page, 'Mouse wheel')).toHaveText('Zoom at the pointer');
  await expect(does(page, 'Hold Shift')).toContainText('whole body');
  await expect(does(page, '?')).toHaveText('Keyboard and mouse (this sheet)');
  // Every command the app has a key for is in it, once. The row headers are read inside the sheet
  // itself: Firefox 153's content process crashes when a locator scoped by a name from
  // aria-labelledby (the sheet's) lists its matches (allTextContents, evaluateAll).
  const listed = await sheet(page).evaluate((d) => [...d.querySelectorAll('th[scope="row"]')].map((th) => th.textContent ?? ''));
  await expect(sheet(page).getByRole('rowheader')).toHaveCount(listed.length);
  expect(new Set(listed).size).toBe(listed.length);
  expect(listed.length).toBeGreaterThan(20);

  // The sheet says "." is "Next frame": pressing it on the stage does that.
  const nextKey = (await sheet(page).getByRole('row').filter({ hasText: /^.*Next frame$/ }).getByRole('rowheader').textContent())!;
  await page.keyboard.press('Escape');
  await expect(sheet(page)).toBeHidden();
  await expect(stage(page)).toBeFocused();
  const before = await frameCounter(page).textContent();
  await page.keyboard.press(nextKey);
  await expect(frameCounter(page)).not.toHaveText(before!);
  expect(nextKey).toBe('.');

  // The Help button opens it too, and Close gives the focus back.
  const help = page.getByRole('button', { name: 'Help', exact: true });
  await help.click();
  await expect(sheet(page)).toBeVisible();
  await sheet(page).getByRole('button', { name: 'Close' }).click();
  await expect(sheet(page)).toBeHidden();
  await expect(help).toBeFocused();
  expect((await hook(page, 'commands')).includes('help')).toBe(true);
  expect(problems).toEqual([]);
});

test('? typed in the text is a character, not the sheet', async ({ page }) => {
  await openStudio(page);
  await page.getByRole('region', { name: 'ADL source' }).locator('.cm-line').first().click();
  await page.keyboard.press('End');
  await page.keyboard.type('?');
  await expect(sheet(page)).toBeHidden();
  expect((await hook(page, 'text')).split('\n')[0]!.endsWith('?')).toBe(true);
});

test('the demo shows a first-visit tip; one click on Got it dismisses it for good', async ({ page }) => {
  const { problems } = await openStudio(page);
  const tip = page.getByRole('note', { name: 'Tip' });
  await expect(tip).toBeVisible();
  await expect(tip).toContainText('Alt+drag its anchor');
  await tip.getByRole('button', { name: 'Got it' }).click();
  await expect(tip).toHaveCount(0);
  await page.reload();
  await page.waitForFunction(() => (window.__adlStudio?.draws() ?? 0) > 0);
  await expect(page.getByRole('button', { name: 'Help', exact: true })).toBeVisible();
  await expect(page.getByRole('note', { name: 'Tip' })).toHaveCount(0);
  expect(problems).toEqual([]);
});
