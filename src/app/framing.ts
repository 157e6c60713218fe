// The app refuses to run inside another site's page: such a page could cover it, disguise it or
// trick the user into clicks and key presses (clickjacking). The CSP's frame-ancestors says the
// same, but only where the host sends it as a header (public/_headers); this works on any host.
import { h } from './dom.ts';
import './framing.css';

interface Framed {
  self: unknown;
  top: { location: { origin: string } } | null;
  location: { origin: string };
}

/** True when the page is inside a frame whose top page is of another origin. */
export function framedByOtherOrigin(win: Framed): boolean {
  if (win.top === win.self) return false;
  try {
    // Reading a cross-origin page's location throws; a same-origin one (our own docs) is fine.
    return win.top?.location.origin !== win.location.origin;
  } catch {
    return true;
  }
}

/** Says why the app did not start, with a link that opens it on its own. */
export function showFramed(root: HTMLElement): void {
  const link = h('a', { href: location.href, target: '_blank', rel: 'noopener noreferrer', text: 'Open ADL Studio on its own' });
  root.replaceChildren(h('div', { class: 'framed', role: 'alert' },
    h('p', { text: 'ADL Studio does not run inside another site\u2019s page, so that no site can disguise it or catch what you do in it.' }),
    h('p', {}, link)));
}
