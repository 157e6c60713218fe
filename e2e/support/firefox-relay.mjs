#!/usr/bin/env node
// Playwright drives a stock Firefox over WebDriver BiDi (channel 'moz-firefox'), with this script
// as the browser's executablePath. It starts the real Firefox (FIREFOX_PATH, else
// /usr/bin/firefox-esr) with the same arguments and relays Firefox's BiDi socket, smoothing over
// two gaps between Firefox ESR 153 and Playwright 1.65:
//  - Playwright sends emulation.setMediaFeaturesOverride on every new context; Firefox answers
//    "unknown command". The relay answers it with an empty success (no media emulation).
//  - Firefox's browsingContext.downloadWillBegin / downloadEnd carry neither the `download` nor a
//    `navigation` id Playwright keys a download by: the relay gives each download one, the same
//    on both events (matched by browsing context and URL).
// Everything else passes through unchanged, both ways.
import { spawn } from 'node:child_process';
import { WebSocket, WebSocketServer } from 'ws';

const LISTENING = /WebDriver BiDi listening on (ws:\/\/\S+)/;

const firefox = spawn(process.env.FIREFOX_PATH || '/usr/bin/firefox-esr', process.argv.slice(2), { stdio: ['ignore', 'inherit', 'pipe'] });
for (const signal of ['SIGTERM', 'SIGINT', 'SIGHUP']) process.on(signal, () => firefox.kill(signal));
firefox.on('exit', (code, signal) => process.exit(code ?? (signal ? 1 : 0)));

// Firefox says where its BiDi socket is on stderr; Playwright reads ours: the relay's address
// takes the place of Firefox's, every other line passes through.
let pending = '';
firefox.stderr.setEncoding('utf8');
firefox.stderr.on('data', (chunk) => {
  pending += chunk;
  let nl;
  while ((nl = pending.indexOf('\n')) >= 0) {
    const line = pending.slice(0, nl + 1);
    pending = pending.slice(nl + 1);
    const found = LISTENING.exec(line);
    if (found) relay(found[1]);
    else process.stderr.write(line);
  }
});

/** Serves a BiDi socket on a free port, each connection relayed to Firefox's at the same path. */
function relay(upstream) {
  const server = new WebSocketServer({ host: '127.0.0.1', port: 0 });
  server.on('listening', () => {
    process.stderr.write(`WebDriver BiDi listening on ws://127.0.0.1:${server.address().port}\n`);
  });
  server.on('connection', (client, request) => {
    const browser = new WebSocket(upstream + (request.url ?? ''), { perMessageDeflate: false });
    const early = [];
    const downloads = new Downloads();
    browser.on('open', () => early.splice(0).forEach((m) => browser.send(m)));
    client.on('message', (data) => {
      const text = data.toString();
      const m = JSON.parse(text);
      if (m.method === 'emulation.setMediaFeaturesOverride') {
        client.send(JSON.stringify({ type: 'success', id: m.id, result: {} }));
      } else if (browser.readyState === WebSocket.OPEN) browser.send(text);
      else early.push(text);
    });
    browser.on('message', (data) => client.send(downloads.name(data.toString())));
    client.on('close', () => browser.close());
    browser.on('close', () => client.close());
    browser.on('error', () => client.close());
    client.on('error', () => browser.close());
  });
}

/** Gives every download event without an id the one of its download. */
class Downloads {
  count = 0;
  /** Ids of begun downloads not ended yet, by browsing context and URL. */
  open = new Map();

  name(text) {
    const m = JSON.parse(text);
    const begins = m.method === 'browsingContext.downloadWillBegin', ends = m.method === 'browsingContext.downloadEnd';
    if ((!begins && !ends) || m.params.download || m.params.navigation) return text;
    const key = `${m.params.context} ${m.params.url}`;
    const ids = this.open.get(key) ?? [];
    let id;
    if (begins) {
      id = `relay-download-${++this.count}`;
      this.open.set(key, [...ids, id]);
    } else {
      id = ids.shift() ?? `relay-download-${++this.count}`;
      if (ids.length) this.open.set(key, ids);
      else this.open.delete(key);
    }
    return JSON.stringify({ ...m, params: { ...m.params, download: id } });
  }
}
