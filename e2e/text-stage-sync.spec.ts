// The text and the stage follow each other both ways: the cursor's line picks what the stage
// shows, a clicked thumbnail puts the cursor on its frame's line (the stage keeps the focus), a
// joint's hover describes its own line's frame, and selecting or nudging a part keeps the start of
// its line in view in a narrow editor (or lines wrap, when the user asks).
import { expect, test, type Page } from './support/test.ts';
import { layoutFrame, loadAdl, type View } from '../src/adl/index.ts';
import { bigAdl } from './support/bench.ts';
import { demoText } from './support/core.ts';
import { clickPixel, pasteText, pixelOf, selectedPart, showFrame, swap } from './support/drag.ts';
import { editorContent, frameCounter, hook, openStudio, pause, pickAnimation, setZoom, stage } from './support/studio.ts';

const demo = demoText();
const animSelect = (page: Page) => page.getByLabel('Animation', { exact: true });
const scroller = (page: Page) => page.getByRole('region', { name: 'ADL source' }).locator('.cm-scroller');

/** Scrolls the editor so the demo's first line starting with `text` is drawn (only lines in view are in the DOM). */
async function scrollToLine(page: Page, text: string) {
  const n = demo.split('\n').findIndex((l) => l.startsWith(text));
  await scroller(page).evaluate((el, k) => {
    const h = el.querySelector('.cm-line')!.getBoundingClientRect().height;
    el.scrollTop = Math.max(0, (k - 5) * h);
  }, n);
  await expect(editorContent(page).locator('.cm-line', { hasText: text }).first()).toBeVisible();
}

/** Clicks into the first line holding `text`, just after it. */
async function clickAfter(page: Page, text: string) {
  await scrollToLine(page, text);
  const line = editorContent(page).locator('.cm-line', { hasText: text }).first();
  const box = await textBox(line, text);
  await page.mouse.click(box.x + box.width - 1, box.y + box.height / 2);
}

/** The screen box of the first occurrence of `text` in an editor line. */
function textBox(line: ReturnType<typeof editorContent>, text: string) {
  return line.evaluate((el, t) => {
    const walker = document.createTreeWalker(el, NodeFilter.SHOW_TEXT);
    let all = '';
    const nodes: { node: Text; at: number }[] = [];
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      nodes.push({ node: n as Text, at: all.length });
      all += n.textContent;
    }
    const i = all.indexOf(t);
    const locate = (k: number) => {
      const e = [...nodes].reverse().find((x) => x.at <= k)!;
      return [e.node, k - e.at] as const;
    };
    const r = document.createRange();
    r.setStart(...locate(i));
    r.setEnd(...locate(i + t.length - 1));
    const b = r.getBoundingClientRect();
    return { x: b.x, y: b.y, width: b.width + 7, height: b.height };
  }, text);
}

test('the cursor in an ANIM_X_N line shows frame N of ANIM_X; in a SKELETON_ line, that rest pose', async ({ page }) => {
  const { problems } = await openStudio(page);
  await clickAfter(page, 'ANIM_WALK_3=');
  await expect(animSelect(page)).toHaveValue('anim:ANIM_WALK');
  await expect(frameCounter(page)).toHaveText('3 / 8');
  await expect(page.getByRole('button', { name: 'Play', exact: true })).toBeVisible();
  await page.keyboard.press('ArrowDown');
  await expect(frameCounter(page)).toHaveText('4 / 8');
  await clickAfter(page, 'SKELETON_STAND=');
  await expect(animSelect(page)).toHaveValue('skel:SKELETON_STAND');
  await clickAfter(page, 'ANIM_RUN_2=');
  await expect(animSelect(page)).toHaveValue('anim:ANIM_RUN');
  await expect(frameCounter(page)).toHaveText('2 / 4');
  expect(problems).toEqual([]);
});

test('a clicked thumbnail puts the cursor on its frame\'s line, scrolled into view, and the stage keeps the focus', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const { problems } = await openStudio(page);
  await pause(page);
  const text = bigAdl(3000);
  await pasteText(page, text);
  await page.keyboard.press('Control+Home');
  const last = [...text.matchAll(/^(ANIM_[A-Z]+)=/gm)].pop()![1]!;
  await pickAnimation(page, last);
  await stage(page).focus();
  await page.getByRole('region', { name: 'Timeline' }).getByRole('group', { name: 'Thumbnails' }).getByRole('button', { name: '5', exact: true }).click();
  await expect(frameCounter(page)).toHaveText('5 / 8');
  await expect.poll(async () => (await hook(page, 'selection')).head).toBe(text.indexOf(`\n${last}_5=`) + 1);
  await expect(stage(page)).toBeFocused();
  const line = editorContent(page).locator('.cm-line', { hasText: `${last}_5=` });
  await expect(line).toBeInViewport();
  expect(problems).toEqual([]);
});

test('hovering a joint on an ANIM_X_1 line describes frame 1, whatever frame the stage shows', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await showFrame(page, 'ANIM_RUN', 4);
  await scrollToLine(page, 'ANIM_RUN_1=');
  const line = editorContent(page).locator('.cm-line', { hasText: 'ANIM_RUN_1=' });
  const box = await textBox(line, 'ARM_FRONT');
  await page.mouse.move(box.x + 4, box.y + box.height / 2);
  const tip = page.locator('.cm-adl-hover');
  await expect(tip).toContainText('ARM_FRONT in ANIM_RUN frame 1:');
  const j = layoutFrame(loadAdl(demo).model, { kind: 'animation', animation: 'ANIM_RUN', frame: 1 })!.joints.find((k) => k.joint === 'ARM_FRONT')!;
  const j4 = layoutFrame(loadAdl(demo).model, { kind: 'animation', animation: 'ANIM_RUN', frame: 4 })!.joints.find((k) => k.joint === 'ARM_FRONT')!;
  expect([j.x, j.y]).not.toEqual([j4.x, j4.y]);
  await expect(tip).toContainText(`joint at ${j.x},${j.y} from the origin`);
  await expect(frameCounter(page)).toHaveText('4 / 4');
});

const RUN1: View = { kind: 'animation', animation: 'ANIM_RUN', frame: 1 };

test('selecting or nudging a part keeps the start of its line in view when the piece fits', async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  await setZoom(page, 6);
  await showFrame(page, 'ANIM_RUN', 1);
  const sc = scroller(page);
  const fits = await sc.evaluate((el) => el.scrollWidth > el.clientWidth);
  expect(fits, 'the editor is narrower than the ANIM_RUN_1 line').toBe(true);
  // WISP is the line's last piece: the editor scrolls to it.
  await clickPixel(page, pixelOf(demo, RUN1, 'WISP'));
  await expect(selectedPart(page)).toHaveText('WISP');
  await expect.poll(() => sc.evaluate((el) => el.scrollLeft)).toBeGreaterThan(0);
  // HEAD is near the start: the whole start of the line comes back, key included.
  await clickPixel(page, pixelOf(demo, RUN1, 'HEAD'));
  await expect(selectedPart(page)).toHaveText('HEAD');
  const keyShown = async () => {
    const gutters = (await page.getByRole('region', { name: 'ADL source' }).locator('.cm-gutters').boundingBox())!;
    const key = await textBox(editorContent(page).locator('.cm-line', { hasText: 'ANIM_RUN_1=' }), 'ANIM_RUN_1=');
    return key.x >= gutters.x + gutters.width - 0.5;
  };
  await expect.poll(keyShown).toBe(true);
  await stage(page).focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => hook(page, 'text')).toBe(swap(demo, 'ANIM_RUN_1=HEAD 1,-1', 'ANIM_RUN_1=HEAD 2,-1'));
  await expect.poll(keyShown).toBe(true);
  expect(problems).toEqual([]);
});

test('"Wrap lines" wraps long lines instead of scrolling sideways, and is remembered', async ({ page }) => {
  await openStudio(page);
  const wrap = page.getByRole('region', { name: 'ADL source' }).getByRole('button', { name: 'Wrap lines', exact: true });
  await expect(wrap).toHaveAttribute('aria-pressed', 'false');
  const sc = scroller(page);
  expect(await sc.evaluate((el) => el.scrollWidth > el.clientWidth)).toBe(true);
  await wrap.click();
  await expect(wrap).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(() => sc.evaluate((el) => el.scrollWidth - el.clientWidth)).toBeLessThanOrEqual(0);
  await page.reload();
  await page.waitForFunction(() => (window.__adlStudio?.draws() ?? 0) > 0);
  await expect(wrap).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(() => sc.evaluate((el) => el.scrollWidth - el.clientWidth)).toBeLessThanOrEqual(0);
  await wrap.click();
  await expect(wrap).toHaveAttribute('aria-pressed', 'false');
  expect(await sc.evaluate((el) => el.scrollWidth > el.clientWidth)).toBe(true);
});
