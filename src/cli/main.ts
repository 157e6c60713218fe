import { runCheck, runInspect } from './check.ts';
import type { CliIo } from './io.ts';

const USAGE = `usage: adl <command> [options]

commands:
  check [--json] FILE...        report what the game would refuse (errors) or find surprising
  inspect --json FILE...        print the properties, the model and the diagnostics as JSON
  export FILE [--assets DIR] -o OUT.tga|OUT.png [--anim NAME --frame N | --skeleton NAME]
                                build the sheet (or one frame) exactly as the game does

exit status: 0 fine, 1 the ADL has errors, 2 bad usage or unreadable files
`;

/** Runs the `adl` command line; returns the exit status. */
export async function run(argv: string[], io: CliIo): Promise<number> {
  const [command, ...rest] = argv;
  switch (command) {
    case 'check':
      return runCheck(rest, io);
    case 'inspect':
      return runInspect(rest, io);
    case 'export': {
      const { runExport } = await import('./export.ts');
      return runExport(rest, io);
    }
    case '-h':
    case '--help':
    case 'help':
      io.stdout(USAGE);
      return 0;
    default:
      io.stderr(command ? `adl: unknown command ${command}\n\n${USAGE}` : USAGE);
      return 2;
  }
}
