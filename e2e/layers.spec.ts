// Layers in step (ADL-ENGINE.md §8), as the editor shows them: a glow file whose ANIM_RUN has
// another DELAY than the body's is listed under the Problems panel's layer files, and with the
// layer shown the stage draws it at the frame its own timing gives, as the game does.
import { expect, test } from './support/test.ts';
import { blendOnto, composeFrame, decodeImage, loadAdl, type RgbaImage, type View } from '../src/adl/index.ts';
import { demoText, partImages } from './support/core.ts';
import { showFrame } from './support/drag.ts';
import { dropTree, files, foxText, kitImages, publicFile } from './support/files.ts';
import { hook, openStudio, pause } from './support/studio.ts';

const body = foxText();
const glow = foxText().replace('sprites/fox/fox_', 'sprites/fox/foxglow_').replace('ANIM_RUN=DELAY 0.08;', 'ANIM_RUN=DELAY 0.16;');
const glowHead = publicFile('demo/kit/kit_wisp.tga');

test('a glow layer drifting from the body: its warning names the file and line, and the stage plays it at its own DELAY', async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  await dropTree(page, [
    { path: 'fox/fox.properties', bytes: body },
    { path: 'fox/fox_glow.properties', bytes: glow },
    ...kitImages('fox_', 'fox/'),
    { path: 'fox/foxglow_head.tga', bytes: glowHead },
  ]);
  await expect(page.locator('.file-name')).toHaveText('fox.properties');
  await expect.poll(async () => (await files(page, 'layers')).length).toBe(1);
  // The warning is on the layer file, which the editor does not show: named with its line.
  const layerProblems = page.getByRole('region', { name: 'Layer files' });
  const line = glow.split('\n').findIndex((l) => l.startsWith('ANIM_RUN=')) + 1;
  const item = layerProblems.getByRole('listitem', { name: `Warning, glow layer fox_glow.properties line ${line}` });
  await expect(item).toContainText('The glow layer\'s ANIM_RUN has DELAY 0.16, the body\'s 0.08: the glow lags behind');
  await expect(item).toContainText(`fox_glow.properties:${line}`);
  await expect(page.locator('.load-state')).toHaveText('Game loads this file');

  // With the layer shown, body frame 3 (0.16 s in) has the glow at its frame 2.
  await page.getByRole('region', { name: 'Preview' }).getByLabel('Show glow layer').check();
  await showFrame(page, 'ANIM_RUN', 3);
  const decoded = decodeImage(new Uint8Array(glowHead), 'foxglow_head.tga');
  if (!decoded.ok) throw new Error(decoded.error);
  const glowImages = new Map<string, RgbaImage>([['HEAD', decoded.image]]);
  const glowModel = loadAdl(glow).model;
  const run = (frame: number): View => ({ kind: 'animation', animation: 'ANIM_RUN', frame });
  // The drift is visible: the glow's frames 2 and 3 differ.
  expect(composeFrame(glowModel, run(2), glowImages)!.data).not.toEqual(composeFrame(glowModel, run(3), glowImages)!.data);
  // Worked out here, not by the preview code: the body's frame 3 with the glow's frame 2 over it.
  const want = composeFrame(loadAdl(body).model, run(3), partImages(demoText()))!;
  blendOnto(want, composeFrame(glowModel, run(2), glowImages)!, 0, 0);
  await expect.poll(async () => {
    const f = await hook(page, 'frame');
    return f !== null && f.data.length === want.data.length && f.data.every((v, i) => v === want.data[i]);
  }).toBe(true);
  expect(problems).toEqual([]);
});
