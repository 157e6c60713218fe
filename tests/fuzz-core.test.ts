// Property-based tests of the core: it never throws, every range lies inside the text, and
// generated valid ADL reads back as the model it was generated from.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  inspectModel, inspectProperties, layoutFrame, listViews, loadAdl, parseProperties, positionDiagnostics,
  type AdlDocument, type Span,
} from '../src/adl/index.ts';
import { expectedInspect, expectedPose, genModel, renderAdl } from './support/gen.ts';

const RUNS = 300;

/** Every span the core hands out, with where it came from. */
function* spans(doc: AdlDocument): Generator<[string, Span]> {
  for (const d of doc.diagnostics) yield [`diagnostic ${d.code}`, d];
  for (const e of doc.props.errors) yield ['properties error', e.span];
  for (const c of doc.props.comments) yield ['comment', c];
  for (const e of doc.props.entries) {
    yield ['entry', e.span];
    yield ['key', e.keySpan];
    yield ['value', e.valueSpan];
    for (let i = 0; i <= e.value.length; i += Math.max(1, e.value.length >> 3)) yield ['value char', e.valueMap.span(i, i + 1)];
  }
  for (const { pieces } of doc.model.table.values()) {
    for (const p of pieces) {
      yield ['piece', p.span];
      yield ['piece mark', p.mark];
      yield ['piece name', p.nameSpan];
      for (const s of [p.inputSpan, p.xSpan, p.ySpan, p.restSpan]) if (s) yield ['piece part', s];
    }
  }
}

/** Loads a text through every entry point the editor and CLI use; fails on a throw or a bad range. */
function exercise(text: string): AdlDocument {
  const doc = loadAdl(text);
  for (const [what, s] of spans(doc)) {
    if (!(Number.isInteger(s.from) && Number.isInteger(s.to) && s.from >= 0 && s.from <= s.to && s.to <= text.length)) {
      throw new Error(`${what} has range ${s.from}..${s.to} in a text of ${text.length}`);
    }
  }
  for (const view of listViews(doc.model).slice(0, 50)) {
    const layout = layoutFrame(doc.model, view, { heldItem: { width: 3, height: 4 } });
    for (const j of layout?.joints ?? []) {
      if (![j.x, j.y, j.left, j.top].every(Number.isFinite)) throw new Error(`joint ${j.joint} placed at a non-number`);
    }
  }
  const positioned = positionDiagnostics(text, doc.diagnostics);
  for (const p of positioned) if (!(p.line >= 1 && p.column >= 1 && p.endLine >= p.line)) throw new Error('bad line/column');
  inspectProperties(doc);
  inspectModel(doc);
  return doc;
}

const TOKENS = [
  'SPRITESHEET', 'EXTENSION', 'CONFIG', 'BODYPARTS', 'SKELETON', 'SKELETON_STAND', 'ANIM_RUN', 'ANIM_RUN_1', 'ANIM_RUN_2',
  'anim_run_3', 'ANIM_X_0', 'ANIM_RUN2_1', 'WALK_1', '_2ND', 'DELAY', 'ROW', 'SIZE', 'ORIGINX', 'ALL', 'HEAD', 'HELD_ITEM',
  '=', ':', ';', ' ', '  ', '\t', '\f', '\\', '\\\n', '\\\r\n', '\\u', '\\u0041', '\\u00', '\n', '\r', '\r\n', '0', '1', '-7',
  '48', '0.15', '.5', '2147483648', '99999999999', ',', '.', '#', '!', '_', '\ufeff', 'é', '\u0000',
];
const soup = fc.array(fc.constantFrom(...TOKENS), { maxLength: 120 }).map((ts) => ts.join(''));
/** Soup behind a valid header, so the deeper stages (animations, frames, layout) get exercised. */
const headedSoup = soup.map((s) => `SPRITESHEET=a/\nEXTENSION=.tga\nCONFIG=SIZE 48,56;ORIGINX 29\nBODYPARTS=HEAD 1,1\n${s}`);

describe('the core never throws, and every range lies inside the text', () => {
  it('on arbitrary strings (lone surrogates included)', () => {
    fc.assert(fc.property(fc.string({ unit: 'binary', maxLength: 300 }), (s) => void exercise(s)), { numRuns: RUNS });
  });

  it('on ADL-shaped token soup', () => {
    fc.assert(fc.property(soup, (s) => void exercise(s)), { numRuns: RUNS });
    fc.assert(fc.property(headedSoup, (s) => void exercise(s)), { numRuns: RUNS });
  });

  it('on binary junk decoded as UTF-8', () => {
    const decoder = new TextDecoder('utf-8', { ignoreBOM: true });
    fc.assert(fc.property(fc.uint8Array({ maxLength: 600 }), (bytes) => void exercise(decoder.decode(bytes))), { numRuns: RUNS });
  });

  it('on valid files with random damage', () => {
    const damaged = fc.tuple(genModel, fc.integer(), fc.array(fc.tuple(fc.nat(), fc.nat(3), fc.constantFrom(...TOKENS)), { minLength: 1, maxLength: 6 }))
      .map(([m, seed, edits]) => {
        let t = renderAdl(m, seed);
        for (const [at, kind, token] of edits) {
          const i = at % (t.length + 1);
          t = kind === 0 ? t.slice(0, i) + t.slice(i + 1) : kind === 1 ? t.slice(0, i) + token + t.slice(i) : t.slice(0, i) + token + t.slice(i + token.length);
        }
        return t;
      });
    fc.assert(fc.property(damaged, (s) => void exercise(s)), { numRuns: RUNS });
  });

  it('on huge frame numbers and counts without hanging', () => {
    const text = 'SPRITESHEET=a/\nEXTENSION=.tga\nCONFIG=SIZE 48,56;ORIGINX 29\nBODYPARTS=HEAD 1,1\nS=HEAD 0,0\n' +
      'ANIM_A=DELAY 1;ROW 2147483647;SKELETON S\nANIM_A_2147483647=\nANIM_A_1=HEAD 1,1\nX_1_-2147483648=\n';
    const doc = exercise(text);
    expect(doc.model.animations.get('ANIM_A')!.frameCount).toBe(2147483647);
    expect(doc.diagnostics.find((d) => d.code === 'frame-missing')!.message).toMatch(/ANIM_A_2, ANIM_A_3, ANIM_A_4 and 2147483642 more/);
  });

  it('on one 5 MB line', () => {
    const unit = 'HEAD 1,1;\\u0041\\t x;\\ ;#!=:\\\\;ALL -1,2;';
    const text = 'ANIM_RUN_1=' + unit.repeat(Math.ceil(5_000_000 / unit.length));
    expect(text.length).toBeGreaterThan(5_000_000);
    const doc = exercise(text);
    expect(doc.props.entries).toHaveLength(1);
    expect(doc.refused).toBe(true);
    // No timing assertion: a quadratic pass over 5 MB would blow the test timeout by far.
    // A 5 MB line of backslashes and broken escapes.
    const junk = 'K=' + '\\u12\\'.repeat(1_000_000);
    expect(exercise(junk).props.errors.length).toBeGreaterThan(0);
  });
});

describe('generated valid ADL', () => {
  it('reads back as the generated model, with no error', () => {
    fc.assert(fc.property(genModel, fc.integer(), (m, seed) => {
      const text = renderAdl(m, seed);
      const doc = exercise(text);
      expect(doc.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
      expect(inspectModel(doc)).toEqual(expectedInspect(m));
    }), { numRuns: RUNS });
  });

  it('lays out every frame as §4 says', () => {
    fc.assert(fc.property(genModel, fc.integer(), (m, seed) => {
      const doc = loadAdl(renderAdl(m, seed));
      const originX = Math.trunc(Number(m.originX));
      const height = m.sizeH + 16;
      for (const a of m.animations) {
        for (let n = 1; n <= a.frames.length; n++) {
          const layout = layoutFrame(doc.model, { kind: 'animation', animation: a.name, frame: n })!;
          expect(layout.joints.map((j) => [j.joint, j.x, j.y])).toEqual(expectedPose(m, a, n));
          for (const j of layout.joints) {
            const part = m.parts.find((p) => p.name === j.joint);
            expect([j.left, j.top]).toEqual(part ? [originX + j.x - part.x, height - 1 - j.y - part.y] : [originX + j.x, height - 1 - j.y]);
          }
        }
      }
    }), { numRuns: 150 });
  });

  it('survives the properties layer unchanged in meaning', () => {
    // The generator's escapes and continuations decode to the plain text of the same model.
    fc.assert(fc.property(genModel, fc.integer(), fc.integer(), (m, a, b) => {
      const left = inspectProperties(loadAdl(renderAdl(m, a)))!;
      const right = inspectProperties(loadAdl(renderAdl(m, b)))!;
      const upper = (o: Record<string, string>) => Object.fromEntries(Object.entries(o).map(([k, v]) => [k.toUpperCase(), v.replace(/ +/g, ' ').trimEnd()]));
      const canon = (o: Record<string, string>) => Object.fromEntries(Object.entries(upper(o)).map(([k, v]) => [k, v.split(';').map((p) => p.toUpperCase()).sort().join(';')]));
      expect(canon(left)).toEqual(canon(right));
      expect(parseProperties(renderAdl(m, a)).errors).toEqual([]);
    }), { numRuns: 100 });
  });
});
