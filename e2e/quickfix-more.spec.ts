// Quick fixes for the usual slips, and where to find them: a misspelt joint, a SKELETON naming no
// skeleton, a missing ";" between two pieces. Each diagnostic's fixes are buttons on its Problems
// item (named by the fix), and the hover with the fixes opens anywhere on the marked range.
import { expect, test, type Page } from './support/test.ts';
import { loadAdl } from '../src/adl/index.ts';
import { demoText } from './support/core.ts';
import { expectText, pasteText, swap } from './support/drag.ts';
import { editorContent, openStudio, pause } from './support/studio.ts';

const demo = demoText();
const WALK1 = 'ANIM_WALK_1=LEG_FRONT 2,0;LEG_BACK -2,0';

async function start(page: Page, text: string) {
  const opened = await openStudio(page);
  await pause(page);
  await pasteText(page, text);
  return opened;
}

const problems = (page: Page) => page.getByRole('region', { name: 'Problems' });

test('a misspelt joint: "Change to LEG_FRONT" on its Problems item fixes it in one step', async ({ page }) => {
  const broken = swap(demo, WALK1, 'ANIM_WALK_1=LEG_FRNOT 2,0;LEG_BACK -2,0');
  const { problems: logged } = await start(page, broken);
  const item = problems(page).getByRole('listitem').filter({ hasText: 'LEG_FRNOT is not a joint' });
  await item.getByRole('button', { name: 'Change to LEG_FRONT', exact: true }).click();
  await expectText(page, demo);
  await expect(problems(page).getByRole('listitem').filter({ hasText: 'LEG_FRNOT' })).toHaveCount(0);
  expect(logged).toEqual([]);
});

test('a missing skeleton: "Use SKELETON_STAND", or "Create SKELETON_WALK as a copy of SKELETON_STAND"', async ({ page }) => {
  const broken = swap(demo, 'ANIM_WALK=DELAY 0.1;ROW 2;SKELETON SKELETON_STAND', 'ANIM_WALK=DELAY 0.1;ROW 2;SKELETON SKELETON_WALK');
  const { problems: logged } = await start(page, broken);
  const item = problems(page).getByRole('listitem').filter({ hasText: 'There is no key SKELETON_WALK' });
  await expect(item.getByRole('button', { name: 'Use SKELETON_STAND', exact: true })).toBeVisible();
  await item.getByRole('button', { name: 'Create SKELETON_WALK as a copy of SKELETON_STAND', exact: true }).click();
  await expect.poll(async () => (await page.evaluate(() => window.__adlStudio!.text())).includes('SKELETON_WALK=WISP 13,24;\\')).toBe(true);
  const text = await page.evaluate(() => window.__adlStudio!.text());
  const doc = loadAdl(text);
  expect(doc.refused).toBe(false);
  expect(doc.model.skeletons.get('SKELETON_WALK')!.joints).toEqual(
    doc.model.skeletons.get('SKELETON_STAND')!.joints.map((j) => ({ ...j, piece: expect.anything() })));
  // Undo brings the broken text back; the other fix uses the existing skeleton.
  await page.keyboard.press('Control+z');
  await expectText(page, broken);
  await problems(page).getByRole('listitem').filter({ hasText: 'There is no key SKELETON_WALK' })
    .getByRole('button', { name: 'Use SKELETON_STAND', exact: true }).click();
  await expectText(page, demo);
  expect(logged).toEqual([]);
});

test('a missing ";" between two pieces: the fix inserts it', async ({ page }) => {
  const broken = swap(demo, WALK1, 'ANIM_WALK_1=LEG_FRONT 2,0 LEG_BACK -2,0');
  await start(page, broken);
  await problems(page).getByRole('listitem').filter({ hasText: 'The game ignores this text' })
    .getByRole('button', { name: 'Insert ";" before LEG_BACK', exact: true }).click();
  await expectText(page, demo);
});

test('the hover with the fixes opens anywhere on the marked range', async ({ page }) => {
  const broken = swap(demo, WALK1, 'ANIM_WALK_1=LEG_FRNOT 2,0;LEG_BACK -2,0');
  await start(page, broken);
  // Bring the line into view through the Problems item.
  await problems(page).getByRole('listitem').filter({ hasText: 'LEG_FRNOT is not a joint' }).getByRole('button').first().click();
  const mark = editorContent(page).locator('.cm-lintRange-error').filter({ hasText: 'LEG_FRNOT' }).first();
  await expect(mark).toHaveText('LEG_FRNOT');
  const box = (await mark.boundingBox())!;
  const tip = page.locator('.cm-tooltip-lint');
  for (const f of [0.08, 0.5, 0.92]) {
    await page.mouse.move(box.x + box.width * f, box.y + box.height / 2);
    await expect(tip.getByRole('button', { name: 'Action: Change to LEG_FRONT' })).toBeVisible();
    await page.mouse.move(5, 5);
    await expect(tip).toHaveCount(0);
  }
});
