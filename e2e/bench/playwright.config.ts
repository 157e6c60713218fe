// The editor benchmark: a separate Playwright run (not part of the test suite) against the built
// app. Run: npx vite build --mode e2e && npx playwright test -c e2e/bench/playwright.config.ts
import { defineConfig } from '@playwright/test';
import base from '../../playwright.config.ts';

export default defineConfig({
  ...base,
  // Figures are for the plain desktop only.
  projects: base.projects?.slice(0, 1),
  testDir: '.',
  testMatch: '*.bench.ts',
  fullyParallel: false,
  workers: 1,
  timeout: 180000,
  // No trace: recording one snapshots the page's DOM around every action, in the page's own main
  // thread, and a keystroke's figure then counted that (most of it, with 1,000 lint marks drawn).
  use: { ...base.use, trace: 'off' },
});
