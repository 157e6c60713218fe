import { readFile } from 'node:fs/promises';

/** Where the CLI writes; tests pass collectors. */
export interface CliIo {
  stdout: (s: string) => void;
  stderr: (s: string) => void;
}

/** Reads an ADL file as the game does: UTF-8, keeping a byte-order mark as a character. */
export async function readAdlFile(path: string): Promise<string> {
  const bytes = await readFile(path);
  return new TextDecoder('utf-8', { ignoreBOM: true }).decode(bytes);
}
