// The one entry point for browser specs: `import { test, expect } from './support/test.ts'`.
// Tags: '@display' for a test that depends on the display (pixels, device-pixel rounding, layout
// at a small window, pointer geometry): it runs at every display set-up, the rest on the desktop
// only. '@chromium' for a test that needs a Chromium-only means (CDP, worker.evaluate, ...).
export { test, expect } from '@playwright/test';
export type { Browser, BrowserContext, CDPSession, Dialog, Download, Locator, Page, Worker } from '@playwright/test';
