// The timeline's thumbnails show each frame as the stage would (backdrop, flip), kept up to date
// while a drag, a rest-pose edit or a toggle changes some pictures and leaves others as they were.
import { expect, test, type Page } from './support/test.ts';
import { loadAdl, type View } from '../src/adl/index.ts';
import { composeForDisplay } from '../src/app/frames.ts';
import { demoText, partImages } from './support/core.ts';
import { dragPixels, expectText, pasteText, pixelOf, showFrame, swap } from './support/drag.ts';
import { hook, openStudio, pause, setToggle, setZoom } from './support/studio.ts';

test.use({ permissions: ['clipboard-read', 'clipboard-write'] });

/** Every thumbnail's pixels, in order. */
function thumbnails(page: Page): Promise<{ width: number; height: number; data: string }[]> {
  return page.getByRole('group', { name: 'Thumbnails' }).locator('canvas').evaluateAll((cs) => cs.map((c) => {
    const canvas = c as HTMLCanvasElement;
    const d = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
    return { width: canvas.width, height: canvas.height, data: Array.from(d).join() };
  }));
}

/** What each of an animation's thumbnails should show for `text`, composed in Node. */
function expected(text: string, animation: string, o: { checker: boolean; flip: boolean }) {
  const model = loadAdl(text).model, images = partImages(text);
  const count = model.animations.get(animation)!.frameCount;
  return Array.from({ length: count }, (_, i) => {
    const view: View = { kind: 'animation', animation, frame: i + 1 };
    const c = composeForDisplay(model, view, images, { checker: o.checker, headroom: false, cell: 4 }, { flip: o.flip, onion: null, count })!;
    return { width: c.display.width, height: c.display.height, data: Array.from(c.display.data).join() };
  });
}

async function expectThumbnails(page: Page, text: string, o: { checker: boolean; flip: boolean }) {
  const want = expected(text, 'ANIM_RUN', o);
  expect(want.length).toBeGreaterThan(2);
  await expect.poll(async () => {
    const got = await thumbnails(page);
    return got.length === want.length && got.every((g, i) => g.width === want[i]!.width && g.height === want[i]!.height && g.data === want[i]!.data);
  }).toBe(true);
}

test('thumbnails show every frame as composed, after a drag in one frame, a rest-pose edit and the Flip and Checker toggles', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await setZoom(page, 6);
  await showFrame(page, 'ANIM_RUN', 2);
  const text = demoText();
  const ui = await hook(page, 'ui');
  let o = { checker: ui.checker === true, flip: ui.flip === true };
  await expectThumbnails(page, text, o);

  // A drag in frame 2 changes frame 2's picture only; the strip shows it (and the others as before).
  const run2: View = { kind: 'animation', animation: 'ANIM_RUN', frame: 2 };
  const from = pixelOf(text, run2, 'HEAD');
  await dragPixels(page, from, [from[0] + 2, from[1] - 1]);
  const dragged = swap(text, 'ANIM_RUN_2=ALL 0,1;HEAD 1,-1;', 'ANIM_RUN_2=ALL 0,1;HEAD 3,0;');
  await expectText(page, dragged);
  await expectThumbnails(page, dragged, o);

  // The rest pose moves every frame's head.
  const rest = swap(dragged, 'HEAD 0,17', 'HEAD 1,15');
  await pasteText(page, rest);
  await expectText(page, rest);
  // The click into the text put the cursor on a line, and the stage followed it: back to the run.
  await showFrame(page, 'ANIM_RUN', 2);
  await expectThumbnails(page, rest, o);

  await setToggle(page, 'Flip', true);
  o = { ...o, flip: true };
  await expectThumbnails(page, rest, o);
  await setToggle(page, 'Checker', !o.checker);
  o = { ...o, checker: !o.checker };
  await expectThumbnails(page, rest, o);
});
