// The one entry point for browser specs: `import { test, expect } from './support/test.ts'`.
// Tags: '@display' for a test that depends on the display (pixels, device-pixel rounding, layout
// at a small window, pointer geometry): it runs at every display set-up, the rest on the desktop
// only. '@window' for one that sets its own pixel ratio and depends on the window's size: the
// desktop and the small window. '@chromium' for a test that needs a Chromium-only means (CDP,
// worker.evaluate, ...).
//
// Every test fails after it ends if any page it opened logged a console error, threw an uncaught
// error or hit a Content-Security-Policy violation. A test that provokes one says which:
//   test.use({ allowConsole: [/regex/] })   tolerated in every test of the file or group;
//   expectConsole(/regex/)                  (a fixture) this test must log it, at least once.
import { test as base, expect, type BrowserContext } from '@playwright/test';
import { driverNoise } from './browsers.ts';

export type { Browser, BrowserContext, CDPSession, Dialog, Download, Locator, Page, Worker } from '@playwright/test';
export { expect };

interface ConsoleFixtures {
  /** Messages (console errors, page errors, CSP violations) this file or group tolerates. */
  allowConsole: RegExp[];
  /** Declares a message this test provokes: tolerated, and the test fails if it never came. */
  expectConsole: (pattern: RegExp) => void;
  /** Internal: what the test's pages logged, and what it declared. */
  consoleLog: { problems: string[]; expected: RegExp[] };
  /** Internal: watches every page of the test and checks the log when it ends. */
  consoleGuard: void;
}

/** Listens on a context: every page it has or opens, its workers' page errors, CSP violations. */
async function watch(context: BrowserContext, problems: string[]): Promise<void> {
  context.on('console', (m) => {
    if (m.type() === 'error' && !driverNoise(m.text())) problems.push(`console error: ${m.text()}`);
  });
  context.on('weberror', (e) => {
    if (!driverNoise(e.error().message)) problems.push(`page error: ${e.error().message}`);
  });
  // The page hears its CSP violations as an event; the console then carries them like any error.
  await context.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) => {
      console.error(`CSP violation: ${e.violatedDirective} ${e.blockedURI} ${e.sourceFile}:${e.lineNumber}:${e.columnNumber} ${e.sample}`);
    });
  });
}

export const test = base.extend<ConsoleFixtures>({
  // The tests of a worker share one browser context (reuseContext in playwright.config.ts), which
  // Playwright resets between tests (pages, storage, cookies, cache, routes, init scripts), but not
  // the permissions a test granted (Firefox's WebDriver BiDi takes no clipboard grants, so there
  // are none there), nor which page has the focus after a test's other pages closed.
  context: async ({ context, permissions, browserName }, use) => {
    if (browserName === 'chromium') {
      await context.clearPermissions();
      if (permissions?.length) await context.grantPermissions(permissions);
    }
    await use(context);
  },
  page: async ({ page, context, browserName }, use) => {
    // In Firefox a reused tab can keep its window inactive (after a file picker, say), so focus
    // checks fail there: each test takes a new tab of the reused context.
    if (browserName === 'firefox') {
      const fresh = await context.newPage();
      await page.close();
      page = fresh;
    }
    await page.bringToFront();
    await use(page);
  },
  allowConsole: [[], { option: true }],
  // eslint-disable-next-line no-empty-pattern -- Playwright's fixture signature
  consoleLog: async ({}, use) => {
    await use({ problems: [], expected: [] });
  },
  expectConsole: async ({ consoleLog }, use) => {
    await use((pattern) => void consoleLog.expected.push(pattern));
  },
  consoleGuard: [
    async ({ context, browser, allowConsole, consoleLog }, use) => {
      const { problems, expected } = consoleLog;
      await watch(context, problems);
      // Contexts a test makes itself (browser.newContext / newPage) are watched as well.
      const newContext = browser.newContext.bind(browser);
      browser.newContext = async (...args) => {
        const c = await newContext(...args);
        await watch(c, problems);
        return c;
      };
      const newPage = browser.newPage.bind(browser);
      browser.newPage = async (...args) => {
        const p = await newPage(...args);
        await watch(p.context(), problems);
        return p;
      };
      try {
        await use();
      } finally {
        browser.newContext = newContext;
        browser.newPage = newPage;
      }
      const unexpected = problems.filter((p) => ![...allowConsole, ...expected].some((re) => re.test(p)));
      expect(unexpected, 'console errors, page errors or CSP violations during the test').toEqual([]);
      for (const re of expected) expect(problems.some((p) => re.test(p)), `expected a console message matching ${re}`).toBe(true);
    },
    { auto: true },
  ],
});
