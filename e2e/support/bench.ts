// Shared by the Playwright benchmarks (e2e/bench): the big test file and the summary of timings.
import { demoText } from './core.ts';

/** p50, p95, max and mean of a list of milliseconds, to the hundredth. */
export function stats(ms: number[]) {
  const s = [...ms].sort((a, b) => a - b);
  const q = (p: number) => s[Math.min(s.length - 1, Math.floor(p * s.length))]!;
  const r = (v: number) => Math.round(v * 100) / 100;
  return { n: s.length, p50: r(q(0.5)), p95: r(q(0.95)), max: r(s[s.length - 1]!), mean: r(s.reduce((a, b) => a + b, 0) / s.length) };
}

/** A valid ADL of about `lines` lines: the demo plus generated animations of 8 frames each. */
export function bigAdl(lines: number): string {
  const out = [demoText().trimEnd()];
  let n = out[0]!.split('\n').length;
  for (let a = 0; n < lines; a++) {
    const name = 'ANIM_' + [a % 26, Math.floor(a / 26) % 26, Math.floor(a / 676) % 26].map((k) => String.fromCharCode(65 + k)).join('');
    out.push(`${name}=DELAY 0.1;ROW ${a + 4};SKELETON SKELETON_STAND`);
    for (let f = 1; f <= 8; f++) out.push(`${name}_${f}=LEG_FRONT ${f % 3},0;LEG_BACK -${f % 2},0;ALL 0,${f % 2}`);
    n += 9;
  }
  return out.join('\n') + '\n';
}
