#!/usr/bin/env node
// A stand-in for Firefox in tests/firefox-relay.test.ts: a WebDriver BiDi server that says where
// it listens as Firefox does, answers every command, and sends download events the way
// Firefox ESR 153 does (no `download` id) when asked with test.download.
import { WebSocketServer } from 'ws';

const received = [];
const server = new WebSocketServer({ host: '127.0.0.1', port: 0 });
server.on('listening', () => {
  const port = server.address().port;
  process.stderr.write(`fake firefox: upstream on ${port}\n`);
  process.stderr.write(`WebDriver BiDi listening on ws://127.0.0.1:${port}\n`);
});
server.on('connection', (socket, request) => {
  socket.on('message', (data) => {
    const m = JSON.parse(data.toString());
    received.push(m.method);
    const event = (method, params) => socket.send(JSON.stringify({ type: 'event', method, params }));
    if (m.method === 'test.download') {
      const u = 'http://127.0.0.1/a.tga', v = 'http://127.0.0.1/b.png';
      event('browsingContext.downloadWillBegin', { context: 'c1', url: u, suggestedFilename: 'a.tga', navigation: null });
      event('browsingContext.downloadWillBegin', { context: 'c1', url: v, suggestedFilename: 'b.png', navigation: null });
      event('browsingContext.downloadEnd', { context: 'c1', url: v, status: 'complete', navigation: null });
      event('browsingContext.downloadEnd', { context: 'c1', url: u, status: 'complete', navigation: null });
      // A download Firefox does name passes as it is.
      event('browsingContext.downloadWillBegin', { context: 'c1', url: u, navigation: 'n7' });
    }
    const result = { method: m.method, path: request.url, argv: process.argv.slice(2), received: [...received] };
    socket.send(JSON.stringify({ type: 'success', id: m.id, result }));
  });
});
for (const signal of ['SIGTERM', 'SIGINT']) process.on(signal, () => process.exit(0));
