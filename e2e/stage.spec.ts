// The stage draws exactly what the game composes, crisp at every zoom, for every view picked.
import { expect, test } from './support/test.ts';
import { blendOnto } from '../src/adl/index.ts';
import { makeBackdrop } from '../src/stage/composite.ts';
import { demoText, expectedFrame } from './support/core.ts';
import {
  expectStageMatches, frameCounter, hook, openStudio, pause, pickAnimation, plainStage, screenshot, setZoom, settle, stage,
} from './support/studio.ts';

test('the stage shows the core\'s composed frame pixel for pixel at zoom 1 and 3', { tag: '@display' }, async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await pickAnimation(page, 'ANIM_RUN');
  await page.getByRole('button', { name: 'Next frame' }).click();
  await expect(frameCounter(page)).toHaveText('2 / 4');
  await plainStage(page);
  // The core run in Node on the same text and images composes the same frame.
  const frame = (await hook(page, 'frame'))!;
  const expected = expectedFrame(demoText(), { kind: 'animation', animation: 'ANIM_RUN', frame: 2 });
  expect(frame.data).toEqual(Array.from(expected.data));
  // On screen: the frame blended with the game's SourceOver onto the plain backdrop.
  const backdrop = makeBackdrop(expected.width, expected.height, { checker: false, headroom: false, cell: 1 });
  blendOnto(backdrop, expected, 0, 0);
  expect((await hook(page, 'display'))!.data).toEqual(Array.from(backdrop.data));
  const translucent = Array.from({ length: expected.width * expected.height }, (_, i) => expected.data[i * 4 + 3]!).filter((a) => a > 0 && a < 255);
  expect(translucent.length).toBeGreaterThan(10);
  for (const level of [1, 3]) {
    await setZoom(page, level);
    // Zoom is counted in device pixels per frame pixel: the level times the pixel ratio.
    const t = (await hook(page, 'transform'))!;
    expect(t.zoom).toBe(Math.round(level * t.dpr));
    await expectStageMatches(page, await screenshot(page));
  }
});

// These set their own pixel ratio: at the high-density set-ups they would run as on the desktop
// again, so they are '@window' tests (the desktop and the small window).
for (const dpr of [1.25, 1.5]) {
  test.describe(`at devicePixelRatio ${dpr}`, () => {
    test.use({ deviceScaleFactor: dpr });
    test('every frame pixel is a whole block of device pixels of one colour', { tag: '@window' }, async ({ page }) => {
      await openStudio(page);
      await pause(page);
      await plainStage(page);
      for (const level of [1, 2, 3, 5]) {
        await setZoom(page, level);
        const t = (await hook(page, 'transform'))!;
        expect(t.dpr).toBe(dpr);
        expect(t.zoom).toBe(Math.max(1, Math.round(level * dpr)));
        const box = (await page.locator('.stage-canvas canvas').boundingBox())!;
        // The canvas's CSS size is exactly its backing size in device pixels.
        expect(Math.abs(box.width * dpr - t.width)).toBeLessThan(1 / 16); // layout keeps 1/64 px
        expect(Math.abs(box.height * dpr - t.height)).toBeLessThan(1 / 16);
        await expectStageMatches(page, await screenshot(page));
      }
    });
  });
}

test('choosing an animation, a frame or a rest pose changes the stage', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await pickAnimation(page, 'ANIM_WALK');
  await expect(frameCounter(page)).toHaveText('1 / 8');
  const walk1 = await hook(page, 'frame');
  await page.getByRole('button', { name: 'Next frame' }).click();
  await expect(frameCounter(page)).toHaveText('2 / 8');
  const walk2 = await hook(page, 'frame');
  expect(walk2).not.toEqual(walk1);
  expect(walk2!.data).toEqual(Array.from(expectedFrame(demoText(), { kind: 'animation', animation: 'ANIM_WALK', frame: 2 }).data));
  await page.getByRole('button', { name: 'Previous frame' }).click();
  await page.getByRole('button', { name: 'Previous frame' }).click();
  await expect(frameCounter(page)).toHaveText('8 / 8');
  // A thumbnail in the strip picks its frame.
  await page.getByRole('group', { name: 'Thumbnails' }).getByRole('button', { name: '5', exact: true }).click();
  await expect(frameCounter(page)).toHaveText('5 / 8');
  // Keys , and . step too (outside the text).
  await page.getByRole('region', { name: 'Character stage' }).focus();
  await page.keyboard.press('.');
  await expect(frameCounter(page)).toHaveText('6 / 8');
  await page.keyboard.press(',');
  await page.keyboard.press(',');
  await expect(frameCounter(page)).toHaveText('4 / 8');
  await pickAnimation(page, 'Rest pose: SKELETON_STAND');
  await expect(frameCounter(page)).toHaveText('1 / 1');
  const rest = await hook(page, 'frame');
  expect(rest!.data).toEqual(Array.from(expectedFrame(demoText(), { kind: 'skeleton', skeleton: 'SKELETON_STAND' }).data));
  await expect(page.getByRole('button', { name: 'Play', exact: true })).toBeDisabled();
});

test('typing that leaves the frame on stage as it was renders nothing; a change to it renders, pixel for pixel', { tag: '@display' }, async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await plainStage(page);
  await pickAnimation(page, 'Rest pose: SKELETON_STAND');
  const editor = page.locator('.cm-content');
  // A comment at the end: the stage is brought up to date (a draw) without rendering again.
  await editor.click();
  await page.keyboard.press('Control+End');
  // The click may have put the cursor on a part's name, which selects it on stage: a render.
  await settle(page);
  const draws = await hook(page, 'draws'), renders = await hook(page, 'renders');
  await page.keyboard.type('\n# x');
  await settle(page);
  expect(await hook(page, 'draws')).toBeGreaterThan(draws);
  expect(await hook(page, 'renders')).toBe(renders);
  // Moving the head in the rest pose changes the picture: it renders, and shows what the core composes.
  const text = await hook(page, 'text');
  const line = editor.locator('.cm-line', { hasText: 'HEAD 0,17' });
  await line.click();
  // The line ends in ";\": step back over both, then write 19 for 17.
  await page.keyboard.press('End');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('Backspace');
  await page.keyboard.press('Backspace');
  await page.keyboard.type('19');
  const moved = text.replace('HEAD 0,17;', 'HEAD 0,19;');
  await expect.poll(() => hook(page, 'text')).toBe(moved);
  await expect.poll(() => hook(page, 'renders')).toBeGreaterThan(renders);
  const shown = await hook(page, 'frame');
  expect(shown!.data).toEqual(Array.from(expectedFrame(moved, { kind: 'skeleton', skeleton: 'SKELETON_STAND' }).data));
  // The cursor in the line may have selected HEAD (its handle is an overlay, not in the frame):
  // Escape on the stage clears it; the pointer leaves the text, so no hover tooltip covers the stage.
  await page.mouse.move(1, 1);
  await stage(page).focus();
  await page.keyboard.press('Escape');
  await expect.poll(() => hook(page, 'ui').then((u) => u.selectedPart)).toBe(null);
  await expect(page.locator('.cm-tooltip')).toHaveCount(0);
  await expectStageMatches(page, await screenshot(page));
});
