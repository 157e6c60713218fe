// Typing an error marks it within one frame and lists it in Problems; fixing it clears both.
import { expect, test, type Page } from './support/test.ts';
import { demoText } from './support/core.ts';
import { cursorAtEndOf, editorContent, hook, openStudio, pause } from './support/studio.ts';

const lineOf = (start: string) => demoText().split('\n').findIndex((l) => l.startsWith(start)) + 1;

/**
 * Records, in the page, what the first animation frame after the next text input sees: rAF
 * callbacks run just before the browser paints, so a mark present then is in the first frame
 * that shows the typed text. Typed text changes on 'input'; a key the editor handles itself
 * (Backspace) changes the text during 'keydown'.
 */
async function watchFirstFrame(page: Page, trigger: 'input' | 'keydown') {
  await page.evaluate((trigger) => {
    const w = window as unknown as { __firstFrame?: { mark: boolean; problem: boolean; ms: number } };
    delete w.__firstFrame;
    const root = document.querySelector('.editor-host')!.shadowRoot!;
    document.addEventListener(trigger, (e) => {
      const at = e.timeStamp;
      requestAnimationFrame(() => {
        w.__firstFrame = {
          mark: root.querySelector('.cm-lintRange-error') !== null,
          problem: document.querySelector('.problem-item.sev-error') !== null,
          ms: performance.now() - at,
        };
      });
    }, { capture: true, once: true });
  }, trigger);
}

const firstFrame = (page: Page) => page.waitForFunction(() => (window as unknown as { __firstFrame?: unknown }).__firstFrame).then((h) => h.jsonValue()) as Promise<{ mark: boolean; problem: boolean; ms: number }>;

test('an error typed in the text is marked within one frame and listed in Problems; fixing it clears both', async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  await expect(editorContent(page).locator('.cm-lintRange-error')).toHaveCount(0);
  await cursorAtEndOf(page, 'ANIM_IDLE_2=WISP 0,1;TAIL 0,1');
  await watchFirstFrame(page, 'input');
  await page.keyboard.type(';');
  // Marked and listed in the first frame painted after the keystroke.
  expect(await firstFrame(page)).toMatchObject({ mark: true, problem: true });
  await expect(editorContent(page).locator('.cm-lintRange-error')).toHaveCount(1);
  const item = page.getByRole('region', { name: 'Problems' }).getByRole('listitem').filter({ hasText: 'Empty piece' });
  await expect(item).toContainText(`Line ${lineOf('ANIM_IDLE_2=')}`);
  await expect(item).toContainText('Error');
  await expect(page.locator('.load-state')).toContainText('Game would refuse');
  // The stage says so too, and keeps drawing.
  await expect(page.locator('.stage-banner')).toContainText('refuse');
  expect((await hook(page, 'transform'))?.stale).toBe(false);

  await watchFirstFrame(page, 'keydown');
  await page.keyboard.press('Backspace');
  expect(await firstFrame(page)).toMatchObject({ mark: false, problem: false });
  await expect(editorContent(page).locator('.cm-lintRange-error')).toHaveCount(0);
  await expect(item).toHaveCount(0);
  await expect(page.locator('.load-state')).toHaveText('Game loads this file');
  await expect(page.locator('.stage-banner')).toBeHidden();
  expect(problems).toEqual([]);
});

test('hovering a mark shows the message, and a quick fix repairs the text in one undoable step', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await cursorAtEndOf(page, 'ANIM_IDLE_2=WISP 0,1;TAIL 0,1');
  await page.keyboard.press('Home');
  for (let i = 0; i < 'ANIM_IDLE_2=WISP 0,1;'.length; i++) await page.keyboard.press('ArrowRight');
  await page.keyboard.type(' ');
  const mark = editorContent(page).locator('.cm-lintRange-error');
  await expect(mark).toHaveCount(1);
  await mark.hover();
  const tip = page.locator('.cm-tooltip-lint');
  await expect(tip).toContainText('space after ";"');
  await tip.getByRole('button').first().click();
  await expect(mark).toHaveCount(0);
  await expect(editorContent(page)).toContainText('ANIM_IDLE_2=WISP 0,1;TAIL 0,1');
  await editorContent(page).click();
  await page.keyboard.press('Control+z');
  await expect(mark).toHaveCount(1);
});

test('while the text has errors the stage keeps the last frame it could build and never goes blank', async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  const before = await hook(page, 'frame');
  // Breaking SIZE leaves no frame size at all: nothing can be built from the text.
  await cursorAtEndOf(page, 'CONFIG=SIZE 24,40;ORIGINX 28');
  for (let i = 0; i < 'ORIGINX 28'.length + 1 + '24,40'.length; i++) await page.keyboard.press('ArrowLeft');
  await page.keyboard.type('x');
  await expect(page.locator('.stage-banner')).toContainText('last frame that could');
  await expect(page.locator('.stage-banner')).toContainText('refuse');
  expect((await hook(page, 'transform'))?.stale).toBe(true);
  expect(await hook(page, 'frame')).toEqual(before);
  await expect(page.getByRole('region', { name: 'Problems' }).getByRole('listitem').first()).toContainText('Line 6');
  await page.keyboard.press('Backspace');
  await expect(page.locator('.stage-banner')).toBeHidden();
  expect((await hook(page, 'transform'))?.stale).toBe(false);
  expect(problems).toEqual([]);
});
