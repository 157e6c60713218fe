// An anchor dragged outside its image: a warning at the anchor (in the text and in Problems),
// saying the part is drawn away from its joint, and a quick fix that moves it inside the image.
import { expect, test } from './support/test.ts';
import type { View } from '../src/adl/index.ts';
import { demoText } from './support/core.ts';
import { dragPixels, expectStageShows, expectText, pixelOf, showFrame, swap } from './support/drag.ts';
import { editorContent, openStudio, pause, setZoom } from './support/studio.ts';

const RUN2: View = { kind: 'animation', animation: 'ANIM_RUN', frame: 2 };

test('an anchor dragged off its image is a warning at the anchor, and its quick fix puts it back inside', async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  await setZoom(page, 4);
  await showFrame(page, 'ANIM_RUN', 2);
  const text = demoText();
  const problemsPanel = page.getByRole('region', { name: 'Problems' });
  await expect(problemsPanel.getByRole('listitem').filter({ hasText: 'outside its' })).toHaveCount(0);

  // Alt+drag HEAD's image 14 pixels left: its anchor goes from 6 to 20, past the 16-pixel-wide head.
  const from = pixelOf(text, RUN2, 'HEAD');
  await dragPixels(page, from, [from[0] - 14, from[1]], { alt: true });
  const off = swap(text, 'BODYPARTS=HEAD 6,13;', 'BODYPARTS=HEAD 20,13;');
  await expectText(page, off);
  const item = problemsPanel.getByRole('listitem').filter({ hasText: 'HEAD: the anchor 20,13 is outside its 16 × 14 image, so the game draws the part away from its joint.' });
  await expect(item).toHaveCount(1);
  await expect(page.locator('.load-state')).toHaveText('Game loads this file');

  // The mark is on the anchor's numbers; hovering it offers the fix.
  const mark = editorContent(page).locator('.cm-lintRange-warning', { hasText: '20,13' });
  await expect(mark).toHaveText('20,13');
  await mark.hover();
  const tip = page.locator('.cm-tooltip-lint').filter({ hasText: 'outside its 16 × 14 image' });
  await tip.getByRole('button', { name: 'Action: Move the anchor inside the image (to 15,13)' }).click();
  const fixed = swap(text, 'BODYPARTS=HEAD 6,13;', 'BODYPARTS=HEAD 15,13;');
  await expectText(page, fixed);
  await expect(item).toHaveCount(0);
  await expectStageShows(page, fixed, RUN2);
  // The fix is one undo step.
  await page.getByRole('button', { name: 'Undo', exact: true }).click();
  await expectText(page, off);
  expect(problems).toEqual([]);
});
