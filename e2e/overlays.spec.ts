// What is shown on demand: onion skin, the flipped preview, checkerboard, frame box, origin,
// joints and the pixel grid each change what is drawn, never the frame the game composes.
import { expect, test } from './support/test.ts';
import { framePixelOnPage, frameCounter, hook, openStudio, pause, pickAnimation, pixel, plainStage, screenshot, setToggle, setZoom } from './support/studio.ts';

test('onion skin ghosts the previous and next frames; opacity and range change them', { tag: '@display' }, async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await pickAnimation(page, 'ANIM_WALK');
  await page.getByRole('button', { name: 'Next frame' }).click();
  await plainStage(page);
  const frame = await hook(page, 'frame');
  const plain = await hook(page, 'display');
  await expect(page.getByLabel('Onion opacity')).toBeDisabled();
  await setToggle(page, 'Onion', true);
  const ghosted = await hook(page, 'display');
  expect(await hook(page, 'frame')).toEqual(frame);
  const changed = plain!.data.filter((v, i) => v !== ghosted!.data[i]).length;
  expect(changed).toBeGreaterThan(0);
  // The frame itself is drawn on top: every opaque frame pixel is unchanged.
  for (let i = 0; i < frame!.data.length; i += 4) {
    if (frame!.data[i + 3] === 255) expect(ghosted!.data.slice(i, i + 3)).toEqual(frame!.data.slice(i, i + 3));
  }
  // On screen too.
  const shotPlain = plain!;
  const shot = await screenshot(page);
  const t = (await hook(page, 'transform'))!;
  let differs = 0;
  for (let row = 0; row < shotPlain.height; row++) {
    for (let col = 0; col < shotPlain.width; col++) {
      const got = pixel(shot, shot.canvasX + t.offsetX + col * t.zoom, shot.canvasY + t.offsetY + row * t.zoom);
      const i = (row * shotPlain.width + col) * 4;
      if (got[0] !== shotPlain.data[i] || got[1] !== shotPlain.data[i + 1] || got[2] !== shotPlain.data[i + 2]) differs++;
    }
  }
  expect(differs).toBeGreaterThan(0);
  await page.getByLabel('Onion opacity').fill('80');
  const stronger = await hook(page, 'display');
  expect(stronger).not.toEqual(ghosted);
  await page.getByLabel('Onion range').selectOption('2');
  expect(await hook(page, 'display')).not.toEqual(stronger);
  await setToggle(page, 'Onion', false);
  expect(await hook(page, 'display')).toEqual(plain);
});

test('Flip mirrors the frame about the origin column, as the game draws a character facing left', { tag: '@display' }, async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await plainStage(page);
  await setZoom(page, 2);
  const t0 = (await hook(page, 'transform'))!;
  const plain = (await hook(page, 'display'))!;
  const before = await screenshot(page);
  await setToggle(page, 'Flip', true);
  const t1 = (await hook(page, 'transform'))!;
  expect(t1.flip).toBe(true);
  expect(await hook(page, 'frame')).not.toBeNull();
  const after = await screenshot(page);
  // Column c now shows at column 2 * originX - c: the origin column stays where it was.
  const w = plain.width;
  let compared = 0;
  for (let row = 0; row < plain.height; row += 3) {
    for (let col = 0; col < w; col++) {
      const mirrored = 2 * t0.originX - col;
      const a = pixel(before, before.canvasX + t0.offsetX + col * t0.zoom, before.canvasY + t0.offsetY + row * t0.zoom);
      const b = pixel(after, after.canvasX + t1.offsetX + mirrored * t1.zoom, after.canvasY + t1.offsetY + row * t1.zoom);
      expect(b).toEqual(a);
      compared++;
    }
  }
  expect(compared).toBeGreaterThan(500);
  await setToggle(page, 'Flip', false);
  expect((await hook(page, 'transform'))!.flip).toBe(false);
});

test('checkerboard, frame box, origin, joints and grid each change the stage, and not the frame', { tag: '@display' }, async ({ page }) => {
  await openStudio(page);
  await pause(page);
  // 6× is the smallest zoom with a pixel grid, and keeps the frame whole in a small window.
  await setZoom(page, 6);
  await plainStage(page);
  const frame = await hook(page, 'frame');
  const base = await screenshot(page);
  const t = (await hook(page, 'transform'))!;
  /** Pixels of the canvas that differ from the first shot. */
  const changedFrom = async (shotA: typeof base) => {
    const shotB = await screenshot(page);
    let n = 0;
    for (let y = 0; y < t.height; y += 2) {
      for (let x = 0; x < t.width; x += 2) {
        const a = pixel(shotA, shotA.canvasX + x, shotA.canvasY + y), b = pixel(shotB, shotB.canvasX + x, shotB.canvasY + y);
        if (a.some((v, k) => v !== b[k])) n++;
      }
    }
    return n;
  };
  for (const name of ['Checker', 'Frame', 'Origin', 'Joints', 'Grid']) {
    await setToggle(page, name, true);
    expect(await changedFrom(base), name).toBeGreaterThan(0);
    expect(await hook(page, 'frame')).toEqual(frame);
    await setToggle(page, name, false);
  }
  expect(await changedFrom(base)).toBe(0);
  // The frame box shades the headroom apart from the SIZE area.
  await setToggle(page, 'Frame', true);
  const d = (await hook(page, 'display'))!;
  const at = (c: number, r: number) => Array.from(d.data.slice((r * d.width + c) * 4, (r * d.width + c) * 4 + 3));
  expect(at(2, 2)).not.toEqual(at(d.width / 2, d.height - 20 > 16 ? 20 : 17));
  // Joint markers sit on the joints: in the rest pose, HEAD 0,17 is frame pixel 28, 56 - 1 - 17.
  await pickAnimation(page, 'Rest pose: SKELETON_STAND');
  await expect(frameCounter(page)).toHaveText('1 / 1');
  await setToggle(page, 'Joints', true);
  const p = await framePixelOnPage(page, 28, 56 - 1 - 17);
  const shot = await screenshot(page);
  const dpr = await page.evaluate(() => devicePixelRatio);
  expect(pixel(shot, Math.floor(p.x * dpr), Math.floor(p.y * dpr))).toEqual([0x9e, 0xce, 0x6a]);
});
