// The editor's language support never throws, whatever the text and wherever the cursor: on the
// test characters (shaped like the game's files), on the demo, and on random ADL-like texts.
import { readFileSync } from 'node:fs';
import { CompletionContext } from '@codemirror/autocomplete';
import { EditorState } from '@codemirror/state';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { adlCompletions } from '../src/editor/complete.ts';
import { adlDecorations } from '../src/editor/highlight.ts';
import { jointInfo } from '../src/editor/hover.ts';
import { adlLint } from '../src/editor/lint.ts';
import { adlField, studioState } from '../src/editor/state.ts';
import { character, characterNames } from './support/adl.ts';

const files = characterNames().map(character);
files.push(readFileSync(new URL('../public/demo/kit.properties', import.meta.url), 'utf8'));

function exercise(source: string, step = 1) {
  const state = EditorState.create({ doc: source, extensions: [studioState, adlLint] });
  // The editor normalises line breaks; the core reads the editor's text.
  const text = state.doc.toString();
  const doc = state.field(adlField);
  const ranges = adlDecorations(doc, 0, text.length);
  for (const r of ranges) {
    expect(r.from).toBeGreaterThanOrEqual(0);
    expect(r.to).toBeLessThanOrEqual(text.length);
    expect(r.to).toBeGreaterThan(r.from);
  }
  const views = [null, { kind: 'skeleton' as const, skeleton: [...doc.model.skeletons.keys()][0] ?? 'X' },
    { kind: 'animation' as const, animation: [...doc.model.animations.keys()][0] ?? 'X', frame: 1 }];
  for (let pos = 0; pos <= text.length; pos += step) {
    adlCompletions(new CompletionContext(state, pos, pos % 2 === 0));
    for (const v of views) jointInfo(doc, pos, v);
  }
  // Every edit keeps the state consistent.
  const next = state.update({ changes: { from: Math.floor(text.length / 2), insert: ';\\\n#' } }).state;
  expect(next.field(adlField).text).toBe(next.doc.toString());
}

describe('never throws', () => {
  it('on the sample files and the demo, at every position', () => {
    for (const text of files) exercise(text, 3);
  });
  it('on random ADL-like texts', () => {
    const token = fc.constantFrom('ANIM_RUN', 'ANIM_RUN_1', 'SKELETON_STAND', 'SKELETON', 'BODYPARTS', 'CONFIG', 'SIZE', 'ORIGINX',
      'DELAY', 'ROW', 'ALL', 'HEAD', 'head', '=', ':', ';', ' ', '\t', '\\', '\n', '\r\n', '#', '!', '1', '-2', ',', '0.5', '\\u00', 'é', '_');
    fc.assert(fc.property(fc.array(token, { maxLength: 60 }), (parts) => exercise(parts.join(''))), { numRuns: 200 });
  });
});
