// Opening the page: the demo character is on stage, alive, with no console error.
import { expect, test } from './support/test.ts';
import AxeBuilder from '@axe-core/playwright';
import { frameCounter, hook, openStudio, shootOnce, stage } from './support/studio.ts';

test('loads the demo with no console error, no CSP violation and a non-blank stage', { tag: '@display' }, async ({ page }) => {
  const { problems } = await openStudio(page);
  await expect(page.getByRole('region', { name: 'ADL source' })).toBeVisible();
  await expect(stage(page)).toBeVisible();
  await expect(page.getByRole('region', { name: 'ADL source' }).locator('.cm-line').first()).toContainText('Kit');
  // The stage shows the character: many distinct colours inside the canvas (it runs: one shot).
  const shot = await shootOnce(page);
  const t = (await hook(page, 'transform'))!;
  const colours = new Set<string>();
  for (let y = 0; y < t.height; y += 2) {
    for (let x = 0; x < t.width; x += 2) {
      const i = ((shot.canvasY + y) * shot.width + shot.canvasX + x) * 4;
      colours.add(`${shot.data[i]},${shot.data[i + 1]},${shot.data[i + 2]}`);
    }
  }
  expect(colours.size).toBeGreaterThan(20);
  // The demo has no error (infos are fine) and the game would load it.
  const diagnostics = await hook(page, 'diagnostics');
  expect(diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
  await expect(page.locator('.load-state')).toHaveText('Game loads this file');
  expect(problems).toEqual([]);
});

test('opens on a running character', async ({ page }) => {
  await openStudio(page);
  await expect(page.getByRole('button', { name: 'Pause', exact: true })).toBeVisible();
  await expect(page.getByLabel('Animation')).toHaveValue('anim:ANIM_RUN');
  const first = await frameCounter(page).textContent();
  await expect(frameCounter(page)).not.toHaveText(first!);
  await expect(frameCounter(page)).toHaveText(/^[1-4] \/ 4$/);
});

test('exposes the named controls the tests and screen readers rely on', async ({ page }) => {
  await openStudio(page);
  // Role locators: in Firefox 153 reading the options through getByLabel and then another
  // getByLabel crashed the content process.
  await expect(page.getByRole('combobox', { name: 'Animation' }).getByRole('option')).toHaveText(['ANIM_IDLE', 'ANIM_WALK', 'ANIM_RUN', 'Rest pose: SKELETON_STAND']);
  for (const name of ['Previous frame', 'Next frame']) await expect(page.getByRole('button', { name })).toBeVisible();
  await expect(page.getByLabel('Zoom', { exact: true })).toBeVisible();
  await expect(page.getByRole('region', { name: 'Problems' })).toBeVisible();
  await expect(page.getByLabel('Cursor position')).toBeAttached();
  await expect(frameCounter(page)).toHaveText(/^\d+ \/ 4$/);
  // The plain (substring) lookups find exactly one element each.
  for (const label of ['Animation', 'Frame', 'Zoom', 'Cursor position', 'ADL source', 'Character stage', 'Problems']) {
    await expect(page.getByLabel(label), label).toHaveCount(1);
  }
  await page.getByRole('button', { name: 'Pause' }).click();
  for (const name of ['Play', 'Previous frame', 'Next frame']) await expect(page.getByRole('button', { name }), name).toHaveCount(1);
  await expect(page.getByRole('region', { name: 'Problems' }).getByRole('listitem')).toHaveCount(1);
});

test('has no serious accessibility violations', async ({ page, browserName }) => {
  await openStudio(page);
  // @axe-core/playwright types its page with its own copy of playwright-core: same object.
  // In Firefox axe runs in the page itself (legacy mode; the app has no frames): its default
  // finishes in a second, blank tab, which over Firefox's BiDi hung past the test's time limit.
  const result = await new AxeBuilder({ page: page as unknown as ConstructorParameters<typeof AxeBuilder>[0]['page'] })
    .setLegacyMode(browserName === 'firefox').analyze();
  const serious = result.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
  expect(serious.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`)).toEqual([]);
});
