// Command-line arguments, parsed by node:util's parseArgs from one options table per command,
// so a new option is one line in its command's table (and one in its help).
import { parseArgs } from 'node:util';

/** One option: a flag (boolean) or an option taking a value (string). */
export interface OptionSpec {
  type: 'boolean' | 'string';
  short?: string;
}

export type OptionTable = Record<string, OptionSpec>;

/** A command's arguments as parsed: option values by long name, and the positionals in order. */
export interface ParsedArgs {
  values: Record<string, string | boolean | undefined>;
  positionals: string[];
}

/** Bad usage: the message is printed with the command's usage, and the command exits 2. */
export class UsageError extends Error {}

/**
 * Parses args against a command's table (strict: unknown options and missing values are usage
 * errors). `-h`/`--help` may be in any table; `-` is a positional (standard input); `--` ends
 * the options. A value option given twice, or given an empty value, is a usage error.
 */
export function parseCommandArgs(args: string[], options: OptionTable): ParsedArgs {
  let parsed;
  try {
    parsed = parseArgs({ args, options, allowPositionals: true, strict: true, tokens: true });
  } catch (e) {
    throw new UsageError(usageMessage(e as Error & { code?: string }));
  }
  const seen = new Set<string>();
  for (const t of parsed.tokens) {
    if (t.kind !== 'option' || options[t.name]?.type !== 'string') continue;
    if (seen.has(t.name)) throw new UsageError(`${t.rawName} is given twice`);
    seen.add(t.name);
    if (t.value === '') throw new UsageError(`${t.rawName} needs a value`);
  }
  return { values: parsed.values as ParsedArgs['values'], positionals: parsed.positionals };
}

/** parseArgs's errors in the words of the other messages. */
function usageMessage(e: Error & { code?: string }): string {
  const name = /'(-[^']*?)'/.exec(e.message)?.[1];
  if (e.code === 'ERR_PARSE_ARGS_UNKNOWN_OPTION' && name) return `unknown option ${name}`;
  if (e.code === 'ERR_PARSE_ARGS_INVALID_OPTION_VALUE' && name) {
    if (/does not take an argument/.test(e.message)) return `${name} takes no value`;
    if (/ambiguous/.test(e.message)) return `${name} is followed by an option where its value should be`;
    return `${name.split(/[, ]/)[0]} needs a value`;
  }
  return e.message.split('\n')[0]!;
}
