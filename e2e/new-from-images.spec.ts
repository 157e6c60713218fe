// "New character from images" (issue 17.1): part images that match no part of the New document
// (a drop, a dropped folder, Open folder) or picked with "New from images" open a dialog that shows
// the proposed character assembled; "Create character" writes the whole text as one undo step and
// holds the images as the parts. The images are made here, each part one solid colour.
import { encodePng, encodeTga, proposeCharacter, type ImageFile, type RgbaImage } from '../src/adl/index.ts';
import { NEW_TEMPLATE } from '../src/io/templates.ts';
import { dropFiles, dropTree, files, lastNotice, type FakeFile } from './support/files.ts';
import { editorContent, hook, openStudio, pause, screenshot, stagePixels } from './support/studio.ts';
import { expect, test, type Dialog, type Locator, type Page } from './support/test.ts';

test.use({ reducedMotion: 'reduce' });

interface Part { name: string; width: number; height: number; rgb: [number, number, number] }

const BOB: Part[] = [
  { name: 'head', width: 8, height: 8, rgb: [230, 60, 60] },
  { name: 'torso', width: 10, height: 12, rgb: [60, 200, 90] },
  { name: 'arm_left', width: 3, height: 10, rgb: [60, 90, 230] },
  { name: 'arm_right', width: 3, height: 10, rgb: [240, 200, 40] },
  { name: 'leg_left', width: 4, height: 8, rgb: [200, 60, 220] },
  { name: 'leg_right', width: 5, height: 9, rgb: [40, 210, 220] },
];

function solid(p: Part): RgbaImage {
  const data = new Uint8Array(p.width * p.height * 4);
  for (let i = 0; i < p.width * p.height; i++) data.set([...p.rgb, 255], i * 4);
  return { width: p.width, height: p.height, data };
}

/** bob_head.png, …; `tga` names the parts written as TGA instead. */
function bobFiles(folder = '', tga: string[] = []): FakeFile[] {
  return BOB.map((p) => tga.includes(p.name)
    ? { path: `${folder}bob_${p.name}.tga`, bytes: encodeTga(solid(p)) }
    : { path: `${folder}bob_${p.name}.png`, bytes: encodePng(solid(p)) });
}

const asImageFiles = (list: FakeFile[]): ImageFile[] => list.map((f, i) => ({ path: f.path, width: BOB[i]!.width, height: BOB[i]!.height }));

/** Reloads; the page asks before leaving unsaved work, and the test says leave. */
async function reloadKeepingWork(page: Page): Promise<void> {
  const leave = (d: Dialog) => void d.accept();
  page.on('dialog', leave);
  await page.reload();
  await page.waitForFunction(() => (window.__adlStudio?.draws() ?? 0) > 0 && window.__adlStudio?.frame() !== null);
  page.off('dialog', leave);
}

function dialog(page: Page): Locator {
  return page.getByRole('dialog', { name: 'New character from images' });
}

/** How many pixels of each part's colour an RGBA buffer holds. */
function countColours(data: ArrayLike<number>): number[] {
  const out = BOB.map(() => 0);
  for (let i = 0; i < data.length; i += 4) {
    const k = BOB.findIndex((p) => p.rgb[0] === data[i] && p.rgb[1] === data[i + 1] && p.rgb[2] === data[i + 2] && data[i + 3] === 255);
    if (k >= 0) out[k]!++;
  }
  return out;
}

/** The dialog's preview canvas, as drawn (its own pixels, not a screenshot). */
async function previewPixels(page: Page): Promise<number[]> {
  return dialog(page).getByRole('img', { name: 'The proposed character, assembled' }).evaluate((c: HTMLCanvasElement) => {
    const ctx = c.getContext('2d')!;
    return Array.from(ctx.getImageData(0, 0, c.width, c.height).data);
  });
}

/** Every pixel of every part on the stage's composed frame. */
async function expectWholeCharacterOnStage(page: Page): Promise<void> {
  await expect.poll(async () => countColours((await hook(page, 'frame'))?.data ?? [])).toEqual(BOB.map((p) => p.width * p.height));
}

async function newDocument(page: Page): Promise<void> {
  await openStudio(page);
  await pause(page);
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await expect.poll(() => hook(page, 'text')).toBe(NEW_TEMPLATE);
}

test('part images dropped on a New document: the proposal assembled, a renamed part, Create character as one undo step', async ({ page }) => {
  await newDocument(page);
  const bob = bobFiles();
  await dropFiles(page, bob);
  const d = dialog(page);
  await expect(d).toBeVisible();
  await expect(d).toContainText('SPRITESHEET');
  await expect(d.locator('dd').first()).toHaveText('bob_');
  await expect(d.locator('dd').nth(1)).toHaveText('.png');
  await expect(d).toContainText('bottom centre');
  // The preview is the character composed: every pixel of every image is drawn.
  expect(countColours(await previewPixels(page))).toEqual(BOB.map((p) => p.width * p.height));
  await expect(d.getByLabel('bob_head.png')).toHaveValue('HEAD');

  // Renaming a part re-proposes: the head named NOGGIN is no longer placed as a head.
  const before = await previewPixels(page);
  await d.getByLabel('bob_head.png').fill('noggin');
  await expect(d.locator('pre')).toContainText('NOGGIN 4,7');
  await expect(d.locator('pre')).not.toContainText('HEAD');
  await expect.poll(async () => (await previewPixels(page)).join() === before.join()).toBe(false);
  await expect(d).toContainText('bob_head.png: the game opens bob_noggin.png for NOGGIN');
  // Back to a head, and the back arm given another name: that one is written.
  await d.getByLabel('bob_head.png').fill('HEAD');
  await d.getByLabel('bob_arm_left.png').fill('ARM_BACK');
  const names = new Map([['bob_head.png', 'HEAD'], ['bob_arm_left.png', 'ARM_BACK']]);
  const want = proposeCharacter(asImageFiles(bob), names).text;
  await expect(d.locator('pre')).toHaveText(want);

  const undoBefore = (await hook(page, 'history')).undo;
  await d.getByRole('button', { name: 'Create character' }).click();
  await expect(d).toBeHidden();
  const text = await hook(page, 'text');
  expect(text).toBe(want);
  expect(text).toContain('SPRITESHEET=bob_\n');
  expect(text).toContain('EXTENSION=.png\n');
  for (const key of ['BODYPARTS=', 'SKELETON_STAND=', 'ANIM_IDLE=', 'ANIM_IDLE_1=', 'ANIM_RUN=', 'ANIM_RUN_1=']) expect(text).toContain(`\n${key}`);
  expect((await hook(page, 'diagnostics')).filter((x) => x.severity === 'error')).toEqual([]);
  // The images are the parts (the renamed one with the game's file name to rename it to).
  const held = await files(page, 'images');
  expect(held.map((i) => `${i.part}=${i.path}`).sort()).toEqual(['ARM_BACK=bob_arm_left.png', 'ARM_RIGHT=bob_arm_right.png', 'HEAD=bob_head.png',
    'LEG_LEFT=bob_leg_left.png', 'LEG_RIGHT=bob_leg_right.png', 'TORSO=bob_torso.png']);
  expect(held.find((i) => i.part === 'ARM_BACK')!.warning).toContain('bob_arm_back.png');
  await expectWholeCharacterOnStage(page);
  await expect(page.locator('.file-name')).toHaveText('bob.properties');
  await expect(page.locator('.unsaved-mark')).toBeVisible();
  expect((await hook(page, 'history')).undo).toBe(undoBefore + 1);

  // One Ctrl+Z takes the whole text back.
  await editorContent(page).click();
  await page.keyboard.press('Control+z');
  await expect.poll(() => hook(page, 'text')).toBe(NEW_TEMPLATE);
  await page.keyboard.press('Control+Shift+Z');
  await expect.poll(() => hook(page, 'text')).toBe(want);
});

test('the created character is on the stage on screen', { tag: '@display' }, async ({ page }) => {
  await newDocument(page);
  await dropFiles(page, bobFiles());
  await dialog(page).getByRole('button', { name: 'Create character' }).click();
  await expectWholeCharacterOnStage(page);
  // The notice saying it was created sits over the stage's foot: out of the way first.
  await page.getByRole('log', { name: 'File messages' }).getByRole('button', { name: 'Dismiss message' }).click();
  await expect(page.locator('.file-notice')).toHaveCount(0);
  const px = stagePixels(await screenshot(page));
  const seen = BOB.map((p) => {
    for (let i = 0; i < px.length; i += 3) if (px[i] === p.rgb[0] && px[i + 1] === p.rgb[1] && px[i + 2] === p.rgb[2]) return true;
    return false;
  });
  expect(seen).toEqual(BOB.map(() => true));
});

test('Escape and Cancel write nothing; images dropped on a document that is not New are not proposed', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  const demo = await hook(page, 'text');
  await dropFiles(page, bobFiles());
  await expect(lastNotice(page)).toContainText('No image was used');
  await expect(dialog(page)).toHaveCount(0);
  expect(await hook(page, 'text')).toBe(demo);

  await page.getByRole('button', { name: 'New', exact: true }).click();
  await dropFiles(page, bobFiles());
  await expect(dialog(page)).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(dialog(page)).toHaveCount(0);
  expect(await hook(page, 'text')).toBe(NEW_TEMPLATE);
  expect(await files(page, 'images')).toEqual([]);

  await dropFiles(page, bobFiles());
  await dialog(page).getByRole('button', { name: 'Cancel' }).click();
  await expect(dialog(page)).toHaveCount(0);
  expect(await hook(page, 'text')).toBe(NEW_TEMPLATE);
});

test('TGA and PNG mixed: the majority is EXTENSION, the others are named, every image is a part, one that cannot be read is left out', async ({ page }) => {
  await newDocument(page);
  const mix = bobFiles('', ['head', 'torso', 'leg_left', 'leg_right']);
  await dropFiles(page, [...mix, { path: 'bob_tail.png', bytes: 'not a PNG' }]);
  const d = dialog(page);
  await expect(d.locator('dd').nth(1)).toHaveText('.tga');
  await expect(d).toContainText('bob_tail.png is not used');
  await expect(d.getByLabel('bob_tail.png')).toHaveCount(0);
  await expect(d).toContainText('Not .tga, so the game would not open them as they are: bob_arm_left.png, bob_arm_right.png');
  expect(countColours(await previewPixels(page))).toEqual(BOB.map((p) => p.width * p.height));
  await d.getByRole('button', { name: 'Create character' }).click();
  const text = await hook(page, 'text');
  expect(text).toBe(proposeCharacter(asImageFiles(mix)).text);
  expect(text).toContain('EXTENSION=.tga\n');
  const held = await files(page, 'images');
  expect(held.map((i) => i.path).sort()).toEqual(mix.map((f) => f.path).sort());
  expect(held.find((i) => i.part === 'ARM_LEFT')!.warning).toContain('bob_arm_left.tga');
  await expectWholeCharacterOnStage(page);
});

test('a dropped folder and Open folder propose the character with the folder in SPRITESHEET', async ({ page }) => {
  const bob = bobFiles('bob/');
  const wire = bob.map((f) => ({ name: f.path.split('/').pop()!, b64: Buffer.from(f.bytes as Uint8Array).toString('base64') }));
  await page.addInitScript((list) => {
    const file = (name: string, b64: string) => ({ kind: 'file', name, getFile: async () => new File([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], name) });
    const dir = (name: string, children: object[]) => ({ kind: 'directory', name, async *values() { yield* children; } });
    Object.assign(window, { showDirectoryPicker: async () => dir('bob', list.map((f) => file(f.name, f.b64))) });
  }, wire);
  await newDocument(page);
  await dropTree(page, bob);
  await expect(dialog(page).locator('dd').first()).toHaveText('bob/bob_');
  await dialog(page).getByRole('button', { name: 'Create character' }).click();
  expect(await hook(page, 'text')).toContain('SPRITESHEET=bob/bob_\n');
  await expectWholeCharacterOnStage(page);

  // Open folder on a New document: the picked folder's files are walked from inside it.
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await expect.poll(() => hook(page, 'text')).toBe(NEW_TEMPLATE);
  await page.getByRole('button', { name: 'Open folder' }).click();
  await expect(dialog(page)).toBeVisible();
  await dialog(page).getByRole('button', { name: 'Create character' }).click();
  await expect.poll(() => hook(page, 'text')).toContain('BODYPARTS=');
  await expectWholeCharacterOnStage(page);
});

test('the "New from images" command picks images, and asks before replacing unsaved work', async ({ page, browserName }) => {
  await openStudio(page);
  await pause(page);
  expect(await hook(page, 'commands')).toContain('new-from-images');
  // Unsaved work in the demo's text.
  await editorContent(page).locator('.cm-line').first().click();
  await page.keyboard.press('End');
  await page.keyboard.type(' mine');
  const edited = await hook(page, 'text');
  const bob = bobFiles();
  const chooser = page.waitForEvent('filechooser');
  await page.getByRole('button', { name: 'New from images' }).click();
  const picker = await chooser;
  expect(picker.isMultiple()).toBe(true);
  await picker.setFiles(bob.map((f) => ({ name: f.path, mimeType: 'image/png', buffer: Buffer.from(f.bytes as Uint8Array) })));
  await expect(dialog(page)).toBeVisible();
  await dialog(page).getByRole('button', { name: 'Create character' }).click();
  // The confirmation New and Open use: cancelling it writes nothing.
  const ask = page.getByRole('dialog', { name: 'Replace unsaved changes?' });
  await expect(ask).toBeVisible();
  await ask.getByRole('button', { name: 'Cancel' }).click();
  expect(await hook(page, 'text')).toBe(edited);

  // In Firefox driven over WebDriver BiDi, a picker answered with setFiles stays open as far as
  // Firefox knows (the input hears no close or cancel), and Firefox opens one picker per input at
  // a time: that input's next click opens none. A user always closes the picker. So there the
  // second pick is made on the page reloaded, which brings back the unsaved work and its undo history.
  if (browserName === 'firefox') {
    await reloadKeepingWork(page);
    expect(await hook(page, 'text')).toBe(edited);
  }
  const again = page.waitForEvent('filechooser');
  await page.getByRole('button', { name: 'New from images' }).click();
  await (await again).setFiles(bob.map((f) => ({ name: f.path, mimeType: 'image/png', buffer: Buffer.from(f.bytes as Uint8Array) })));
  await dialog(page).getByRole('button', { name: 'Create character' }).click();
  await ask.getByRole('button', { name: 'Replace' }).click();
  await expect.poll(() => hook(page, 'text')).toBe(proposeCharacter(asImageFiles(bob)).text);
  await expectWholeCharacterOnStage(page);
  // Undo brings the unsaved text back.
  await editorContent(page).click();
  await page.keyboard.press('Control+z');
  await expect.poll(() => hook(page, 'text')).toBe(edited);
});
