#!/usr/bin/env node
// Import cycles among the TypeScript modules under a folder (type-only imports count: a cycle of
// types still ties the modules into one). `node scripts/import-cycles.mjs [dir...]` prints each
// cycle and exits 1 when there is one; tests/import-cycles.test.ts keeps src/adl free of them.
import { existsSync, readFileSync, readdirSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const SPECIFIER = /(?:^|[\s;}])(?:import|export)\s+(?:type\s+)?(?:[^'"`;]*?\sfrom\s+)?['"]([^'"]+)['"]|import\(\s*['"]([^'"]+)['"]\s*\)/g;

function modules(dir, out = []) {
  for (const name of readdirSync(dir)) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) modules(p, out);
    else if (name.endsWith('.ts') && !name.endsWith('.d.ts')) out.push(p);
  }
  return out;
}

/** Relative imports of a module's text that name a module of `known`, as absolute paths. */
export function importsOf(file, text, known) {
  const out = new Set();
  for (const m of text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/^\s*\/\/.*$/gm, '').matchAll(SPECIFIER)) {
    const spec = m[1] ?? m[2];
    if (!spec.startsWith('.')) continue;
    const p = resolve(dirname(file), spec);
    if (known.has(p)) out.add(p);
  }
  return [...out];
}

/** Every elementary cycle's first occurrence per strongly connected component (Tarjan), as paths relative to `root`. */
export function importCycles(dirs, root = process.cwd()) {
  const files = dirs.flatMap((d) => (existsSync(d) ? modules(resolve(root, d)) : []));
  const known = new Set(files);
  const graph = new Map(files.map((f) => [f, importsOf(f, readFileSync(f, 'utf8'), known)]));
  let index = 0;
  const idx = new Map(), low = new Map(), stack = [], on = new Set(), comps = [];
  const strong = (v) => {
    idx.set(v, index); low.set(v, index); index++;
    stack.push(v); on.add(v);
    for (const w of graph.get(v)) {
      if (!idx.has(w)) { strong(w); low.set(v, Math.min(low.get(v), low.get(w))); }
      else if (on.has(w)) low.set(v, Math.min(low.get(v), idx.get(w)));
    }
    if (low.get(v) === idx.get(v)) {
      const comp = [];
      let w;
      do { w = stack.pop(); on.delete(w); comp.push(w); } while (w !== v);
      if (comp.length > 1 || graph.get(v).includes(v)) comps.push(comp);
    }
  };
  for (const f of files) if (!idx.has(f)) strong(f);
  // One cycle through each component, found by a walk inside it, for the message.
  return comps.map((comp) => {
    const inside = new Set(comp);
    const start = comp.sort()[0];
    const path = [start], seen = new Set([start]);
    for (let v = start; ;) {
      const next = graph.get(v).filter((w) => inside.has(w));
      const back = next.find((w) => w === start);
      if (back && path.length > 1) break;
      const w = next.find((x) => !seen.has(x)) ?? next[0];
      if (w === start || seen.has(w)) break;
      path.push(w); seen.add(w); v = w;
    }
    return { modules: comp.map((f) => relative(root, f).split(sep).join('/')).sort(), cycle: [...path, start].map((f) => relative(root, f).split(sep).join('/')) };
  });
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const dirs = process.argv.slice(2);
  const cycles = importCycles(dirs.length ? dirs : ['src']);
  for (const c of cycles) console.log(`cycle among ${c.modules.length} modules: ${c.cycle.join(' -> ')}`);
  console.log(`${cycles.length} import cycle(s)`);
  process.exitCode = cycles.length ? 1 : 0;
}
