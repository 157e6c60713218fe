// The Firefox relay (e2e/support/firefox-relay.mjs) run against a fake Firefox: it passes the
// arguments on, says its own BiDi address instead of Firefox's, answers the media command itself,
// names every download, relays the rest both ways, and stops Firefox when it is stopped.
import { spawn, type ChildProcess } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { afterEach, describe, expect, it } from 'vitest';
import { WebSocket } from 'ws';

const RELAY = fileURLToPath(new URL('../e2e/support/firefox-relay.mjs', import.meta.url));
const FAKE = fileURLToPath(new URL('./support/fake-bidi-firefox.mjs', import.meta.url));
const ARGS = ['--remote-debugging-port=0', '--headless', '--profile', '/tmp/no-such-profile'];

interface Message { type: string; id?: number; method?: string; params?: Record<string, unknown>; result?: Record<string, unknown> }

let relay: ChildProcess | null = null;
// The relay runs in its own process group, so that a SIGKILL takes the fake Firefox with it
// (killing the relay alone left its child running after the suite).
afterEach(() => {
  if (relay?.pid && relay.exitCode === null && relay.signalCode === null) {
    try { process.kill(-relay.pid, 'SIGKILL'); } catch { /* already gone */ }
  }
  relay = null;
});

/** Starts the relay on the fake; resolves with what it printed up to its BiDi address. */
function start(): Promise<{ address: string; printed: string }> {
  const child = spawn(process.execPath, [RELAY, ...ARGS], { env: { ...process.env, FIREFOX_PATH: FAKE }, stdio: ['ignore', 'ignore', 'pipe'], detached: true });
  relay = child;
  let printed = '';
  return new Promise((resolve, reject) => {
    child.stderr!.setEncoding('utf8');
    child.stderr!.on('data', (s: string) => {
      printed += s;
      const found = /WebDriver BiDi listening on (ws:\/\/\S+)/.exec(printed);
      if (found && /upstream on \d+\n/.test(printed)) resolve({ address: found[1]!, printed });
    });
    child.on('exit', () => reject(new Error(`the relay exited: ${printed}`)));
  });
}

/** A BiDi client: every message it gets, and commands that resolve with their answer. */
async function connect(address: string) {
  const socket = new WebSocket(`${address}/session`);
  const got: Message[] = [];
  const waiters: (() => void)[] = [];
  socket.on('message', (d) => {
    got.push(JSON.parse(d.toString()) as Message);
    waiters.splice(0).forEach((w) => w());
  });
  await new Promise((resolve, reject) => socket.once('open', resolve).once('error', reject));
  const until = (test: (m: Message[]) => boolean) => new Promise<void>((resolve) => {
    const check = () => (test(got) ? resolve() : waiters.push(check));
    check();
  });
  let id = 0;
  const send = async (method: string) => {
    const n = ++id;
    socket.send(JSON.stringify({ id: n, method, params: {} }));
    await until((m) => m.some((x) => x.id === n));
    return got.find((x) => x.id === n)!;
  };
  return { socket, got, send };
}

describe('firefox relay', () => {
  it('says its own address, passes the arguments and the path on, and relays commands and answers', async () => {
    const { address, printed } = await start();
    const upstream = /upstream on (\d+)/.exec(printed)![1];
    // Firefox's own line is replaced (Playwright takes the first address it reads); others pass.
    expect(printed).toContain('fake firefox: upstream on');
    expect(printed.match(/WebDriver BiDi listening/g)).toHaveLength(1);
    expect(new URL(address).port).not.toBe(upstream);
    const c = await connect(address);
    const answer = await c.send('session.status');
    expect(answer).toMatchObject({ type: 'success', id: 1, result: { method: 'session.status', path: '/session', argv: ARGS } });
    c.socket.close();
  });

  it('answers emulation.setMediaFeaturesOverride itself with an empty success, and Firefox never sees it', async () => {
    const c = await connect((await start()).address);
    const answer = await c.send('emulation.setMediaFeaturesOverride');
    expect(answer).toEqual({ type: 'success', id: 1, result: {} });
    const next = await c.send('browsingContext.getTree');
    expect(next.result!.received).toEqual(['browsingContext.getTree']);
    c.socket.close();
  });

  it('gives each download one id, the same when it begins and ends, and leaves a named download alone', async () => {
    const c = await connect((await start()).address);
    await c.send('test.download');
    const events = c.got.filter((m) => m.type === 'event');
    expect(events.map((e) => [e.method, e.params!.url, e.params!.download ?? null, e.params!.navigation])).toEqual([
      ['browsingContext.downloadWillBegin', 'http://127.0.0.1/a.tga', 'relay-download-1', null],
      ['browsingContext.downloadWillBegin', 'http://127.0.0.1/b.png', 'relay-download-2', null],
      ['browsingContext.downloadEnd', 'http://127.0.0.1/b.png', 'relay-download-2', null],
      ['browsingContext.downloadEnd', 'http://127.0.0.1/a.tga', 'relay-download-1', null],
      ['browsingContext.downloadWillBegin', 'http://127.0.0.1/a.tga', null, 'n7'],
    ]);
    c.socket.close();
  });

  it('stops Firefox when it is stopped, and exits with it', async () => {
    await start();
    const exited = new Promise<number | null>((resolve) => relay!.once('exit', (code) => resolve(code)));
    relay!.kill('SIGTERM');
    expect(await exited).toBe(0);
  });
});
