// Runs the core on every .properties file of a folder (the game's own characters, say) and
// compares what it makes of each with the expectations kept in the repository:
//   npm run check:corpus -- DIR            exit 0 if nothing changed, 1 if anything did
//   npm run check:corpus -- DIR --update   rewrites the expectations from DIR
// Options: --expect FILE (default tests/corpus/expected.json).
// The unit tests never read such a folder (tests/self-contained.test.ts); this is the check on
// real files, run by .ci/run when the folder is there.
import { existsSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { inspectModel, loadAdl, positionDiagnostics, sheetSize } from '../src/adl/index.ts';

/** What the core makes of one file: enough to notice any change in loading or diagnostics. */
export interface FileSummary {
  refused: boolean;
  /** `line:col-endLine:endCol severity code`, in the order the core gives them. */
  diagnostics: string[];
  /** Frame width, height and origin column; null when refused. */
  frame: [number, number, number] | null;
  /** Sheet width and height; null when refused. */
  sheet: [number, number] | null;
  parts: string[];
  skeletons: Record<string, number>;
  animations: Record<string, { delay: number; row: number; frames: number; skeleton: string | null }>;
}

export function summarise(text: string): FileSummary {
  const doc = loadAdl(text);
  const diagnostics = positionDiagnostics(text, doc.diagnostics)
    .map((d) => `${d.line}:${d.column}-${d.endLine}:${d.endColumn} ${d.severity} ${d.code}`);
  const m = inspectModel(doc);
  if (!m) return { refused: doc.refused, diagnostics, frame: null, sheet: null, parts: [], skeletons: {}, animations: {} };
  const size = sheetSize(doc.model);
  return {
    refused: doc.refused,
    diagnostics,
    frame: [m.frameWidth, m.frameHeight, m.originX],
    sheet: [size.width, size.height],
    parts: Object.keys(m.bodyparts),
    skeletons: Object.fromEntries(Object.entries(m.skeletons).map(([k, v]) => [k, v.length])),
    animations: m.animations as FileSummary['animations'],
  };
}

/** Every difference between two sets of summaries, one line each (empty: the same). */
export function differences(want: Record<string, FileSummary>, got: Record<string, FileSummary>): string[] {
  const out: string[] = [];
  for (const name of Object.keys(want)) if (!(name in got)) out.push(`${name}: expected, but not in the folder`);
  for (const [name, g] of Object.entries(got)) {
    const w = want[name];
    if (!w) { out.push(`${name}: new file, not in the expectations (run with --update)`); continue; }
    for (const key of Object.keys({ ...w, ...g }) as (keyof FileSummary)[]) {
      const a = JSON.stringify(w[key]), b = JSON.stringify(g[key]);
      if (a !== b) out.push(`${name}: ${key} was ${a}, is now ${b}`);
    }
  }
  return out;
}

function main(argv: string[]): number {
  let parsed;
  try {
    parsed = parseArgs({ args: argv, allowPositionals: true, options: { update: { type: 'boolean' }, expect: { type: 'string' } } });
  } catch (e) {
    process.stderr.write(`check:corpus: ${(e as Error).message}\nusage: npm run check:corpus -- DIR [--update] [--expect FILE]\n`);
    return 2;
  }
  const [dir] = parsed.positionals;
  if (!dir || parsed.positionals.length > 1 || !existsSync(dir)) {
    process.stderr.write('usage: npm run check:corpus -- DIR [--update] [--expect FILE]\n');
    return 2;
  }
  const expectFile = resolve(parsed.values.expect ?? join(import.meta.dirname, '..', 'tests', 'corpus', 'expected.json'));
  const names = readdirSync(dir).filter((f) => f.endsWith('.properties')).sort();
  const got: Record<string, FileSummary> = {};
  for (const name of names) got[name] = summarise(readFileSync(join(dir, name), 'utf8'));
  for (const [name, s] of Object.entries(got)) {
    const counts = ['error', 'warning', 'info'].map((sev) => `${s.diagnostics.filter((d) => d.includes(` ${sev} `)).length} ${sev}`).join(', ');
    const shape = s.frame ? `frame ${s.frame[0]} x ${s.frame[1]}, sheet ${s.sheet![0]} x ${s.sheet![1]}, ${Object.keys(s.animations).length} animations` : 'refused';
    process.stdout.write(`${name}: ${shape}; ${counts}\n`);
  }
  if (parsed.values.update) {
    writeFileSync(expectFile, JSON.stringify(got, null, 2) + '\n');
    process.stdout.write(`wrote ${names.length} files' expectations to ${expectFile}\n`);
    return 0;
  }
  if (!existsSync(expectFile)) {
    process.stderr.write(`no expectations at ${expectFile} (run with --update)\n`);
    return 1;
  }
  const diff = differences(JSON.parse(readFileSync(expectFile, 'utf8')) as Record<string, FileSummary>, got);
  for (const d of diff) process.stdout.write(`changed: ${d}\n`);
  process.stdout.write(diff.length ? `${diff.length} change(s) from ${expectFile}\n` : `${names.length} files as expected\n`);
  return diff.length ? 1 : 0;
}

if (import.meta.filename === resolve(process.argv[1] ?? '')) process.exitCode = main(process.argv.slice(2));
