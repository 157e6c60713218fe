// Entry point: styles, then the app. Nothing runs inline in index.html (strict CSP).
import './app/styles.css';
import { startApp } from './app/app.ts';
import { framedByOtherOrigin, showFramed } from './app/framing.ts';
import { watchForUpdates } from './app/update.ts';

// For public/boot.js: the app's code runs (opened from file://, some browsers never run it).
document.documentElement.dataset.app = 'running';
const root = document.getElementById('app');
if (root && framedByOtherOrigin(window)) {
  showFramed(root);
} else if (root) {
  startApp(root).catch((e: unknown) => {
    // The page must never go blank: say what failed where the app would be.
    const p = document.createElement('p');
    p.className = 'fatal';
    p.textContent = `ADL Studio could not start: ${e instanceof Error ? e.message : String(e)}`;
    root.replaceChildren(p);
  });
  // The built app works offline once loaded and offers each new build (src/app/update.ts).
  if (import.meta.env.PROD && 'serviceWorker' in navigator) watchForUpdates();
}
