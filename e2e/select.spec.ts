// Selecting on stage: a click picks the topmost part with an opaque pixel there (not bounding
// boxes), highlights it with its joint handle, and puts the editor's cursor on the piece that
// defines it in the view shown; the cursor on a name in the text selects on stage; Escape clears.
import { expect, test, type Page } from './support/test.ts';
import type { View } from '../src/adl/index.ts';
import { demoText } from './support/core.ts';
import { clickPixel, jointPixel, partBox, pixelOf, pixelsIn, selectedPart, topPartAt } from './support/drag.ts';
import {
  cursorAtEndOf, editorContent, framePixelOnPage, hook, openStudio, pause, pickAnimation, pixel, screenshot, setZoom, stage,
} from './support/studio.ts';

const REST: View = { kind: 'skeleton', skeleton: 'SKELETON_STAND' };
const RUN2: View = { kind: 'animation', animation: 'ANIM_RUN', frame: 2 };

async function showRun2(page: Page) {
  await pickAnimation(page, 'ANIM_RUN');
  await page.getByRole('button', { name: 'Next frame' }).click();
  await expect(page.getByLabel('Frame', { exact: true })).toHaveText('2 / 4');
}

const cursor = async (page: Page) => (await hook(page, 'selection')).head;

test('a click selects the topmost part with an opaque pixel there, and the cursor goes to its skeleton piece', { tag: '@display' }, async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  await setZoom(page, 6);
  await pickAnimation(page, 'Rest pose: SKELETON_STAND');
  const text = demoText();
  await clickPixel(page, pixelOf(text, REST, 'HEAD'));
  await expect(selectedPart(page)).toHaveText('HEAD');
  expect(await cursor(page)).toBe(text.indexOf('HEAD 0,17'));
  // The stage keeps the focus (for nudges); the editor shows the line.
  await expect(stage(page)).toBeFocused();
  await expect(editorContent(page).locator('.cm-activeLine')).toContainText('HEAD 0,17');

  // Inside ARM_FRONT's image box where ARM_FRONT (painted over TORSO) is transparent, TORSO is
  // picked: by pixels, not by boxes.
  const under = pixelsIn(text, REST, 'ARM_FRONT', (top) => top === 'TORSO')[0];
  expect(under, 'a transparent pixel of ARM_FRONT over TORSO').toBeDefined();
  await clickPixel(page, under!);
  await expect(selectedPart(page)).toHaveText('TORSO');
  expect(await cursor(page)).toBe(text.indexOf('TORSO 0,7'));
  // Inside HEAD's box where no part has a pixel: nothing is selected.
  const empty = pixelsIn(text, REST, 'HEAD', (top) => top === null)[0];
  expect(empty, 'a pixel of HEAD\'s box where nothing is drawn').toBeDefined();
  await clickPixel(page, pixelOf(text, REST, 'WISP'));
  await expect(selectedPart(page)).toHaveText('WISP');
  await clickPixel(page, empty!);
  await expect(selectedPart(page)).toHaveText('none');
  expect(problems).toEqual([]);
});

test('in a frame the cursor goes to the frame\'s own piece for the joint, else to the skeleton\'s; the joint shows as a handle', { tag: '@display' }, async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await setZoom(page, 6);
  await showRun2(page);
  const text = demoText();
  const run2 = text.indexOf('ANIM_RUN_2=');
  await clickPixel(page, pixelOf(text, RUN2, 'HEAD'));
  await expect(selectedPart(page)).toHaveText('HEAD');
  expect(await cursor(page)).toBe(text.indexOf('HEAD 1,-1', run2));
  // ANIM_RUN_2 does not move ARM_FRONT: its skeleton piece defines it.
  await clickPixel(page, pixelOf(text, RUN2, 'ARM_FRONT'));
  await expect(selectedPart(page)).toHaveText('ARM_FRONT');
  expect(await cursor(page)).toBe(text.indexOf('ARM_FRONT 2,15'));

  // The selected joint's handle is drawn (amber) on its joint pixel, and the part's box is outlined.
  const t = (await hook(page, 'transform'))!;
  const [col, row] = jointPixel(text, RUN2, 'ARM_FRONT');
  const joint = { col, row };
  const shot = await screenshot(page);
  const cx = shot.canvasX + t.offsetX + joint.col * t.zoom + Math.floor(t.zoom / 2);
  const cy = shot.canvasY + t.offsetY + joint.row * t.zoom + Math.floor(t.zoom / 2);
  expect(pixel(shot, cx, cy)).toEqual([0xff, 0xcf, 0x6e]);
  const box = partBox(text, RUN2, 'ARM_FRONT');
  // The box outline is amber at 90 % over whatever is behind it.
  const ring = pixel(shot, shot.canvasX + t.offsetX + box.left * t.zoom - 1, cy);
  [0xff, 0xcf, 0x6e].forEach((v, i) => expect(Math.abs(ring[i]! - v)).toBeLessThan(30));
  expect(topPartAt(text, RUN2, [joint.col, joint.row])).not.toBeNull();
});

test('the cursor on a joint or part name in the text selects it on stage, and Escape on the stage clears it', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await cursorAtEndOf(page, 'ANIM_IDLE_2=WISP 0,1;TAIL 0,1');
  await page.keyboard.press('Home');
  for (let i = 0; i < 'ANIM_IDLE_2=WISP 0,1;TA'.length; i++) await page.keyboard.press('ArrowRight');
  await expect(selectedPart(page)).toHaveText('TAIL');
  // A BODYPARTS name.
  await cursorAtEndOf(page, 'TORSO 4,9;');
  await page.keyboard.press('Home');
  await expect(selectedPart(page)).toHaveText('TORSO');
  // A skeleton joint, by clicking on the word.
  await editorContent(page).locator('.cm-line', { hasText: 'LEG_BACK -1,7' }).getByText('LEG_BACK').click();
  await expect(selectedPart(page)).toHaveText('LEG_BACK');
  // Numbers, keys and DELAY/ROW/SKELETON leave the selection alone.
  await cursorAtEndOf(page, 'ANIM_IDLE=DELAY 0.3;ROW 1;SKELETON SKELETON_STAND');
  await expect(selectedPart(page)).toHaveText('LEG_BACK');

  await stage(page).focus();
  await page.keyboard.press('Escape');
  await expect(selectedPart(page)).toHaveText('none');
  // Clicking outside the frame clears it too.
  await clickPixel(page, pixelOf(demoText(), { kind: 'animation', animation: 'ANIM_RUN', frame: 1 }, 'HEAD'));
  await expect(selectedPart(page)).toHaveText('HEAD');
  const out = await framePixelOnPage(page, -3, 10);
  await page.mouse.click(out.x, out.y);
  await expect(selectedPart(page)).toHaveText('none');
});
