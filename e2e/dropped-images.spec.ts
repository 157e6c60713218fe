// An image dropped on a part's row is the user's unsaved work (issue 18.12): opening another
// document keeps it where that document has the part, and asks first, naming it, where it would
// not; the mark that it was dropped is kept with the session.
import type { Page } from '@playwright/test';
import { encodePng } from '../src/adl/index.ts';
import { dropFiles, expect, files, foxText, kitText, partRow, test } from './support/files.ts';
import { hook, openStudio } from './support/studio.ts';

test.use({ reducedMotion: 'reduce' });

function png(shade: number): Uint8Array {
  const w = 12, h = 12, data = new Uint8Array(w * h * 4);
  for (let i = 0; i < data.length; i += 4) data.set([shade, 64, 128, 255], i);
  return encodePng({ width: w, height: h, data });
}

/** The demo with HEAD called SKULL: a document that has no part for an image dropped on HEAD. */
const skullText = (): string => kitText().replace(/\bHEAD\b/g, 'SKULL');

const headPath = async (page: Page): Promise<string | undefined> => (await files(page, 'images')).find((i) => i.part === 'HEAD')?.path;

async function dropOnHead(page: Page) {
  await dropFiles(page, [{ path: 'head.png', bytes: png(200) }], partRow(page, 'HEAD'));
  await expect.poll(() => headPath(page)).toBe('head.png');
}

test('opening a document without the part asks first, naming the dropped image; Cancel keeps everything', async ({ page }) => {
  await openStudio(page);
  await dropOnHead(page);
  const before = await hook(page, 'text');
  await dropFiles(page, [{ path: 'skull.properties', bytes: skullText() }]);
  const dialog = page.getByRole('dialog', { name: 'Discard the dropped image?' });
  await expect(dialog).toContainText('Opening skull.properties discards the image head.png you dropped on HEAD');
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  await expect(dialog).toBeHidden();
  expect(await hook(page, 'text')).toBe(before);
  expect(await headPath(page)).toBe('head.png');
  // Asked again, and this time opened: the image goes with the part.
  await dropFiles(page, [{ path: 'skull.properties', bytes: skullText() }]);
  await dialog.getByRole('button', { name: 'Open anyway' }).click();
  await expect(page.locator('.file-name')).toHaveText('skull.properties');
  expect(await headPath(page)).toBeUndefined();
});

test('a document with the part keeps the dropped image without asking, and it is still guarded afterwards', async ({ page }) => {
  await openStudio(page);
  await dropOnHead(page);
  await dropFiles(page, [{ path: 'fox.properties', bytes: foxText() }]);
  await expect(page.locator('.file-name')).toHaveText('fox.properties');
  await expect(page.getByRole('dialog')).toHaveCount(0);
  expect(await headPath(page)).toBe('head.png');
  await dropFiles(page, [{ path: 'skull.properties', bytes: skullText() }]);
  await expect(page.getByRole('dialog', { name: 'Discard the dropped image?' })).toContainText('head.png you dropped on HEAD');
});

test('the dropped image and its mark are kept with the session: after a reload it is still guarded', async ({ page }) => {
  await openStudio(page);
  await dropOnHead(page);
  await files(page, 'flushAutosave');
  await page.reload();
  await page.waitForFunction(() => (window.__adlStudio?.draws() ?? 0) > 0);
  await expect.poll(() => headPath(page)).toBe('head.png');
  await dropFiles(page, [{ path: 'skull.properties', bytes: skullText() }]);
  await expect(page.getByRole('dialog', { name: 'Discard the dropped image?' })).toContainText('Opening skull.properties discards the image head.png you dropped on HEAD');
});

test('New keeps a dropped image where its template has the part, and names the one it lets go', async ({ page }) => {
  await openStudio(page);
  await dropOnHead(page);
  await dropFiles(page, [{ path: 'tail.png', bytes: png(90) }], partRow(page, 'TAIL'));
  await expect.poll(async () => (await files(page, 'images')).find((i) => i.part === 'TAIL')?.path).toBe('tail.png');
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await expect(page.locator('.file-name')).toHaveText('untitled.properties');
  // The template has HEAD but no TAIL.
  expect(await headPath(page)).toBe('head.png');
  expect((await files(page, 'images')).map((i) => i.part)).toEqual(['HEAD']);
  await expect(page.getByRole('status').filter({ hasText: 'tail.png' })).toContainText('dropped on TAIL, no longer held');
});
