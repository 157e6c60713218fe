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

describe('core layers', () => {
  it('each folder of src/adl imports only the layers below it (text, model, render, export, edit)', async () => {
    const { readFileSync, readdirSync, statSync } = await import('node:fs');
    const { join } = await import('node:path');
    const order = ['text', 'model', 'render', 'export', 'edit'];
    const walk = (d: string): string[] => readdirSync(d).flatMap((n) => (statSync(join(d, n)).isDirectory() ? walk(join(d, n)) : n.endsWith('.ts') ? [join(d, n)] : []));
    const upward: string[] = [];
    for (const layer of order) {
      for (const file of walk(join('src/adl', layer))) {
        for (const m of readFileSync(file, 'utf8').matchAll(/from '((?:\.\.\/)+)(text|model|render|export|edit)\//g)) {
          if (order.indexOf(m[2]!) > order.indexOf(layer)) upward.push(`${file} -> ${m[2]}`);
        }
      }
    }
    expect(upward).toEqual([]);
  });
});
