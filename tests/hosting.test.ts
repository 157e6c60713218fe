// What the app ships for hosts and installs: the headers every host file gives (public/_headers,
// vercel.json, the nginx and Apache snippets in docs/hosting.md) are vite.config.ts's HEADERS,
// the manifest and its icons are what the browser expects, and the icons are what
// scripts/make-icons.ts draws. The framing check of src/app/framing.ts on made-up windows.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { CSP, HEADERS } from '../vite.config.ts';
import { decodePng, encodePng } from '../src/adl/index.ts';
import { framedByOtherOrigin } from '../src/app/framing.ts';
import { drawIcon, ICONS, SPRITE } from '../scripts/make-icons.ts';
import { hash, serviceWorker } from '../build/offline.ts';

const repo = (p: string) => readFileSync(new URL(`../${p}`, import.meta.url));
const text = (p: string) => repo(p).toString('utf8');

describe('host header files', () => {
  it('HEADERS hold the full CSP, frame-ancestors included, and refuse framing', () => {
    expect(HEADERS['Content-Security-Policy']).toBe(CSP);
    expect(CSP).toContain("frame-ancestors 'none'");
    expect(HEADERS['X-Frame-Options']).toBe('DENY');
  });

  it('public/_headers gives every file exactly HEADERS', () => {
    const lines = text('public/_headers').split('\n').filter((l) => l.trim() && !l.startsWith('#'));
    expect(lines[0]).toBe('/*');
    const headers = Object.fromEntries(lines.slice(1).map((l) => {
      expect(l).toMatch(/^ {2}\S/);
      const at = l.indexOf(':');
      return [l.slice(0, at).trim(), l.slice(at + 1).trim()];
    }));
    expect(headers).toEqual(HEADERS);
  });

  it('vercel.json gives every path exactly HEADERS and publishes dist', () => {
    const config = JSON.parse(text('vercel.json')) as { outputDirectory: string; headers: { source: string; headers: { key: string; value: string }[] }[] };
    expect(config.outputDirectory).toBe('dist');
    expect(config.headers).toHaveLength(1);
    expect(config.headers[0]!.source).toBe('/(.*)');
    expect(Object.fromEntries(config.headers[0]!.headers.map((h) => [h.key, h.value]))).toEqual(HEADERS);
  });

  const block = (lang: string) => {
    const m = new RegExp('```' + lang + '\\n([\\s\\S]*?)```').exec(text('docs/hosting.md'));
    expect(m, `a ${lang} block in docs/hosting.md`).not.toBeNull();
    return m![1]!.trim().split('\n');
  };

  it('the nginx snippet in docs/hosting.md sends exactly HEADERS', () => {
    const headers = Object.fromEntries(block('nginx').map((l) => {
      const m = /^add_header (\S+) "([^"]*)" always;$/.exec(l);
      expect(m, l).not.toBeNull();
      return [m![1]!, m![2]!];
    }));
    expect(headers).toEqual(HEADERS);
  });

  it('the Apache snippet in docs/hosting.md sends exactly HEADERS', () => {
    const headers = Object.fromEntries(block('apache').map((l) => {
      const m = /^Header always set (\S+) "([^"]*)"$/.exec(l);
      expect(m, l).not.toBeNull();
      return [m![1]!, m![2]!];
    }));
    expect(headers).toEqual(HEADERS);
  });

  it('the table in docs/hosting.md lists HEADERS', () => {
    for (const [name, value] of Object.entries(HEADERS)) expect(text('docs/hosting.md')).toContain(`| \`${name}\` | \`${value}\` |`);
  });
});

describe('web app manifest and icons', () => {
  const manifest = JSON.parse(text('public/manifest.webmanifest')) as Record<string, unknown> & { icons: { src: string; sizes: string; type: string; purpose: string }[] };
  const bg = /--bg:\s*(#[0-9a-f]{6})/i.exec(text('src/app/styles.css'))![1];

  it('names the app, opens standalone and stays relative (any sub-path)', () => {
    expect(manifest).toMatchObject({ name: 'ADL Studio', display: 'standalone', start_url: './', scope: './' });
  });

  it('uses the app\'s background colour, as index.html\'s theme-color does', () => {
    expect(manifest.background_color).toBe(bg);
    expect(manifest.theme_color).toBe(bg);
    expect(text('index.html')).toContain(`<meta name="theme-color" content="${bg}" />`);
    expect(text('index.html')).toContain('<link rel="manifest" href="./manifest.webmanifest" />');
  });

  it('lists PNG icons of 192 and 512 and a maskable one, each of its declared size', () => {
    expect(manifest.icons.map((i) => `${i.sizes} ${i.purpose}`)).toEqual(['192x192 any', '512x512 any', '512x512 maskable']);
    for (const icon of manifest.icons) {
      expect(icon.type).toBe('image/png');
      const png = decodePng(repo(`public/${icon.src}`));
      expect(`${png.width}x${png.height}`).toBe(icon.sizes);
    }
  });

  it('the committed icons are what scripts/make-icons.ts draws', () => {
    expect(ICONS.map((i) => i.file)).toEqual(manifest.icons.map((i) => i.src));
    for (const icon of ICONS) expect(Buffer.from(encodePng(drawIcon(icon))).equals(repo(`public/${icon.file}`)), icon.file).toBe(true);
  });

  it('the maskable icon is opaque to its edges and keeps the figure inside the safe circle', () => {
    const icon = ICONS.find((i) => i.purpose === 'maskable')!;
    const img = drawIcon(icon);
    const c = icon.size / 2, safe = icon.size * 0.4;
    const bg = [0x0e, 0x10, 0x16];
    let transparent = 0, figure = 0;
    const outside: string[] = [];
    for (let y = 0; y < icon.size; y++) {
      for (let x = 0; x < icon.size; x++) {
        const i = (y * icon.size + x) * 4;
        if (img.data[i + 3] !== 255) transparent++;
        if (img.data[i] === bg[0] && img.data[i + 1] === bg[1] && img.data[i + 2] === bg[2]) continue;
        figure++;
        if (Math.hypot(x + 0.5 - c, y + 0.5 - c) > safe) outside.push(`${x},${y}`);
      }
    }
    expect(transparent).toBe(0);
    expect(outside).toEqual([]);
    expect(figure).toBeGreaterThan(icon.size * icon.size * 0.1);
    expect(SPRITE.every((row) => row.length === SPRITE.length)).toBe(true);
  });
});

describe('framing', () => {
  const page = (origin: string) => ({ location: { origin } });
  it('a top-level page is not framed', () => {
    const win = { ...page('https://app.example'), self: null as unknown, top: null as unknown };
    win.self = win; win.top = win;
    expect(framedByOtherOrigin(win as never)).toBe(false);
  });
  it('a frame in a page of its own origin may run', () => {
    expect(framedByOtherOrigin({ self: {}, top: page('https://app.example'), location: { origin: 'https://app.example' } })).toBe(false);
  });
  it('a frame in another origin\'s page, whose location cannot be read, refuses', () => {
    const top = { get location(): { origin: string } { throw new DOMException('Blocked a frame', 'SecurityError'); } };
    expect(framedByOtherOrigin({ self: {}, top, location: { origin: 'https://app.example' } })).toBe(true);
    expect(framedByOtherOrigin({ self: {}, top: page('https://evil.example'), location: { origin: 'https://app.example' } })).toBe(true);
  });
});

describe('service worker', () => {
  it('the version changes with any file\'s content, not only its name', () => {
    expect(hash('index.html\n' + hash('<title>a'))).not.toBe(hash('index.html\n' + hash('<title>b')));
    expect(hash(new Uint8Array([1, 2]))).not.toBe(hash(new Uint8Array([1, 3])));
  });
  it('keeps the shell under the app\'s own index only, and never skips waiting by itself', () => {
    const sw = serviceWorker('v', ['./']);
    expect(sw.match(/cache\.put\(/g)).toHaveLength(2);
    expect(sw).toContain("if (res.ok) await cache.put(SHELL, res.clone());");
    expect(sw).toContain("if (url.href === SHELL || url.href === INDEX) {");
    expect(sw.match(/self\.skipWaiting\(\)/g)).toHaveLength(1);
    expect(sw).toContain("if (event.data === 'skip-waiting') self.skipWaiting();");
  });
});
