// A small static file server for specs that need the built app as a plain static host serves it:
// under a sub-path, with or without headers, on a second origin, or with its files swapped for a
// newer build. Listens on 127.0.0.1 on a free port (127.0.0.1 counts as a secure context).
import { createServer, type Server } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve, sep } from 'node:path';

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.webmanifest': 'application/manifest+json',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.map': 'application/json',
  '.properties': 'text/plain; charset=utf-8',
};

export interface StaticServer {
  /** The address of the base path, ending in '/'. */
  url: string;
  /** Serves another folder from now on (a new build deployed). */
  setRoot(dir: string): void;
  /** Extra pages served from memory, by path (e.g. a page that frames the app). */
  pages: Map<string, string>;
  close(): Promise<void>;
}

export async function serveStatic(options: { root: string; base?: string; headers?: Record<string, string> }): Promise<StaticServer> {
  const base = options.base ?? '/';
  let root = resolve(options.root);
  const pages = new Map<string, string>();
  const server: Server = createServer((req, res) => {
    void (async () => {
      const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
      const page = pages.get(path);
      if (page !== undefined) {
        res.writeHead(200, { 'Content-Type': TYPES['.html']!, 'Cache-Control': 'no-cache' });
        res.end(page);
        return;
      }
      if (!path.startsWith(base)) return notFound(res);
      let file = normalize(join(root, path.slice(base.length)));
      if (file !== root && !file.startsWith(root + sep)) return notFound(res);
      try {
        if ((await stat(file)).isDirectory()) file = join(file, 'index.html');
        const body = await readFile(file);
        res.writeHead(200, {
          ...options.headers,
          'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream',
          'Cache-Control': 'no-cache',
        });
        res.end(body);
      } catch {
        notFound(res);
      }
    })();
  });
  await new Promise<void>((done) => server.listen(0, '127.0.0.1', done));
  const address = server.address();
  const port = typeof address === 'object' && address ? address.port : 0;
  return {
    url: `http://127.0.0.1:${port}${base}`,
    setRoot: (dir) => void (root = resolve(dir)),
    pages,
    close: () => new Promise<void>((done) => {
      server.closeAllConnections();
      server.close(() => done());
    }),
  };
}

function notFound(res: import('node:http').ServerResponse): void {
  res.writeHead(404, { 'Content-Type': 'text/plain' });
  res.end('not found');
}
