// Writing `adl export`'s output without destroying anything: never over its own inputs, never
// through a symbolic link or over a read-only file, and never leaving a half-written file behind
// (nor the temporary one, even on Ctrl+C).
import { constants, rmSync } from 'node:fs';
import { access, lstat, open, realpath, rename, rm, stat, type FileHandle } from 'node:fs/promises';
import { basename, dirname, join, resolve } from 'node:path';

/** A file the export reads, and how to name it in a message. */
export interface InputFile {
  path: string;
  /** E.g. "the ADL file", "the image of part HEAD". */
  role: string;
}

async function identity(path: string): Promise<{ real: string; dev: number; ino: number } | null> {
  try {
    const info = await stat(path);
    return { real: await realpath(path), dev: info.dev, ino: info.ino };
  } catch {
    return null;
  }
}

/**
 * Why out must not be written, or null when it may: it is a symbolic link, a folder or other
 * non-regular file, a read-only file, or the same file (by real
 * path, or by device and inode for a hard link) as one of the inputs.
 */
export async function outputProblem(out: string, inputs: readonly InputFile[]): Promise<string | null> {
  const info = await lstat(out).catch(() => null);
  if (info?.isSymbolicLink()) return 'it is a symbolic link; adl does not write through or replace one (give the real path, or remove the link)';
  if (info?.isDirectory()) return 'it is a folder';
  if (info && !info.isFile()) return 'it is not a regular file';
  if (info) {
    const writable = (info.mode & 0o222) !== 0 && (await access(out, constants.W_OK).then(() => true, () => false));
    if (!writable) return 'it is read-only; adl does not replace a read-only file (make it writable, or choose another name)';
  }
  const dir = dirname(resolve(out));
  // In a folder that does not exist nothing is read; the write itself then says so.
  if (!(await stat(dir).catch(() => null))?.isDirectory()) return null;
  const target = info ? await identity(out) : { real: join(await realpath(dir), basename(out)), dev: -1, ino: -1 };
  for (const input of inputs) {
    const id = await identity(input.path);
    if (!id || !target) continue;
    if (id.real === target.real || (id.dev === target.dev && id.ino === target.ino)) {
      return `it is ${input.role} (${input.path}); writing there would destroy it`;
    }
  }
  return null;
}

/** Words for a failed write that name the user's path, never the temporary file. */
function writeFailure(e: NodeJS.ErrnoException, out: string, tmp: string): string {
  switch (e.code) {
    case 'EACCES': case 'EPERM': return `permission denied (is the folder ${dirname(out)} writable?)`;
    case 'ENOSPC': return 'the disk is full';
    case 'EROFS': return 'the file system is read-only';
    case 'EDQUOT': return 'the disk quota is used up';
    case 'EISDIR': return 'it is a folder';
    case 'ENOENT': case 'ENOTDIR': return `the folder ${dirname(out)} does not exist`;
    default: return e.message.split(tmp).join(out);
  }
}

/** An error whose message is meant for the user as it is. */
export class WriteError extends Error {}

const CHUNK = 4 << 20;

/**
 * Writes bytes to out via a temporary `.NAME.PID.tmp` beside it, then renames it into place, so a
 * failed or interrupted write leaves out as it was. The temporary file is created exclusively
 * (never through an existing file or link), and removed on failure and on SIGINT or SIGTERM
 * (after which the signal is raised again, so the process ends as the signal asks).
 */
export async function writeAtomically(out: string, bytes: Uint8Array): Promise<void> {
  const tmp = join(dirname(out), `.${basename(out)}.${process.pid}.tmp`);
  const onSignal = (signal: NodeJS.Signals): void => {
    rmSync(tmp, { force: true });
    process.removeListener('SIGINT', onSignal);
    process.removeListener('SIGTERM', onSignal);
    process.kill(process.pid, signal);
  };
  // Listening before the file is created: a signal at any moment of the write finds a listener
  // that removes the file (a signal's default action would end the process and leave it).
  process.on('SIGINT', onSignal);
  process.on('SIGTERM', onSignal);
  let handle: FileHandle | null = null;
  try {
    try {
      handle = await open(tmp, 'wx', 0o666);
    } catch (e) {
      throw new WriteError(writeFailure(e as NodeJS.ErrnoException, out, tmp));
    }
    for (let at = 0; at < bytes.length; at += CHUNK) {
      await handle.write(bytes, at, Math.min(CHUNK, bytes.length - at));
    }
    await handle.close();
    handle = null;
    await rename(tmp, out);
  } catch (e) {
    if (e instanceof WriteError) throw e;
    await handle?.close().catch(() => undefined);
    await rm(tmp, { force: true }).catch(() => undefined);
    throw new WriteError(writeFailure(e as NodeJS.ErrnoException, out, tmp));
  } finally {
    process.removeListener('SIGINT', onSignal);
    process.removeListener('SIGTERM', onSignal);
  }
}
