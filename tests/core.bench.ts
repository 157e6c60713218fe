// Lex + model + diagnostics (loadAdl) on generated valid files of 10 KB, 1 MB and 10 MB
// (animations × 24 frames × 20 joints). Goal: 1 MB well under 50 ms, cost linear in size.
//   npx vitest bench --run tests/core.bench.ts
import { bench, describe } from 'vitest';
import { loadAdl, parseProperties } from '../src/adl/index.ts';
import { bigAdl } from './support/gen.ts';

const FRAMES = 24;
const JOINTS = 20;
const perAnimation = bigAdl(1, FRAMES, JOINTS).length - bigAdl(0, FRAMES, JOINTS).length;

/** A valid file of about `bytes` characters. */
function sized(bytes: number): string {
  return bigAdl(Math.max(1, Math.round(bytes / perAnimation)), FRAMES, JOINTS);
}

const SIZES = [
  ['10 KB', sized(10_000), { time: 1000 }],
  ['1 MB', sized(1_000_000), { time: 2000, warmupIterations: 3 }],
  ['10 MB', sized(10_000_000), { time: 0, iterations: 5, warmupIterations: 1 }],
] as const;

for (const [label, text, options] of SIZES) {
  const mb = (text.length / 1e6).toFixed(2);
  describe(`${label} (${mb} MB, ${text.split('\n').length} lines)`, () => {
    bench('loadAdl (lex + model + diagnostics)', () => {
      const doc = loadAdl(text);
      if (doc.refused) throw new Error('the generated file should load');
    }, options);
    bench('parseProperties (lex only)', () => {
      parseProperties(text);
    }, options);
  });
}
