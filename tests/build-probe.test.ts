// The test probes (src/app/test-probe.ts, src/app/files/test-probe.ts) are in builds made with
// `--mode e2e` only: a production build must not carry a window into the running app.
import { build, type Rollup } from 'vite';
import { describe, expect, it } from 'vitest';

async function bundleText(mode: string): Promise<string> {
  const out = await build({ mode, logLevel: 'silent', build: { write: false, sourcemap: false, minify: false } });
  const outputs = (Array.isArray(out) ? out : [out]) as Rollup.RollupOutput[];
  return outputs.flatMap((o) => o.output).map((f) => (f.type === 'chunk' ? f.code : '')).join('\n');
}

describe('the test probe', () => {
  it('is left out of a production build and built into an e2e one', async () => {
    const [production, e2e] = [await bundleText('production'), await bundleText('e2e')];
    expect(production).toContain('ADL Studio could not start');
    expect(production).not.toContain('__adlStudio');
    expect(production).not.toContain('__adlFiles');
    expect(e2e).toContain('__adlStudio');
    expect(e2e).toContain('__adlFiles');
  });
});
