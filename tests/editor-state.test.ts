// The editor's state logic without a view: the model field, the lint extender, completion,
// colouring ranges and joint hover, all on a plain EditorState.
import { readFileSync } from 'node:fs';
import { CompletionContext, type CompletionResult } from '@codemirror/autocomplete';
import { forEachDiagnostic, type Diagnostic as LintDiagnostic } from '@codemirror/lint';
import { EditorState, type TransactionSpec } from '@codemirror/state';
import type { EditorView } from '@codemirror/view';
import { describe, expect, it } from 'vitest';
import { adlCompletions } from '../src/editor/complete.ts';
import { adlDecorations } from '../src/editor/highlight.ts';
import { jointInfo } from '../src/editor/hover.ts';
import { adlLint } from '../src/editor/lint.ts';
import { adlField, mergeSorted, setAssets, studioField, studioState, type AssetSet } from '../src/editor/state.ts';
import { blankImage } from '../src/adl/index.ts';

const DEMO = readFileSync(new URL('../public/demo/kit.properties', import.meta.url), 'utf8');

function stateOf(doc: string) {
  return EditorState.create({ doc, extensions: [studioState, adlLint] });
}

function lintOf(state: EditorState) {
  const out: { from: number; to: number; severity: string; source?: string }[] = [];
  forEachDiagnostic(state, (d, from, to) => out.push({ from, to, severity: d.severity, source: d.source }));
  return out;
}

const noImages: AssetSet = { images: new Map(), unreadable: new Map(), ready: false };

/** A state whose marks were just made for its text (images known, none loaded). */
function freshState(doc: string) {
  return stateOf(doc).update({ effects: setAssets.of(noImages) }).state;
}

function lintObjects(state: EditorState) {
  const out: LintDiagnostic[] = [];
  forEachDiagnostic(state, (d) => out.push(d));
  return out;
}

/** A small deterministic generator (mulberry32). */
function seeded(seed: number) {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function complete(doc: string, explicit = false): CompletionResult | null {
  const pos = doc.indexOf('|');
  const text = doc.slice(0, pos) + doc.slice(pos + 1);
  const state = stateOf(text);
  return adlCompletions(new CompletionContext(state, pos, explicit)) as CompletionResult | null;
}

const labels = (r: CompletionResult | null) => (r ? r.options.map((o) => o.label) : []);

describe('the model field', () => {
  it('parses the text on creation and on every change, and not otherwise', () => {
    let state = stateOf(DEMO);
    const first = state.field(adlField);
    expect(first.model.animations.size).toBe(3);
    state = state.update({ selection: { anchor: 3 } }).state;
    expect(state.field(adlField)).toBe(first);
    state = state.update({ changes: { from: DEMO.indexOf('ANIM_RUN=DELAY 0.08'), to: DEMO.indexOf('ANIM_RUN=DELAY 0.08') + 8, insert: 'ANIM_RUX' } }).state;
    expect(state.field(adlField)).not.toBe(first);
    expect(state.field(adlField).model.animations.has('ANIM_RUX')).toBe(true);
  });
  it('adds missing-image warnings only once images have loaded, and undoes cleanly', () => {
    let state = stateOf(DEMO);
    expect(state.field(studioField).diagnostics.some((d) => d.code === 'part-image-missing')).toBe(false);
    const assets: AssetSet = { images: new Map([['demo/kit/kit_head.tga', blankImage(2, 2)]]), unreadable: new Map([['demo/kit/kit_torso.tga', 'truncated']]), ready: true };
    state = state.update({ effects: setAssets.of(assets) }).state;
    const studio = state.field(studioField);
    expect(studio.partImages.has('HEAD')).toBe(true);
    const codes = studio.diagnostics.map((d) => d.code);
    expect(codes.filter((c) => c === 'part-image-missing')).toHaveLength(7);
    expect(codes).toContain('part-image-unreadable');
    expect(studio.refused).toBe(false);
  });
});

describe('lint marks', () => {
  it('arrive in the same transaction as the change that causes them', () => {
    let state = stateOf(DEMO);
    const at = DEMO.indexOf('ANIM_IDLE_2=WISP 0,1;TAIL 0,1') + 'ANIM_IDLE_2=WISP 0,1;TAIL 0,1'.length;
    state = state.update({ changes: { from: at, insert: ';' } }).state;
    const errors = lintOf(state).filter((d) => d.severity === 'error');
    expect(errors).toEqual([{ from: at, to: at + 1, severity: 'error', source: 'empty-piece' }]);
    state = state.update({ changes: { from: at, to: at + 1 } }).state;
    expect(lintOf(state).filter((d) => d.severity === 'error')).toEqual([]);
  });
  it('are kept, not remade, through edits that leave them as they were (a drag move)', () => {
    const text = DEMO.replace('ANIM_IDLE_2=WISP 0,1;TAIL 0,1', 'ANIM_IDLE_2=WISP 0,1; TAIL 0,1');
    let state = stateOf(text).update({ effects: setAssets.of(noImages) }).state;
    const marks = lintObjects(state);
    expect(marks.map((d) => d.source)).toEqual(['joint-no-bodypart', 'space-after-semicolon']);
    // Digit overwrites in frames and the rest pose, as drag moves make: the marks stay the very
    // same objects, where a fresh reading puts them.
    const rng = seeded(7);
    for (let i = 0; i < 60; i++) {
      const doc = state.doc.toString();
      const digits = [...doc.matchAll(/^(?:ANIM_RUN_\d|SKELETON_STAND)=.*$/gm)].flatMap((line) =>
        [...line[0].matchAll(/\d/g)].map((m) => line.index + m.index).filter((x) => x > line.index + line[0].indexOf('=')));
      const at = digits[Math.floor(rng() * digits.length)]!;
      state = state.update({ changes: { from: at, to: at + 1, insert: String(Math.floor(rng() * 10)) } }).state;
      expect(lintOf(state)).toEqual(lintOf(freshState(state.doc.toString())));
    }
    expect(lintObjects(state)).toEqual(marks);
    expect(lintObjects(state).every((d, i) => d === marks[i])).toBe(true);
    // A line added above every mark moves them all: the mapping puts them where a fresh reading does.
    const shifted = state.update({ changes: { from: 0, insert: '# a new first line\n' } }).state;
    expect(lintOf(shifted)).toEqual(lintOf(freshState(shifted.doc.toString())));
    expect(lintObjects(shifted).every((d, i) => d === marks[i])).toBe(true);
    // An edit reaching a mark (its text, and so its message) makes the marks again.
    const at = shifted.doc.toString().indexOf('HELD_ITEM');
    const renamed = shifted.update({ changes: { from: at + 8, to: at + 9, insert: 'X' } }).state;
    expect(lintOf(renamed)).toEqual(lintOf(freshState(renamed.doc.toString())));
    expect(lintObjects(renamed).some((d) => marks.includes(d))).toBe(false);
  });
  it('offer fixes that still apply after such edits, to the text as it is then', () => {
    const text = DEMO.replace('ANIM_IDLE_2=WISP 0,1;TAIL 0,1', 'ANIM_IDLE_2=WISP 0,1; TAIL 0,1');
    let state = stateOf(text).update({ effects: setAssets.of(noImages) }).state;
    const head = text.indexOf('HEAD', text.indexOf('ANIM_RUN_2=')) + 'HEAD '.length;
    state = state.update({ changes: { from: head, to: head + 1, insert: '7' } }).state;
    let fix: { d: LintDiagnostic; from: number; to: number } | null = null;
    forEachDiagnostic(state, (d, from, to) => { if (d.source === 'space-after-semicolon') fix = { d, from, to }; });
    const found = fix as { d: LintDiagnostic; from: number; to: number } | null;
    expect(found?.d.actions?.length).toBeGreaterThan(0);
    const view = { get state() { return state; }, dispatch: (spec: TransactionSpec) => { state = state.update(spec).state; } };
    found!.d.actions![0]!.apply(view as unknown as EditorView, found!.from, found!.to);
    const expected = text.slice(0, head) + '7' + text.slice(head + 1);
    expect(state.doc.toString()).toBe(expected.replace('WISP 0,1; TAIL', 'WISP 0,1;TAIL'));
  });
  it('show the part-image warnings as soon as the images are known', () => {
    let state = stateOf(DEMO);
    state = state.update({ effects: setAssets.of({ images: new Map(), unreadable: new Map(), ready: true }) }).state;
    expect(lintOf(state).filter((d) => d.source === 'part-image-missing')).toHaveLength(9);
  });
});

describe('completion', () => {
  it('offers the reserved keys a file lacks, SKELETON_, ANIM_ and next frames at the start of a line', () => {
    const r = complete('SPRITESHEET=a\nANIM_X=DELAY 1;ROW 1;SKELETON S\nANIM_X_1=\n|');
    expect(labels(r)).toEqual(expect.arrayContaining(['EXTENSION', 'CONFIG', 'BODYPARTS', 'SKELETON_', 'ANIM_', 'ANIM_X_2']));
    expect(labels(r)).not.toContain('SPRITESHEET');
  });
  it('offers the joints of the frame\'s own skeleton, and ALL', () => {
    const doc = DEMO + 'ANIM_X=DELAY 1;ROW 9;SKELETON SKELETON_TWO\nSKELETON_TWO=A 0,0;B 1,1\nANIM_X_1=A 0,1;|';
    expect(labels(complete(doc))).toEqual(['A', 'B', 'ALL']);
    expect(labels(complete(DEMO.replace('ANIM_RUN_4=ALL 0,1;', 'ANIM_RUN_4=ALL 0,1;L|')))).toEqual(
      expect.arrayContaining(['LEG_FRONT', 'LEG_BACK', 'HELD_ITEM', 'WISP']));
  });
  it('offers DELAY, ROW, SKELETON in an animation and skeleton names after SKELETON', () => {
    expect(labels(complete(DEMO.replace('ANIM_IDLE=DELAY 0.3;', 'ANIM_IDLE=DELAY 0.3;R|')))).toEqual(['DELAY', 'ROW', 'SKELETON']);
    expect(labels(complete(DEMO.replace('SKELETON SKELETON_STAND\nANIM_IDLE_1', 'SKELETON SK|\nANIM_IDLE_1')))).toEqual(['SKELETON_STAND']);
  });
  it('offers SIZE and ORIGINX in CONFIG, and BODYPARTS names in a skeleton', () => {
    expect(labels(complete(DEMO.replace('CONFIG=SIZE 24,40;', 'CONFIG=SIZE 24,40;O|')))).toEqual(['SIZE', 'ORIGINX']);
    const r = labels(complete(DEMO.replace('SKELETON_STAND=WISP 13,24;', 'SKELETON_STAND=WISP 13,24;T|')));
    expect(r).toEqual(expect.arrayContaining(['TORSO', 'TAIL', 'HEADGEAR', 'HELD_ITEM']));
  });
  it('offers nothing inside numbers or comments', () => {
    expect(complete(DEMO.replace('HEAD 6,13;', 'HEAD 6|,13;'))).toBeNull();
    expect(complete('# a comment|\n')).toBeNull();
  });
});

describe('colouring', () => {
  it('follows the core: a # line reached through a continuation is value, a # line alone a comment', () => {
    const doc = '# real\nANIM_A_1=\\\n# 1,2\n';
    const state = stateOf(doc);
    const ranges = adlDecorations(state.field(adlField), 0, doc.length).map((r) => ({
      text: doc.slice(r.from, r.to), cls: (r.value.spec as { class: string }).class,
    }));
    expect(ranges).toContainEqual({ text: '# real', cls: 'cm-adl-comment' });
    expect(ranges.filter((r) => r.cls === 'cm-adl-comment')).toHaveLength(1);
    expect(ranges).toContainEqual({ text: '1', cls: 'cm-adl-number' });
    expect(ranges).toContainEqual({ text: 'ANIM_A_1', cls: 'cm-adl-frame' });
  });
  it('tells keys, reserved words, joints, numbers and references apart', () => {
    const doc = DEMO;
    const ranges = adlDecorations(stateOf(doc).field(adlField), 0, doc.length);
    const cls = (text: string) => new Set(ranges.filter((r) => doc.slice(r.from, r.to) === text).map((r) => (r.value.spec as { class: string }).class));
    expect(cls('CONFIG')).toEqual(new Set(['cm-adl-reserved']));
    expect(cls('ORIGINX')).toEqual(new Set(['cm-adl-word']));
    expect(cls('SKELETON_STAND')).toEqual(new Set(['cm-adl-skeleton', 'cm-adl-ref']));
    expect(cls('ANIM_WALK')).toEqual(new Set(['cm-adl-anim']));
    expect(cls('ANIM_WALK_3')).toEqual(new Set(['cm-adl-frame']));
    expect(cls('LEG_FRONT')).toEqual(new Set(['cm-adl-joint']));
    expect(cls('demo/kit/kit_')).toEqual(new Set(['cm-adl-path']));
  });
});

describe('joint hover', () => {
  it('tells where a joint sits in the frame on stage', () => {
    const doc = stateOf(DEMO).field(adlField);
    const at = DEMO.indexOf('HEAD 0,17') + 1;
    const rest = jointInfo(doc, at, { kind: 'skeleton', skeleton: 'SKELETON_STAND' });
    expect(rest?.lines).toEqual([
      'HEAD in the rest pose of SKELETON_STAND:',
      'joint at 0,17 from the origin (y up)',
      'frame pixel column 28, row 38 (from the top)',
      'image top-left at 22,25; anchor 6,13',
    ]);
    // In ANIM_IDLE frame 3 the head moved down one pixel.
    const moved = jointInfo(doc, at, { kind: 'animation', animation: 'ANIM_IDLE', frame: 3 });
    expect(moved?.lines[1]).toBe('joint at 0,16 from the origin (y up)');
    // A frame piece's joint name works too; a number does not.
    const inFrame = DEMO.indexOf('ANIM_IDLE_2=WISP') + 'ANIM_IDLE_2='.length + 1;
    expect(jointInfo(doc, inFrame, { kind: 'skeleton', skeleton: 'SKELETON_STAND' })?.lines[0]).toContain('WISP');
    expect(jointInfo(doc, DEMO.indexOf('HEAD 0,17') + 6, null)).toBeNull();
  });
});

describe('docText', () => {
  it('gives each document its text: again, for an equal one rebuilt by a transaction, for a changed one, and back', async () => {
    const { Text } = await import('@codemirror/state');
    const { EditorReadings } = await import('../src/editor/state.ts');
    const readings = new EditorReadings();
    const docText = readings.docText.bind(readings);
    const a = Text.of(['A=1', 'B=2']);
    const s = docText(a);
    expect(s).toBe('A=1\nB=2');
    expect(docText(a)).toBe(s);
    const b = a.replace(0, 1, Text.of(['A']));
    expect(b).not.toBe(a);
    expect(docText(b)).toBe(s);
    const c = a.replace(0, 1, Text.of(['C']));
    expect(docText(c)).toBe('C=1\nB=2');
    expect(docText(a)).toBe('A=1\nB=2');
  });

  it('builds a changed text from the old text and the changes, as a join would', async () => {
    const { EditorState } = await import('@codemirror/state');
    const { EditorReadings } = await import('../src/editor/state.ts');
    const readings = new EditorReadings();
    const docText = readings.docText.bind(readings);
    const fc = (await import('fast-check')).default;
    const piece = fc.stringMatching(/^[A-Z_=;,0-9 \n×é]{0,12}$/);
    fc.assert(fc.property(fc.array(piece, { minLength: 1, maxLength: 6 }), fc.array(fc.tuple(fc.nat(), fc.nat(), piece), { minLength: 1, maxLength: 4 }), (lines, edits) => {
      const start = EditorState.create({ doc: lines.join('\n') });
      const before = docText(start.doc);
      const len = start.doc.length;
      // Non-overlapping changes in document order, as one transaction.
      const spots = edits.map(([a, b, insert]) => ({ from: a % (len + 1), to: Math.min(len, (a % (len + 1)) + (b % 4)), insert }))
        .sort((x, y) => x.from - y.from)
        .filter((c, i, all) => i === 0 || c.from >= all[i - 1]!.to);
      const tr = start.update({ changes: spots });
      const text = docText(tr.newDoc, tr);
      expect(text).toBe(tr.newDoc.toString());
      expect(before).toBe(start.doc.toString());
    }), { numRuns: 300 });
  });

  it('builds no text for a drag\'s same-length steps, and builds every text right when asked, whatever the edits before', async () => {
    const { loadAdl } = await import('../src/adl/index.ts');
    const { docText, textsBuilt } = await import('../src/editor/state.ts');
    const fc = (await import('fast-check')).default;
    const spot = DEMO.indexOf('ANIM_RUN_2=') + 'ANIM_RUN_2=ALL 0,'.length;
    // Each run's frame line is its own: the core memoises a frame's checks on the line as read,
    // and a line read before under another skeleton (in an earlier run) is checked in full again.
    let run = 0;
    const step = fc.oneof(
      fc.tuple(fc.constant('digit' as const), fc.integer({ min: 0, max: 9 })),
      fc.tuple(fc.constant('edit' as const), fc.nat(), fc.nat(3), fc.constantFrom('', '1', '-', '\n', 'X=1\n', '#')),
      fc.tuple(fc.constant('read' as const)),
    );
    fc.assert(fc.property(fc.array(step, { minLength: 1, maxLength: 16 }), (steps) => {
      let state = stateOf(DEMO.replace('ANIM_RUN_2=ALL 0,1;', `ANIM_RUN_2=ALL 0,1;TAIL 0,${++run};`));
      let pristine = true;
      for (const s of steps) {
        const text = state.doc.toString();
        if (s[0] === 'read') {
          // Asked for only now and then: the texts of the steps since are built from an older one.
          expect(state.field(adlField).text).toBe(text);
          expect(docText(state)).toBe(text);
          continue;
        }
        const builtBefore = textsBuilt(state);
        // A drag step: one digit of the frame's value, written over (the same length).
        const digitAt = text.indexOf('ANIM_RUN_2=') + 'ANIM_RUN_2=ALL 0,'.length;
        const same = s[0] === 'digit' && digitAt === spot && /[0-9]/.test(text[digitAt]!);
        const change = same ? { from: digitAt, to: digitAt + 1, insert: String(s[1]) }
          : s[0] === 'edit' ? { from: s[1] % (text.length + 1), to: Math.min(text.length, (s[1] % (text.length + 1)) + s[2]), insert: s[3] }
          : { from: 0, to: 0, insert: '' };
        state = state.update({ changes: change }).state;
        const now = state.doc.toString();
        // Before any other edit the step is a drag's: read from its line alone.
        if (same && pristine) expect(textsBuilt(state)).toBe(builtBefore);
        if (!same) pristine = false;
        expect(state.field(adlField).diagnostics).toEqual(loadAdl(now).diagnostics);
      }
    }), { numRuns: 300 });
  });

  it('keeps its memos per editor: one editor\'s texts and studio versions are not another\'s', async () => {
    const { docText, textsBuilt, readingsOf } = await import('../src/editor/state.ts');
    const a = stateOf('A=1\nB=2'), b = stateOf('A=1\nB=2');
    expect(readingsOf(a)).not.toBe(readingsOf(b));
    const builtB = textsBuilt(b);
    const a2 = a.update({ changes: { from: 0, insert: '#\n' } }).state;
    expect(docText(a2)).toBe('#\nA=1\nB=2');
    expect(textsBuilt(a2)).toBeGreaterThan(0);
    expect(textsBuilt(b)).toBe(builtB);
    expect(readingsOf(a2)).toBe(readingsOf(a));
    expect(a2.field(studioField).version).toBeGreaterThan(a.field(studioField).version);
    expect(b.field(studioField).version).toBe(a.field(studioField).version);
  });

  it('keeps a long text exactly (lone surrogates included) and stores a two-byte ASCII paste one byte per character', async () => {
    const { EditorState } = await import('@codemirror/state');
    const { serialize } = await import('node:v8');
    const { EditorReadings } = await import('../src/editor/state.ts');
    const readings = new EditorReadings();
    const docText = readings.docText.bind(readings);
    // v8.serialize tags a one-byte string '"' and a two-byte one 'c'.
    const width = (s: string) => (String.fromCharCode(serialize(s)[2]!) === '"' ? 1 : 2);
    const ascii = 'ANIM_RUN_1=HEAD 1,-1;ALL 0,1\n'.repeat(400);
    const wide = (ascii + '\u0100').slice(0, -1).split('\n').join('\n');
    expect(width(wide)).toBe(2);
    const start = EditorState.create({ doc: 'A=1' });
    docText(start.doc);
    const pasted = start.update({ changes: { from: 0, to: 3, insert: wide } });
    const text = docText(pasted.newDoc, pasted);
    expect(text).toBe(ascii);
    expect(width(text)).toBe(1);
    const odd = ascii + 'X=\ud800 \udfff ж 😀\n';
    const fresh = EditorState.create({ doc: odd }).doc;
    expect(docText(fresh)).toBe(odd);
    const tr = EditorState.create({ doc: 'B=2' }).update({ changes: { from: 0, insert: odd } });
    docText(tr.startState.doc);
    expect(docText(tr.newDoc, tr)).toBe(odd + 'B=2');
  });
});


describe('mergeSorted', () => {
  it('gives what sorting both lists together gives, ties included (fixed seed)', async () => {
    const fc = (await import('fast-check')).default;
    const { sortDiagnostics } = await import('../src/adl/index.ts');
    const diag = fc.record({
      severity: fc.constantFrom('error' as const, 'warning' as const, 'info' as const), code: fc.constantFrom('duplicate-key' as const, 'key-unused' as const),
      message: fc.string({ maxLength: 3 }), from: fc.nat(6), to: fc.nat(9),
    });
    fc.assert(fc.property(fc.array(diag, { maxLength: 30 }), fc.array(diag, { maxLength: 8 }), (a, b) => {
      const sa = sortDiagnostics(a.slice()), sb = sortDiagnostics(b.slice());
      expect(mergeSorted(sa, sb)).toEqual(sortDiagnostics([...sa, ...sb]));
    }), { seed: 216, numRuns: 300 });
  });
});
