// The stage is drawn by a worker on the page's canvas. Where no worker can (no OffscreenCanvas),
// the page draws it, pixel for pixel the same; if the worker stops, the page takes over.
import { expect, test, type Page } from './support/test.ts';
import { demoText, expectedFrame } from './support/core.ts';
import { dragPixels, expectStageShows, expectText, pixelOf, showFrame, swap } from './support/drag.ts';
import { expectStageMatches, hook, openStudio, pause, plainStage, screenshot, setToggle, setZoom, stage, stagePixels } from './support/studio.ts';

/** The demo's run, frame 2, at zoom 3 with the joints shown: the stage's whole canvas. */
async function stagePicture(page: Page): Promise<number[]> {
  await pause(page);
  await showFrame(page, 'ANIM_RUN', 2);
  await setZoom(page, 3);
  await setToggle(page, 'Joints', true);
  return stagePixels(await screenshot(page));
}

test('the stage is drawn by a worker, and where a worker cannot draw the page draws it the same, pixel for pixel', { tag: '@display' }, async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const byWorker = await context.newPage();
  const a = await openStudio(byWorker);
  expect((await hook(byWorker, 'stageThread')).by).toBe('worker');
  const fromWorker = await stagePicture(byWorker);

  // A context of its own: a second tab of the same profile would say the first is open over the stage.
  const pageContext = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const byPage = await pageContext.newPage();
  // A browser without OffscreenCanvas control of a page canvas.
  await byPage.addInitScript(() => {
    delete (HTMLCanvasElement.prototype as { transferControlToOffscreen?: unknown }).transferControlToOffscreen;
  });
  const b = await openStudio(byPage);
  expect((await hook(byPage, 'stageThread')).by).toBe('page');
  const fromPage = await stagePicture(byPage);
  expect(fromPage.length).toBe(fromWorker.length);
  // Not a blank canvas: the backdrop, the frame and the joint handles are all there.
  expect(new Set(fromWorker).size).toBeGreaterThan(10);
  expect(fromPage.findIndex((v, i) => v !== fromWorker[i])).toBe(-1);
  expect([...a.problems, ...b.problems]).toEqual([]);
  await context.close();
  await pageContext.close();
});

test('the first frame needs two scripts: the page\'s and the stage worker\'s, with its renderer in it', async ({ page }) => {
  // Loaded on demand, PixiJS's renderer and its extensions were fetched one after another, each
  // holding up the first frame.
  const scripts: string[] = [];
  page.on('request', (r) => {
    const name = new URL(r.url()).pathname.split('/').pop()!;
    // sw.js is the offline worker; boot.js, the file:// note, returns at once over http.
    if (name.endsWith('.js') && name !== 'sw.js' && name !== 'boot.js') scripts.push(name.replace(/-[\w-]{8}\.js$/, '.js'));
  });
  const { problems } = await openStudio(page);
  expect((await hook(page, 'stageThread')).by).toBe('worker');
  expect(scripts.sort()).toEqual(['index.js', 'stage-worker.js']);
  expect(problems).toEqual([]);
});

// @chromium: worker.evaluate (Playwright reaches a page's workers over CDP only).
test('when the worker stops, the stage goes on drawing on the page, and a drag still writes the text', { tag: '@chromium' }, async ({ page }) => {
  const workers: import('./support/test.ts').Worker[] = [];
  page.on('worker', (w) => workers.push(w));
  const { problems } = await openStudio(page);
  await pause(page);
  await showFrame(page, 'ANIM_RUN', 2);
  await setZoom(page, 6);
  await plainStage(page);
  expect((await hook(page, 'stageThread')).by).toBe('worker');
  const stageWorker = workers.find((w) => w.url().includes('stage-worker'));
  expect(stageWorker, 'the stage worker').toBeTruthy();
  const draws = await hook(page, 'draws');
  // An error nothing in the worker catches stops it for the page.
  await stageWorker!.evaluate(() => { setTimeout(() => { throw new Error('the stage worker fell over'); }); });
  await expect.poll(async () => (await hook(page, 'stageThread')).by).toBe('page');
  await expect.poll(() => hook(page, 'draws')).toBeGreaterThan(draws);
  await expectStageMatches(page, await screenshot(page));
  // Editing on the stage goes on as before, on the new canvas.
  const text = demoText();
  const view = { kind: 'animation', animation: 'ANIM_RUN', frame: 2 } as const;
  const from = pixelOf(text, view, 'HEAD');
  await dragPixels(page, from, [from[0] + 2, from[1] - 1]);
  const want = swap(text, 'ANIM_RUN_2=ALL 0,1;HEAD 1,-1;', 'ANIM_RUN_2=ALL 0,1;HEAD 3,0;');
  await expectText(page, want);
  await expectStageShows(page, want, view);
  // The drag selected HEAD (its box is drawn over the frame): Escape clears it for the pixel check.
  await stage(page).focus();
  await page.keyboard.press('Escape');
  await expect.poll(() => hook(page, 'ui').then((u) => u.selectedPart)).toBe(null);
  await expectStageMatches(page, await screenshot(page));
  expect(problems).toHaveLength(1);
  expect(problems[0]).toContain("The stage's worker stopped");
});

test('a worker that never starts gives way to the page after 10 s, and the stage is drawn the same', async ({ page }) => {
  // The stage worker gets its canvas but never hears "init", so it never says it is ready.
  await page.addInitScript(() => {
    const Real = window.Worker;
    window.Worker = class extends Real {
      override postMessage(m: unknown, t?: unknown) {
        if ((m as { type?: string } | null)?.type === 'init') return;
        super.postMessage(m, t as Transferable[]);
      }
    };
  });
  const started = Date.now();
  const { problems } = await openStudio(page);
  expect(Date.now() - started).toBeGreaterThan(9000);
  expect((await hook(page, 'stageThread')).by).toBe('page');
  await pause(page);
  await showFrame(page, 'ANIM_RUN', 2);
  await plainStage(page);
  await expectStageMatches(page, await screenshot(page));
  expect(problems).toEqual(["warning: The stage's worker did not start within 10 s; the stage draws on the page."]);
});

test('when the worker falls over in any browser (its script throws after a few scenes), the page draws the stage on', async ({ page }) => {
  // The worker's own script, made to throw once it has rendered three scenes: no worker.evaluate,
  // so this runs in Firefox too.
  await page.route('**/stage-worker*.js', async (route) => {
    const response = await route.fetch();
    const prefix = `{ let n = 0; self.addEventListener('message', (e) => {
      if (e.data && e.data.type === 'draw' && ++n === 3) setTimeout(() => { throw new Error('the stage worker fell over'); });
    }); }\n`;
    await route.fulfill({ response, body: prefix + await response.text() });
  });
  const { problems } = await openStudio(page);
  await pause(page);
  await showFrame(page, 'ANIM_RUN', 2);
  await plainStage(page);
  await expect.poll(async () => (await hook(page, 'stageThread')).by).toBe('page');
  await showFrame(page, 'ANIM_RUN', 3);
  await expectStageShows(page, demoText(), { kind: 'animation', animation: 'ANIM_RUN', frame: 3 });
  await expectStageMatches(page, await screenshot(page));
  expect(problems).toHaveLength(1);
  expect(problems[0]).toContain("The stage's worker stopped");
});

// @chromium: worker.evaluate (Playwright reaches a page's workers over CDP only).
test('a worker that hangs gives way to the page once a scene has waited 10 s for it', { tag: '@chromium' }, async ({ page }) => {
  const workers: import('./support/test.ts').Worker[] = [];
  page.on('worker', (w) => workers.push(w));
  const { problems } = await openStudio(page);
  await pause(page);
  await showFrame(page, 'ANIM_RUN', 2);
  await plainStage(page);
  const stageWorker = workers.find((w) => w.url().includes('stage-worker'))!;
  await stageWorker.evaluate(() => { setTimeout(() => { for (;;) { /* hangs the worker's thread */ } }); });
  await showFrame(page, 'ANIM_RUN', 3);
  await expect.poll(async () => (await hook(page, 'stageThread')).by, { timeout: 20000 }).toBe('page');
  await expectStageShows(page, demoText(), { kind: 'animation', animation: 'ANIM_RUN', frame: 3 });
  await expectStageMatches(page, await screenshot(page));
  expect(problems).toEqual(["warning: The stage's worker stopped (it rendered nothing for 10 s); the stage now draws on the page."]);
});

// @chromium: worker.evaluate (Playwright reaches a page's workers over CDP only).
test('a busy worker is sent only the newest scene: it never falls behind the running character', { tag: '@chromium' }, async ({ page }) => {
  const workers: import('./support/test.ts').Worker[] = [];
  page.on('worker', (w) => workers.push(w));
  const { problems } = await openStudio(page);
  await expect(page.getByRole('button', { name: 'Pause', exact: true })).toBeVisible();
  const stageWorker = workers.find((w) => w.url().includes('stage-worker'))!;
  // The page records the most scenes ever in the worker unrendered, and counts the frames shown.
  await page.evaluate(() => {
    const w = window as unknown as { mostQueued: number; frames: number };
    w.mostQueued = 0;
    w.frames = 0;
    let last: unknown = null;
    const look = () => {
      const hook = window.__adlStudio!;
      w.mostQueued = Math.max(w.mostQueued, hook.stageThread().queued);
      const picked = JSON.stringify(hook.ui().picked);
      if (picked !== last) w.frames++;
      last = picked;
      requestAnimationFrame(look);
    };
    look();
  });
  const frames = () => page.evaluate(() => (window as unknown as { frames: number }).frames);
  // Two seconds in which the worker does nothing else while the character runs on.
  const before = await frames();
  await stageWorker.evaluate(() => { const end = Date.now() + 2000; while (Date.now() < end) { /* busy */ } });
  expect(await frames() - before).toBeGreaterThan(3);
  // Two scenes went to the worker, the newest was held back; once free it catches up at once.
  await pause(page);
  await expect.poll(async () => (await hook(page, 'stageThread')).pending, { timeout: 3000 }).toBe(0);
  expect(await page.evaluate(() => (window as unknown as { mostQueued: number }).mostQueued)).toBe(2);
  const shown = await hook(page, 'frame');
  const picked = (await hook(page, 'ui')).picked as Parameters<typeof expectedFrame>[1];
  expect(shown!.data).toEqual(Array.from(expectedFrame(demoText(), picked).data));
  expect(problems).toEqual([]);
});
