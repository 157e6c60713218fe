// The built app works offline once it has loaded: sw.js precaches the build and keeps the demo
// files once fetched. Nothing is ever requested from another origin.
import { expect, files, partRow, test } from './support/files.ts';
import { editorContent, hook, openStudio } from './support/studio.ts';

// The demo does not start playing: less drawing, steadier timing on slow machines.
// The offline shell is the service worker's: these specs need it (the config blocks it elsewhere).
test.use({ reducedMotion: 'reduce', serviceWorkers: 'allow' });

const drawn = () => (window.__adlStudio?.draws() ?? 0) > 0 && window.__adlStudio?.frame() !== null;

// Chromium only: in Firefox over WebDriver BiDi (the firefox project), Playwright's offline
// emulation leaves navigations served by the service worker hanging (seen with this worker and
// with the one before it), so these cannot tell there whether the app works offline.
test('after one visit the app loads offline, with the demo character', { tag: '@chromium' }, async ({ page, context }) => {
  await openStudio(page);
  // The service worker installs after the first load and takes the page over.
  await page.evaluate(() => navigator.serviceWorker.ready.then(() => undefined));
  await page.waitForFunction(() => navigator.serviceWorker.controller !== null);
  // The demo was fetched before the worker was in charge: fetch it once more through the worker.
  await page.reload();
  await page.waitForFunction(drawn);
  const text = await hook(page, 'text');

  await context.setOffline(true);
  await page.reload();
  await page.waitForFunction(drawn);
  expect(await page.evaluate(() => navigator.onLine)).toBe(false);
  await expect(page.getByRole('region', { name: 'ADL source' }).locator('.cm-line').first()).toContainText('Kit');
  expect(await hook(page, 'text')).toBe(text);
  await expect(page.locator('.stage-banner')).not.toContainText('could not be loaded');
  await expect(partRow(page, 'HEAD').locator('.part-status')).toHaveText('loaded');
  // The part images came from the cache: the character is drawn, not an empty frame.
  const frame = (await hook(page, 'frame'))!;
  const opaque = frame.data.filter((_, i) => i % 4 === 3 && frame.data[i] === 255).length;
  expect(opaque).toBeGreaterThan(200);
  await expect(page.locator('.load-state')).toHaveText('Game loads this file');
  // Editing and the autosave keep working offline.
  const saves = (await files(page, 'autosave')).saves;
  await editorContent(page).click();
  await page.keyboard.press('Control+End');
  await page.keyboard.type('\n# offline');
  await expect.poll(async () => (await files(page, 'autosave')).saves).toBeGreaterThan(saves);
  expect((await files(page, 'autosave')).failures).toBe(0);
  await context.setOffline(false);
});

test.describe(() => {
  // The JSON page may ask for /favicon.ico, which the site does not have (404 online, failed once
  // offline). Anything the app itself failed to load would leave it undrawn, failing the test.
  test.use({ allowConsole: [/status of 404|net::ERR_FAILED/] });

  test('another page of the site opened while online never becomes the offline app', { tag: '@chromium' }, async ({ page, context }) => {
    await openStudio(page);
    await page.waitForFunction(() => navigator.serviceWorker.controller !== null);
    // Any other page of the same origin, opened through the service worker while online.
    const json = await page.goto('./demo/demo.json');
    expect(json?.headers()['content-type']).toContain('json');

    await context.setOffline(true);
    await page.goto('./');
    // The app's own shell comes back, not the last page that was opened.
    await page.waitForFunction(drawn);
    await expect(page).toHaveTitle(/ADL Studio$/);
    await expect(page.getByRole('region', { name: 'ADL source' }).locator('.cm-line').first()).toContainText('Kit');
    await context.setOffline(false);
  });
});
