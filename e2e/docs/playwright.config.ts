// Takes the README screenshot from the built app: npx vite build --mode e2e && npx playwright test -c e2e/docs/playwright.config.ts
import { defineConfig } from '@playwright/test';
import base from '../../playwright.config.ts';

export default defineConfig({ ...base, projects: base.projects?.slice(0, 1), testDir: '.', testMatch: '*.doc.ts', workers: 1 });
