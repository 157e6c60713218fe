// The built app as users get it from a static host: under any sub-path, installable, telling the
// user about a new build, explaining itself when opened from disk, and refusing to run inside
// another site's frame. Each test serves dist/ with its own small server (support/static-server.ts).
import { cp, readFile, writeFile } from 'node:fs/promises';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { expect, test, type Page } from './support/test.ts';
import { serveStatic } from './support/static-server.ts';
import { hook } from './support/studio.ts';
import { HEADERS } from '../vite.config.ts';

const DIST = fileURLToPath(new URL(`../${process.env.E2E_DIST ?? 'dist'}/`, import.meta.url));

// The demo does not start playing: less drawing, steadier timing on slow machines.
// The offline shell is the service worker's: these specs need it (the config blocks it elsewhere).
test.use({ reducedMotion: 'reduce', serviceWorkers: 'allow' });

const drawn = () => (window.__adlStudio?.draws() ?? 0) > 0 && window.__adlStudio?.frame() !== null;

async function started(page: Page): Promise<void> {
  await page.waitForFunction(drawn);
  await expect(page.getByRole('region', { name: 'ADL source' }).locator('.cm-line').first()).toContainText('Kit');
}

async function controlled(page: Page): Promise<void> {
  await page.waitForFunction(() => navigator.serviceWorker.controller !== null, undefined, { timeout: 30000 });
}

test('dist/ served from a static host under /some/path/ runs the demo, its worker and its service worker', async ({ page }) => {
  // Two loads of the app and an install of its worker.
  test.slow();
  const server = await serveStatic({ root: DIST, base: '/some/path/', headers: HEADERS });
  try {
    const elsewhere: string[] = [];
    page.on('request', (r) => {
      if (/^https?:/.test(r.url()) && !r.url().startsWith(server.url)) elsewhere.push(r.url());
    });
    const res = await page.goto(server.url);
    expect(res?.headers()['content-security-policy']).toBe(HEADERS['Content-Security-Policy']);
    await started(page);
    await expect(page.locator('.load-state')).toHaveText('Game loads this file');
    await expect.poll(async () => (await hook(page, 'stageThread')).by).toBe('worker');
    await controlled(page);
    expect(await page.evaluate(() => navigator.serviceWorker.getRegistration().then((r) => r?.scope))).toBe(server.url);
    // Served by the worker now, from the sub-path as well.
    await page.reload();
    await started(page);
    expect(await page.evaluate(() => navigator.serviceWorker.controller?.scriptURL)).toBe(`${server.url}sw.js`);
    // Nothing was asked for outside the sub-path (an absolute '/assets/…' would be).
    expect(elsewhere).toEqual([]);
    await expect(page.getByText('A new version is ready')).toHaveCount(0);
  } finally {
    await server.close();
  }
});

// CDP's installability check is Chromium's own: the very criteria behind its install prompt.
// Chromium never offers to install from an incognito-like context, which test contexts are: this
// one runs in a browser profile of its own.
test('the app is installable: a valid manifest, its icons at their declared sizes, a service worker in control', { tag: '@chromium' }, async ({ playwright }, info) => {
  const server = await serveStatic({ root: DIST, base: '/some/path/', headers: HEADERS });
  const context = await playwright.chromium.launchPersistentContext(info.outputPath('profile'), { ...info.project.use.launchOptions, viewport: info.project.use.viewport ?? null });
  const problems: string[] = [];
  context.on('console', (m) => void (m.type() === 'error' && problems.push(m.text())));
  try {
    const page = context.pages()[0] ?? await context.newPage();
    await page.goto(server.url);
    await started(page);
    await controlled(page);
    const cdp = await page.context().newCDPSession(page);
    const manifest = await cdp.send('Page.getAppManifest');
    expect(manifest.url).toBe(`${server.url}manifest.webmanifest`);
    expect(manifest.errors).toEqual([]);
    const data = JSON.parse(manifest.data ?? '{}') as { name: string; start_url: string; scope: string; display: string; icons: { src: string; sizes: string; purpose: string }[] };
    expect(data).toMatchObject({ name: 'ADL Studio', display: 'standalone' });
    expect(new URL(data.start_url, manifest.url).href).toBe(server.url);
    expect(new URL(data.scope, manifest.url).href).toBe(server.url);
    expect(data.icons.map((i) => `${i.sizes} ${i.purpose}`).sort()).toEqual(['192x192 any', '512x512 any', '512x512 maskable']);
    const sizes = await page.evaluate(async (icons) => Promise.all(icons.map(async (i) => {
      const bitmap = await createImageBitmap(await (await fetch(new URL(i.src, new URL('manifest.webmanifest', location.href)))).blob());
      return `${bitmap.width}x${bitmap.height}`;
    })), data.icons);
    expect(sizes).toEqual(data.icons.map((i) => i.sizes));
    await expect.poll(async () => (await cdp.send('Page.getInstallabilityErrors')).installabilityErrors).toEqual([]);
    expect(problems).toEqual([]);
  } finally {
    await context.close();
    await server.close();
  }
});

test('a newly deployed build is announced ("A new version is ready") and Reload opens it', async ({ page }, info) => {
  // Four loads of the app and two installs of its worker: more than one test's usual share.
  test.slow();
  // Two builds: this one, and the same with a marker in its page (as a rebuild would change it).
  const v1 = info.outputPath('v1'), v2 = info.outputPath('v2');
  await cp(DIST, v1, { recursive: true });
  await cp(DIST, v2, { recursive: true });
  const html = await readFile(`${v2}/index.html`, 'utf8');
  await writeFile(`${v2}/index.html`, html.replace('<title>', '<meta name="adl-build" content="v2" />\n    <title>'));
  const sw = await readFile(`${v2}/sw.js`, 'utf8');
  await writeFile(`${v2}/sw.js`, sw.replace(/const CACHE = 'adl-studio-(\w+)'/, "const CACHE = 'adl-studio-$1-v2'"));
  const build = () => page.evaluate(() => document.querySelector('meta[name="adl-build"]')?.getAttribute('content') ?? 'v1')
    .catch(() => 'reloading');

  const server = await serveStatic({ root: v1, base: '/app/', headers: HEADERS });
  try {
    await page.goto(server.url);
    await started(page);
    await controlled(page);
    await page.reload();
    await started(page);
    const notice = page.getByRole('status').filter({ hasText: 'A new version is ready' });
    await expect(notice).toHaveCount(0);

    server.setRoot(v2);
    // The user comes back: the browser checks for a new sw.js, and the page keeps its version.
    await page.reload();
    await started(page);
    expect(await build()).toBe('v1');
    await expect(notice).toBeVisible({ timeout: 30000 });
    expect(await build()).toBe('v1');
    await notice.getByRole('button', { name: 'Reload' }).click();
    await expect.poll(build, { timeout: 30000 }).toBe('v2');
    await started(page);
    await expect(notice).toHaveCount(0);
    // Once on the new build it stays there.
    await page.reload();
    await started(page);
    expect(await build()).toBe('v2');
  } finally {
    await server.close();
  }
});

test('opened from file:// the page says how to serve it where the browser does not run it', async ({ page, browserName, expectConsole }) => {
  if (browserName === 'chromium') {
    // Chromium refuses module scripts and CORS-mode stylesheets from file://: what this is about.
    expectConsole(/blocked by CORS policy/);
    expectConsole(/net::ERR_FAILED/);
  }
  await page.goto(pathToFileURL(`${DIST}index.html`).href);
  const message = page.getByRole('alert').filter({ hasText: 'must be served' });
  if (browserName === 'chromium') {
    await expect(message).toContainText('ADL Studio must be served over http(s)');
    await expect(message).toContainText('npx vite preview');
    await expect(message).toBeVisible();
    await expect(page.getByText('Loading ADL Studio…')).toHaveCount(0);
  } else {
    // Firefox runs modules from file://: the app starts, and nothing claims it cannot.
    await page.waitForFunction(drawn);
    await page.waitForLoadState('load');
    await expect(message).toHaveCount(0);
  }
});

test('inside a frame of another site the app does not start and links to itself; opened directly it starts', async ({ page, context }) => {
  // Three pages, two of them starting the app: more than one test's usual share.
  test.slow();
  // A plain static host: no headers, so no frame-ancestors; the page itself has to refuse.
  const app = await serveStatic({ root: DIST });
  const other = await serveStatic({ root: DIST, base: '/nothing/' });
  try {
    other.pages.set('/framer.html', `<!doctype html><title>Another site</title><link rel="icon" href="data:,"><iframe src="${app.url}" width="800" height="600"></iframe>`);
    // A frame of the app's own origin is not refused (e.g. the app shown in its own docs).
    app.pages.set('/own-frame.html', `<!doctype html><title>Own page</title><link rel="icon" href="data:,"><iframe src="${app.url}" width="800" height="600"></iframe>`);

    await page.goto(`${other.url.replace('/nothing/', '')}/framer.html`);
    const frame = page.frameLocator('iframe');
    const message = frame.getByRole('alert');
    await expect(message).toContainText('does not run inside another site');
    const link = message.getByRole('link', { name: 'Open ADL Studio on its own' });
    await expect(link).toHaveAttribute('href', app.url);
    await expect(link).toHaveAttribute('target', '_blank');
    await expect(frame.locator('.app')).toHaveCount(0);
    const inner = page.frames().find((f) => f.url() === app.url)!;
    expect(await inner.evaluate(() => window.__adlStudio === undefined)).toBe(true);
    expect(await inner.evaluate(() => navigator.serviceWorker.getRegistrations().then((r) => r.length))).toBe(0);

    const own = await context.newPage();
    await own.goto(`${app.url}own-frame.html`);
    const ownFrame = own.frames().find((f) => f.url() === app.url)!;
    await ownFrame.waitForFunction(drawn);

    const direct = await context.newPage();
    await direct.goto(app.url);
    await started(direct);
    await expect(direct.getByRole('alert').filter({ hasText: 'does not run inside' })).toHaveCount(0);
  } finally {
    await app.close();
    await other.close();
  }
});
