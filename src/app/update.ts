// Keeps the app up to date without surprises: sw.js (build/offline.ts) serves the version it
// holds; when a new build is deployed, the new worker waits and the page says so, with a Reload
// button that lets it take over and reloads onto it. Nothing changes under the user's feet.
import { h } from './dom.ts';
import './update.css';

/** How often an open page asks the server whether a new build is out. */
const CHECK_MS = 60 * 60 * 1000;

export function watchForUpdates(): void {
  const sw = navigator.serviceWorker;
  let reloading = false;
  let notice: HTMLElement | null = null;
  const offer = (reload: () => void) => {
    if (notice) return;
    const button = h('button', { type: 'button', class: 'update-reload', text: 'Reload' });
    button.addEventListener('click', () => {
      reloading = true;
      button.disabled = true;
      reload();
    });
    notice = h('div', { class: 'update-notice', role: 'status' }, h('span', { text: 'A new version is ready' }), button);
    document.body.append(notice);
  };
  // A controller taking over a page that already had one: a new version, asked for here or in
  // another tab. (The first install also takes the page over; that is not a new version.)
  const hadController = sw.controller !== null;
  sw.addEventListener('controllerchange', () => {
    if (reloading) location.reload();
    else if (hadController) offer(() => location.reload());
  });
  const offerWaiting = (w: ServiceWorker) => offer(() => w.postMessage('skip-waiting'));
  addEventListener('load', () => {
    // Registered once the page has loaded, so the first visit's own requests are not held up.
    sw.register('./sw.js').then((reg) => {
      if (reg.waiting && sw.controller) offerWaiting(reg.waiting);
      reg.addEventListener('updatefound', () => {
        const w = reg.installing;
        w?.addEventListener('statechange', () => {
          if (w.state === 'installed' && sw.controller) offerWaiting(w);
        });
      });
      const check = () => void reg.update().catch(() => undefined);
      setInterval(check, CHECK_MS);
      document.addEventListener('visibilitychange', () => {
        if (document.visibilityState === 'visible') check();
      });
    }).catch(() => undefined);
  });
}
