// Dragging on stage writes the text: integer ADL pixels (y up), one image pixel per step at any
// zoom; the rest pose edits the SKELETON, a frame its own move (Shift: its ALL piece), Alt the
// part's BODYPARTS anchor. Escape cancels, one drag is one undo step from either pane, arrow keys
// nudge, and an edit an error makes unsafe is refused with a message. After each: the whole text
// is exactly as expected and the stage shows what the core composes from it.
import { expect, test, type Page } from './support/test.ts';
import { loadAdl, type View } from '../src/adl/index.ts';
import { adlDecorations } from '../src/editor/highlight.ts';
import { bigAdl } from './support/bench.ts';
import { demoText } from './support/core.ts';
import {
  clickPixel, dragPixels, expectStageShows, expectText, pasteText, pixelOf, selectedPart, showFrame, swap, swapLine, undoSteps, type Pixel,
} from './support/drag.ts';
import { editorContent, framePixelOnPage, hook, openStudio, pause, pickAnimation, setToggle, setZoom, stage } from './support/studio.ts';

const REST: View = { kind: 'skeleton', skeleton: 'SKELETON_STAND' };
const frame = (animation: string, n: number): View => ({ kind: 'animation', animation, frame: n });
const by = ([c, r]: Pixel, dcol: number, drow: number): Pixel => [c + dcol, r + drow];

async function start(page: Page, zoom = 6) {
  const opened = await openStudio(page);
  await pause(page);
  await setZoom(page, zoom);
  return opened;
}

test('in the rest pose a drag moves the joint in the SKELETON entry, following the pointer pixel by pixel', { tag: '@display' }, async ({ page }) => {
  const { problems } = await start(page, 12);
  await pickAnimation(page, 'Rest pose: SKELETON_STAND');
  const text = demoText();
  const from = pixelOf(text, REST, 'HEAD');
  const undoBefore = await undoSteps(page);
  // Held down: every move writes the text (3 right, 2 up: y is up in ADL).
  await dragPixels(page, from, by(from, 1, 0), { release: false });
  await expectText(page, swap(text, 'HEAD 0,17', 'HEAD 1,17'));
  const p = await framePixelOnPage(page, from[0] + 3, from[1] - 2);
  await page.mouse.move(p.x, p.y, { steps: 4 });
  await expectText(page, swap(text, 'HEAD 0,17', 'HEAD 3,19'));
  await page.mouse.up();
  const moved = swap(text, 'HEAD 0,17', 'HEAD 3,19');
  await expectText(page, moved);
  await expectStageShows(page, moved, REST);
  expect(await undoSteps(page)).toBe(undoBefore + 1);
  expect((await hook(page, 'selection')).head).toBe(moved.indexOf('HEAD 3,19'));

  // At zoom 2 one frame pixel is still one step (the drag starts past a 4 px threshold).
  await setZoom(page, 2);
  const at = pixelOf(moved, REST, 'HEAD');
  await dragPixels(page, at, by(at, -4, 3));
  const again = swap(text, 'HEAD 0,17', 'HEAD -1,16');
  await expectText(page, again);
  await expectStageShows(page, again, REST);
  expect(problems).toEqual([]);
});

test('in a frame a drag sets that frame\'s own move: the piece changes, or is appended, or goes at 0,0, and an emptied frame is KEY=', async ({ page }) => {
  await start(page);
  const text = demoText();
  await showFrame(page, 'ANIM_RUN', 2);
  let from = pixelOf(text, frame('ANIM_RUN', 2), 'HEAD');
  await dragPixels(page, from, by(from, 2, -1));
  let want = swap(text, 'ANIM_RUN_2=ALL 0,1;HEAD 1,-1;', 'ANIM_RUN_2=ALL 0,1;HEAD 3,0;');
  await expectText(page, want);
  await expectStageShows(page, want, frame('ANIM_RUN', 2));

  // ANIM_IDLE_2 does not move HEAD: the piece is appended...
  await showFrame(page, 'ANIM_IDLE', 2);
  const idle2 = frame('ANIM_IDLE', 2);
  from = pixelOf(want, idle2, 'HEAD');
  await dragPixels(page, from, by(from, 1, 0));
  const base = want;
  want = swap(base, 'ANIM_IDLE_2=WISP 0,1;TAIL 0,1\n', 'ANIM_IDLE_2=WISP 0,1;TAIL 0,1;HEAD 1,0\n');
  await expectText(page, want);
  await expectStageShows(page, want, idle2);
  // ...and removed when it comes back to 0,0.
  from = pixelOf(want, idle2, 'HEAD');
  await dragPixels(page, from, by(from, -1, 0));
  await expectText(page, base);
  // WISP back to 0,0 goes, then TAIL: the frame is left as `ANIM_IDLE_2=`.
  from = pixelOf(base, idle2, 'WISP');
  await dragPixels(page, from, by(from, 0, 1));
  want = swap(base, 'ANIM_IDLE_2=WISP 0,1;TAIL 0,1\n', 'ANIM_IDLE_2=TAIL 0,1\n');
  await expectText(page, want);
  from = pixelOf(want, idle2, 'TAIL');
  await dragPixels(page, from, by(from, 0, 1));
  want = swap(base, 'ANIM_IDLE_2=WISP 0,1;TAIL 0,1\n', 'ANIM_IDLE_2=\n');
  await expectText(page, want);
  await expectStageShows(page, want, idle2);
});

test('Shift+drag moves the frame\'s ALL piece (every joint in a rest pose); Alt+drag moves the part\'s anchor in BODYPARTS', async ({ page }) => {
  await start(page);
  const text = demoText();
  await showFrame(page, 'ANIM_RUN', 2);
  let from = pixelOf(text, frame('ANIM_RUN', 2), 'TORSO');
  await dragPixels(page, from, by(from, 1, 0), { shift: true });
  let want = swap(text, 'ANIM_RUN_2=ALL 0,1;', 'ANIM_RUN_2=ALL 1,1;');
  await expectText(page, want);
  await expectStageShows(page, want, frame('ANIM_RUN', 2));
  // A frame without ALL gets one, written last.
  await showFrame(page, 'ANIM_RUN', 1);
  from = pixelOf(want, frame('ANIM_RUN', 1), 'TORSO');
  await dragPixels(page, from, by(from, 0, -2), { shift: true });
  const run1 = text.split('\n').find((l) => l.startsWith('ANIM_RUN_1='))!;
  want = swapLine(want, 'ANIM_RUN_1=', `${run1};ALL 0,2`);
  await expectText(page, want);
  await expectStageShows(page, want, frame('ANIM_RUN', 1));

  // Alt: the image moves against its joint (2 right, 1 up), so the anchor moves by -2,+1.
  from = pixelOf(want, frame('ANIM_RUN', 1), 'HEAD');
  await dragPixels(page, from, by(from, 2, -1), { alt: true });
  want = swap(want, 'BODYPARTS=HEAD 6,13;', 'BODYPARTS=HEAD 4,14;');
  await expectText(page, want);
  await expectStageShows(page, want, frame('ANIM_RUN', 1));

  // In the rest pose Shift moves the whole skeleton, continuation lines and all.
  await pickAnimation(page, 'Rest pose: SKELETON_STAND');
  from = pixelOf(want, REST, 'TORSO');
  await dragPixels(page, from, by(from, -1, 0), { shift: true });
  const skeleton = want.slice(want.indexOf('SKELETON_STAND='), want.indexOf('SHADOW 0,0') + 'SHADOW 0,0'.length);
  want = swap(want, skeleton, skeleton.replace(/ (-?\d+),(-?\d+)/g, (_, x: string, y: string) => ` ${Number(x) - 1},${y}`));
  await expectText(page, want);
  await expectStageShows(page, want, REST);
});

test('Escape during a drag cancels it: the text and the undo history are as they were', async ({ page }) => {
  await start(page);
  await pickAnimation(page, 'Rest pose: SKELETON_STAND');
  const text = demoText();
  const undoBefore = await undoSteps(page);
  const from = pixelOf(text, REST, 'HEAD');
  await dragPixels(page, from, by(from, 3, 2), { release: false });
  await expectText(page, swap(text, 'HEAD 0,17', 'HEAD 3,15'));
  await page.keyboard.press('Escape');
  await expectText(page, text);
  await expectStageShows(page, text, REST);
  // The button is still down: moving on and releasing writes nothing.
  const p = await framePixelOnPage(page, from[0] + 5, from[1]);
  await page.mouse.move(p.x, p.y);
  await page.mouse.up();
  await expectText(page, text);
  expect(await undoSteps(page)).toBe(undoBefore);
  // Escape ended the drag, not the selection; the next Escape clears it.
  await expect(selectedPart(page)).toHaveText('HEAD');
  await page.keyboard.press('Escape');
  await expect(selectedPart(page)).toHaveText('none');
});

test('one drag is one undo step; Ctrl+Z and Ctrl+Shift+Z (or Ctrl+Y) work from the stage and from the editor', async ({ page }) => {
  await start(page);
  await pickAnimation(page, 'Rest pose: SKELETON_STAND');
  const text = demoText();
  let from = pixelOf(text, REST, 'HEAD');
  await dragPixels(page, from, by(from, 2, 0), { steps: 12 });
  const one = swap(text, 'HEAD 0,17', 'HEAD 2,17');
  await expectText(page, one);
  from = pixelOf(one, REST, 'HEAD');
  await dragPixels(page, from, by(from, 1, -1), { steps: 12 });
  const two = swap(text, 'HEAD 0,17', 'HEAD 3,18');
  await expectText(page, two);

  await expect(stage(page)).toBeFocused();
  await page.keyboard.press('Control+z');
  await expectText(page, one);
  await expectStageShows(page, one, REST);
  await page.keyboard.press('Control+z');
  await expectText(page, text);
  await page.keyboard.press('Control+Shift+Z');
  await expectText(page, one);
  // The editor's own keys see the same history.
  await editorContent(page).locator('.cm-line').first().click();
  await page.keyboard.press('Control+Shift+Z');
  await expectText(page, two);
  await page.keyboard.press('Control+z');
  await expectText(page, one);
  await stage(page).focus();
  await page.keyboard.press('Control+y');
  await expectText(page, two);
  await expectStageShows(page, two, REST);
});

test('arrow keys nudge the selection by 1 pixel (Shift: 10, Alt: its anchor) when the stage has focus', async ({ page }) => {
  await start(page);
  await pickAnimation(page, 'Rest pose: SKELETON_STAND');
  const text = demoText();
  await clickPixel(page, pixelOf(text, REST, 'HEAD'));
  await expect(selectedPart(page)).toHaveText('HEAD');
  await page.keyboard.press('ArrowRight');
  await expectText(page, swap(text, 'HEAD 0,17', 'HEAD 1,17'));
  await page.keyboard.press('Shift+ArrowUp');
  await expectText(page, swap(text, 'HEAD 0,17', 'HEAD 1,27'));
  await page.keyboard.press('ArrowDown');
  let want = swap(text, 'HEAD 0,17', 'HEAD 1,26');
  await expectText(page, want);
  await expectStageShows(page, want, REST);
  // Alt: the image one pixel left, so the anchor one to the right.
  await page.keyboard.press('Alt+ArrowLeft');
  want = swap(want, 'BODYPARTS=HEAD 6,13;', 'BODYPARTS=HEAD 7,13;');
  await expectText(page, want);
  // Each nudge is its own undo step.
  await page.keyboard.press('Control+z');
  want = swap(text, 'HEAD 0,17', 'HEAD 1,26');
  await expectText(page, want);

  // In a frame, the frame's own move (picking another animation cleared the selection).
  await showFrame(page, 'ANIM_RUN', 2);
  await clickPixel(page, pixelOf(want, frame('ANIM_RUN', 2), 'HEAD'));
  await page.keyboard.press('ArrowLeft');
  want = swap(want, 'ANIM_RUN_2=ALL 0,1;HEAD 1,-1;', 'ANIM_RUN_2=ALL 0,1;HEAD 0,-1;');
  await expectText(page, want);
  await expectStageShows(page, want, frame('ANIM_RUN', 2));
  // In the editor the arrows move the cursor, never the part.
  await editorContent(page).locator('.cm-line').first().click();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowDown');
  await expectText(page, want);
});

test('a drag or nudge the entry\'s error makes unsafe is refused with a message, and nothing is written', async ({ page }) => {
  await start(page);
  await showFrame(page, 'ANIM_RUN', 2);
  // Break HEAD's piece in ANIM_RUN_2: `HEAD 1, -1` (a space in the vector). Selecting HEAD on
  // stage brings the editor's cursor to that piece.
  await clickPixel(page, pixelOf(demoText(), frame('ANIM_RUN', 2), 'HEAD'));
  await editorContent(page).focus();
  for (let i = 0; i < 'HEAD 1,'.length; i++) await page.keyboard.press('ArrowRight');
  await page.keyboard.type(' ');
  const broken = swap(demoText(), 'ANIM_RUN_2=ALL 0,1;HEAD 1,-1;', 'ANIM_RUN_2=ALL 0,1;HEAD 1, -1;');
  await expectText(page, broken);
  await showFrame(page, 'ANIM_RUN', 2);
  const undoBefore = await undoSteps(page);
  const from = pixelOf(broken, frame('ANIM_RUN', 2), 'HEAD');
  await dragPixels(page, from, by(from, 2, 0));
  const alert = page.getByRole('alert').filter({ hasText: 'Cannot move HEAD in ANIM_RUN_2' });
  await expect(alert).toBeVisible();
  await expect(alert).toContainText('Fix it first');
  await expectText(page, broken);
  expect(await undoSteps(page)).toBe(undoBefore);
  // A nudge says the same and writes nothing either.
  await page.getByRole('button', { name: 'Dismiss message' }).click();
  await expect(alert).toBeHidden();
  await stage(page).focus();
  await page.keyboard.press('ArrowUp');
  await expect(alert).toBeVisible();
  await expectText(page, broken);
  // Other joints of the frame are still editable.
  const torso = pixelOf(broken, frame('ANIM_RUN', 2), 'TORSO');
  await dragPixels(page, torso, by(torso, 1, 0));
  await expectText(page, swapLine(broken, 'ANIM_RUN_2=', 'ANIM_RUN_2=ALL 0,1;HEAD 1, -1;LEG_FRONT 1,1;LEG_BACK -1,-1;TAIL -1,3;WISP -1,1;TORSO 1,0'));
});

test('on the flipped stage a drag to the right moves the joint left in the frame', { tag: '@display' }, async ({ page }) => {
  await start(page);
  await pickAnimation(page, 'Rest pose: SKELETON_STAND');
  await setToggle(page, 'Flip', true);
  const text = demoText();
  const from = pixelOf(text, REST, 'HEAD');
  // Frame column c - 2 is shown two pixels to the right of c.
  const a = await framePixelOnPage(page, from[0], from[1]);
  const b = await framePixelOnPage(page, from[0] - 2, from[1]);
  expect(b.x).toBeGreaterThan(a.x);
  await dragPixels(page, from, by(from, -2, 0));
  const want = swap(text, 'HEAD 0,17', 'HEAD -2,17');
  await expectText(page, want);
  await expectStageShows(page, want, REST);
  // Nudges follow the screen too.
  await page.keyboard.press('ArrowRight');
  await expectText(page, swap(text, 'HEAD 0,17', 'HEAD -3,17'));
});

test('a joint without a part (HELD_ITEM) is grabbed by its handle when the Joints overlay shows it', { tag: '@display' }, async ({ page }) => {
  await start(page);
  await pickAnimation(page, 'Rest pose: SKELETON_STAND');
  await setToggle(page, 'Joints', true);
  const text = demoText();
  // HELD_ITEM 3,9 sits on frame pixel (28 + 3, 55 - 9); its handle is drawn over ARM_FRONT.
  const at: Pixel = [31, 46];
  await dragPixels(page, at, by(at, 2, -1));
  const want = swap(text, 'HELD_ITEM 3,9', 'HELD_ITEM 5,10');
  await expectText(page, want);
  await expect(selectedPart(page)).toHaveText('HELD_ITEM');
  await expectStageShows(page, want, REST);
  // Without the overlay, the same press picks the part under it.
  await setToggle(page, 'Joints', false);
  await clickPixel(page, pixelOf(want, REST, 'TORSO'));
  await clickPixel(page, at);
  await expect(selectedPart(page)).not.toHaveText('HELD_ITEM');
});

// @chromium: ShadowRoot.getSelection is Chromium's (Firefox has none); the test after this one
// checks what Firefox users see, the click into the text after a drag.
test('while a drag is held the editor\'s root skips the selection read; after it, clicking the text places the cursor as before', { tag: '@chromium' }, async ({ page }) => {
  await start(page);
  const text = demoText();
  // The text had focus first: the browser's selection is inside the editor when the drag begins.
  await editorContent(page).locator('.cm-line', { hasText: 'EXTENSION=' }).locator('span').first().click();
  const domSelection = () => page.evaluate(() => {
    const root = document.querySelector('.editor-host')!.shadowRoot as ShadowRoot & { getSelection(): Selection };
    const s = root.getSelection();
    return { type: s.type, inEditor: !!s.anchorNode && !!root.querySelector('.cm-content')!.contains(s.anchorNode) };
  });
  expect(await domSelection()).toEqual({ type: 'Caret', inEditor: true });
  await pickAnimation(page, 'Rest pose: SKELETON_STAND');
  const from = pixelOf(text, REST, 'HEAD');
  await dragPixels(page, from, by(from, 1, 0), { release: false });
  await expectText(page, swap(text, 'HEAD 0,17', 'HEAD 1,17'));
  expect(await domSelection()).toEqual({ type: 'None', inEditor: false });
  await page.mouse.up();
  const moved = swap(text, 'HEAD 0,17', 'HEAD 1,17');
  await expectText(page, moved);
  // Released: the real selection again, and a click in the text puts the cursor where clicked.
  expect((await domSelection()).type).not.toBe('None');
  // On the first letters of the key of the line shown (the selected joint's): a line is as wide as
  // the longest, so its middle may be off the pane, and lines scrolled away are still in the DOM.
  const line = editorContent(page).locator('.cm-line', { hasText: 'SKELETON_STAND=' });
  await line.locator('span').first().click({ position: { x: 3, y: 5 } });
  const lineStart = moved.indexOf('SKELETON_STAND=');
  await expect.poll(async () => {
    const { anchor, head } = await hook(page, 'selection');
    return anchor === head && head >= lineStart && head <= lineStart + 2;
  }).toBe(true);
  expect(await domSelection()).toEqual({ type: 'Caret', inEditor: true });
});

test('after a drag that began with the text focused, clicking the text places the cursor where clicked', async ({ page }) => {
  await start(page);
  const text = demoText();
  await editorContent(page).locator('.cm-line', { hasText: 'EXTENSION=' }).locator('span').first().click();
  await pickAnimation(page, 'Rest pose: SKELETON_STAND');
  const from = pixelOf(text, REST, 'HEAD');
  await dragPixels(page, from, by(from, 1, 0));
  const moved = swap(text, 'HEAD 0,17', 'HEAD 1,17');
  await expectText(page, moved);
  const line = editorContent(page).locator('.cm-line', { hasText: 'SKELETON_STAND=' });
  await line.locator('span').first().click({ position: { x: 3, y: 5 } });
  const lineStart = moved.indexOf('SKELETON_STAND=');
  await expect.poll(async () => {
    const { anchor, head } = await hook(page, 'selection');
    return anchor === head && head >= lineStart && head <= lineStart + 2;
  }).toBe(true);
  // Typing goes where the cursor is.
  const at = (await hook(page, 'selection')).head;
  await page.keyboard.type('X');
  await expectText(page, `${moved.slice(0, at)}X${moved.slice(at)}`);
});

test('the editor colours the moved numbers as numbers on every step of a drag, and the lines around as before', async ({ page }) => {
  const { problems } = await start(page);
  await showFrame(page, 'ANIM_RUN', 2);
  const text = demoText();
  const from = pixelOf(text, frame('ANIM_RUN', 2), 'HEAD');
  // Held: the colours are checked while the drag is still going.
  await dragPixels(page, from, by(from, 2, -1), { release: false });
  const want = swap(text, 'ANIM_RUN_2=ALL 0,1;HEAD 1,-1;', 'ANIM_RUN_2=ALL 0,1;HEAD 3,0;');
  await expectText(page, want);
  // Each line's coloured tokens, as the core's reading of the whole new text colours them.
  const doc = loadAdl(want);
  for (const start of ['ANIM_RUN=DELAY', 'ANIM_RUN_1=', 'ANIM_RUN_2=', 'ANIM_RUN_3=', 'ANIM_RUN_4=']) {
    const at = want.indexOf(start), end = want.indexOf('\n', at);
    const tokens = adlDecorations(doc, at, end).sort((a, b) => a.from - b.from)
      .map((r) => [String(r.value.spec.class), want.slice(r.from, r.to)]);
    expect(tokens.length).toBeGreaterThan(5);
    const line = editorContent(page).locator('.cm-line', { hasText: want.slice(at, end) });
    await expect.poll(() => line.locator('[class*="cm-adl-"]').evaluateAll((els) => els.map((e) => [e.className, e.textContent]))).toEqual(tokens);
  }
  await page.mouse.up();
  expect(problems).toEqual([]);
});

test('on a 5,000-line file a drag\'s steps that keep the text\'s length never join its lines; all reads as a fresh load', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const { problems } = await start(page, 4);
  const text = bigAdl(5000);
  await pasteText(page, text);
  await showFrame(page, 'ANIM_RUN', 2);
  const from = pixelOf(text, frame('ANIM_RUN', 2), 'HEAD');
  await dragPixels(page, from, by(from, 1, 0), { release: false });
  const before = await hook(page, 'textsBuilt');
  // Seven more steps, each its own pixel (and so its own text): HEAD 3,-1 to HEAD 9,-1.
  for (let i = 2; i <= 8; i++) {
    const p = await framePixelOnPage(page, from[0] + i, from[1]);
    await page.mouse.move(p.x, p.y);
  }
  const want = swap(text, 'ANIM_RUN_2=ALL 0,1;HEAD 1,-1;', 'ANIM_RUN_2=ALL 0,1;HEAD 9,-1;');
  await expect.poll(() => hook(page, 'selection')).toEqual({ anchor: want.indexOf('HEAD 9,-1;'), head: want.indexOf('HEAD 9,-1;') });
  expect(await hook(page, 'textsBuilt')).toBe(before);
  await expectText(page, want);
  await expectStageShows(page, want, frame('ANIM_RUN', 2));
  const marks = (t: string) => loadAdl(t).diagnostics.map(({ severity, code, from: f, to }) => ({ severity, code, from: f, to }));
  expect(await hook(page, 'diagnostics')).toEqual(marks(want));
  // A step that makes a number longer reads the whole text again, as before.
  const p = await framePixelOnPage(page, from[0] + 9, from[1]);
  await page.mouse.move(p.x, p.y);
  const longer = swap(text, 'ANIM_RUN_2=ALL 0,1;HEAD 1,-1;', 'ANIM_RUN_2=ALL 0,1;HEAD 10,-1;');
  await expectText(page, longer);
  await expectStageShows(page, longer, frame('ANIM_RUN', 2));
  expect(await hook(page, 'diagnostics')).toEqual(marks(longer));
  await page.mouse.up();
  expect(problems).toEqual([]);
});
