// Play holds each frame max(DELAY, 1/16) s like the game, with a speed factor; driven by a fake clock.
import { expect, test, type Page } from './support/test.ts';
import { demoText } from './support/core.ts';
import { frameCounter, goToLine, openStudio, pause, pickAnimation } from './support/studio.ts';

const lineOf = (start: string) => demoText().split('\n').findIndex((l) => l.startsWith(start)) + 1;

/** Opens the app under Playwright's fake clock, paused on frame 1 of an animation. */
async function openPaused(page: Page, animation: string) {
  await page.clock.install();
  await openStudio(page);
  await pause(page);
  await pickAnimation(page, animation);
  await expect(frameCounter(page)).toHaveText(/^1 \//);
  await page.clock.pauseAt(await page.evaluate(() => Date.now() + 1000));
}

const frameNo = async (page: Page) => Number((await frameCounter(page).textContent())!.split(' / ')[0]);

test('Play advances one frame per DELAY and the button becomes Pause', async ({ page }) => {
  await openPaused(page, 'ANIM_WALK'); // DELAY 0.1, 8 frames
  await page.getByRole('button', { name: 'Play', exact: true }).click();
  await expect(page.getByRole('button', { name: 'Pause', exact: true })).toBeVisible();
  // Sampled in the middle of each 0.1 s hold (animation frames come every 16 ms).
  await page.clock.runFor(50);
  const seen = [await frameNo(page)];
  for (let i = 0; i < 9; i++) {
    await page.clock.runFor(100);
    seen.push(await frameNo(page));
  }
  expect(seen).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 1, 2]);
  await page.getByRole('button', { name: 'Pause', exact: true }).click();
  const paused = await frameNo(page);
  await page.clock.runFor(500);
  expect(await frameNo(page)).toBe(paused);
});

test('the speed factor scales time and Loop off stops on the last frame', async ({ page }) => {
  await openPaused(page, 'ANIM_RUN'); // DELAY 0.08, 4 frames
  await page.getByLabel('Speed').selectOption('2');
  await page.getByRole('button', { name: 'Loop' }).click();
  await expect(page.getByRole('button', { name: 'Loop' })).toHaveAttribute('aria-pressed', 'false');
  await page.getByRole('button', { name: 'Play', exact: true }).click();
  // At 2×, each 0.08 s frame holds 40 ms: sampled mid-hold.
  const seen: number[] = [];
  await page.clock.runFor(20);
  seen.push(await frameNo(page));
  for (let i = 0; i < 3; i++) {
    await page.clock.runFor(40);
    seen.push(await frameNo(page));
  }
  expect(seen).toEqual([1, 2, 3, 4]);
  await page.clock.runFor(60);
  // The run ended on the last frame.
  await expect(page.getByRole('button', { name: 'Play', exact: true })).toBeVisible();
  expect(await frameNo(page)).toBe(4);
});

test('a DELAY below 1/16 s plays at 1/16 s per frame, as the game clamps it', async ({ page }) => {
  await openPaused(page, 'ANIM_WALK');
  // Make DELAY 0.01 by editing the text.
  await goToLine(page, lineOf('ANIM_WALK=DELAY 0.1'));
  for (let i = 0; i < 'ANIM_WALK=DELAY 0.'.length; i++) await page.keyboard.press('ArrowRight');
  await page.keyboard.type('0');
  await pickAnimation(page, 'ANIM_WALK');
  await expect(page.getByText('0.0625 s per frame')).toBeVisible();
  await page.getByRole('button', { name: 'Play', exact: true }).click();
  // 1/16 s holds, sampled mid-hold: 31, 94, 156, 219 ms.
  const seen: number[] = [];
  await page.clock.runFor(31);
  seen.push(await frameNo(page));
  for (let i = 0; i < 3; i++) {
    await page.clock.runFor(62.5);
    seen.push(await frameNo(page));
  }
  expect(seen).toEqual([1, 2, 3, 4]);
});

test('Space on the stage plays and pauses', async ({ page }) => {
  await openPaused(page, 'ANIM_IDLE');
  await page.getByRole('region', { name: 'Character stage' }).focus();
  await page.keyboard.press('Space');
  await expect(page.getByRole('button', { name: 'Pause', exact: true })).toBeVisible();
  await page.clock.runFor(450);
  expect(await frameNo(page)).toBe(2);
  await page.keyboard.press('Space');
  await expect(page.getByRole('button', { name: 'Play', exact: true })).toBeVisible();
});
