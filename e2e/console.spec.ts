// The shared fixture (support/test.ts) fails any test whose pages log a console error, throw, or
// hit a Content-Security-Policy violation. These check that it does (each `test.fail` must fail),
// and that the app's own surfaces set no inline style the strict style-src would refuse.
import { expect, test } from './support/test.ts';
import { editorContent, hook, openStudio, pause, stage } from './support/studio.ts';

test.describe('the console guard fails a test', () => {
  test.fail();

  test('on a console error', async ({ page }) => {
    await openStudio(page);
    await page.evaluate(() => console.error('something broke'));
  });

  test('on an inline style attribute the CSP refuses', async ({ page }) => {
    await openStudio(page);
    await page.evaluate(() => document.body.setAttribute('style', 'color: red'));
    // Violation events are queued as tasks.
    await page.waitForTimeout(100);
  });

  test('on an uncaught error in a second page of the context', async ({ page, context }) => {
    await openStudio(page);
    const other = await context.newPage();
    await other.goto('./');
    await other.evaluate(() => void setTimeout(() => { throw new Error('thrown late'); }, 0));
    await other.waitForTimeout(100);
  });

  test('on a console error in a context the test makes itself', async ({ browser }) => {
    const context = await browser.newContext();
    const page = await context.newPage();
    await page.goto('./');
    await page.evaluate(() => console.error('in my own context'));
    await context.close();
  });

  test('when a message it declared never comes', async ({ page, expectConsole }) => {
    expectConsole(/this never happens/);
    await openStudio(page);
  });
});

test('a declared message is tolerated, and only that one', async ({ page, expectConsole }) => {
  expectConsole(/^console error: expected one$/);
  await openStudio(page);
  await page.evaluate(() => console.error('expected one'));
});

test.describe('a file-wide allowance', () => {
  test.use({ allowConsole: [/^console error: tolerated$/] });
  test('tolerates its messages', async ({ page }) => {
    await openStudio(page);
    await page.evaluate(() => console.error('tolerated'));
  });
});

// A session saw "inline style" CSP errors. Everything below goes through the app's surfaces that
// build DOM (editor with its completion, search and hover tooltips, panels, dialogs, splitters,
// toolbar, timeline, resizes); the page's own listener and the fixture both must hear nothing.
test('the app sets no inline style the CSP refuses, on any of its surfaces', async ({ page }) => {
  // Many surfaces in one test: on a loaded two-core machine it takes a while.
  test.slow();
  await page.addInitScript(() => {
    const w = window as unknown as { styleRefused: string[] };
    w.styleRefused = [];
    document.addEventListener('securitypolicyviolation', (e) => w.styleRefused.push(`${e.effectiveDirective} ${e.sourceFile}:${e.lineNumber} ${e.sample}`));
  });
  await openStudio(page);
  await pause(page);
  const text = editorContent(page);
  await text.click();
  await page.keyboard.press('Control+End');
  await page.keyboard.press('Enter');
  await page.keyboard.type('AN');
  await page.keyboard.press('Control+Space');
  await expect(page.locator('.cm-tooltip-autocomplete')).toBeVisible();
  await page.keyboard.press('Escape');
  await page.keyboard.press('Control+z');
  // Typing over a selection across coloured spans and lines: Chromium's own editing would write
  // style attributes there (the violations a session saw); the editor types it itself.
  const before = await hook(page, 'text');
  await text.locator('.cm-line').nth(3).click();
  await page.keyboard.press('Shift+ArrowDown');
  await page.keyboard.press('Shift+ArrowDown');
  await page.keyboard.type('x');
  // Two line breaks went with the selection, and the x is in.
  await expect.poll(async () => (await hook(page, 'text')).split('\n').length).toBe(before.split('\n').length - 2);
  await page.keyboard.press('Control+a');
  await page.keyboard.type('y');
  await expect.poll(() => hook(page, 'text')).toBe('y');
  // Undo brings the demo back (the history may have joined the two typings into one step).
  for (let i = 0; i < 4 && (await hook(page, 'text')) !== before; i++) await page.keyboard.press('Control+z');
  expect(await hook(page, 'text')).toBe(before);
  await page.keyboard.press('Control+f');
  await expect(page.locator('.cm-search')).toBeVisible();
  await page.keyboard.press('Escape');
  // Hover over the text's first lines: joint and diagnostic tooltips.
  const box = (await text.boundingBox())!;
  for (let y = 4; y < 240; y += 16) await page.mouse.move(box.x + 40, box.y + y);
  // A drag on the stage, the splitters, the toolbar's toggles and the timeline.
  const s = (await stage(page).boundingBox())!;
  await page.mouse.move(s.x + s.width / 2, s.y + s.height / 2);
  await page.mouse.down();
  await page.mouse.move(s.x + s.width / 2 + 20, s.y + s.height / 2 + 10, { steps: 5 });
  await page.mouse.up();
  for (const sep of await page.getByRole('separator').all()) {
    const b = await sep.boundingBox();
    if (!b) continue;
    await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
    await page.mouse.down();
    await page.mouse.move(b.x + b.width / 2 - 30, b.y + b.height / 2 - 20, { steps: 4 });
    await page.mouse.up();
  }
  for (const name of ['Checker', 'Grid', 'Flip', 'Onion', 'Next frame', 'Rename animation…']) {
    await page.getByRole('button', { name, exact: true }).click();
    await page.keyboard.press('Escape');
  }
  await page.setViewportSize({ width: 800, height: 560 });
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.waitForTimeout(100);
  // Firefox holds the <style> Playwright adds before each screenshot (from evaluated code, which
  // the app's CSP rules out for itself) to the page's CSP: that one is the driver's, not the app's.
  const refused = await page.evaluate(() => (window as unknown as { styleRefused: string[] }).styleRefused);
  expect(refused.filter((r) => !/^style-src-elem \S*%20%3E%20eval:/.test(r))).toEqual([]);
});
