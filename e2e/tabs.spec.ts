// Never lose work in the browser: each tab keeps its own session (a second tab knows the first is
// open and says so, and never offers its live work as abandoned), the last keystroke survives a
// reload, a navigation or a closed tab, and with storage full the newest edits are kept apart and
// offered back on reopen.
import type { Dialog, Page } from '@playwright/test';
import { expect, files, test } from './support/files.ts';
import { editorContent, hook, openStudio } from './support/studio.ts';

test.use({ reducedMotion: 'reduce' });
// Several pages, reloads and closes each: three times the usual time on a loaded machine.
test.beforeEach(() => test.slow());

async function typeAtEnd(page: Page, text: string): Promise<void> {
  await editorContent(page).click();
  await page.keyboard.press('Control+End');
  await page.keyboard.type(text);
  await expect.poll(() => hook(page, 'text')).toContain(text.trim());
}

const ready = (page: Page) => page.waitForFunction(() => (window.__adlStudio?.draws() ?? 0) > 0 && window.__adlStudio?.frame() !== null);

const accepting = new WeakSet<Page>();

/** Leaving with unsaved work asks first; these tests always say yes. */
function acceptLeaving(page: Page): void {
  if (accepting.has(page)) return;
  accepting.add(page);
  page.on('dialog', (d: Dialog) => void d.accept());
}

async function reload(page: Page): Promise<void> {
  acceptLeaving(page);
  await page.reload();
  await ready(page);
}

const offer = (page: Page) => page.locator('.file-notice', { hasText: 'Unsaved work from' });

test('two tabs keep their own sessions: each reload brings back its own text, and each tab says the other is open', async ({ page: a, context }) => {
  await openStudio(a);
  await typeAtEnd(a, '\n# typed in A');
  await files(a, 'flushAutosave');

  const b = await context.newPage();
  await openStudio(b);
  // A's live work is not offered as abandoned; B says A is open.
  await expect(b.locator('.file-notice', { hasText: 'ADL Studio is open in another tab' })).toContainText('kit.properties');
  await expect(offer(b)).toHaveCount(0);
  expect(await hook(b, 'text')).not.toContain('# typed in A');
  // And A, open first, is told of B (BroadcastChannel), naming B's file.
  await expect(a.locator('.file-notice', { hasText: 'ADL Studio is also open in another tab' })).toContainText('kit.properties');

  await typeAtEnd(b, '\n# typed in B');
  await typeAtEnd(a, '\n# A again');
  await files(b, 'flushAutosave');
  await files(a, 'flushAutosave');

  await reload(a);
  const textA = await hook(a, 'text');
  expect(textA).toContain('# typed in A');
  expect(textA).toContain('# A again');
  expect(textA).not.toContain('# typed in B');
  await reload(b);
  const textB = await hook(b, 'text');
  expect(textB).toContain('# typed in B');
  expect(textB).not.toContain('# typed in A');
  await expect(offer(a)).toHaveCount(0);
  await expect(offer(b)).toHaveCount(0);

  // A closed tab's work is offered to the next new tab; the open tab's is not.
  await a.close();
  const c = await context.newPage();
  await openStudio(c);
  await expect(offer(c)).toHaveCount(1);
  await expect(offer(c).locator('li')).toHaveCount(1);
  await offer(c).getByRole('button', { name: 'Restore previous session' }).click();
  await expect.poll(() => hook(c, 'text')).toBe(textA);
  // B is untouched and still brings back its own text.
  await reload(b);
  expect(await hook(b, 'text')).toBe(textB);
});

test('several closed tabs: each one\'s work is listed, and the one chosen is restored', async ({ page: a, context }) => {
  await openStudio(a);
  await typeAtEnd(a, '\n# first tab');
  const b = await context.newPage();
  await openStudio(b);
  await typeAtEnd(b, '\n# second tab');
  for (const p of [a, b]) {
    await files(p, 'flushAutosave');
    await p.close();
  }
  const c = await context.newPage();
  await openStudio(c);
  await expect(offer(c)).toContainText('Unsaved work from 2 earlier visits');
  await expect(offer(c).locator('li')).toHaveCount(2);
  await offer(c).getByRole('button', { name: 'Restore previous session' }).click();
  const dialog = c.getByRole('dialog', { name: 'Restore which session?' });
  await expect(dialog.locator('.dialog-choice')).toHaveCount(2);
  // Newest first: the second tab was written last.
  await dialog.locator('.dialog-choice').nth(1).click();
  await expect.poll(() => hook(c, 'text')).toContain('# first tab');
  expect(await hook(c, 'text')).not.toContain('# second tab');
  // The other one is still kept, and offered to the next new tab.
  await files(c, 'flushAutosave');
  const d = await context.newPage();
  await openStudio(d);
  await expect(offer(d).locator('li')).toHaveCount(1);
  await offer(d).getByRole('button', { name: 'Restore previous session' }).click();
  await expect.poll(() => hook(d, 'text')).toContain('# second tab');
});

test('the last keystroke survives a reload right after it (3 runs)', async ({ page }) => {
  await openStudio(page);
  acceptLeaving(page);
  for (let run = 1; run <= 3; run++) {
    await editorContent(page).click();
    await page.keyboard.press('Control+End');
    await page.keyboard.type(`\n# run ${run}`);
    // No wait for the autosave: the reload comes at once.
    await page.reload();
    await ready(page);
    expect(await hook(page, 'text')).toContain(`# run ${run}`);
  }
});

test('the last keystroke survives navigating away and back, and closing the tab', async ({ page, context }) => {
  await openStudio(page);
  acceptLeaving(page);
  await editorContent(page).click();
  await page.keyboard.press('Control+End');
  await page.keyboard.type('\n# before leaving');
  await page.goto('about:blank');
  await page.goto('./');
  await ready(page);
  expect(await hook(page, 'text')).toContain('# before leaving');

  await editorContent(page).click();
  await page.keyboard.press('Control+End');
  await page.keyboard.type('\n# before closing');
  await page.close({ runBeforeUnload: false });
  const next = await context.newPage();
  await openStudio(next);
  await offer(next).getByRole('button', { name: 'Restore previous session' }).click();
  await expect.poll(() => hook(next, 'text')).toContain('# before closing');
});

/** IndexedDB refuses every write while the page's `__full` is set, as a full quota does. */
async function fillableStorage(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const put = IDBObjectStore.prototype.put;
    IDBObjectStore.prototype.put = function (...args: Parameters<typeof put>) {
      if ((window as unknown as { __full?: boolean }).__full) throw new DOMException('full', 'QuotaExceededError');
      return put.apply(this, args);
    };
  });
}

test('storage full: on reopen the user is told the latest edits were not saved, and they are offered back', async ({ page, context }) => {
  await fillableStorage(page);
  await openStudio(page);
  await typeAtEnd(page, '\n# saved before');
  await files(page, 'flushAutosave');
  await page.evaluate(() => { (window as unknown as { __full: boolean }).__full = true; });
  await typeAtEnd(page, '\n# after the quota');
  await expect(page.getByRole('alert')).toContainText('Autosave failed: the browser\'s storage for this page is full');
  await typeAtEnd(page, '\n# newest');
  const text = await hook(page, 'text');
  await page.close({ runBeforeUnload: false });

  const next = await context.newPage();
  await openStudio(next);
  await expect(offer(next)).toContainText('The latest edits were not in the saved session');
  await offer(next).getByRole('button', { name: 'Restore previous session' }).click();
  await expect.poll(() => hook(next, 'text')).toBe(text);
  // Once written to its own record, the kept-apart copy is gone: the next tab is offered nothing.
  await files(next, 'flushAutosave');
  const third = await context.newPage();
  await openStudio(third);
  await expect(third.locator('.file-notice', { hasText: 'ADL Studio is open in another tab' })).toBeVisible();
  await expect(offer(third)).toHaveCount(0);
});

test('storage full, then a reload of the same tab: the newest text is back and the notice says why', async ({ page }) => {
  await fillableStorage(page);
  await openStudio(page);
  await page.evaluate(() => { (window as unknown as { __full: boolean }).__full = true; });
  await typeAtEnd(page, '\n# only in the fallback');
  await expect(page.getByRole('alert')).toContainText('storage for this page is full');
  await reload(page);
  expect(await hook(page, 'text')).toContain('# only in the fallback');
  await expect(page.locator('.file-notice', { hasText: 'The latest edits were not in the saved session' })).toBeVisible();
});
