// Entry point: styles, then the app. Nothing runs inline in index.html (strict CSP).
import './app/styles.css';
import { startApp } from './app/app.ts';

const root = document.getElementById('app');
if (root) {
  startApp(root).catch((e: unknown) => {
    // The page must never go blank: say what failed where the app would be.
    const p = document.createElement('p');
    p.className = 'fatal';
    p.textContent = `ADL Studio could not start: ${e instanceof Error ? e.message : String(e)}`;
    root.replaceChildren(p);
  });
}

// The built app works offline once loaded: sw.js (build/offline.ts) precaches it. Registered
// after the page has loaded, so the first visit's own requests are not held up by it.
if (import.meta.env.PROD && 'serviceWorker' in navigator) {
  addEventListener('load', () => {
    navigator.serviceWorker.register('./sw.js').catch(() => undefined);
  });
}
