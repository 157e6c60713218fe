// Every quick fix the lint offers, reached by mouse (hover the mark, click the action) and by
// keyboard (Ctrl+Shift+M opens the diagnostics panel, arrows pick the diagnostic, the action's
// underlined letter applies it): the text becomes exactly the expected one, in one undo step.
import { expect, test, type Page } from './support/test.ts';
import type { View } from '../src/adl/index.ts';
import { demoText } from './support/core.ts';
import { dragPixels, expectStageShows, expectText, pasteText, pixelOf, showFrame, swap } from './support/drag.ts';
import { editorContent, openStudio, pause } from './support/studio.ts';

const demo = demoText();
const BODYPARTS = demo.slice(demo.indexOf('BODYPARTS='), demo.indexOf('WISP 3,3\n') + 'WISP 3,3\n'.length);
const noBodyparts = demo.replace(BODYPARTS, '');
/** What the fix writes for the old file: one piece per joint with an image, anchored at its centre. */
const generated = 'BODYPARTS=' + ['WISP 3,3', 'ARM_FRONT 2,4', 'HEAD 8,7', 'TORSO 5,5', 'LEG_FRONT 3,4', 'LEG_BACK 3,4', 'ARM_BACK 2,4', 'TAIL 5,4', 'SHADOW 7,1']
  .join(';\\\n          ') + '\n';
const IDLE2 = 'ANIM_IDLE_2=WISP 0,1;TAIL 0,1';

interface Case {
  name: string;
  broken: string;
  /** Part of the diagnostic's message, and its severity (the mark's class). */
  message: string;
  severity: 'error' | 'warning';
  fix: string;
  fixed: string;
  view: View;
}

const idle2: View = { kind: 'animation', animation: 'ANIM_IDLE', frame: 2 };
const CASES: Case[] = [
  { name: 'insert a missing frame', broken: swap(demo, IDLE2 + '\n', ''), message: 'ANIM_IDLE_2 is missing', severity: 'error',
    fix: 'Add ANIM_IDLE_2 as empty frame', fixed: swap(demo, IDLE2, 'ANIM_IDLE_2='), view: idle2 },
  { name: 'drop a trailing ";"', broken: swap(demo, IDLE2, IDLE2 + ';'), message: 'trailing ";"', severity: 'error',
    fix: 'Remove the extra ";"', fixed: demo, view: idle2 },
  { name: 'remove the space after ";"', broken: swap(demo, IDLE2, 'ANIM_IDLE_2=WISP 0,1; TAIL 0,1'), message: 'A space after ";"', severity: 'error',
    fix: 'Remove the space after ";"', fixed: demo, view: idle2 },
  { name: 'write 11, 11 as 11,11', broken: swap(demo, 'HEAD 6,13', 'HEAD 6, 13'), message: 'Spaces inside "6, 13"', severity: 'error',
    fix: 'Write 6,13 without spaces', fixed: demo, view: idle2 },
  { name: 'upper-case a reserved key', broken: swap(demo, 'BODYPARTS=', 'Bodyparts='), message: 'spelled exactly in upper case', severity: 'error',
    fix: 'Write BODYPARTS', fixed: demo, view: idle2 },
  { name: 'upper-case a BODYPARTS name', broken: swap(demo, 'BODYPARTS=HEAD', 'BODYPARTS=Head'), message: '"Head" is not in upper case', severity: 'warning',
    fix: 'Write HEAD', fixed: demo, view: idle2 },
  { name: 'generate BODYPARTS for an old file from the skeleton joints, anchors at the image centres', broken: noBodyparts,
    message: 'BODYPARTS is missing', severity: 'error', fix: 'Add BODYPARTS for the 9 joints with images (anchors at the image centres)',
    fixed: swap(noBodyparts, 'CONFIG=SIZE 24,40;ORIGINX 28\n', 'CONFIG=SIZE 24,40;ORIGINX 28\n' + generated), view: idle2 },
];

/** Brings the diagnostic into view by clicking it in the Problems panel (the editor gets the cursor). */
async function goToProblem(page: Page, message: string) {
  await page.getByRole('region', { name: 'Problems' }).getByRole('listitem').filter({ hasText: message }).getByRole('button').first().click();
}

async function fixByMouse(page: Page, c: Case) {
  await goToProblem(page, c.message);
  await editorContent(page).locator(`.cm-lintRange-${c.severity}`).first().hover();
  const tip = page.locator('.cm-tooltip-lint').filter({ hasText: c.message });
  await tip.getByRole('button', { name: `Action: ${c.fix}` }).click();
}

async function fixByKeyboard(page: Page, c: Case) {
  await goToProblem(page, c.message);
  await page.keyboard.press('Control+Shift+M');
  const panel = page.locator('.cm-panel-lint [role=listbox]');
  await expect(panel).toBeFocused();
  await page.keyboard.press('Home');
  const selected = panel.locator('[role=option][aria-selected=true]');
  for (let i = 0; i < 10 && !(await selected.textContent())?.includes(c.message); i++) await page.keyboard.press('ArrowDown');
  await expect(selected).toContainText(c.message);
  // The action's access key is named in its label: ` Action: … (access key "R").`
  const label = await selected.getByRole('button', { name: `Action: ${c.fix}` }).getAttribute('aria-label');
  const letter = /access key "(.)/.exec(label ?? '')?.[1];
  expect(letter, `an access key for ${c.fix}`).toBeTruthy();
  await page.keyboard.press(letter!.toLowerCase());
  await page.keyboard.press('Escape');
}

test.use({ permissions: ['clipboard-read', 'clipboard-write'] });

for (const c of CASES) {
  test(`quick fix: ${c.name}, by mouse and by keyboard`, async ({ page }) => {
    const { problems } = await openStudio(page);
    await pause(page);
    await pasteText(page, c.broken);
    await fixByMouse(page, c);
    await expectText(page, c.fixed);
    await showFrame(page, 'ANIM_IDLE', 2);
    await expectStageShows(page, c.fixed, c.view);
    // One undo step back to the broken text, then the same fix from the keyboard.
    await editorContent(page).focus();
    await page.keyboard.press('Control+z');
    await expectText(page, c.broken);
    await fixByKeyboard(page, c);
    await expectText(page, c.fixed);
    await expect(page.locator('.load-state')).toHaveText('Game loads this file');
    expect(problems).toEqual([]);
  });
}

test('a drag leaves the marks and their gutter markers as they were, and a fix offered before it still applies after it', async ({ page }) => {
  const { problems } = await openStudio(page);
  await pause(page);
  const c = CASES.find((x) => x.name === 'remove the space after ";"')!;
  await pasteText(page, c.broken);
  await showFrame(page, 'ANIM_RUN', 2);
  const marker = page.locator('.cm-gutter-lint .cm-lint-marker-error');
  await expect(marker).toHaveCount(1);
  // Marked, so the very element can be found again after the drag.
  await marker.evaluate((el) => { el.setAttribute('data-before-drag', ''); });
  const run2: View = { kind: 'animation', animation: 'ANIM_RUN', frame: 2 };
  const from = pixelOf(c.broken, run2, 'HEAD');
  await dragPixels(page, from, [from[0] + 2, from[1] - 1]);
  const dragged = swap(c.broken, 'ANIM_RUN_2=ALL 0,1;HEAD 1,-1;', 'ANIM_RUN_2=ALL 0,1;HEAD 3,0;');
  await expectText(page, dragged);
  await expect(page.locator('.cm-gutter-lint .cm-lint-marker-error[data-before-drag]')).toHaveCount(1);
  await fixByMouse(page, c);
  const fixed = swap(dragged, 'WISP 0,1; TAIL', 'WISP 0,1;TAIL');
  await expectText(page, fixed);
  await showFrame(page, 'ANIM_RUN', 2);
  await expectStageShows(page, fixed, run2);
  expect(problems).toEqual([]);
});
