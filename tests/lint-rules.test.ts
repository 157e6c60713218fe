// The project's ESLint rules that keep user text out of HTML and code out of strings: each way of
// doing it is an error in app code, and the safe way is not.
import { ESLint } from 'eslint';
import { describe, expect, it } from 'vitest';

const eslint = new ESLint({ cwd: process.cwd() });

/** The rules a snippet of app code breaks, linted with the project's own config. */
async function broken(code: string): Promise<string[]> {
  const [result] = await eslint.lintText(`export function f(el: HTMLElement, name: string): void {\n  ${code};\n}\n`, { filePath: 'src/app/snippet.ts' });
  return result!.messages.map((m) => m.ruleId ?? m.message);
}

describe('lint: no user text into HTML, no code from strings', () => {
  it.each([
    ['el.innerHTML = name', 'no-restricted-syntax'],
    ['el.innerHTML += name', 'no-restricted-syntax'],
    ["el['innerHTML'] = name", 'no-restricted-syntax'],
    ['el.outerHTML = name', 'no-restricted-syntax'],
    ["el.insertAdjacentHTML('beforeend', name)", 'no-restricted-syntax'],
    ['document.write(name)', 'no-restricted-syntax'],
    ['eval(name)', 'no-eval'],
    ['new Function(name)', 'no-new-func'],
    ["setTimeout('alert(1)')", 'no-implied-eval'],
  ])('%s is an error', async (code, rule) => {
    expect(await broken(code)).toContain(rule);
  });

  it('textContent, the safe way, is not', async () => {
    expect(await broken('el.textContent = name')).toEqual([]);
  });
});

describe('lint: outside code imports the core only through src/adl/index.ts', () => {
  async function importBroken(source: string, filePath: string): Promise<string[]> {
    const [result] = await eslint.lintText(`import { x } from '${source}';\nexport const y = x;\n`, { filePath });
    return result!.messages.map((m) => m.ruleId ?? m.message);
  }

  it.each([
    ['../adl/model/load.ts', 'src/app/snippet.ts'],
    ['../adl/text/properties.ts', 'src/io/snippet.ts'],
    ['../adl/edit/index.ts', 'src/editor/snippet.ts'],
    ['../src/adl/render/compose.ts', 'e2e/snippet.ts'],
    ['../src/adl/model/load.ts', 'tests/snippet.ts'],
  ])('%s from %s is an error', async (source, file) => {
    expect(await importBroken(source, file)).toContain('no-restricted-imports');
  });

  it.each([
    ['../adl/index.ts', 'src/app/snippet.ts'],
    ['../src/adl/index.ts', 'tests/snippet.ts'],
    ['../src/adl/model/overlay-map.ts', 'tests/snippet.ts'],
    ['../model/load.ts', 'src/adl/edit/snippet.ts'],
  ])('%s from %s is not', async (source, file) => {
    expect(await importBroken(source, file)).toEqual([]);
  });
});
