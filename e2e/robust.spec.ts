// Whatever the text, the page keeps working: no exception reaches the console, the stage keeps a
// picture, and the app says whether the game would load the file.
import { expect, test } from './support/test.ts';
import { editorContent, hook, openStudio, pause } from './support/studio.ts';

const HOSTILE = [
  '',
  '#only a comment',
  'CONFIG=SIZE 0,0;ORIGINX 0',
  'SPRITESHEET=a\nEXTENSION=.tga\nCONFIG=SIZE 2500,2000;ORIGINX 9\nBODYPARTS=A 0,0\nSKELETON_S=A 0,0\nANIM_A=DELAY 1;ROW 1;SKELETON SKELETON_S\nANIM_A_1=',
  'SPRITESHEET=a\nEXTENSION=.tga\nCONFIG=SIZE 8,8;ORIGINX 999999\nBODYPARTS=A 0,0\nSKELETON_S=A 0,-999\nANIM_A=DELAY 1;ROW 1;SKELETON SKELETON_S\nANIM_A_2000=',
  'KEY=\\u12\nANIM_X_1=ALL 99999999999,1\nSKELETON_2ND=\\\n',
  'ANIM_A=SKELETON ANIM_A;DELAY .5;ROW -3\nANIM_A_1=ANIM_A 1,1;;',
];

test('hostile texts never throw, and the stage never goes blank', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const { problems } = await openStudio(page);
  await pause(page);
  for (const text of HOSTILE) {
    await editorContent(page).click();
    await page.keyboard.press('Control+a');
    // Pasted as a user would (a multi-line insertText goes through the browser's own editing,
    // which writes style attributes that the strict CSP rightly blocks).
    if (text === '') await page.keyboard.press('Delete');
    else {
      await page.evaluate((t) => navigator.clipboard.writeText(t), text);
      await page.keyboard.press('Control+v');
    }
    await expect.poll(() => hook(page, 'text')).toBe(text);
    // Each is either refused by the game or too large to preview; the banner says which.
    // Something is still drawn: the last frame that could be built.
    expect(await hook(page, 'frame')).not.toBeNull();
    await expect(page.locator('.stage-banner')).toBeVisible();
  }
  // Back to a good text: the stage follows again.
  await page.getByRole('button', { name: 'Demo', exact: true }).click();
  await expect(page.locator('.load-state')).toHaveText('Game loads this file');
  expect((await hook(page, 'transform'))!.stale).toBe(false);
  expect(problems).toEqual([]);
});

test('without the demo files the editor opens on the template and says why', async ({ page, expectConsole, browserName }) => {
  // Chromium logs the refused request itself; Firefox logs nothing for a fetch answered 404.
  if (browserName === 'chromium') expectConsole(/^console error: Failed to load resource: the server responded with a status of 404/);
  await page.route('**/demo/demo.json', (r) => r.fulfill({ status: 404, body: 'not here' }));
  const { problems } = await openStudio(page);
  await expect(page.locator('.stage-banner')).toContainText('The demo could not be loaded');
  await expect(page.locator('.file-name')).toHaveText('untitled.properties');
  await expect(page.getByRole('button', { name: 'Demo', exact: true })).toBeDisabled();
  await expect(page.locator('.load-state')).toHaveText('Game loads this file');
  // Only the refused request itself reaches the console.
  expect(problems.filter((p) => !p.includes('404'))).toEqual([]);
});
