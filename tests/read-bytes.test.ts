// The one reader for ADL bytes: the browser's import and the CLI refuse the same files with the
// same words, and the CLI reads only regular files (or standard input) up to the shared limit.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { Readable } from 'node:stream';
import { afterAll, describe, expect, it } from 'vitest';
import { MAX_ADL_BYTES, MAX_IMAGE_BYTES, readAdlText } from '../src/adl/index.ts';
import { readAdlFile } from '../src/cli/io.ts';
import { readRegularFile, readStdin } from '../src/cli/read.ts';
import { MAX_IMAGE_BYTES as BROWSER_IMAGE_LIMIT, MAX_ADL_BYTES as BROWSER_ADL_LIMIT } from '../src/io/files.ts';
import { readAdlSource } from '../src/io/importer.ts';

const tmp = mkdtempSync(join(tmpdir(), 'adl-read-'));
afterAll(() => rmSync(tmp, { recursive: true, force: true }));
let n = 0;

const CASES: [string, Uint8Array][] = [
  ['UTF-16 LE', Uint8Array.of(0xff, 0xfe, 0x4b, 0, 0x3d, 0, 0x31, 0)],
  ['UTF-16 BE', Uint8Array.of(0xfe, 0xff, 0, 0x4b, 0, 0x3d, 0, 0x31)],
  ['invalid UTF-8 throughout', Uint8Array.from({ length: 64 }, (_, i) => 0x80 + (i % 64))],
  ['a PNG', Uint8Array.of(0x89, 0x50, 0x4e, 0x47, 13, 10, 26, 10, 0, 0, 0, 13)],
  ['empty', new Uint8Array(0)],
];

async function cliMessage(bytes: Uint8Array): Promise<string> {
  const file = join(tmp, `case${++n}.properties`);
  writeFileSync(file, bytes);
  return readAdlFile(file).then(() => 'read', (e: Error) => e.message);
}

async function browserMessage(bytes: Uint8Array): Promise<string> {
  const r = await readAdlSource({ path: 'x.properties', size: bytes.length, read: async () => bytes });
  return r.ok ? 'read' : r.error;
}

describe('one reader for the browser and the CLI', () => {
  it.each(CASES)('%s: the same refusal in both', async (_name, bytes) => {
    const cli = await cliMessage(bytes);
    expect(cli).not.toBe('read');
    expect(cli).toBe(await browserMessage(bytes));
  });

  it('names the encoding for UTF-16 and the content for binary files', async () => {
    expect(await cliMessage(CASES[0]![1])).toBe('the file is saved as UTF-16; the game reads ADL files as UTF-8, so save it as UTF-8');
    expect(await cliMessage(CASES[2]![1])).toBe('this is not a text file (it holds binary data), so it cannot be an ADL file');
  });

  it('keeps a UTF-8 byte-order mark as U+FEFF and a stray Latin-1 byte as U+FFFD, as the game does', async () => {
    const bytes = Uint8Array.of(0xef, 0xbb, 0xbf, ...new TextEncoder().encode('A=caf'), 0xe9, ...new TextEncoder().encode(' au lait\n'));
    const text = await readAdlFile((writeFileSync(join(tmp, 'bom.properties'), bytes), join(tmp, 'bom.properties')));
    expect(text).toBe('\uFEFFA=caf\uFFFD au lait\n');
    expect(readAdlText(bytes)).toEqual({ ok: true, text });
  });

  it('has one set of limits: the browser re-exports the core\'s', () => {
    expect(BROWSER_IMAGE_LIMIT).toBe(MAX_IMAGE_BYTES);
    expect(BROWSER_ADL_LIMIT).toBe(MAX_ADL_BYTES);
    expect(MAX_IMAGE_BYTES).toBe(32 * 1024 * 1024);
  });
});

describe('readRegularFile', () => {
  it('refuses a FIFO at once instead of waiting for a writer', async () => {
    const fifo = join(tmp, 'pipe.properties');
    execFileSync('mkfifo', [fifo]);
    const t0 = Date.now();
    await expect(readRegularFile(fifo, 1000, 'an ADL file')).rejects.toThrow(/named pipe \(FIFO\), not a regular file/);
    expect(Date.now() - t0).toBeLessThan(2000);
  });

  it('refuses /dev/zero (a device) without reading it', async () => {
    await expect(readRegularFile('/dev/zero', MAX_ADL_BYTES, 'an ADL file')).rejects.toThrow(/it is a device, not a regular file/);
  });

  it('refuses a file over the limit, saying the limit', async () => {
    const file = join(tmp, 'big.properties');
    writeFileSync(file, new Uint8Array(2049));
    await expect(readRegularFile(file, 2048, 'an ADL file')).rejects.toThrow('too large: 3 KiB; an ADL file may be at most 2 KiB');
    expect(await readRegularFile(file, 2049, 'an ADL file')).toHaveLength(2049);
  });

  it('refuses a folder and names a missing file plainly', async () => {
    await expect(readRegularFile(tmp, 100, 'an ADL file')).rejects.toThrow('it is a folder, not a file');
    await expect(readRegularFile(join(tmp, 'nowhere'), 100, 'an ADL file')).rejects.toThrow('no such file');
  });
});

describe('readStdin', () => {
  it('reads a stream to its end', async () => {
    const bytes = await readStdin(100, 'an ADL file', Readable.from([Buffer.from('A=1\n'), Buffer.from('B=2\n')]));
    expect(new TextDecoder().decode(bytes)).toBe('A=1\nB=2\n');
  });

  it('stops an endless stream once it passes the limit', async () => {
    function* endless() {
      for (;;) yield Buffer.alloc(4096);
    }
    await expect(readStdin(64 * 1024, 'an ADL file', Readable.from(endless()))).rejects.toThrow('too large: more than 64 KiB; an ADL file may be at most 64 KiB');
  });
});
