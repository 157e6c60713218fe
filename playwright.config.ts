import { defineConfig } from '@playwright/test';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

// Debian's Chromium (or CHROMIUM_PATH); else Playwright's own browser where one is installed.
function chromiumPath(): string | undefined {
  const fromEnv = process.env.CHROMIUM_PATH;
  if (fromEnv && existsSync(fromEnv)) return fromEnv;
  if (existsSync('/usr/bin/chromium')) return '/usr/bin/chromium';
  return undefined;
}

// E2E_PORT and E2E_DIST let several test runs (each with its own build) share one machine.
const PORT = Number(process.env.E2E_PORT ?? 4173);
const DIST = process.env.E2E_DIST ?? 'dist';

// Every browser test runs on a plain desktop; those tagged '@display' (pixels, device-pixel
// rounding, layout at a small window, pointer geometry) also on high-density displays and in a
// small window (`npm test`). `--project=desktop` (npm run test:e2e:desktop) takes the desktop only.
const DISPLAY = /@display/;
const DISPLAYS = [
  { name: 'desktop', use: { viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 } },
  { name: 'dpr-1.5', grep: DISPLAY, use: { viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1.5 } },
  { name: 'dpr-2', grep: DISPLAY, use: { viewport: { width: 1280, height: 800 }, deviceScaleFactor: 2 } },
  { name: 'small-window', grep: DISPLAY, use: { viewport: { width: 1024, height: 700 }, deviceScaleFactor: 1 } },
];

export default defineConfig({
  testDir: 'e2e',
  testMatch: '**/*.spec.ts',
  fullyParallel: true,
  // One worker per core of the 2-core CI machine (each runs its own Chromium).
  workers: 2,
  retries: 0,
  // Generous for a loaded two-core machine; waits are on conditions, so a pass is never slower.
  timeout: 60000,
  expect: { timeout: 10000 },
  reporter: process.env.CI ? [['list']] : [['list']],
  use: {
    baseURL: `http://127.0.0.1:${PORT}/`,
    browserName: 'chromium',
    viewport: { width: 1280, height: 800 },
    acceptDownloads: true,
    // A failed test leaves its trace and a screenshot in test-results/ (npx playwright show-trace).
    trace: 'retain-on-failure',
    screenshot: 'only-on-failure',
    launchOptions: {
      executablePath: chromiumPath(),
      args: [
        '--no-sandbox',
        '--disable-gpu',
        '--disable-background-networking',
        '--disable-component-update',
        '--disable-sync',
        '--no-first-run',
        '--use-angle=swiftshader',
        '--enable-unsafe-swiftshader',
      ],
    },
  },
  projects: DISPLAYS,
  webServer: {
    command: `npx vite preview --port ${PORT} --strictPort --host 127.0.0.1 --outDir ${DIST} --bypass-lock`,
    url: `http://127.0.0.1:${PORT}/`,
    // The repo root, also for the bench and docs configs that live in sub-folders.
    cwd: fileURLToPath(new URL('.', import.meta.url)),
    reuseExistingServer: !process.env.CI,
    timeout: 60000,
  },
});
