// The browsers the e2e suite drives, found on this machine. Shared by playwright.config.ts and by
// specs that launch a browser their own way (test.use({ launchOptions })).
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

/** Debian's Chromium (or CHROMIUM_PATH); else undefined: Playwright's own browser where one is installed. */
export function chromiumPath(): string | undefined {
  const fromEnv = process.env.CHROMIUM_PATH;
  if (fromEnv && existsSync(fromEnv)) return fromEnv;
  if (existsSync('/usr/bin/chromium')) return '/usr/bin/chromium';
  return undefined;
}

export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
];

/** Chromium as the suite launches it, with extra flags. */
export function chromiumLaunch(...extra: string[]) {
  return { executablePath: chromiumPath(), args: [...CHROMIUM_ARGS, ...extra] };
}

/** Debian's Firefox ESR (or FIREFOX_PATH); undefined where there is none (no firefox project then). */
export function firefoxPath(): string | undefined {
  const fromEnv = process.env.FIREFOX_PATH;
  if (fromEnv && existsSync(fromEnv)) return fromEnv;
  if (existsSync('/usr/bin/firefox-esr')) return '/usr/bin/firefox-esr';
  return undefined;
}

/** The relay Playwright starts as "Firefox" (firefox-relay.mjs says why). */
export const FIREFOX_RELAY = fileURLToPath(new URL('./firefox-relay.mjs', import.meta.url));

/** The X display Firefox renders on (WebGL needs one): .ci/run starts Xvfb there. */
export const FIREFOX_DISPLAY = process.env.FIREFOX_DISPLAY ?? ':99';

/**
 * What Firefox logs about the test driver itself, not the app. Before every screenshot Playwright
 * adds a <style> to the page from a script it evaluates; over WebDriver BiDi, Firefox holds that
 * style to the page's CSP, refuses it, fires a violation whose source is the evaluated script
 * ("… line N > eval") and logs "The page's settings blocked an inline style". The app cannot be the
 * source: its CSP allows no eval. A refused inline style of the app's own still fails a test: its
 * violation names the app's script.
 */
export function driverNoise(text: string): boolean {
  return /CSP violation: style-src-elem inline \S*%20%3E%20eval:/.test(text)
    || /The page’s settings blocked an inline style \(style-src-elem\) from being applied/.test(text);
}
