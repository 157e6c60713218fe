// Summarises a CPU profile (.cpuprofile JSON, e.g. from BENCH_PROFILE=... npm run bench:diagnostics):
// the functions with the most self time and the most total time. Usage: node scripts/profile-top.mjs FILE [N]
import { readFileSync } from 'node:fs';

const [file, n = '25'] = process.argv.slice(2);
const profile = JSON.parse(readFileSync(file, 'utf8'));
const byId = new Map(profile.nodes.map((node) => [node.id, node]));
const parent = new Map();
for (const node of profile.nodes) for (const c of node.children ?? []) parent.set(c, node.id);
const self = new Map();
profile.samples.forEach((id, i) => self.set(id, (self.get(id) ?? 0) + (profile.timeDeltas[i] ?? 0) / 1000));
const name = (node) => {
  const f = node.callFrame;
  return `${f.functionName || '(anonymous)'} ${f.url.split('/').pop()}:${f.lineNumber + 1}:${f.columnNumber + 1}`;
};
const selfBy = new Map(), totalBy = new Map();
for (const [id, ms] of self) {
  const key = name(byId.get(id));
  selfBy.set(key, (selfBy.get(key) ?? 0) + ms);
  // Each function once per stack (recursion counted once).
  const seen = new Set();
  for (let at = id; at !== undefined; at = parent.get(at)) {
    const k = name(byId.get(at));
    if (seen.has(k)) continue;
    seen.add(k);
    totalBy.set(k, (totalBy.get(k) ?? 0) + ms);
  }
}
const all = [...self.values()].reduce((a, b) => a + b, 0);
const top = (m) => [...m].sort((a, b) => b[1] - a[1]).slice(0, Number(n)).map(([k, v]) => `${v.toFixed(1).padStart(9)} ms  ${k}`).join('\n');
console.log(`sampled ${all.toFixed(0)} ms\n\nself:\n${top(selfBy)}\n\ntotal:\n${top(totalBy)}`);
