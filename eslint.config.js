import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';

const noInnerHtml = {
  // el.innerHTML = …, el.innerHTML += …, el['innerHTML'] = …
  selector: "AssignmentExpression:matches([left.property.name=/^(innerHTML|outerHTML)$/], [left.property.value=/^(innerHTML|outerHTML)$/])",
  message: 'User text and file names must never reach innerHTML; build DOM nodes and set textContent.',
};
const noDocumentWrite = {
  selector: "CallExpression[callee.object.name='document'][callee.property.name=/^(write|writeln)$/]",
  message: 'No HTML strings: build DOM nodes and set textContent.',
};
const noInsertAdjacentHtml = {
  selector: "CallExpression[callee.property.name='insertAdjacentHTML']",
  message: 'No HTML strings: build DOM nodes and set textContent.',
};

/** Core modules that tests import directly, for names src/adl/index.ts does not export. */
const TESTED_INTERNALS = [
  'text/reparse.ts', 'model/value-update.ts', 'model/overlay-map.ts', 'model/piece-checks.ts',
  'render/javaorder.ts', 'edit/fix-names.ts',
];

/** Imports of src/adl other than its index.ts (and `allowed`, paths under src/adl) are errors. */
function coreOnlyThroughIndex(allowed = []) {
  return {
    group: ['**/adl/**/*.ts', '!**/adl/index.ts', ...allowed.map((p) => `!**/adl/${p}`)],
    message: 'Import the core from src/adl/index.ts: its folders are its own (issue 20).',
  };
}

export default tseslint.config(
  { ignores: ['dist/**', 'dist-*/**', 'lib/**', 'node_modules/**', 'test-results/**', 'test-results-*/**', 'playwright-report/**', 'bench/**'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      'no-eval': 'error',
      'no-implied-eval': 'error',
      'no-new-func': 'error',
      'no-restricted-syntax': ['error', noInnerHtml, noInsertAdjacentHtml, noDocumentWrite],
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
    },
  },
  {
    // The core runs in Node and the browser alike: no DOM, no PixiJS, no CodeMirror.
    files: ['src/adl/**/*.ts'],
    languageOptions: { globals: { ...globals.es2022 } },
    rules: {
      'no-restricted-imports': ['error', {
        patterns: [
          { group: ['pixi.js', 'pixi.js/*', '@pixi/*'], message: 'src/adl must not depend on PixiJS.' },
          { group: ['@codemirror/*', 'codemirror', '@lezer/*'], message: 'src/adl must not depend on CodeMirror.' },
          { group: ['../editor/*', '../stage/*', '../io/*', '../app/*', '../cli/*', 'node:*', 'fs', 'path'], message: 'src/adl is the bottom layer: it imports nothing above it and no Node built-ins.' },
        ],
      }],
      'no-restricted-globals': ['error', 'window', 'document', 'navigator', 'HTMLElement', 'HTMLCanvasElement', 'OffscreenCanvas', 'ImageData', 'localStorage', 'indexedDB'],
    },
  },
  {
    // Outside the core, the core is one module: its layers and files are its own to rearrange.
    files: ['**/*.ts', '**/*.mjs', '**/*.js'],
    ignores: ['src/adl/**'],
    rules: { 'no-restricted-imports': ['error', { patterns: [coreOnlyThroughIndex()] }] },
  },
  {
    // Tests may reach the few internals they unit-test, which would be wrong as public API
    // (Java's string hash, the re-reader's common prefix, the overlay map, a piece's checks...).
    files: ['tests/**/*.ts'],
    rules: { 'no-restricted-imports': ['error', { patterns: [coreOnlyThroughIndex(TESTED_INTERNALS)] }] },
  },
);
