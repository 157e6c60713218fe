#!/usr/bin/env node
// `npm run test:pack` (part of `npm test`): packs the package as `npm publish` would, installs the
// tarball into an empty temporary folder with npm, and uses it as a user does: `adl --version`,
// `adl check` (exit 0, 1 and 2), `adl export` (a TGA), and a .mjs file importing the library.
// Prints the tarball's size and file count, the installed footprint, and `adl check` on one small
// file against `node -e 0` in the same run. Fails (exit 1) on any surprise.
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const tmp = mkdtempSync(join(tmpdir(), 'adl-pack-'));
const npm = process.platform === 'win32' ? 'npm.cmd' : 'npm';
let failures = 0;

function expect(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures++;
}

function du(path) {
  const st = statSync(path);
  if (!st.isDirectory()) return { bytes: st.size, files: 1 };
  let bytes = 0, files = 0;
  for (const name of readdirSync(path)) {
    const r = du(join(path, name));
    bytes += r.bytes;
    files += r.files;
  }
  return { bytes, files };
}

const KiB = (n) => `${(n / 1024).toFixed(0)} KiB`;

try {
  // 1. Pack (prepack builds lib/ with its declarations).
  const packed = JSON.parse(execFileSync(npm, ['pack', '--json', '--pack-destination', tmp], { cwd: root, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] }));
  const info = packed[0];
  const tarball = join(tmp, info.filename);
  const paths = info.files.map((f) => f.path);
  console.log(`tarball: ${KiB(info.size)}, ${info.entryCount} files, ${KiB(info.unpackedSize)} unpacked`);
  expect(paths.includes('lib/adl.mjs') && paths.includes('lib/index.mjs') && paths.includes('lib/types/index.d.ts'), 'the tarball holds the built CLI, library and types');
  expect(paths.includes('LICENSE') && paths.includes('README.md') && paths.includes('package.json'), 'the tarball holds LICENSE, README.md and package.json');
  const stray = paths.filter((p) => !/^(lib\/|LICENSE$|README\.md$|package\.json$)/.test(p));
  expect(stray.length === 0, `nothing else is shipped${stray.length ? `: ${stray.slice(0, 5).join(', ')}` : ''}`);

  // 2. Install into an empty folder, as a user would.
  const app = join(tmp, 'app');
  mkdirSync(app);
  writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'adl-pack-smoke', private: true, type: 'module' }));
  execFileSync(npm, ['install', '--no-audit', '--no-fund', '--prefer-offline', '--loglevel=error', tarball], { cwd: app, stdio: 'inherit' });
  const installed = readdirSync(join(app, 'node_modules')).filter((n) => !n.startsWith('.'));
  const footprint = du(join(app, 'node_modules'));
  console.log(`installed: ${KiB(footprint.bytes)} in ${footprint.files} files (${installed.join(', ')})`);
  expect(footprint.bytes < 2 * 1024 * 1024, 'the installed footprint is under 2 MB');
  expect(installed.sort().join(',') === 'adl-studio,fflate', 'only adl-studio and fflate are installed');

  // 3. The command, through the bin link npm made.
  const bin = join(app, 'node_modules/.bin/adl');
  const adl = (...args) => spawnSync(bin, args, { cwd: app, encoding: 'utf8', timeout: 30000 });
  const version = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8')).version;
  const v = adl('--version');
  expect(v.status === 0 && v.stdout.trim() === version, `adl --version prints ${version}`);

  mkdirSync(join(app, 'sprites/kit'), { recursive: true });
  const good = [
    'SPRITESHEET=sprites/kit/kit_', 'EXTENSION=.tga', 'CONFIG=SIZE 8,4;ORIGINX 5', 'BODYPARTS=HEAD 0,0',
    'SKELETON_STAND=HEAD 0,0', 'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_RUN_1=',
    'ANIM_IDLE=DELAY 1;ROW 2;SKELETON SKELETON_STAND', 'ANIM_IDLE_1=', '',
  ].join('\n');
  writeFileSync(join(app, 'kit.properties'), good);
  writeFileSync(join(app, 'refused.properties'), 'SPRITESHEET=sprites/kit/kit_\nEXTENSION=.tga\nCONFIG=SIZE 8,4;ORIGINX 5\n');
  // A 1 × 1 red TGA (uncompressed, 32-bit, top-left origin) for HEAD.
  writeFileSync(join(app, 'sprites/kit/kit_head.tga'), Uint8Array.of(0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 32, 0x28, 0, 0, 255, 255));
  const ok = adl('check', 'kit.properties');
  expect(ok.status === 0, `adl check on a good file exits 0 (${ok.status}) ${ok.stderr.trim()}`);
  const bad = adl('check', 'refused.properties');
  expect(bad.status === 1 && /refused\.properties:\d+:\d+: error: .* \[[a-z-]+\]/.test(bad.stdout), `adl check on a file the game refuses exits 1 with FILE:LINE:COL lines (${bad.status})`);
  const usage = adl('check', '--no-such-option', 'kit.properties');
  expect(usage.status === 2 && /unknown option --no-such-option/.test(usage.stderr) && /usage: adl check/.test(usage.stderr), `adl check with an unknown option exits 2 with its usage (${usage.status})`);
  const missing = adl('check', 'nowhere.properties');
  expect(missing.status === 2 && /cannot read nowhere\.properties/.test(missing.stderr), `adl check on a missing file exits 2 (${missing.status})`);
  const exp = adl('export', 'kit.properties', '-o', 'kit.tga');
  const tga = exp.status === 0 ? readFileSync(join(app, 'kit.tga')) : Buffer.alloc(0);
  // 40 × 20 sheet (SIZE + 32, + 16), 2 rows: 40 × 40, the engine's 32-bit TGA.
  expect(exp.status === 0 && tga[2] === 2 && tga.readUInt16LE(12) === 40 && tga.readUInt16LE(14) === 40, `adl export writes the 40 × 40 TGA sheet (${exp.status}) ${exp.stderr.trim()}`);

  // 4. The library, from a plain .mjs file.
  writeFileSync(join(app, 'use.mjs'), `import { loadAdl, composeSheet, encodeTga, decodeImage } from 'adl-studio';
import { readFileSync } from 'node:fs';
const doc = loadAdl(readFileSync('kit.properties', 'utf8'));
const head = decodeImage(new Uint8Array(readFileSync('sprites/kit/kit_head.tga')), 'kit_head.tga');
const sheet = composeSheet(doc.model, new Map([['HEAD', head.image]]));
console.log(JSON.stringify({ refused: doc.refused, parts: doc.model.parts.map((p) => p.name), w: sheet.width, h: sheet.height, tga: encodeTga(sheet).length }));
`);
  const lib = spawnSync(process.execPath, ['use.mjs'], { cwd: app, encoding: 'utf8', timeout: 30000 });
  let libOut = null;
  try { libOut = JSON.parse(lib.stdout); } catch { /* reported below */ }
  expect(lib.status === 0 && libOut?.refused === false && libOut.parts.join() === 'HEAD' && libOut.w === 40 && libOut.h === 40 && libOut.tga > 40 * 40 * 4,
    `a .mjs file imports the library and loads a character ${lib.stderr.trim()}`);
  // The types, as a TypeScript user's project (nodenext, full lib check) sees them.
  writeFileSync(join(app, 'use.ts'), `import { loadAdl, composeSheet, encodeTga, type AdlModel } from 'adl-studio';
const model: AdlModel = loadAdl('A=1').model;
const sheet = composeSheet(model, new Map());
export const bytes: number = sheet ? encodeTga(sheet).length : 0;
// @ts-expect-error loadAdl takes the text
loadAdl(42);
`);
  writeFileSync(join(app, 'tsconfig.json'), JSON.stringify({ compilerOptions: { module: 'nodenext', moduleResolution: 'nodenext', strict: true, noEmit: true, skipLibCheck: false, types: [] }, files: ['use.ts'] }));
  const tsc = spawnSync(process.execPath, [join(root, 'node_modules/typescript/bin/tsc'), '-p', app], { cwd: app, encoding: 'utf8', timeout: 300000 });
  expect(tsc.status === 0, `a TypeScript file type-checks against the package's .d.ts ${tsc.stdout.trim()}`);

  // 5. Start-up: adl check on one small file against bare Node, best of 7 each.
  const best = (args) => {
    let min = Infinity;
    for (let i = 0; i < 7; i++) {
      const t0 = process.hrtime.bigint();
      spawnSync(process.execPath, args, { cwd: app });
      min = Math.min(min, Number(process.hrtime.bigint() - t0) / 1e6);
    }
    return min;
  };
  const bare = best(['-e', '0']);
  const check = best([join(app, 'node_modules/adl-studio/lib/adl.mjs'), 'check', 'kit.properties']);
  console.log(`start-up: node -e 0 ${bare.toFixed(0)} ms, adl check ${check.toFixed(0)} ms (${(check / bare).toFixed(1)}× bare Node)`);
  expect(check < bare * 3 + 150, 'adl check starts within 3× bare Node (plus 150 ms of slack for a loaded machine)');
} finally {
  rmSync(tmp, { recursive: true, force: true });
}
if (failures) {
  console.error(`pack-smoke: ${failures} check(s) failed`);
  process.exitCode = 1;
} else console.log('pack-smoke: all checks passed');
