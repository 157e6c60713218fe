// The core's modules form no import cycle (types included): each layer imports only those below
// it (src/adl/index.ts lists them), and inside a layer the modules are a tree.
import { describe, expect, it } from 'vitest';
// @ts-expect-error a plain .mjs script without declarations
import { importCycles } from '../scripts/import-cycles.mjs';

type Cycle = { modules: string[]; cycle: string[] };

describe('import cycles', () => {
  it('src/adl has none', () => {
    expect((importCycles(['src/adl']) as Cycle[]).map((c) => c.cycle.join(' -> '))).toEqual([]);
  });

  it('the script finds a cycle, type-only imports included', async () => {
    const { mkdtempSync, writeFileSync, rmSync } = await import('node:fs');
    const { join } = await import('node:path');
    const { tmpdir } = await import('node:os');
    const dir = mkdtempSync(join(tmpdir(), 'cycles-'));
    try {
      writeFileSync(join(dir, 'a.ts'), "import { b } from './b.ts';\nexport const a = b;\n");
      writeFileSync(join(dir, 'b.ts'), "import type { C } from './c.ts';\nexport const b: C | 1 = 1;\n");
      writeFileSync(join(dir, 'c.ts'), "export type { A } from './a.ts';\nexport type C = 1;\n");
      writeFileSync(join(dir, 'd.ts'), "// import { a } from './a.ts';\nexport const d = 1;\n");
      const found = importCycles([dir], dir) as Cycle[];
      expect(found.map((c) => c.modules)).toEqual([['a.ts', 'b.ts', 'c.ts']]);
      expect(found[0]!.cycle).toEqual(['a.ts', 'b.ts', 'c.ts', 'a.ts']);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
