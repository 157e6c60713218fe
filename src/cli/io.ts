import { readAdlArg } from './read.ts';

/** Where the CLI writes; tests pass collectors. */
export interface CliIo {
  stdout: (s: string) => void;
  stderr: (s: string) => void;
}

/**
 * Reads an ADL file (or `-`, standard input) as the game does, with the editor's checks: a
 * regular file of at most 8 MiB, UTF-8 (UTF-16 and binary files are refused), a byte-order mark
 * kept as a character. Throws an Error whose message says why not.
 */
export async function readAdlFile(path: string): Promise<string> {
  return readAdlArg(path);
}
