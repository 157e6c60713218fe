// Summarises a Chromium trace (e.g. from BENCH_TRACE=... npm run bench:diagnostics): the time of
// each kind of event on the page's main thread (outermost events of a kind only, so nested ones
// of the same name are not counted twice). Usage: node scripts/trace-top.mjs FILE [N]
import { readFileSync } from 'node:fs';

const [file, n = '30'] = process.argv.slice(2);
const raw = JSON.parse(readFileSync(file, 'utf8'));
const events = Array.isArray(raw) ? raw : raw.traceEvents;
const main = events.find((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain');
const on = events.filter((e) => e.pid === main?.pid && e.tid === main?.tid && e.ph === 'X' && e.dur);
on.sort((a, b) => a.ts - b.ts);
const total = new Map();
const open = new Map();
for (const e of on) {
  const end = open.get(e.name) ?? -1;
  if (e.ts < end) continue;
  open.set(e.name, e.ts + e.dur);
  total.set(e.name, (total.get(e.name) ?? 0) + e.dur / 1000);
}
for (const [k, v] of [...total].sort((a, b) => b[1] - a[1]).slice(0, Number(n))) console.log(`${v.toFixed(1).padStart(9)} ms  ${k}`);
