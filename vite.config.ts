/// <reference types="vitest/config" />
import { defineConfig, type Plugin } from 'vite';
import { offline } from './build/offline.ts';

// The built app runs under this policy: no inline script, no eval, nothing leaves the machine.
export const CSP = [
  "default-src 'self'",
  "script-src 'self'",
  "style-src 'self'",
  "img-src 'self' blob: data:",
  "worker-src 'self' blob:",
  "connect-src 'self' blob: data:",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
  "frame-ancestors 'none'",
].join('; ');

// What every host should send with the app's files: public/_headers, vercel.json and the server
// snippets in docs/hosting.md say the same (tests/hosting.test.ts keeps them in step).
export const HEADERS: Record<string, string> = {
  'Content-Security-Policy': CSP,
  'X-Frame-Options': 'DENY',
  'X-Content-Type-Options': 'nosniff',
  'Referrer-Policy': 'no-referrer',
};

// frame-ancestors only works as a header; in a <meta> the browser ignores it and logs an error.
const CSP_META = CSP.split('; ').filter((d) => !d.startsWith('frame-ancestors')).join('; ');

function cspMeta(): Plugin {
  return {
    name: 'adl-csp-meta',
    apply: 'build',
    transformIndexHtml(html) {
      return html.replace(
        '<meta charset="UTF-8" />',
        `<meta charset="UTF-8" />\n    <meta http-equiv="Content-Security-Policy" content="${CSP_META}" />`,
      );
    },
  };
}

export default defineConfig({
  base: './',
  plugins: [cspMeta(), offline()],
  build: { target: 'es2022', sourcemap: true },
  // The stage worker is an ES module, as the page's code.
  worker: { format: 'es' },
  // Found only when the worker loads: named here, the dev server does not reload the page for it.
  optimizeDeps: { include: ['pixi.js/webworker'] },
  preview: { headers: HEADERS },
  test: {
    include: ['tests/**/*.test.ts'],
    // fast-check's seed and run counts fixed, whatever the machine's speed.
    setupFiles: ['tests/support/fixed-seed.ts'],
    environment: 'node',
    // Generous: the suite shares two cores with browser tests in CI.
    testTimeout: 60000,
    // Vitest's default is one worker fewer than the cores: one on the 2-core CI machine
    // (82 s there; 68 s with two).
    maxWorkers: 2,
    benchmark: { include: ['tests/**/*.bench.ts'] },
  },
});
