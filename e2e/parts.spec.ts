// The Parts panel (one row per BODYPARTS part: thumbnail, expected file, status; drop an image on
// a row to replace it) and the equipment preview (HELD_ITEM and HEADGEAR slots).
import { composeFrame, decodeImage, encodePng, loadAdl, type RgbaImage, type View } from '../src/adl/index.ts';
import { composePreview, type PreviewExtras } from '../src/io/preview.ts';
import { dropFiles, expect, files, KIT_PARTS, kitText, lastNotice, partRow, partsPanel, publicFile, replaceEditorText, test } from './support/files.ts';
import { hook, openStudio, pause, pickAnimation } from './support/studio.ts';

// The demo does not start playing: less drawing, steadier timing on slow machines.
test.use({ reducedMotion: 'reduce' });

function kitImage(part: string): RgbaImage {
  const r = decodeImage(new Uint8Array(publicFile(`demo/kit/kit_${part}.tga`)), part);
  if (!r.ok) throw new Error(r.error);
  return r.image;
}

function solid(width: number, height: number, rgba: [number, number, number, number]): RgbaImage {
  const data = new Uint8Array(width * height * 4);
  for (let i = 0; i < data.length; i += 4) data.set(rgba, i);
  return { width, height, data };
}

/** What the stage must show for text with the demo's images (by part) and optional extras. */
function expected(text: string, view: View, replace: Record<string, RgbaImage> = {}, extras: PreviewExtras | null = null): string {
  const model = loadAdl(text).model;
  const images = new Map<string, RgbaImage>();
  for (const p of model.parts) {
    const name = p.name.toLowerCase();
    if (replace[p.name]) images.set(p.name, replace[p.name]!);
    else if (KIT_PARTS.includes(name)) images.set(p.name, kitImage(name));
  }
  const frame = extras ? composePreview(model, view, images, extras) : composeFrame(model, view, images);
  return Array.from(frame!.data).join();
}

async function shown(page: import('./support/test.ts').Page): Promise<{ view: View; data: string }> {
  const view = (await hook(page, 'ui')).picked as View;
  return { view, data: (await hook(page, 'frame'))!.data.join() };
}

test('one list item per BODYPARTS part with its thumbnail, expected file and status', async ({ page }) => {
  const { problems } = await openStudio(page);
  const items = partsPanel(page).getByRole('listitem');
  await expect(items).toHaveCount(9);
  // Top-most first, as painting programs list layers: SKELETON_STAND's order (the engine paints it reversed).
  const paintOrder = ['WISP', 'ARM_FRONT', 'HEAD', 'TORSO', 'LEG_FRONT', 'LEG_BACK', 'ARM_BACK', 'TAIL', 'SHADOW'];
  await expect(items.locator('.part-name')).toHaveText(paintOrder);
  await expect(items.locator('.part-file')).toHaveText(paintOrder.map((p) => `kit_${p.toLowerCase()}.tga`));
  await expect(items.locator('.part-status')).toHaveText(Array(9).fill('loaded'));
  // The thumbnail is the image itself, pixel for pixel.
  const head = kitImage('head');
  const thumb = await partRow(page, 'HEAD').locator('canvas').evaluate((c: HTMLCanvasElement) => {
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height);
    return { width: c.width, height: c.height, data: Array.from(d.data).join() };
  });
  expect(thumb).toEqual({ width: head.width, height: head.height, data: Array.from(head.data).join() });

  // A part no skeleton uses, and a part whose image is missing.
  const text = kitText()
    .replace('WISP 3,3', 'WISP 3,3;\\\n          EXTRA 0,0;\\\n          GHOST 1,1')
    .replace('SKELETON_STAND=WISP 13,24;', 'SKELETON_STAND=WISP 13,24;GHOST 0,5;');
  await replaceEditorText(page, text);
  await expect.poll(() => hook(page, 'text')).toBe(text);
  await expect(items).toHaveCount(11);
  await expect(partRow(page, 'EXTRA').locator('.part-status')).toHaveText('not used by any skeleton');
  await expect(partRow(page, 'GHOST').locator('.part-status')).toHaveText('missing');
  await expect(partRow(page, 'GHOST').locator('.part-file')).toHaveText('kit_ghost.tga');
  // Unreadable: a corrupt file dropped for GHOST says why.
  await dropFiles(page, [{ path: 'kit_ghost.tga', bytes: publicFile('demo/kit/kit_head.tga').subarray(0, 40) }]);
  await expect(partRow(page, 'GHOST').locator('.part-status')).toHaveText(/^unreadable: .+/);
  expect(problems).toEqual([]);
});

test('dropping an image on a part replaces that part, whatever its name', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  const tail = kitImage('tail');
  await dropFiles(page, [{ path: 'my-new-head.tga', bytes: publicFile('demo/kit/kit_tail.tga') }], partRow(page, 'HEAD'));
  await expect(lastNotice(page)).toContainText('HEAD now uses my-new-head.tga');
  await expect(partRow(page, 'HEAD').locator('.part-note')).toContainText('the game looks for kit_head.tga');
  await expect(partRow(page, 'HEAD').locator('canvas')).toHaveAttribute('width', String(tail.width));
  const s = await shown(page);
  expect(s.data).toBe(expected(kitText(), s.view, { HEAD: tail }));
  // The document did not change, so there is nothing to save.
  expect(await hook(page, 'text')).toBe(kitText());
  await expect(page.locator('.unsaved-mark')).toBeHidden();
  // A bad file dropped on the row leaves the image it has.
  await dropFiles(page, [{ path: 'broken.tga', bytes: 'junk' }], partRow(page, 'HEAD'));
  await expect(page.getByRole('alert')).toContainText('broken.tga was not used for HEAD');
  expect((await shown(page)).data).toBe(s.data);
  expect((await files(page, 'images')).find((i) => i.part === 'HEAD')?.path).toBe('my-new-head.tga');
});

test('HELD_ITEM preview: bottom-left on the joint, drawn in paint order, never part of the document', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  const slot = page.getByRole('group', { name: 'HELD_ITEM slot' });
  await expect(slot).toContainText('drop an image here');
  const sword = solid(3, 9, [250, 20, 20, 255]);
  await dropFiles(page, [{ path: 'sword.png', bytes: encodePng(sword) }], slot);
  await expect(slot).toContainText('sword.png');
  expect(await files(page, 'equipment')).toEqual([{ slot: 'HELD_ITEM', name: 'sword.png', width: 3, height: 9 }]);
  const s = await shown(page);
  expect(s.data).toBe(expected(kitText(), s.view, {}, { heldItem: sword }));
  expect(s.data).not.toBe(expected(kitText(), s.view));
  expect(await hook(page, 'text')).toBe(kitText());
  await expect(page.locator('.unsaved-mark')).toBeHidden();
  await slot.getByRole('button', { name: 'Clear HELD_ITEM preview' }).click();
  await expect(slot).toContainText('drop an image here');
  expect((await shown(page)).data).toBe(expected(kitText(), s.view));
});

test('HEADGEAR preview: centred on the joint, or placed by the HEADGEAR part anchor when BODYPARTS has one', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  const slot = page.getByRole('group', { name: 'HEADGEAR slot' });
  await expect(slot).toContainText('no HEADGEAR joint in the skeleton');
  const hat = solid(7, 4, [30, 200, 60, 255]);
  const withJoint = kitText().replace('SKELETON_STAND=WISP 13,24;', 'SKELETON_STAND=HEADGEAR 1,30;WISP 13,24;');
  await replaceEditorText(page, withJoint);
  await expect.poll(() => hook(page, 'text')).toBe(withJoint);
  await expect(slot).toContainText('drop an image here');
  // The rest pose: the joint exactly where the skeleton puts it.
  await pickAnimation(page, 'Rest pose: SKELETON_STAND');
  await dropFiles(page, [{ path: 'hat.png', bytes: encodePng(hat) }], slot);
  await expect(slot).toContainText('hat.png');
  let s = await shown(page);
  expect(s.data).toBe(expected(withJoint, s.view, {}, { headgear: hat }));
  // Centred: the hat's centre pixel (3, 2) sits on the joint.
  const frame = (await hook(page, 'frame'))!;
  const col = 28 + 1, row = frame.height - 1 - 30;
  const at = (x: number, y: number) => frame.data.slice((y * frame.width + x) * 4, (y * frame.width + x) * 4 + 4);
  expect(at(col - 3, row - 2)).toEqual([30, 200, 60, 255]);
  expect(at(col + 3, row + 1)).toEqual([30, 200, 60, 255]);
  // With a HEADGEAR part, its anchor goes on the joint, as for any part.
  const withPart = withJoint.replace('WISP 3,3', 'WISP 3,3;\\\n          HEADGEAR 0,3');
  await replaceEditorText(page, withPart);
  await expect.poll(() => hook(page, 'text')).toBe(withPart);
  s = await shown(page);
  expect(s.data).toBe(expected(withPart, s.view, {}, { headgear: hat }));
  const f2 = (await hook(page, 'frame'))!;
  const at2 = (x: number, y: number) => f2.data.slice((y * f2.width + x) * 4, (y * f2.width + x) * 4 + 4);
  expect(at2(col, row - 3)).toEqual([30, 200, 60, 255]);
  expect(at2(col + 6, row)).toEqual([30, 200, 60, 255]);
});
