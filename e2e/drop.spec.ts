// Dropping files and folders anywhere on the window: the ADL becomes the document, images are
// matched to parts by the game's naming rule, and what was not used is listed with the reason.
import { composeFrame, decodeImage, encodePng, loadAdl, type RgbaImage } from '../src/adl/index.ts';
import { dropFiles, dropTree, expect, files, foxText, kitImages, kitText, lastNotice, partRow, partsPanel, publicFile, test } from './support/files.ts';
import { editorContent, hook, openStudio, pause } from './support/studio.ts';

// The demo does not start playing: less drawing, steadier timing on slow machines.
test.use({ reducedMotion: 'reduce' });

function kitImage(part: string): RgbaImage {
  const r = decodeImage(new Uint8Array(publicFile(`demo/kit/kit_${part}.tga`)), part);
  if (!r.ok) throw new Error(r.error);
  return r.image;
}

/** The frame the game composes for text with the demo's images, by part. */
function expected(text: string, view: { kind: 'animation'; animation: string; frame: number }): number[] {
  const model = loadAdl(text).model;
  const images = new Map(model.parts.map((p) => [p.name, kitImage(p.name.toLowerCase())]));
  return Array.from(composeFrame(model, view, images)!.data);
}

test('dropping an ADL file with its images opens it: text, images, title, parts and stage', async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  await dropFiles(page, [{ path: 'fox.properties', bytes: foxText() }, ...kitImages('fox_')]);
  await expect(page.locator('.file-name')).toHaveText('fox.properties');
  expect(await hook(page, 'text')).toBe(foxText());
  await expect(lastNotice(page)).toContainText('Opened fox.properties');
  await expect(lastNotice(page)).toContainText('9 of 9 part images found');
  await expect(partsPanel(page).getByRole('listitem')).toHaveCount(9);
  await expect(partRow(page, 'HEAD')).toContainText('fox_head.tga');
  await expect(partRow(page, 'HEAD').locator('.part-status')).toHaveText('loaded');
  expect((await files(page, 'images')).map((i) => i.part).sort()).toEqual(['ARM_BACK', 'ARM_FRONT', 'HEAD', 'LEG_BACK', 'LEG_FRONT', 'SHADOW', 'TAIL', 'TORSO', 'WISP']);
  // Opening is not an edit: nothing to save yet, and undo has nothing to take back.
  await expect(page.locator('.unsaved-mark')).toBeHidden();
  await expect(page).toHaveTitle('fox.properties — ADL Studio');
  const ui = await hook(page, 'ui');
  const view = ui.picked as { kind: 'animation'; animation: string; frame: number };
  expect((await hook(page, 'frame'))!.data).toEqual(expected(foxText(), view));
  expect(problems).toEqual([]);
});

test('an ADL file alone, then its images: parts go from missing to loaded', async ({ page }) => {
  await openStudio(page);
  await dropFiles(page, [{ path: 'fox.properties', bytes: foxText() }]);
  await expect(lastNotice(page)).toContainText('0 of 9 part images found');
  await expect(partRow(page, 'TORSO').locator('.part-status')).toHaveText('missing');
  await dropFiles(page, kitImages('fox_').slice(0, 3));
  await expect(lastNotice(page)).toContainText('3 part images loaded');
  await expect(partRow(page, 'HEAD').locator('.part-status')).toHaveText('loaded');
  await expect(partRow(page, 'ARM_FRONT').locator('.part-status')).toHaveText('loaded');
  await expect(partRow(page, 'LEG_FRONT').locator('.part-status')).toHaveText('missing');
  expect(await hook(page, 'text')).toBe(foxText());
});

test('other extension and other case match with a warning; unmatched files are listed with the reason', async ({ page }) => {
  await openStudio(page);
  await dropFiles(page, [{ path: 'fox.properties', bytes: foxText() }]);
  const headPng = encodePng(kitImage('head'));
  await dropFiles(page, [
    { path: 'fox_head.png', bytes: headPng },
    { path: 'FOX_TORSO.TGA', bytes: publicFile('demo/kit/kit_torso.tga') },
    { path: 'fox_tail.tga', bytes: publicFile('demo/kit/kit_tail.tga') },
    { path: 'wolf_head.tga', bytes: publicFile('demo/kit/kit_head.tga') },
    { path: 'notes.md', bytes: '# notes' },
    { path: 'photo.jpg', bytes: 'not really' },
  ]);
  const notice = lastNotice(page);
  await expect(notice).toContainText('3 part images loaded');
  await expect(notice).toContainText('fox_head.png: used for HEAD, but the game looks for fox_head.tga, not fox_head.png');
  await expect(notice).toContainText('FOX_TORSO.TGA: used for TORSO');
  await expect(notice).toContainText('case-sensitive');
  await expect(notice).toContainText('wolf_head.tga: no body part uses this file name; the game looks for names such as fox_head.tga');
  await expect(notice).toContainText('notes.md: not an ADL or image file');
  await expect(notice).toContainText('photo.jpg: only TGA and PNG images can be read');
  await expect(partRow(page, 'HEAD').locator('.part-status')).toHaveText('loaded');
  await expect(partRow(page, 'HEAD').locator('.part-note')).toContainText('the game looks for fox_head.tga');
  await expect(partRow(page, 'TORSO').locator('.part-note')).toContainText('case-sensitive');
  const images = await files(page, 'images');
  expect(images.find((i) => i.part === 'HEAD')).toMatchObject({ path: 'fox_head.png', state: 'loaded' });
  expect(images.find((i) => i.part === 'TAIL')!.warning).toBeUndefined();
});

test('a dropped folder is walked: the characters are offered, images matched by their path', async ({ page }) => {
  await openStudio(page);
  const wolf = foxText().replace('sprites/fox/fox_', 'sprites/wolf/wolf_');
  await dropTree(page, [
    { path: 'game/chars/fox.properties', bytes: foxText() },
    { path: 'game/chars/wolf.properties', bytes: wolf },
    { path: 'game/chars/README.txt', bytes: 'notes' },
    ...kitImages('fox_', 'game/sprites/fox/'),
    // The same names in another folder: SPRITESHEET's path decides.
    ...kitImages('fox_', 'game/old/').slice(0, 2).map((f) => ({ ...f, bytes: publicFile('demo/kit/kit_wisp.tga') })),
  ]);
  const dialog = page.getByRole('dialog', { name: 'Which character?' });
  await expect(dialog).toBeVisible();
  await expect(dialog.getByRole('button')).toHaveText([/fox\.properties/, /wolf\.properties/, 'Cancel']);
  await dialog.getByRole('button', { name: /fox\.properties/ }).click();
  await expect(page.locator('.file-name')).toHaveText('fox.properties');
  await expect(lastNotice(page)).toContainText('9 of 9 part images found');
  await expect(lastNotice(page)).toContainText('game/chars/README.txt: a .txt file beside .properties files');
  await expect(lastNotice(page)).toContainText('game/old/fox_head.tga: another file already matched HEAD');
  const head = (await files(page, 'images')).find((i) => i.part === 'HEAD');
  expect(head?.path).toBe('game/sprites/fox/fox_head.tga');
});

test('a folder with glow and emissive siblings opens the main file; the layers can be shown over it', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  const glow = foxText().replace('sprites/fox/fox_', 'sprites/fox/foxglow_');
  await dropTree(page, [
    { path: 'fox/fox.properties', bytes: foxText() },
    { path: 'fox/fox_glow.properties', bytes: glow },
    { path: 'fox/fox_emsv.properties', bytes: foxText().replace('sprites/fox/fox_', 'sprites/fox/foxemsv_') },
    ...kitImages('fox_', 'fox/'),
    { path: 'fox/foxglow_wisp.tga', bytes: publicFile('demo/kit/kit_head.tga') },
  ]);
  await expect(page.getByRole('dialog')).toHaveCount(0);
  await expect(page.locator('.file-name')).toHaveText('fox.properties');
  // The layer's image was used, so it is not listed as unmatched.
  await expect(lastNotice(page)).toContainText('glow layer fox_glow.properties and emissive layer fox_emsv.properties can be shown');
  await expect(lastNotice(page)).not.toContainText('foxglow_wisp.tga');
  expect(await files(page, 'layers')).toEqual([
    { kind: 'glow', fileName: 'fox_glow.properties', visible: false },
    { kind: 'emsv', fileName: 'fox_emsv.properties', visible: false },
  ]);
  const before = (await hook(page, 'frame'))!.data.join();
  const preview = page.getByRole('region', { name: 'Preview' });
  await preview.getByLabel('Show glow layer').check();
  await expect.poll(async () => (await files(page, 'layers'))[0]!.visible).toBe(true);
  const after = (await hook(page, 'frame'))!.data.join();
  expect(after).not.toEqual(before);
  // The glow layer is drawn over the main frame: the main frame's pixels stay where the glow has none.
  await preview.getByLabel('Show glow layer').uncheck();
  await expect.poll(async () => (await hook(page, 'frame'))!.data.join() === before).toBe(true);
});

test('the whole window is a drop target with a visible overlay, and a drop on the editor is not typed into it', async ({ page }) => {
  await openStudio(page);
  const overlay = page.locator('.drop-overlay');
  await expect(overlay).toBeHidden();
  // A drag held over the editor: dragover repeats (every 100 ms here) as the browser sends it
  // while the pointer is over the window. A single event would leave the overlay up for 400 ms
  // only, which a loaded machine's first look can miss.
  await editorContent(page).evaluate((el) => {
    const dt = new DataTransfer();
    dt.items.add(new File(['x'], 'fox_head.tga'));
    const over = () => el.dispatchEvent(new DragEvent('dragover', { bubbles: true, cancelable: true, composed: true, dataTransfer: dt }));
    over();
    (window as unknown as { dragging: ReturnType<typeof setInterval> }).dragging = setInterval(over, 100);
  });
  await expect(overlay).toBeVisible();
  await expect(overlay).toContainText('Drop to open');
  // It goes away by itself when the drag leaves (dragover stops).
  await page.evaluate(() => clearInterval((window as unknown as { dragging: ReturnType<typeof setInterval> }).dragging));
  await expect(overlay).toBeHidden();
  const text = await hook(page, 'text');
  await dropFiles(page, [{ path: 'fox.properties', bytes: foxText() }], editorContent(page));
  await expect(page.locator('.file-name')).toHaveText('fox.properties');
  expect(await hook(page, 'text')).toBe(foxText());
  expect(text).not.toBe(foxText());
});

test('unsaved changes are not replaced without asking', async ({ page }) => {
  await openStudio(page);
  await editorContent(page).click();
  await page.keyboard.press('Control+End');
  await page.keyboard.type('\n# my edit');
  await expect(page.locator('.unsaved-mark')).toBeVisible();
  const edited = await hook(page, 'text');
  await dropFiles(page, [{ path: 'fox.properties', bytes: foxText() }]);
  const dialog = page.getByRole('dialog', { name: 'Replace unsaved changes?' });
  await expect(dialog).toContainText('kit.properties has changes that are not saved');
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  expect(await hook(page, 'text')).toBe(edited);
  await expect(page.locator('.file-name')).toHaveText('kit.properties');
  await dropFiles(page, [{ path: 'fox.properties', bytes: foxText() }]);
  await page.getByRole('dialog', { name: 'Replace unsaved changes?' }).getByRole('button', { name: 'Replace' }).click();
  await expect(page.locator('.file-name')).toHaveText('fox.properties');
  expect(await hook(page, 'text')).toBe(foxText());
});

test.describe('bad input gets a clear message and changes nothing', () => {
  test.beforeEach(async ({ page }) => {
    await openStudio(page);
    await pause(page);
  });

  async function unchanged(page: import('./support/test.ts').Page, text: string, frame: number[]) {
    expect(await hook(page, 'text')).toBe(text);
    expect((await hook(page, 'frame'))!.data).toEqual(frame);
    await expect(page.locator('.file-name')).toHaveText('kit.properties');
  }

  test('binary junk named .properties', async ({ page }) => {
    const text = await hook(page, 'text'), frame = (await hook(page, 'frame'))!.data;
    const junk = new Uint8Array(4096).map((_, i) => (i * 7919) % 256);
    await dropFiles(page, [{ path: 'evil.properties', bytes: junk }]);
    await expect(page.getByRole('alert')).toContainText('evil.properties could not be opened');
    await expect(page.getByRole('alert')).toContainText('this is not a text file (it holds binary data), so it cannot be an ADL file');
    await expect(page.getByRole('alert')).toContainText('The current document and images are unchanged.');
    await unchanged(page, text, frame);
    // A PNG renamed is named for what it is.
    await dropFiles(page, [{ path: 'sheet.properties', bytes: encodePng(kitImage('head')) }]);
    await expect(page.getByRole('alert').last()).toContainText('this is a PNG image, not an ADL text file');
    await unchanged(page, text, frame);
  });

  test('a 50 MB image', async ({ page }) => {
    const text = await hook(page, 'text'), frame = (await hook(page, 'frame'))!.data;
    await dropFiles(page, [{ path: 'kit_head.tga', size: 50 * 1024 * 1024 }]);
    await expect(page.getByRole('alert')).toContainText('The image was not used');
    await expect(page.getByRole('alert')).toContainText('kit_head.tga: too large: 50 MiB; an image may be at most 32 MiB');
    await unchanged(page, text, frame);
    await expect(partRow(page, 'HEAD').locator('.part-status')).toHaveText('loaded');
  });

  test('a corrupt TGA', async ({ page }) => {
    const text = await hook(page, 'text'), frame = (await hook(page, 'frame'))!.data;
    const good = publicFile('demo/kit/kit_head.tga');
    await dropFiles(page, [{ path: 'kit_head.tga', bytes: good.subarray(0, 30) }]);
    await expect(page.getByRole('alert')).toContainText('kit_head.tga: not used for HEAD:');
    await unchanged(page, text, frame);
    await expect(partRow(page, 'HEAD').locator('.part-status')).toHaveText('loaded');
    // Without a good image to keep, the part says why.
    await dropFiles(page, [{ path: 'fox.properties', bytes: foxText() }]);
    await dropFiles(page, [{ path: 'fox_head.tga', bytes: good.subarray(0, 30) }]);
    await expect(partRow(page, 'HEAD').locator('.part-status')).toHaveText(/^unreadable: .+/);
  });

  test('an empty folder', async ({ page }) => {
    const text = await hook(page, 'text'), frame = (await hook(page, 'frame'))!.data;
    await dropTree(page, [], { count: { folder: 'empty', files: 0 } });
    await expect(page.getByRole('alert')).toContainText('Nothing to open: the folder is empty.');
    await unchanged(page, text, frame);
  });

  test('a folder of thousands of files', async ({ page }) => {
    const text = await hook(page, 'text'), frame = (await hook(page, 'frame'))!.data;
    await dropTree(page, [{ path: 'huge/fox.properties', bytes: foxText() }], { count: { folder: 'huge/notes', files: 6000 } });
    await expect(page.getByRole('alert')).toContainText('This holds more than 5000 files, which is more than one character needs.');
    await unchanged(page, text, frame);
  });

  test('nothing usable', async ({ page }) => {
    const text = await hook(page, 'text'), frame = (await hook(page, 'frame'))!.data;
    await dropFiles(page, [{ path: 'notes.md', bytes: 'x' }]);
    await expect(page.getByRole('alert')).toContainText('Nothing to open: no ADL file (.properties, .adl, .txt) and no TGA or PNG image.');
    await expect(page.getByRole('alert')).toContainText('notes.md: not an ADL or image file');
    await unchanged(page, text, frame);
  });

  test('file names and file content never reach innerHTML', async ({ page }) => {
    const evil = '<img src=x onerror="window.__pwned=1">';
    await dropFiles(page, [{ path: `${evil}.tga`, bytes: 'x' }, { path: `${evil}.md`, bytes: 'x' }]);
    await expect(page.getByRole('alert')).toContainText(`${evil}.tga`);
    const text = `SPRITESHEET=${evil}\nEXTENSION=.tga\nCONFIG=SIZE 8,8;ORIGINX 4\nBODYPARTS=<img/src=x/onerror=window.__pwned=2> 0,0\nSKELETON_S=A 0,0\nANIM_A=DELAY 1;ROW 1;SKELETON SKELETON_S\nANIM_A_1=\n`;
    await dropFiles(page, [{ path: `${evil}.properties`, bytes: text }]);
    await expect(partsPanel(page).getByRole('listitem')).toHaveCount(1);
    await expect(partsPanel(page).getByRole('listitem')).toContainText('<img/src=x/onerror=window.__pwned=2>');
    await expect(page.locator('.file-name')).toHaveText(`${evil}.properties`);
    expect(await page.locator('.file-notices img, .side-column img, .topbar img, dialog img').count()).toBe(0);
    expect(await page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
  });
});

test('the demo text stays the document when only images are dropped', async ({ page }) => {
  await openStudio(page);
  const text = await hook(page, 'text');
  expect(text).toBe(kitText());
  await dropFiles(page, [{ path: 'kit_head.tga', bytes: publicFile('demo/kit/kit_tail.tga') }]);
  await expect(lastNotice(page)).toContainText('1 part image loaded');
  expect(await hook(page, 'text')).toBe(text);
  await expect(page.locator('.unsaved-mark')).toBeHidden();
});
