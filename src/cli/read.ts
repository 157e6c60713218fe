// Reading the files the `adl` command is given: regular files only (a FIFO would wait for a
// writer forever, /dev/zero never ends), and never more than the caller's limit.
import { constants } from 'node:fs';
import { open } from 'node:fs/promises';
import { formatBytes, MAX_ADL_BYTES, readAdlText, sizeProblem } from '../adl/index.ts';

/** What a read could not do, in words for the user (the path is added by the caller). */
export class ReadError extends Error {
  constructor(message: string, readonly code?: string) {
    super(message);
  }
}

const CHUNK = 1 << 16;

/** Reads up to limit + 1 bytes from a file handle or stream, chunk by chunk. */
async function readBounded(read: (buf: Uint8Array) => Promise<number>, limit: number, what: string): Promise<Uint8Array> {
  const chunks: Uint8Array[] = [];
  let total = 0;
  for (;;) {
    const buf = new Uint8Array(CHUNK);
    const n = await read(buf);
    if (n === 0) break;
    chunks.push(buf.subarray(0, n));
    total += n;
    if (total > limit) throw new ReadError(`too large: more than ${formatBytes(limit)}; ${what} may be at most ${formatBytes(limit)}`);
  }
  const out = new Uint8Array(total);
  let at = 0;
  for (const c of chunks) {
    out.set(c, at);
    at += c.length;
  }
  return out;
}

/** Words for the errors a user can act on. */
function errnoMessage(e: NodeJS.ErrnoException): string {
  switch (e.code) {
    case 'ENOENT': return 'no such file';
    case 'ENOTDIR': return 'a folder on the path is a file';
    case 'EACCES': case 'EPERM': return 'permission denied';
    case 'EISDIR': return 'it is a folder, not a file';
    case 'ELOOP': return 'too many symbolic links';
    default: return e.message;
  }
}

/**
 * Reads a regular file of at most limit bytes. The file is opened without blocking (a FIFO opens
 * at once) and checked with fstat before any byte is read; a folder, FIFO, device or socket is
 * refused, and a file larger than the limit is refused unread (or, should it grow while read,
 * once the limit is passed).
 */
export async function readRegularFile(path: string, limit: number, what: string): Promise<Uint8Array> {
  let handle;
  try {
    handle = await open(path, constants.O_RDONLY | constants.O_NONBLOCK | constants.O_NOCTTY);
  } catch (e) {
    throw new ReadError(errnoMessage(e as NodeJS.ErrnoException), (e as NodeJS.ErrnoException).code);
  }
  try {
    const info = await handle.stat();
    if (info.isDirectory()) throw new ReadError('it is a folder, not a file', 'EISDIR');
    if (!info.isFile()) {
      const kind = info.isFIFO() ? 'a named pipe (FIFO)' : info.isCharacterDevice() || info.isBlockDevice() ? 'a device' : info.isSocket() ? 'a socket' : 'not a regular file';
      throw new ReadError(`it is ${kind}, not a regular file; give a file, or - to read standard input`);
    }
    const tooBig = sizeProblem(info.size, limit, what);
    if (tooBig) throw new ReadError(tooBig);
    return await readBounded(async (buf) => (await handle.read(buf, 0, buf.length, null)).bytesRead, limit, what);
  } catch (e) {
    if (e instanceof ReadError) throw e;
    throw new ReadError(errnoMessage(e as NodeJS.ErrnoException), (e as NodeJS.ErrnoException).code);
  } finally {
    await handle.close();
  }
}

/** Reads standard input to its end, refusing it once it passes limit bytes. */
export async function readStdin(limit: number, what: string, stdin: NodeJS.ReadableStream = process.stdin): Promise<Uint8Array> {
  const it = stdin[Symbol.asyncIterator]() as AsyncIterator<Uint8Array | string>;
  let pending: Uint8Array | null = null;
  try {
    return await readBounded(async (buf) => {
      if (!pending || pending.length === 0) {
        const r = await it.next();
        if (r.done) return 0;
        pending = typeof r.value === 'string' ? new TextEncoder().encode(r.value) : r.value;
      }
      const n = Math.min(buf.length, pending.length);
      buf.set(pending.subarray(0, n));
      pending = pending.subarray(n);
      return n;
    }, limit, what);
  } finally {
    await it.return?.();
  }
}

/** The name standard input goes by in messages. */
export const STDIN_NAME = '<stdin>';

/** The name a file argument goes by in messages: `-` is standard input. */
export const displayName = (arg: string): string => (arg === '-' ? STDIN_NAME : arg);

/**
 * Reads an ADL argument (a file, or `-` for standard input) with the editor's own checks: at most
 * MAX_ADL_BYTES, not UTF-16, not binary; decoded as the game does. Throws ReadError otherwise.
 */
export async function readAdlArg(arg: string): Promise<string> {
  const bytes = arg === '-' ? await readStdin(MAX_ADL_BYTES, 'an ADL file') : await readRegularFile(arg, MAX_ADL_BYTES, 'an ADL file');
  const r = readAdlText(bytes);
  if (!r.ok) throw new ReadError(r.error);
  return r.text;
}
