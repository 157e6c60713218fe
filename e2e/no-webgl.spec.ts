// The stage without WebGL: a blocklisted GPU, Firefox without a display, a browser whose workers
// have none. The page then draws on a 2D canvas, every change; a worker that cannot draw says so
// at once and the page takes over (it used to wait 10 s).
// @chromium: Chromium's --disable-3d-apis is the means to take WebGL away (the whole file runs in
// a Chromium launched with it).
import { expect, test, type Page } from './support/test.ts';
import { WORKER_START_MS } from '../src/stage/worker-renderer.ts';
import { chromiumLaunch } from './support/browsers.ts';
import { showFrame } from './support/drag.ts';
import { expectStageMatches, hook, openStudio, pause, plainStage, screenshot, setToggle, stagePixels, type Shot } from './support/studio.ts';

// The page has no WebGL; Chromium's workers keep theirs, which the specs take away where they need.
test.use({ launchOptions: chromiumLaunch('--disable-3d-apis') });

const differ = (a: Shot, b: Shot) => {
  const pa = stagePixels(a), pb = stagePixels(b);
  return pa.length !== pb.length || pa.some((v, i) => v !== pb[i]);
};

/** Checker, Next frame and Flip each change the picture, and each picture is the frame as built. */
async function everyChangeDrawn(page: Page) {
  await pause(page);
  await showFrame(page, 'ANIM_RUN', 2);
  await plainStage(page);
  await setToggle(page, 'Checker', true);
  let before = await screenshot(page);
  await expectStageMatches(page, before);
  const steps: [string, () => Promise<void>][] = [
    ['Checker off', () => setToggle(page, 'Checker', false)],
    ['Next frame', async () => {
      await page.getByRole('button', { name: 'Next frame', exact: true }).click();
      await expect(page.getByLabel('Frame', { exact: true })).toHaveText(/^3 \//);
    }],
    ['Flip', () => setToggle(page, 'Flip', true)],
  ];
  for (const [name, step] of steps) {
    await step();
    const after = await screenshot(page);
    expect(differ(before, after), `${name} changes the stage`).toBe(true);
    await expectStageMatches(page, after);
    before = after;
  }
}

/**
 * Runs `refuse` context types as refused in the stage worker (getContext gives null), and makes
 * its canvases behave as Firefox's: asked for a second kind of context, one throws.
 */
async function workerWithout(page: Page, refuse: string[]) {
  await page.route('**/stage-worker*.js', async (route) => {
    const response = await route.fetch();
    const prefix = `{
      const get = OffscreenCanvas.prototype.getContext, kinds = new WeakMap(), refuse = ${JSON.stringify(refuse)};
      OffscreenCanvas.prototype.getContext = function (kind, ...rest) {
        const first = kinds.get(this);
        if (first !== undefined && first !== kind) throw new DOMException('OffscreenCanvas.getContext: Cannot update created context to different thread', 'InvalidStateError');
        kinds.set(this, kind);
        return refuse.includes(kind) ? null : get.call(this, kind, ...rest);
      };
    }\n`;
    await route.fulfill({ response, body: prefix + await response.text() });
  });
}

test('without WebGL and without the stage worker, the page draws every change on the stage', { tag: '@chromium' }, async ({ page }) => {
  // The worker's script is blocked (a proxy, an extension): the page hears the worker fail.
  await page.route('**/stage-worker*.js', (r) => r.fulfill({ status: 404, body: '' }));
  const { problems } = await openStudio(page);
  expect(await page.evaluate(() => document.createElement('canvas').getContext('webgl') === null)).toBe(true);
  expect((await hook(page, 'stageThread')).by).toBe('page');
  await everyChangeDrawn(page);
  expect(problems).toEqual([]);
});

test('a stage worker without WebGL says so at once, and the page draws the stage without waiting for the 10 s timeout', { tag: '@chromium' }, async ({ page }) => {
  // This worker has none either (as in WebKitGTK).
  await workerWithout(page, ['webgl', 'webgl2', 'experimental-webgl']);
  // The page's 10 s timer for a worker that never starts does not fire here: only the worker's
  // own word can hand the stage to the page.
  await page.addInitScript((ms) => {
    const real = window.setTimeout;
    window.setTimeout = ((fn: TimerHandler, delay?: number, ...rest: unknown[]) => (delay === ms ? 0 : real(fn, delay, ...rest))) as typeof setTimeout;
  }, WORKER_START_MS);
  const { problems } = await openStudio(page);
  expect((await hook(page, 'stageThread')).by).toBe('page');
  // No bound on the time itself: on a loaded two-core machine the first picture came 6-11 s
  // after navigation, the worker's script blocked or not. The timer above is what rules out waiting.
  await everyChangeDrawn(page);
  expect(problems).toEqual([]);
});

test('the stage worker asks its canvas for one context only: with WebGL 1 alone it draws there, where a second ask would throw', { tag: '@chromium' }, async ({ page }) => {
  // A refused 'webgl2' used to be followed by 'webgl' on the same canvas: Firefox throws on that.
  await workerWithout(page, ['webgl2']);
  const { problems } = await openStudio(page);
  expect((await hook(page, 'stageThread')).by).toBe('worker');
  await everyChangeDrawn(page);
  expect(problems).toEqual([]);
});
