// The portrait in the Preview panel (ADL-ENGINE.md §8): the core's 48 × 48 picture of HEAD (with
// HAIR and HAIR_FORE), live as the text and the images change, and the game's crash when HEAD
// has an image but no BODYPARTS entry.
import { expect, test, type Page } from './support/test.ts';
import { buildPortrait, decodeImage, loadAdl, type RgbaImage } from '../src/adl/index.ts';
import { demoText, partImages } from './support/core.ts';
import { pasteText } from './support/drag.ts';
import { dropFiles, dropTree, foxText, kitImages, partRow, publicFile } from './support/files.ts';
import { openStudio, pause } from './support/studio.ts';

const LABEL = 'Portrait, as the game\'s menus show it';
const demo = demoText();

/** The portrait canvas's pixels as the page holds them. */
async function shownPortrait(page: Page): Promise<number[]> {
  return page.getByRole('img', { name: LABEL }).evaluate((c: HTMLCanvasElement) => Array.from(c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data));
}

/** True when the canvas shows the image: exact where opaque or clear, within the canvas's rounding of translucent pixels. */
function same(shown: number[], want: RgbaImage): boolean {
  if (shown.length !== want.data.length) return false;
  for (let i = 0; i < shown.length; i += 4) {
    const a = want.data[i + 3]!;
    if (shown[i + 3] !== a) return false;
    if (a === 0) continue;
    const tolerance = a === 255 ? 0 : Math.ceil(255 / a);
    for (let c = 0; c < 3; c++) if (Math.abs(shown[i + c]! - want.data[i + c]!) > tolerance) return false;
  }
  return true;
}

function expected(text: string, head: RgbaImage | undefined): RgbaImage {
  const p = buildPortrait(loadAdl(text).model, (n) => (n === 'HEAD' ? head : undefined));
  if (!p.ok) throw new Error(p.reason);
  return p.image;
}

test('the Preview panel shows the demo\'s portrait exactly as the core builds it', async ({ page }) => {
  const { problems } = await openStudio(page);
  const portrait = page.getByRole('region', { name: 'Preview' }).getByRole('img', { name: LABEL });
  await expect(portrait).toBeVisible();
  await expect(page.getByRole('region', { name: 'Preview' }).getByText(LABEL)).toBeVisible();
  expect(await portrait.evaluate((c: HTMLCanvasElement) => [c.width, c.height])).toEqual([48, 48]);
  const want = expected(demo, partImages(demo).get('HEAD'));
  expect(want.data.some((v, i) => i % 4 === 3 && v > 0)).toBe(true);
  await expect.poll(async () => same(await shownPortrait(page), want)).toBe(true);
  expect(problems).toEqual([]);
});

test('live: an image dropped on HEAD becomes the portrait', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  const torso = publicFile('demo/kit/kit_torso.tga');
  await dropFiles(page, [{ path: 'face.tga', bytes: torso }], partRow(page, 'HEAD'));
  const decoded = decodeImage(new Uint8Array(torso), 'face.tga');
  if (!decoded.ok) throw new Error(decoded.error);
  const want = expected(demo, decoded.image);
  await expect.poll(async () => same(await shownPortrait(page), want)).toBe(true);
  expect(same(await shownPortrait(page), expected(demo, partImages(demo).get('HEAD')))).toBe(false);
});

test.use({ permissions: ['clipboard-read', 'clipboard-write'] });

test('HEAD\'s image without a HEAD entry: the game crashes when the sprite is created, and there is no portrait', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  const noHead = demo.replace('BODYPARTS=HEAD 6,13;\\\n          ', 'BODYPARTS=');
  expect(noHead).not.toBe(demo);
  await pasteText(page, noHead);
  await expect(page.locator('.load-state')).toHaveText('Game loads this file, but crashes when the player\'s sprite is created');
  const item = page.getByRole('region', { name: 'Problems' }).getByRole('listitem').filter({ hasText: 'HEAD has an image (demo/kit/kit_head.tga) but no BODYPARTS entry' });
  await expect(item).toContainText('Error');
  const preview = page.getByRole('region', { name: 'Preview' });
  await expect(preview.getByText('HEAD has an image but no BODYPARTS entry: the game crashes when the player\'s sprite is created.')).toBeVisible();
  await expect(preview.getByRole('img', { name: LABEL })).toHaveAttribute('data-state', 'none');
  // Back: the portrait returns as the text does.
  await pasteText(page, demo);
  await expect(preview.getByRole('img', { name: LABEL })).toHaveAttribute('data-state', 'shown');
  await expect(page.locator('.load-state')).toHaveText('Game loads this file');
});

test('a HAIR image opened with the file: without a HAIR entry the game crashes; with one, the portrait wears it', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  const hairBytes = publicFile('demo/kit/kit_wisp.tga');
  await dropTree(page, [{ path: 'fox/fox.properties', bytes: foxText() }, ...kitImages('fox_', 'fox/'), { path: 'fox/fox_hair.tga', bytes: hairBytes }]);
  await expect(page.locator('.file-name')).toHaveText('fox.properties');
  await expect(page.locator('.load-state')).toHaveText('Game loads this file, but crashes when the player\'s sprite is created');
  await expect(page.getByRole('region', { name: 'Problems' }).getByRole('listitem')
    .filter({ hasText: 'HAIR has an image (sprites/fox/fox_hair.tga) but no BODYPARTS entry' })).toContainText('Error');
  // With a HAIR entry the portrait has the hair, placed by its anchor against HEAD's.
  const withHair = foxText().replace('BODYPARTS=HEAD 6,13;', 'BODYPARTS=HEAD 6,13;HAIR 9,11;');
  await pasteText(page, withHair);
  await expect(page.locator('.load-state')).toHaveText('Game loads this file');
  const hair = decodeImage(new Uint8Array(hairBytes), 'fox_hair.tga');
  if (!hair.ok) throw new Error(hair.error);
  const head = partImages(demo).get('HEAD');
  const p = buildPortrait(loadAdl(withHair).model, (n) => (n === 'HEAD' ? head : n === 'HAIR' ? hair.image : undefined));
  if (!p.ok) throw new Error(p.reason);
  expect(same(Array.from(p.image.data), expected(demo, head))).toBe(false);
  await expect.poll(async () => same(await shownPortrait(page), p.image)).toBe(true);
});
