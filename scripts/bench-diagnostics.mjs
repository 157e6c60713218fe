// Runs e2e/bench/diagnostics.bench.ts against each given build in turn, in one run, and prints the
// keystroke figures side by side: on the 5 MB file with ~107,000 diagnostics, and on the control
// (the same size, its lines commented out: no problems), which tells what the number of
// diagnostics adds. Usage: node scripts/bench-diagnostics.mjs [LABEL=DIST ...] (default:
// current=dist). Build first, e.g. `npx vite build --mode e2e --outDir dist`; a baseline build of
// an older commit goes in its own folder (git worktree, then vite build --mode e2e --outDir).
// BENCH_ROUNDS=n repeats the whole set n times, the builds interleaved (a shared machine drifts).
import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';

const runs = (process.argv.slice(2).length ? process.argv.slice(2) : ['current=dist']).map((a) => a.split('='));
const port = process.env.E2E_PORT ?? '4173';
const rounds = Number(process.env.BENCH_ROUNDS ?? 1);
const rows = [];
for (let round = 0; round < rounds; round++) {
  for (const [label, dist] of runs) {
    for (const text of ['problems', 'control']) {
      const name = `${label}-${text}`;
      const r = spawnSync('npx', ['playwright', 'test', '-c', 'e2e/bench/playwright.config.ts', 'diagnostics.bench.ts', '--reporter=line', '--output=test-results/bench-diagnostics'], {
        stdio: 'inherit', env: { ...process.env, E2E_DIST: dist, E2E_PORT: port, BENCH_LABEL: name, BENCH_TEXT: text },
      });
      if (r.status !== 0) process.exit(r.status ?? 1);
      rows.push(JSON.parse(readFileSync(`bench/diagnostics-${name}.json`, 'utf8')));
    }
  }
}
console.log('\n| build, text | diagnostics | keystroke p50 | p95 | max | marks drawn | Problems |');
console.log('| --- | --- | --- | --- | --- | --- | --- |');
for (const r of rows) {
  console.log(`| ${r.label} | ${r.diagnostics} | ${r.keystrokeMs.p50} ms | ${r.keystrokeMs.p95} ms | ${r.keystrokeMs.max} ms | ${r.shownMarks} | ${r.problemsSummary ?? r.problemsCount} |`);
}
