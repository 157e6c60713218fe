// A session too big to restore must not crash the tab at every start: decoded images have a total
// budget (an image that would pass it is refused, naming the budget), and a restore that never
// finished is marked, so the next start opens the text without the images and offers them. The
// budget is lowered for the test through window.__adlImageBudget; the code path is production's.
import type { Dialog, Page } from '@playwright/test';
import { encodePng } from '../src/adl/index.ts';
import { dropFiles, expect, files, partRow, test } from './support/files.ts';
import { editorContent, hook, openStudio } from './support/studio.ts';

test.use({ reducedMotion: 'reduce' });
test.beforeEach(() => test.slow());

/** A w × h PNG of one opaque colour: a part image of a known decoded size (w × h × 4 bytes). */
function png(w: number, h: number, shade: number): Uint8Array {
  const data = new Uint8Array(w * h * 4);
  for (let i = 0; i < data.length; i += 4) data.set([shade, 64, 128, 255], i);
  return encodePng({ width: w, height: h, data });
}

const MiB = 1024 * 1024;

async function lowBudget(page: Page, bytes: number): Promise<void> {
  await page.addInitScript((b) => { (window as unknown as { __adlImageBudget: number }).__adlImageBudget = b; }, bytes);
}

const loaded = async (page: Page, part: string): Promise<boolean> => (await files(page, 'images')).some((i) => i.part === part && i.state === 'loaded');

test('an image that would pass the decoded-image budget is refused, and the message names the budget', async ({ page }) => {
  await lowBudget(page, 2.5 * MiB);
  await openStudio(page);
  // 512 × 512 decodes to 1 MiB: two fit in 2.5 MiB, a third does not.
  await dropFiles(page, [{ path: 'big_head.png', bytes: png(512, 512, 10) }], partRow(page, 'HEAD'));
  await expect.poll(() => loaded(page, 'HEAD')).toBe(true);
  await dropFiles(page, [{ path: 'big_torso.png', bytes: png(512, 512, 20) }], partRow(page, 'TORSO'));
  await expect.poll(() => loaded(page, 'TORSO')).toBe(true);
  await dropFiles(page, [{ path: 'big_tail.png', bytes: png(512, 512, 30) }], partRow(page, 'TAIL'));
  const refusal = page.getByRole('alert').filter({ hasText: 'big_tail.png was not used for TAIL' });
  await expect(refusal).toContainText('2.5 MiB budget for decoded images');
  expect(await loaded(page, 'TAIL')).toBe(false);
  // Replacing an image lets the old one go: it does not count against the new one.
  await dropFiles(page, [{ path: 'other_head.png', bytes: png(512, 512, 40) }], partRow(page, 'HEAD'));
  await expect.poll(async () => (await files(page, 'images')).find((i) => i.part === 'HEAD')?.path).toBe('other_head.png');
});

test('the same budget applies when a session is restored: the image past it is not decoded', async ({ page }) => {
  await openStudio(page);
  await dropFiles(page, [{ path: 'big_head.png', bytes: png(512, 512, 10) }], partRow(page, 'HEAD'));
  await dropFiles(page, [{ path: 'big_torso.png', bytes: png(512, 512, 20) }], partRow(page, 'TORSO'));
  await expect.poll(() => loaded(page, 'TORSO')).toBe(true);
  await files(page, 'flushAutosave');
  await lowBudget(page, 1.5 * MiB);
  page.on('dialog', (d: Dialog) => void d.accept());
  await page.reload();
  await page.waitForFunction(() => (window.__adlStudio?.draws() ?? 0) > 0);
  await expect.poll(async () => (await files(page, 'images')).map((i) => `${i.part}:${i.state}`).sort()).toEqual(['HEAD:loaded', 'TORSO:unreadable']);
  expect((await files(page, 'images')).find((i) => i.part === 'TORSO')?.error).toContain('1.5 MiB budget for decoded images');
});

test('a restore that never finished: the next start opens the text without the images and offers them', async ({ page }) => {
  await openStudio(page);
  await dropFiles(page, [{ path: 'big_head.png', bytes: png(256, 256, 10) }], partRow(page, 'HEAD'));
  await expect.poll(() => loaded(page, 'HEAD')).toBe(true);
  await editorContent(page).click();
  await page.keyboard.press('Control+End');
  await page.keyboard.type('\n# typed before the crash');
  await expect.poll(() => hook(page, 'text')).toContain('# typed before the crash');
  await files(page, 'flushAutosave');
  const text = await hook(page, 'text');
  // As a tab that died while decoding would leave it: the mark set, never cleared.
  const mark = () => page.evaluate(() => localStorage.getItem('adl-studio-restoring'));
  const own = await page.evaluate(() => `tab:${sessionStorage.getItem('adl-studio-tab')}`);
  expect(await mark()).toBeNull();
  await page.evaluate((k) => localStorage.setItem('adl-studio-restoring', k), own);
  page.on('dialog', (d: Dialog) => void d.accept());
  await page.reload();
  await page.waitForFunction(() => (window.__adlStudio?.draws() ?? 0) > 0);

  const offer = page.locator('.file-notice', { hasText: 'The last start did not finish restoring this session' });
  await expect(offer).toBeVisible();
  expect(await hook(page, 'text')).toBe(text);
  expect(await loaded(page, 'HEAD')).toBe(false);
  // Undecided, the images stay in the session: a reload meanwhile loses nothing.
  await offer.getByRole('button', { name: 'Open without images' }).click();
  await expect(offer).toHaveCount(0);
  expect(await hook(page, 'text')).toBe(text);
  expect(await loaded(page, 'HEAD')).toBe(false);
  expect(await mark()).toBeNull();
  await files(page, 'flushAutosave');
  await page.reload();
  await page.waitForFunction(() => (window.__adlStudio?.draws() ?? 0) > 0);
  await expect(page.locator('.file-notice', { hasText: 'The last start did not finish' })).toHaveCount(0);
  expect(await hook(page, 'text')).toBe(text);
});

test('after a failed restore, Restore the images brings them back and clears the mark', async ({ page }) => {
  await openStudio(page);
  await dropFiles(page, [{ path: 'big_head.png', bytes: png(256, 256, 10) }], partRow(page, 'HEAD'));
  await expect.poll(() => loaded(page, 'HEAD')).toBe(true);
  await files(page, 'flushAutosave');
  await page.evaluate(() => localStorage.setItem('adl-studio-restoring', `tab:${sessionStorage.getItem('adl-studio-tab')}`));
  await page.reload();
  await page.waitForFunction(() => (window.__adlStudio?.draws() ?? 0) > 0);
  const offer = page.locator('.file-notice', { hasText: 'The last start did not finish restoring this session' });
  await offer.getByRole('button', { name: 'Restore the images' }).click();
  await expect.poll(() => loaded(page, 'HEAD')).toBe(true);
  await expect.poll(() => page.evaluate(() => localStorage.getItem('adl-studio-restoring'))).toBeNull();
});
