// Colouring after an edit: patching the previous decorations (moved through the change, made
// again over what the edit touched) must give exactly the decorations made from scratch.
import { ChangeSet, Text, type RangeSet } from '@codemirror/state';
import type { Decoration } from '@codemirror/view';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { loadAdl } from '../src/adl/index.ts';
import { decorationsFor, patchDecorations } from '../src/editor/highlight.ts';
import { VALID, character, characterNames } from './support/adl.ts';
import { genModel, renderAdl } from './support/gen.ts';

function list(set: RangeSet<Decoration>) {
  const out: [number, number, string][] = [];
  set.between(0, 1e9, (from, to, d) => { out.push([from, to, String(d.spec.class)]); });
  return out;
}

type Edit = { at: number; len: number; insert: string; sameLength: boolean };
const CHARS = ['0', '1', '7', '9', '-', ',', ';', ' ', 'A', 'x', '#', '=', ':', '\\', '\n', 'é', '\t', 'SKELETON_STAND', 'ANIM_RUN'];
const edit: fc.Arbitrary<Edit> = fc.record({
  at: fc.nat(), len: fc.nat(4), sameLength: fc.boolean(),
  insert: fc.array(fc.constantFrom(...CHARS), { minLength: 0, maxLength: 3 }).map((c) => c.join('')),
});

const texts = fc.oneof(
  fc.tuple(genModel, fc.integer()).map(([m, seed]) => renderAdl(m, seed)),
  fc.constantFrom(VALID, ...characterNames().map(character)),
);

describe('patchDecorations', () => {
  it('gives the decorations made from scratch, or null, after any edit', () => {
    let patched = 0, total = 0;
    fc.assert(fc.property(texts, fc.array(edit, { minLength: 1, maxLength: 6 }), (start, edits) => {
      let doc = loadAdl(start);
      let decos = decorationsFor(doc, [{ from: 0, to: doc.text.length }]);
      for (const e of edits) {
        const t = doc.text;
        const from = e.at % (t.length + 1);
        // A same-length overwrite of digits and signs, as a drag move makes, or any edit.
        const to = Math.min(t.length, from + (e.sameLength ? e.insert.length : e.len));
        const insert = e.sameLength ? e.insert.slice(0, to - from) : e.insert;
        const changes = ChangeSet.of([{ from, to, insert }], t.length);
        const next = loadAdl(t.slice(0, from) + insert + t.slice(to), doc);
        const fresh = decorationsFor(next, [{ from: 0, to: next.text.length }]);
        const p = patchDecorations(decos, doc, next, changes);
        total++;
        if (p) {
          patched++;
          expect(list(p)).toEqual(list(fresh));
          // The editor passes its document, whose lines are the text's where no \r is left.
          if (!next.text.includes('\r')) expect(list(patchDecorations(decos, doc, next, changes, Text.of(next.text.split('\n')))!)).toEqual(list(fresh));
        }
        doc = next;
        decos = p ?? fresh;
      }
    }), { numRuns: 300 });
    // Most edits here can be patched; the property must not pass by giving up.
    expect(patched / total).toBeGreaterThan(0.3);
  });

  it('colours again the first line when an edit at the very start puts a line break there', () => {
    // Found by the property above: the line around offset 0 was taken to start at 1.
    const text = 'SPRITESHEET=a/\nEXTENSION=.tga\nCONFIG=SIZE 20,40;ORIGINX 10\nBODYPARTS=HEAD 1,1\nPOSE_A=HEAD 0,30\n' +
      'ANIM_X=DELAY 1;ROW 1;SKELETON POSE_A\nANIM_X_1=HEAD 1,1\n';
    const doc = loadAdl(text);
    const next = loadAdl('\n' + text.slice(1), doc);
    const p = patchDecorations(decorationsFor(doc, [{ from: 0, to: text.length }]), doc, next, ChangeSet.of([{ from: 0, to: 1, insert: '\n' }], text.length));
    expect(p).not.toBeNull();
    expect(list(p!)).toEqual(list(decorationsFor(next, [{ from: 0, to: text.length }])));
  });

  it('colours again keys elsewhere when an animation names another skeleton', () => {
    const text = 'SPRITESHEET=a/\nEXTENSION=.tga\nCONFIG=SIZE 20,40;ORIGINX 10\nBODYPARTS=HEAD 1,1\nPOSE_A=HEAD 0,30\nPOSE_B=HEAD 0,31\n' +
      'ANIM_X=DELAY 1;ROW 1;SKELETON POSE_A\nANIM_X_1=HEAD 1,1\n';
    const doc = loadAdl(text);
    const at = text.indexOf('SKELETON POSE_A') + 'SKELETON POSE_'.length;
    const next = loadAdl(text.slice(0, at) + 'B' + text.slice(at + 1), doc);
    const p = patchDecorations(decorationsFor(doc, [{ from: 0, to: text.length }]), doc, next, ChangeSet.of([{ from: at, to: at + 1, insert: 'B' }], text.length));
    const fresh = decorationsFor(next, [{ from: 0, to: text.length }]);
    // POSE_A is no longer a skeleton, POSE_B is: their keys are coloured otherwise.
    expect(list(fresh)).not.toEqual(list(decorationsFor(doc, [{ from: 0, to: text.length }])));
    if (p) expect(list(p)).toEqual(list(fresh));
  });

  it('patches a drag move over one number of a 5,000-line file', () => {
    const lines = ['SPRITESHEET=a/', 'EXTENSION=.tga', 'CONFIG=SIZE 20,40;ORIGINX 10', 'BODYPARTS=HEAD 1,1', 'SKELETON_STAND=HEAD 0,30',
      'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND'];
    for (let i = 1; i <= 5000; i++) lines.push(`ANIM_RUN_${i}=HEAD 1,${i % 9}`);
    const text = lines.join('\n') + '\n';
    const doc = loadAdl(text);
    const at = text.indexOf('ANIM_RUN_2500=HEAD 1,') + 'ANIM_RUN_2500=HEAD '.length;
    const next = loadAdl(text.slice(0, at) + '7' + text.slice(at + 1), doc);
    const changes = ChangeSet.of([{ from: at, to: at + 1, insert: '7' }], text.length);
    const p = patchDecorations(decorationsFor(doc, [{ from: 0, to: text.length }]), doc, next, changes);
    expect(p).not.toBeNull();
    expect(list(p!)).toEqual(list(decorationsFor(next, [{ from: 0, to: text.length }])));
    // Given the editor's document for the new text (its lines), the same.
    const editorDoc = Text.of(next.text.split('\n'));
    expect(list(patchDecorations(decorationsFor(doc, [{ from: 0, to: text.length }]), doc, next, changes, editorDoc)!)).toEqual(list(p!));
  });
});
