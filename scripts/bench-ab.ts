// The core benches (tests/core.bench.ts) for two checkouts of the core in one process, their
// rounds interleaved (A B, B A, A B, ...), so both see the same load at the same moments: on a
// shared machine, runs minutes apart measure the neighbours more than the code.
//   npx tsx scripts/bench-ab.ts <dir A> <dir B> [rounds]
// Prints, per bench, the median and the lowest of the rounds' mean times for A and B and B/A.
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

type Core = typeof import('../src/adl/index.ts');
type Gen = typeof import('../tests/support/gen.ts');

const [dirA, dirB, roundsArg] = process.argv.slice(2);
if (!dirA || !dirB) {
  console.error('usage: npx tsx scripts/bench-ab.ts <dir A> <dir B> [rounds]');
  process.exit(2);
}
const ROUNDS = Number(roundsArg ?? 15);
const load = async <T>(dir: string, file: string): Promise<T> => (await import(pathToFileURL(path.resolve(dir, file)).href)) as T;
const a = await load<Core>(dirA, 'src/adl/index.ts');
const b = await load<Core>(dirB, 'src/adl/index.ts');
const { bigAdl } = await load<Gen>(dirA, 'tests/support/gen.ts');

const FRAMES = 24, JOINTS = 20;
const perAnimation = bigAdl(1, FRAMES, JOINTS).length - bigAdl(0, FRAMES, JOINTS).length;
const sized = (bytes: number) => bigAdl(Math.max(1, Math.round(bytes / perAnimation)), FRAMES, JOINTS);

/** A bench: made once per core (its own documents), then run `n` times per round. */
interface Bench { name: string; n: number; make(core: Core): () => void }
const benches: Bench[] = [];
for (const [label, text, n] of [['10 KB', sized(10_000), 400], ['1 MB', sized(1_000_000), 6], ['10 MB', sized(10_000_000), 1]] as const) {
  benches.push({ name: `${label}: loadAdl`, n, make: (core) => () => void core.loadAdl(text) });
  benches.push({ name: `${label}: parseProperties`, n, make: (core) => () => void core.parseProperties(text) });
}
/** loadAdl going back and forth between two texts, each time with the previous document. */
const alternating = (name: string, texts: [string, string], n: number): Bench => ({
  name, n,
  make(core) {
    let doc = core.loadAdl(texts[0]);
    let i = 0;
    return () => void (doc = core.loadAdl(texts[++i % 2]!, doc));
  },
});
for (const [label, text] of [['5,000 lines', bigAdl(500, 8, 3)], ['1 MB', sized(1_000_000)]] as const) {
  const at = text.indexOf('\n', text.length >> 1) - 1;
  benches.push(alternating(`typing in the middle of ${label}`, [text, text.slice(0, at) + '1' + text.slice(at)], 40));
  const digit = text.slice(text.length >> 1).search(/[0-9],/) + (text.length >> 1);
  benches.push(alternating(`a drag step in the middle of ${label}`, [text, text.slice(0, digit) + (text[digit] === '3' ? '4' : '3') + text.slice(digit + 1)], 400));
  const line = text.search(/^SKELETON[A-Z_]*=/m);
  const joint = text.slice(line).search(/[0-9],/) + line;
  benches.push(alternating(`a rest-pose drag step in ${label}`, [text, text.slice(0, joint) + (text[joint] === '3' ? '4' : '3') + text.slice(joint + 1)], 400));
}
{
  // Typing on the first line above 100,000 comment lines (as in tests/core.bench.ts).
  const text = '# typed here\n' + bigAdl(20, 8, 3) + '# NIM_RUN_2=HEAD 1,-1;LEG_FRONT 1,1;TAIL -1,3\n'.repeat(100_000);
  benches.push(alternating('typing at the top of 100,000 comment lines', [text, '# typed here1' + text.slice('# typed here'.length)], 20));
}

/** Mean ms per call over n calls. */
function time(fn: () => void, n: number): number {
  const t0 = performance.now();
  for (let i = 0; i < n; i++) fn();
  return (performance.now() - t0) / n;
}
const median = (xs: number[]) => [...xs].sort((x, y) => x - y)[xs.length >> 1]!;
const ms = (v: number) => (v < 1 ? v.toFixed(3) : v < 10 ? v.toFixed(2) : v.toFixed(1));

const loads: number[] = [os.loadavg()[0]!];
console.log(`| bench | A median (lowest) ms | B median (lowest) ms | B/A median | B/A lowest |`);
console.log('|---|---:|---:|---:|---:|');
for (const bench of benches) {
  const fa = bench.make(a), fb = bench.make(b);
  // Warm-up: both compiled before any round counts.
  time(fa, Math.max(1, bench.n >> 1));
  time(fb, Math.max(1, bench.n >> 1));
  const ta: number[] = [], tb: number[] = [];
  for (let r = 0; r < ROUNDS; r++) {
    if (r % 2 === 0) {
      ta.push(time(fa, bench.n));
      tb.push(time(fb, bench.n));
    } else {
      tb.push(time(fb, bench.n));
      ta.push(time(fa, bench.n));
    }
  }
  loads.push(os.loadavg()[0]!);
  const [ma, mb, la, lb] = [median(ta), median(tb), Math.min(...ta), Math.min(...tb)];
  console.log(`| ${bench.name} | ${ms(ma)} (${ms(la)}) | ${ms(mb)} (${ms(lb)}) | ${(mb / ma).toFixed(2)} | ${(lb / la).toFixed(2)} |`);
}
console.log(`\n${ROUNDS} rounds each, interleaved; 1-minute load average ${Math.min(...loads).toFixed(1)}–${Math.max(...loads).toFixed(1)} on ${os.cpus().length} cores.`);
