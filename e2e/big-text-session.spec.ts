// Issue 21.6 beside 21.2: the autosave of a big text waits for a pause in typing (each write
// serialises all of it, io/autosave.ts), and the keystrokes typed after its last write still
// survive a reload right after them (the page's synchronous copy on leaving), with undo.
import type { Page } from '@playwright/test';
import { demoText } from './support/core.ts';
import { files } from './support/files.ts';
import { expect, test } from './support/test.ts';
import { editorContent, hook, openStudio, pasteText } from './support/studio.ts';

test.use({ reducedMotion: 'reduce' });
// A 1 MB paste and a reload: three times the usual time on a loaded machine.
test.beforeEach(() => test.slow());

const ready = (page: Page) => page.waitForFunction(() => (window.__adlStudio?.draws() ?? 0) > 0 && window.__adlStudio?.frame() !== null);

test('in a 1 MB text, keys typed after the last autosave survive a reload right after them, and undo goes back to the paste', async ({ page }) => {
  await openStudio(page);
  page.on('dialog', (d) => void d.accept());
  const text = demoText() + '# a filler line of a big file, about fifty characters\n'.repeat(20_000);
  await pasteText(page, text);
  // The paste is written once typing pauses.
  await expect.poll(async () => (await files(page, 'autosave')).saves, { timeout: 30_000 }).toBeGreaterThan(0);
  // CodeMirror joins typing within 500 ms of the last change (here the paste) into that change's
  // undo step: waited out, so the keys are an undo step of their own however fast the save came.
  await page.waitForTimeout(600);
  await editorContent(page).click();
  await page.keyboard.press('Control+End');
  // One input event, so one undo step whatever the machine's speed (keys typed more than half a
  // second apart on a loaded machine would be undo steps of their own).
  await page.keyboard.insertText('# typed last');
  await expect.poll(() => hook(page, 'text')).toBe(text + '# typed last');
  // No wait for the autosave: the reload comes at once.
  await page.reload();
  await ready(page);
  expect(await hook(page, 'text')).toBe(text + '# typed last');
  // The stored history (kept without its copy of the text) came back: undo takes the keys away, then the paste.
  await editorContent(page).click();
  await page.keyboard.press('ControlOrMeta+z');
  await expect.poll(() => hook(page, 'text')).toBe(text);
  await page.keyboard.press('ControlOrMeta+z');
  await expect.poll(() => hook(page, 'text')).toBe(demoText());
});
