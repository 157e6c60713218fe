// Lex + model + diagnostics (loadAdl) on generated valid files of 10 KB, 1 MB and 10 MB
// (animations × 24 frames × 20 joints). Goal: 1 MB well under 50 ms, cost linear in size.
// Then typing: loadAdl given the previous document after a one-character edit in the middle of a
// 5,000-line file (500 animations × 8 frames × 3 joints) and of the 1 MB file, and drag steps (a
// digit of a frame, of the skeleton) there, and typing above 100,000 comment lines. Goal: a few ms.
//   npx vitest bench --run tests/core.bench.ts
import { bench, describe } from 'vitest';
import { loadAdl, parseProperties, type AdlDocument } from '../src/adl/index.ts';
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

const TYPED = [
  ['5,000 lines', bigAdl(500, 8, 3)],
  ['1 MB', sized(1_000_000)],
] as const;

/** Benches loadAdl going back and forth between two texts, with the previous document (and, if asked, without). */
function alternating(title: string, texts: readonly [string, string], fresh: boolean) {
  describe(title, () => {
    let doc: AdlDocument = loadAdl(texts[0]);
    let i = 0;
    bench('loadAdl(text, previous)', () => {
      doc = loadAdl(texts[++i % 2]!, doc);
      if (doc.refused) throw new Error('the edited file should load');
    }, { time: 2000, warmupIterations: 20 });
    if (fresh) {
      bench('loadAdl(text) (no previous)', () => {
        loadAdl(texts[++i % 2]!);
      }, { time: 1000, warmupIterations: 3 });
    }
  });
}

for (const [label, text] of TYPED) {
  // A digit typed into the last number of a frame near the middle, then deleted, and so on.
  const at = text.indexOf('\n', text.length >> 1) - 1;
  alternating(`typing in the middle of ${label} (${(text.length / 1e6).toFixed(2)} MB, ${text.split('\n').length} lines)`,
    [text, text.slice(0, at) + '1' + text.slice(at)], true);
  // A drag step: one digit of a frame near the middle changes, the length stays (the frame-only path).
  const digit = text.slice(text.length >> 1).search(/[0-9],/) + (text.length >> 1);
  alternating(`a drag step in the middle of ${label}`, [text, text.slice(0, digit) + (text[digit] === '3' ? '4' : '3') + text.slice(digit + 1)], false);
  // A rest-pose drag step: one digit of the skeleton changes (the skeleton-only path).
  const line = text.search(/^SKELETON[A-Z_]*=/m);
  const joint = text.slice(line).search(/[0-9],/) + line;
  alternating(`a rest-pose drag step in ${label}`, [text, text.slice(0, joint) + (text[joint] === '3' ? '4' : '3') + text.slice(joint + 1)], false);
}

// Typing on the first line of a file with 100,000 comment lines after its entries: the comments
// after an edit are moved, not copied (text/span-list.ts).
{
  const entries = bigAdl(20, 8, 3);
  const text = '# typed here\n' + entries + '# NIM_RUN_2=HEAD 1,-1;LEG_FRONT 1,1;TAIL -1,3\n'.repeat(100_000);
  alternating(`typing at the top of 100,000 comment lines (${(text.length / 1e6).toFixed(2)} MB)`,
    [text, '# typed here1' + text.slice('# typed here'.length)], false);
}
