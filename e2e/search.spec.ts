// Search is loaded on first use: Ctrl+F opens it (a chunk fetched then, not at start).
import { expect, test } from './support/test.ts';
import { editorContent, openStudio, pause } from './support/studio.ts';

test('Ctrl+F opens the search panel, loaded on demand', async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  await editorContent(page).locator('.cm-line').first().click();
  await page.keyboard.press('Control+f');
  const field = page.getByRole('region', { name: 'ADL source' }).locator('.cm-search input[name="search"]');
  await expect(field).toBeFocused();
  await field.fill('SKELETON_STAND');
  await page.keyboard.press('Enter');
  await expect(editorContent(page).locator('.cm-searchMatch').first()).toBeVisible();
  expect(problems).toEqual([]);
});
