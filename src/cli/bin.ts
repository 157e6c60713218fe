// The `adl` command's entry point: the built package's bin (lib/adl.mjs) and, through tsx, the
// repository's bin/adl.mjs.
import { run } from './main.ts';

process.exitCode = await run(process.argv.slice(2), {
  stdout: (s) => process.stdout.write(s),
  stderr: (s) => process.stderr.write(s),
});
