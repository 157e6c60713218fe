#!/usr/bin/env node
// Builds what the npm package ships, into lib/ (or the folder given):
//   lib/adl.mjs     the `adl` command, one ES module (bin)
//   lib/index.mjs   the core as a library: import { loadAdl, composeSheet, encodeTga } from 'adl-studio'
//   lib/types/      its .d.ts declarations (unless --no-types)
// esbuild bundles the TypeScript sources as they are (it strips types, no type check: `npm run
// typecheck` does that), in well under a second; fflate stays an import, the one runtime
// dependency. tsc writes the declarations from tsconfig.lib.json.
import { build } from 'esbuild';
import { execFileSync } from 'node:child_process';
import { readdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));

/** Bundles the CLI and the library into outDir (absolute or relative to the repository). */
export async function buildLib(outDir = 'lib') {
  const out = resolve(root, outDir);
  const common = {
    absWorkingDir: root, bundle: true, platform: 'node', format: 'esm', target: 'node20.19',
    packages: 'external', legalComments: 'none', logLevel: 'warning', charset: 'utf8',
  };
  await build({ ...common, entryPoints: ['src/cli/bin.ts'], outfile: join(out, 'adl.mjs'), banner: { js: '#!/usr/bin/env node' } });
  await build({ ...common, entryPoints: ['src/adl/index.ts'], outfile: join(out, 'index.mjs') });
  return out;
}

/** The .d.ts files, with their `./x.ts` imports written `./x.js` as every TypeScript set-up resolves them. */
function buildTypes() {
  const types = join(root, 'lib/types');
  rmSync(types, { recursive: true, force: true });
  execFileSync(process.execPath, [join(root, 'node_modules/typescript/bin/tsc'), '-p', 'tsconfig.lib.json'], { cwd: root, stdio: 'inherit' });
  const walk = (dir) => {
    for (const name of readdirSync(dir)) {
      const p = join(dir, name);
      if (statSync(p).isDirectory()) walk(p);
      else if (name.endsWith('.d.ts')) writeFileSync(p, readFileSync(p, 'utf8').replace(/(from\s+'\.{1,2}\/[^']*)\.ts'/g, "$1.js'"));
    }
  };
  walk(types);
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  // --no-types (for `prepare`, after every npm install) rebuilds the two modules only.
  if (!process.argv.includes('--no-types')) rmSync(join(root, 'lib'), { recursive: true, force: true });
  await buildLib();
  if (!process.argv.includes('--no-types')) buildTypes();
}
