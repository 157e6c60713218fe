// The built app runs under a strict Content-Security-Policy (vite.config.ts), sent as a header and
// kept in the page as a <meta> for when the service worker serves it. These check what the
// browser enforces, not only the policy's text: a weaker policy fails them.
import { expect, test } from './support/test.ts';
import { openStudio } from './support/studio.ts';

/** A policy's directives, each with its sources. */
function directives(policy: string): Map<string, string[]> {
  const out = new Map<string, string[]>();
  for (const d of policy.split(';')) {
    const [name, ...sources] = d.trim().split(/\s+/);
    if (name) out.set(name, sources);
  }
  return out;
}

test('the page runs under a strict CSP: inline script, eval and requests to other origins are refused', async ({ page, expectConsole, browserName }) => {
  // Each refusal reaches the console, as the browser's own message and as the violation event.
  expectConsole(/^console error: CSP violation: script-src-elem inline /);
  expectConsole(/^console error: CSP violation: script-src eval /);
  expectConsole(/^console error: CSP violation: connect-src http:\/\/127\.0\.0\.2:9\/upload /);
  if (browserName === 'firefox') {
    // Firefox words its own messages differently and reports them as page errors.
    expectConsole(/^page error: The page’s settings blocked an inline script \(script-src-elem\)/);
    expectConsole(/^page error: The page’s settings blocked a JavaScript eval \(script-src\)/);
    expectConsole(/^page error: The page’s settings blocked the loading of a resource \(connect-src\) at http:\/\/127\.0\.0\.2:9\/upload /);
  } else {
    expectConsole(/^console error: Executing inline script violates the following Content Security Policy directive/);
    expectConsole(/^console error: Connecting to 'http:\/\/127\.0\.0\.2:9\/upload' violates the following Content Security Policy directive/);
    expectConsole(/^console error: Fetch API cannot load http:\/\/127\.0\.0\.2:9\/upload\. Refused to connect/);
  }
  await openStudio(page);
  const header = (await page.request.get(page.url())).headers()['content-security-policy'] ?? '';
  const meta = await page.evaluate(() => document.querySelector('meta[http-equiv="Content-Security-Policy"]')?.getAttribute('content') ?? '');
  for (const policy of [header, meta]) {
    const d = directives(policy);
    expect(d.get('default-src')).toEqual(["'self'"]);
    expect(d.get('script-src')).toEqual(["'self'"]);
    expect(d.get('object-src')).toEqual(["'none'"]);
    // Files the user drops are read as blobs; nothing goes to another origin.
    for (const source of d.get('connect-src') ?? []) expect(["'self'", 'blob:', 'data:']).toContain(source);
  }
  expect(directives(header).get('frame-ancestors')).toEqual(["'none'"]);

  const tried = await page.evaluate(async () => {
    const refused: string[] = [];
    document.addEventListener('securitypolicyviolation', (e) => refused.push(e.effectiveDirective));
    const w = window as unknown as { inlineRan?: boolean };
    const s = document.createElement('script');
    s.textContent = 'window.inlineRan = true';
    document.head.append(s);
    let evalRan = false, functionRan = false, fetched = false;
    // DevTools lets code it evaluates use eval while it runs; after a timer, the page's policy holds.
    await new Promise((r) => setTimeout(r, 0));
    // Both must be refused by the policy: that is what this test is about.
    // eslint-disable-next-line no-eval
    try { evalRan = (0, eval)('true') as boolean; } catch { /* refused */ }
    // eslint-disable-next-line no-new-func
    try { functionRan = new Function('return true')() as boolean; } catch { /* refused */ }
    try { await fetch('http://127.0.0.2:9/upload', { method: 'POST', body: 'x', mode: 'no-cors' }); fetched = true; } catch { /* refused */ }
    // Violation events are queued as tasks.
    await new Promise((r) => setTimeout(r, 100));
    return { inline: w.inlineRan === true, evalRan, functionRan, fetched, refused: [...new Set(refused)].sort() };
  });
  expect(tried).toEqual({ inline: false, evalRan: false, functionRan: false, fetched: false, refused: ['connect-src', 'script-src', 'script-src-elem'] });
});
