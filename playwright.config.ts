import { defineConfig, type Project } from '@playwright/test';
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { CHROMIUM_ARGS, chromiumPath, FIREFOX_DISPLAY, FIREFOX_RELAY, firefoxPath } from './e2e/support/browsers.ts';

// E2E_PORT and E2E_DIST let several test runs (each with its own build) share one machine.
const PORT = Number(process.env.E2E_PORT ?? 4173);
const DIST = process.env.E2E_DIST ?? 'dist';

// The tests read the app through its test probe (src/app/test-probe.ts), which only a build with
// `--mode e2e` has (npm run test:e2e builds so): a production build would fail every test late.
const ASSETS = join(fileURLToPath(new URL('.', import.meta.url)), DIST, 'assets');
if (existsSync(ASSETS) && !readdirSync(ASSETS).some((f) => f.endsWith('.js') && readFileSync(join(ASSETS, f), 'utf8').includes('__adlStudio'))) {
  throw new Error(`${DIST} was built without the test probe: build it with \`npx vite build --mode e2e\` (npm run test:e2e does).`);
}

// Every browser test runs on a plain desktop; those tagged '@display' (pixels, device-pixel
// rounding, layout at a small window, pointer geometry) also on high-density displays and in a
// small window (`npm test`). `--project=desktop` (npm run test:e2e:desktop) takes the desktop only.
// A test that sets its own pixel ratio and depends on the window's size is tagged '@window': the
// high-density set-ups would run it as the desktop does, so it runs on the desktop and in the small window.
const DISPLAY = /@display/;
const DISPLAYS = [
  { name: 'desktop', use: { viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 } },
  { name: 'dpr-1.5', grep: DISPLAY, use: { viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1.5 } },
  { name: 'dpr-2', grep: DISPLAY, use: { viewport: { width: 1280, height: 800 }, deviceScaleFactor: 2 } },
  { name: 'small-window', grep: /@display|@window/, use: { viewport: { width: 1024, height: 700 }, deviceScaleFactor: 1 } },
];

// Firefox, asked for with E2E_FIREFOX=1 (npm run test:e2e:firefox) where it is installed
// (FIREFOX_PATH or Debian's firefox-esr): the desktop set-up, over WebDriver BiDi through
// e2e/support/firefox-relay.mjs, on an X display for WebGL (Xvfb on FIREFOX_DISPLAY). Not yet in
// npm test: its whole run is not yet green here. Tests tagged '@chromium' are not run there.
const FIREFOX = process.env.E2E_FIREFOX === '1' ? firefoxPath() : undefined;
const FIREFOX_PROJECTS: Project[] = FIREFOX ? [{
  name: 'firefox',
  grepInvert: /@chromium/,
  use: {
    ...DISPLAYS[0]!.use,
    browserName: 'firefox',
    channel: 'moz-firefox',
    launchOptions: {
      executablePath: FIREFOX_RELAY,
      env: { ...process.env, FIREFOX_PATH: FIREFOX, DISPLAY: process.env.DISPLAY ?? FIREFOX_DISPLAY },
    },
  },
}] : [];

export default defineConfig({
  testDir: 'e2e',
  testMatch: '**/*.spec.ts',
  // Runs that share the work tree (each with its own E2E_PORT) keep their traces apart: a run
  // empties its output folder when it starts, which would take the files from under another.
  outputDir: process.env.E2E_PORT ? `test-results-${PORT}` : 'test-results',
  fullyParallel: true,
  // One worker per core of the 2-core CI machine (each runs its own Chromium).
  workers: 2,
  // Recording a trace costs about half again a test's CPU time (bench/e2e-cost.sh), so a test
  // that fails runs once more with its trace on (below). A real break fails both runs; a test
  // that passes on its second run is listed as flaky at the end of the run, to be fixed, but one
  // slow moment on a loaded machine does not turn the whole run red.
  retries: 1,
  // Generous for a loaded two-core machine; waits are on conditions, so a pass is never slower.
  timeout: 60000,
  expect: { timeout: 10000 },
  reporter: process.env.CI ? [['list']] : [['list']],
  use: {
    baseURL: `http://127.0.0.1:${PORT}/`,
    browserName: 'chromium',
    viewport: { width: 1280, height: 800 },
    acceptDownloads: true,
    // One browser context per worker, reset by Playwright between tests (and made anew when a
    // test asks for other context options), instead of a new one per test: the app's second and
    // later boots in a context cost about half the CPU time of a first (bench/test-cost.ts).
    reuseContext: true,
    // No service worker: each new context would install it and precache the whole app (about
    // 0.5 s of CPU per test, bench/test-cost.ts). The specs of the offline shell and of hosting
    // (e2e/offline.spec.ts, e2e/hosting.spec.ts) allow it again.
    serviceWorkers: 'block',
    // A failed test leaves a screenshot of its failure and the trace of its second run in
    // test-results/ (npx playwright show-trace); a test that passes records no trace at all.
    trace: 'on-first-retry',
    screenshot: 'only-on-failure',
    launchOptions: {
      executablePath: chromiumPath(),
      args: CHROMIUM_ARGS,
    },
  },
  projects: [...DISPLAYS, ...FIREFOX_PROJECTS],
  webServer: {
    command: `npx vite preview --port ${PORT} --strictPort --host 127.0.0.1 --outDir ${DIST} --bypass-lock`,
    url: `http://127.0.0.1:${PORT}/`,
    // The repo root, also for the bench and docs configs that live in sub-folders.
    cwd: fileURLToPath(new URL('.', import.meta.url)),
    reuseExistingServer: !process.env.CI,
    timeout: 60000,
  },
});
