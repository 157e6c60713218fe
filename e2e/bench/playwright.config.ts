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
});
