// The autosaved session: every change reaches IndexedDB within half a second; a reload restores
// text, images, undo history, what is on stage and the zoom; a new tab restores a saved document
// and offers unsaved work back; storage that is full or missing is reported and editing goes on.
import type { Page } from './support/test.ts';
import { dropTree, expect, files, foxText, kitImages, lastNotice, partRow, test } from './support/files.ts';
import { dragPixels, expectText, pixelOf, swap } from './support/drag.ts';
import { demoText } from './support/core.ts';
import { editorContent, framePixelOnPage, hook, openStudio, pause, pickAnimation, setZoom } from './support/studio.ts';

// The demo does not start playing: less drawing, steadier timing on slow machines.
test.use({ reducedMotion: 'reduce' });

async function typeAtEnd(page: Page, text: string): Promise<void> {
  await editorContent(page).click();
  await page.keyboard.press('Control+End');
  await page.keyboard.type(text);
}

/** Reloads; the page asks before leaving unsaved work, and the test says yes. */
async function reload(page: Page): Promise<void> {
  const accept = (d: import('./support/test.ts').Dialog) => void d.accept();
  page.on('dialog', accept);
  await page.reload();
  await page.waitForFunction(() => (window.__adlStudio?.draws() ?? 0) > 0 && window.__adlStudio?.frame() !== null);
  page.off('dialog', accept);
}

/** Presses key (undo or redo) until the text is want; fails if 30 presses do not get there. */
async function undoUntil(page: Page, key: string, want: string): Promise<void> {
  for (let i = 0; i < 30; i++) {
    if ((await hook(page, 'text')) === want) return;
    await page.keyboard.press(key);
  }
  expect(await hook(page, 'text')).toBe(want);
}

async function openFox(page: Page): Promise<void> {
  await dropTree(page, [{ path: 'fox/fox.properties', bytes: foxText() }, ...kitImages('fox_', 'fox/sprites/fox/')]);
  await expect(page.locator('.file-name')).toHaveText('fox.properties');
  await expect(partRow(page, 'TAIL').locator('.part-status')).toHaveText('loaded');
}

async function noPickers(page: Page): Promise<void> {
  await page.addInitScript(() => {
    // Window's methods live on the window itself (a [Global] interface), not on its prototype.
    for (const name of ['showOpenFilePicker', 'showSaveFilePicker']) delete (window as unknown as Record<string, unknown>)[name];
  });
}

test('every change is autosaved within half a second', async ({ page }) => {
  await openStudio(page);
  const before = (await files(page, 'autosave')).saves;
  await typeAtEnd(page, '\n# a');
  const t0 = Date.now();
  await expect.poll(async () => (await files(page, 'autosave')).saves, { intervals: [25] }).toBeGreaterThan(before);
  // The autosaver writes at most 0.5 s after the change; the rest is the write itself and polling.
  expect(Date.now() - t0).toBeLessThan(1000);
  expect((await files(page, 'autosave')).failures).toBe(0);
});

test('a drag is written when the button is released, not while it is held, and a reload brings it back', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await setZoom(page, 6);
  await pickAnimation(page, 'Rest pose: SKELETON_STAND');
  const text = demoText();
  const from = pixelOf(text, { kind: 'skeleton', skeleton: 'SKELETON_STAND' }, 'HEAD');
  // Settle: whatever the opening scheduled is written first.
  await expect.poll(async () => (await files(page, 'autosave')).pending, { intervals: [50] }).toBe(false);
  const before = (await files(page, 'autosave')).saves;
  await dragPixels(page, from, [from[0] + 1, from[1]], { release: false });
  await expectText(page, swap(text, 'HEAD 0,17', 'HEAD 1,17'));
  // Held for well over the half second autosave otherwise takes, moving now and then.
  for (let i = 2; i <= 4; i++) {
    await page.waitForTimeout(400);
    const p = await framePixelOnPage(page, from[0] + i, from[1]);
    await page.mouse.move(p.x, p.y);
  }
  await expectText(page, swap(text, 'HEAD 0,17', 'HEAD 4,17'));
  expect((await files(page, 'autosave')).saves).toBe(before);
  await page.mouse.up();
  await expect.poll(async () => (await files(page, 'autosave')).saves, { intervals: [25] }).toBeGreaterThan(before);
  await reload(page);
  expect(await hook(page, 'text')).toBe(swap(text, 'HEAD 0,17', 'HEAD 4,17'));
});

test('a reload restores text, images, undo history and view exactly, unsaved work included', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await openFox(page);
  await typeAtEnd(page, '\n# first');
  await typeAtEnd(page, '\n# second');
  await pickAnimation(page, 'ANIM_WALK');
  await page.getByRole('button', { name: 'Next frame' }).click();
  await page.getByRole('button', { name: 'Next frame' }).click();
  await setZoom(page, 3);
  const text = await hook(page, 'text');
  const ui = await hook(page, 'ui');
  const frame = (await hook(page, 'frame'))!.data.join();
  await files(page, 'flushAutosave');

  await reload(page);
  await expect(page.locator('.file-name')).toHaveText('fox.properties');
  expect(await hook(page, 'text')).toBe(text);
  // Still not saved to a file, and still said so.
  await expect(page.locator('.unsaved-mark')).toBeVisible();
  await expect(page.locator('.file-notice', { hasText: 'Unsaved work from an earlier visit' })).toHaveCount(0);
  const after = await hook(page, 'ui');
  expect(after.picked).toEqual({ kind: 'animation', animation: 'ANIM_WALK', frame: 3 });
  expect(after.picked).toEqual(ui.picked);
  expect(after.camera).toEqual(ui.camera);
  expect(after.playing).toBe(false);
  expect((await hook(page, 'frame'))!.data.join()).toBe(frame);
  await expect(partRow(page, 'TAIL').locator('.part-status')).toHaveText('loaded');
  expect((await files(page, 'images')).length).toBe(9);
  // Undo history came back too: undo walks back through the typing to the file as opened, redo forward again.
  await editorContent(page).click();
  await undoUntil(page, 'Control+z', foxText());
  await undoUntil(page, 'Control+y', text);
});

test('a document saved to a file comes back silently in a new tab', async ({ page, context }) => {
  await noPickers(page);
  await openStudio(page);
  await openFox(page);
  await typeAtEnd(page, '\n# saved');
  const download = page.waitForEvent('download');
  await page.keyboard.press('Control+s');
  await download;
  const text = await hook(page, 'text');
  await files(page, 'flushAutosave');
  await page.close();

  const again = await context.newPage();
  await openStudio(again);
  await expect(again.locator('.file-name')).toHaveText('fox.properties');
  expect(await hook(again, 'text')).toBe(text);
  await expect(again.locator('.unsaved-mark')).toBeHidden();
  await expect(again.locator('.file-notice', { hasText: 'Unsaved work from an earlier visit' })).toHaveCount(0);
  await expect(partRow(again, 'HEAD').locator('.part-status')).toHaveText('loaded');
});

/** Closes the tab (as a crash or a closed window would end it) and opens the app in a new one. */
async function reopen(page: Page): Promise<Page> {
  await files(page, 'flushAutosave');
  const context = page.context();
  await page.close();
  const next = await context.newPage();
  await openStudio(next);
  return next;
}

test('work never saved to a file, left in a closed tab, is offered back with Restore previous session', async ({ page: first }) => {
  await openStudio(first);
  await openFox(first);
  await typeAtEnd(first, '\n# unsaved work');
  const text = await hook(first, 'text');
  const page = await reopen(first);
  // The page opens fresh (the demo) and offers the unsaved work back.
  await expect(page.locator('.file-name')).toHaveText('kit.properties');
  const offer = page.locator('.file-notice', { hasText: 'Unsaved work from an earlier visit' });
  await expect(offer).toContainText('fox.properties');
  await offer.getByRole('button', { name: 'Restore previous session' }).click();
  await expect(page.locator('.file-name')).toHaveText('fox.properties');
  expect(await hook(page, 'text')).toBe(text);
  await expect(page.locator('.unsaved-mark')).toBeVisible();
  await expect(partRow(page, 'HEAD').locator('.part-status')).toHaveText('loaded');
  await expect(lastNotice(page)).toContainText('Restored fox.properties');
  await editorContent(page).click();
  await undoUntil(page, 'Control+z', foxText());
});

test('declining the previous session keeps it aside and starts fresh', async ({ page: first }) => {
  await openStudio(first);
  await typeAtEnd(first, '\n# draft');
  const page = await reopen(first);
  const offer = page.locator('.file-notice', { hasText: 'Unsaved work from an earlier visit' });
  await offer.getByRole('button', { name: 'Start fresh' }).click();
  await expect(offer).toHaveCount(0);
  expect(await hook(page, 'text')).not.toContain('# draft');
  // The declined work was copied aside before anything could overwrite it.
  const kept = await page.evaluate(() => new Promise<string | null>((resolve) => {
    const req = indexedDB.open('adl-studio');
    req.onsuccess = () => {
      const get = req.result.transaction('sessions').objectStore('sessions').get('previous');
      get.onsuccess = () => resolve((get.result as { text?: string } | undefined)?.text ?? null);
    };
  }));
  expect(kept).toContain('# draft');
});

test('storage unavailable: says so, and editing goes on', async ({ page }) => {
  await page.addInitScript(() => {
    Object.defineProperty(window, 'indexedDB', { get: () => undefined, configurable: true });
  });
  await openStudio(page);
  await expect(page.getByRole('alert')).toContainText('Autosave is off: this browser does not let the page store data here');
  await expect(page.locator('.autosave-off')).toBeVisible();
  await typeAtEnd(page, '\n# still editing');
  await expect.poll(() => hook(page, 'text')).toContain('# still editing');
  await expect(page.locator('.unsaved-mark')).toBeVisible();
});

test('storage full: says so, and editing goes on', async ({ page }) => {
  await page.addInitScript(() => {
    const put = IDBObjectStore.prototype.put;
    IDBObjectStore.prototype.put = function (...args: Parameters<typeof put>) {
      if ((window as unknown as { __full?: boolean }).__full) throw new DOMException('full', 'QuotaExceededError');
      return put.apply(this, args);
    };
  });
  await openStudio(page);
  await page.evaluate(() => { (window as unknown as { __full: boolean }).__full = true; });
  await typeAtEnd(page, '\n# big');
  await expect(page.getByRole('alert')).toContainText('Autosave failed: the browser\'s storage for this page is full');
  await typeAtEnd(page, '\n# more');
  await expect.poll(() => hook(page, 'text')).toContain('# more');
  // Once there is room again, autosave says nothing more and the mark goes.
  await page.evaluate(() => { (window as unknown as { __full: boolean }).__full = false; });
  await typeAtEnd(page, '\n# room');
  await expect(page.locator('.autosave-off')).toBeHidden();
  await expect(page.getByRole('alert')).toHaveCount(0);
});
