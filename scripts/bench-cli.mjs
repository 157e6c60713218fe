#!/usr/bin/env node
// `npm run bench:cli [-- --bin PATH]`: the `adl` command's heavy cases, each as a user runs it,
// with time and peak memory (max RSS of the process): bare `node -e 0`, `adl check` on one
// small file, `adl export` of 30 part images of 4096 × 4096, and 200,000 BODYPARTS entries.
// The test files are generated in a temporary folder, never in the repository.
// --bin PATH runs another build of the command (e.g. an older checkout's bin/adl.mjs) for a baseline.
import { spawnSync } from 'node:child_process';
import { copyFileSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { zlibSync } from 'fflate';

const root = fileURLToPath(new URL('..', import.meta.url));
const argv = process.argv.slice(2);
const binAt = argv.indexOf('--bin');
const bin = resolve(binAt >= 0 ? argv[binAt + 1] : join(root, 'lib/adl.mjs'));
const tmp = mkdtempSync(join(tmpdir(), 'adl-bench-cli-'));

// Reports the process's peak RSS to a file on exit; loaded with --import into every run.
const probe = join(tmp, 'probe.mjs');
writeFileSync(probe, `import { writeFileSync } from 'node:fs';
process.on('exit', () => writeFileSync(process.env.ADL_BENCH_RSS, String(process.resourceUsage().maxRSS)));\n`);

function measure(args, opts = {}) {
  const rssFile = join(tmp, 'rss.txt');
  rmSync(rssFile, { force: true });
  const t0 = process.hrtime.bigint();
  const r = spawnSync(process.execPath, ['--import', probe, ...args], {
    encoding: 'utf8', env: { ...process.env, ADL_BENCH_RSS: rssFile }, maxBuffer: 1 << 30, ...opts,
  });
  const ms = Number(process.hrtime.bigint() - t0) / 1e6;
  let rssKiB = NaN;
  try { rssKiB = Number(readFileSync(rssFile, 'utf8')); } catch { /* killed before exit */ }
  return { ms, rssMiB: rssKiB / 1024, status: r.status, stdout: r.stdout, stderr: r.stderr };
}

/** A 4096 × 4096 RGBA PNG: transparent but for an opaque 16 × 16 square at the top-left. */
function bigPng() {
  const w = 4096, h = 4096, row = 1 + w * 4;
  const raw = new Uint8Array(row * h);
  for (let y = 0; y < 16; y++) for (let x = 0; x < 16; x++) raw.set([200, 100, 50, 255], y * row + 1 + x * 4);
  const crcTable = Array.from({ length: 256 }, (_, n) => {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    return c >>> 0;
  });
  const chunk = (type, data) => {
    const out = new Uint8Array(12 + data.length), dv = new DataView(out.buffer);
    dv.setUint32(0, data.length);
    out.set(new TextEncoder().encode(type), 4);
    out.set(data, 8);
    let c = 0xffffffff;
    for (const b of out.subarray(4, 8 + data.length)) c = crcTable[(c ^ b) & 0xff] ^ (c >>> 8);
    dv.setUint32(8 + data.length, (c ^ 0xffffffff) >>> 0);
    return out;
  };
  const ihdr = new Uint8Array(13), dv = new DataView(ihdr.buffer);
  dv.setUint32(0, w); dv.setUint32(4, h); ihdr.set([8, 6, 0, 0, 0], 8);
  const parts = [Uint8Array.of(0x89, 0x50, 0x4e, 0x47, 13, 10, 26, 10), chunk('IHDR', ihdr), chunk('IDAT', zlibSync(raw)), chunk('IEND', new Uint8Array(0))];
  return Buffer.concat(parts);
}

const rows = [];
const row = (name, r, note = '') => {
  rows.push({ name, ms: r.ms, rssMiB: r.rssMiB, status: r.status, note });
  console.log(`${name.padEnd(46)} ${r.ms.toFixed(0).padStart(7)} ms  ${r.rssMiB.toFixed(0).padStart(6)} MiB  exit ${r.status}  ${note}`);
};

try {
  console.log(`bench-cli: ${bin}`);
  // Start-up: best of 5, against bare Node in the same run.
  const small = join(tmp, 'small.properties');
  writeFileSync(small, 'SPRITESHEET=s/kit_\nEXTENSION=.tga\nCONFIG=SIZE 8,4;ORIGINX 5\nBODYPARTS=HEAD 0,0\nSKELETON_STAND=HEAD 0,0\nANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND\nANIM_RUN_1=\n');
  const best = (args) => Array.from({ length: 5 }, () => measure(args)).sort((a, b) => a.ms - b.ms)[0];
  const bare = best(['-e', '0']);
  row('node -e 0 (best of 5)', bare);
  const check = best([bin, 'check', small]);
  row('adl check small.properties (best of 5)', check, `${(check.ms / bare.ms).toFixed(1)}× bare node`);

  // 30 parts of 4096 × 4096.
  const png = bigPng();
  const heavy = join(tmp, 'heavy');
  mkdirSync(join(heavy, 'parts'), { recursive: true });
  const names = Array.from({ length: 30 }, (_, i) => `P${i + 1}`);
  writeFileSync(join(heavy, 'parts/p_p1.png'), png);
  for (const n of names.slice(1)) copyFileSync(join(heavy, 'parts/p_p1.png'), join(heavy, `parts/p_${n.toLowerCase()}.png`));
  writeFileSync(join(heavy, 'heavy.properties'), [
    'SPRITESHEET=parts/p_', 'EXTENSION=.png', 'CONFIG=SIZE 48,56;ORIGINX 29',
    `BODYPARTS=${names.map((n) => `${n} 0,0`).join(';')}`,
    `SKELETON_STAND=${names.map((n, i) => `${n} 0,${i}`).join(';')}`,
    'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_RUN_1=', 'ANIM_RUN_2=ALL 1,0', '',
  ].join('\n'));
  const exp = measure([bin, 'export', join(heavy, 'heavy.properties'), '-o', join(heavy, 'out.tga')]);
  row('adl export: 30 parts of 4096 × 4096 PNG', exp, exp.status === 0 ? '' : exp.stderr.trim().split('\n').slice(-1)[0]);

  // 200,000 BODYPARTS entries, none with an image.
  const many = join(tmp, 'many');
  mkdirSync(many, { recursive: true });
  const bodyparts = Array.from({ length: 200000 }, (_, i) => `P${i} 0,0`).join(';');
  writeFileSync(join(many, 'many.properties'), [
    'SPRITESHEET=parts/m_', 'EXTENSION=.tga', 'CONFIG=SIZE 48,56;ORIGINX 29', `BODYPARTS=${bodyparts}`,
    'SKELETON_STAND=P0 0,0', 'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_RUN_1=', '',
  ].join('\n'));
  const m = measure([bin, 'export', join(many, 'many.properties'), '-o', join(many, 'out.tga')], { timeout: 600000 });
  row('adl export: 200,000 BODYPARTS, no images', m, `${m.stderr.split('\n').filter(Boolean).length} stderr lines`);
} finally {
  rmSync(tmp, { recursive: true, force: true });
}
