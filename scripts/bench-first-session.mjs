// Runs e2e/bench/first-session.bench.ts (issue 18's figures, the page's CPU slowed 4×) against each
// given build in turn, in one run, and prints them side by side. Usage:
// node scripts/bench-first-session.mjs [LABEL=DIST ...] (default: current=dist). Build first; a
// baseline of an older commit goes in its own folder (git worktree, then vite build --mode e2e --outDir).
// Giving the pairs twice (base=a new=b base2=a new2=b) alternates them on a noisy machine.
import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';

const runs = (process.argv.slice(2).length ? process.argv.slice(2) : ['current=dist']).map((a) => a.split('='));
const port = process.env.E2E_PORT ?? '4173';
const rows = [];
for (const [label, dist] of runs) {
  const r = spawnSync('npx', ['playwright', 'test', '-c', 'e2e/bench/playwright.config.ts', 'first-session.bench.ts', '--reporter=line', '--output=test-results/bench-first-session'], {
    stdio: 'inherit', env: { ...process.env, E2E_DIST: dist, E2E_PORT: port, BENCH_LABEL: label },
  });
  if (r.status !== 0) process.exit(r.status ?? 1);
  rows.push(JSON.parse(readFileSync(`bench/first-session-${label}.json`, 'utf8')));
}
console.log('\n| build | file | keystroke to marker p50 | p95 | key to paint (Event Timing) p50 | p95 | drag fps | playback: longest task | long tasks | fps | load |');
console.log('| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |');
for (const r of rows) {
  for (const file of ['demo', 'lines5000']) {
    const f = r[file];
    if (!f) continue;
    console.log(`| ${r.label} (×${r.cpuSlowdown}) | ${file} | ${f.keyToMarkerMs.p50} ms | ${f.keyToMarkerMs.p95} ms | ${f.keyToPaintMs?.p50 ?? '–'} ms | ${f.keyToPaintMs?.p95 ?? '–'} ms | ${f.drag.fps} | ${f.playback.longestTaskMs ?? f.playback} ms | ${f.playback.longTasks ?? '–'} | ${f.playback.fps ?? '–'} | ${f.load.join(' → ')} |`);
  }
}
