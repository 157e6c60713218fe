// Runs e2e/bench/diagnostics.bench.ts against each given build in turn, in one run, and prints the
// keystroke figures side by side. Usage: node scripts/bench-diagnostics.mjs [LABEL=DIST ...]
// (default: current=dist). Build first, e.g. `npx vite build --mode e2e --outDir dist`; a baseline build of
// an older commit goes in its own folder (git worktree, then vite build --mode e2e --outDir).
import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';

const runs = (process.argv.slice(2).length ? process.argv.slice(2) : ['current=dist']).map((a) => a.split('='));
const port = process.env.E2E_PORT ?? '4173';
const rows = [];
for (const [label, dist] of runs) {
  const r = spawnSync('npx', ['playwright', 'test', '-c', 'e2e/bench/playwright.config.ts', 'diagnostics.bench.ts', '--reporter=line', '--output=test-results/bench-diagnostics'], {
    stdio: 'inherit', env: { ...process.env, E2E_DIST: dist, E2E_PORT: port, BENCH_LABEL: label },
  });
  if (r.status !== 0) process.exit(r.status ?? 1);
  rows.push(JSON.parse(readFileSync(`bench/diagnostics-${label}.json`, 'utf8')));
}
console.log('\n| build | diagnostics | keystroke p50 | p95 | max | marks drawn | Problems |');
console.log('| --- | --- | --- | --- | --- | --- | --- |');
for (const r of rows) {
  console.log(`| ${r.label} | ${r.diagnostics} | ${r.keystrokeMs.p50} ms | ${r.keystrokeMs.p95} ms | ${r.keystrokeMs.max} ms | ${r.shownMarks} | ${r.problemsSummary ?? r.problemsCount} |`);
}
