// docs/screenshot.png: the editor on the demo at 1280 × 800, a run frame with onion skin and a part selected.
import { expect, test } from '@playwright/test';
import { framePixelOnPage, frameCounter, openStudio, pause, pickAnimation, setToggle } from '../support/studio.ts';

test.use({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });

test('README screenshot', async ({ page }) => {
  await openStudio(page);
  await pause(page);
  await pickAnimation(page, 'ANIM_RUN');
  await page.getByRole('button', { name: 'Next frame' }).click();
  await expect(frameCounter(page)).toHaveText('2 / 4');
  await setToggle(page, 'Onion', true);
  await page.getByLabel('Onion opacity').fill('45');
  const head = await framePixelOnPage(page, 28, 38);
  await page.mouse.click(head.x, head.y);
  await expect(page.getByLabel('Selected part')).toHaveText('HEAD');
  await page.mouse.move(head.x + 40, head.y + 60);
  await page.screenshot({ path: 'docs/screenshot.png' });
});
