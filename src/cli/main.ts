import { runCheck, runInspect } from './check.ts';
// A static import: in the bundle a dynamic one makes esbuild initialise modules lazily, and a
// cycle in the core then runs code before its module is initialised.
import { runExport } from './export.ts';
import type { CliIo } from './io.ts';
import { escapeControls } from './output.ts';
import { packageVersion } from './version.ts';

const USAGE = `usage: adl <command> [options]

commands:
  check [--json] [--assets DIR] FILE...   report what the game would refuse (errors) or find surprising
  inspect --json FILE...        print the properties, the model and the diagnostics as JSON
  export FILE [--assets DIR] -o OUT.tga|OUT.png [--anim NAME --frame N | --skeleton NAME | --portrait]
                                build the sheet (or one frame) exactly as the game does

A FILE of - reads standard input (check, inspect). adl COMMAND --help tells more.
  -h, --help      this help
  -v, --version   the version

exit status: 0 fine, 1 the ADL has errors, 2 bad usage or unreadable files
`;

/**
 * Runs the `adl` command line; returns the exit status. Everything printed goes through
 * escapeControls, so no file name or file content reaches the terminal as a control sequence.
 */
export async function run(argv: string[], rawIo: CliIo): Promise<number> {
  const io: CliIo = {
    stdout: (s) => rawIo.stdout(escapeControls(s)),
    stderr: (s) => rawIo.stderr(escapeControls(s)),
  };
  const [command, ...rest] = argv;
  switch (command) {
    case 'check':
      return runCheck(rest, io);
    case 'inspect':
      return runInspect(rest, io);
    case 'export':
      return runExport(rest, io);
    case '-v':
    case '--version':
      io.stdout(`${packageVersion()}\n`);
      return 0;
    case '-h':
    case '--help':
      io.stdout(USAGE);
      return 0;
    case 'help':
      // `adl help COMMAND` is `adl COMMAND --help`.
      return rest[0] === 'check' || rest[0] === 'inspect' || rest[0] === 'export' ? run([rest[0], '--help'], rawIo) : (io.stdout(USAGE), 0);
    default:
      io.stderr(command ? `adl: unknown command ${command}\n\n${USAGE}` : USAGE);
      return 2;
  }
}
