// loadAdl(text, previous) must be observably the same as loadAdl(text), whatever the previous
// document was: random texts (valid, damaged, token soup, our test characters) under random edits.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  countDiagnostics, diagnosticCounts, diagnosticsHead, editAdl, inspectModel, inspectProperties, layoutFrame, listViews, loadAdl,
  type AdlDocument, type Piece, type PropEntry, type Span, type TextMap,
} from '../src/adl/index.ts';
import { commonPrefix, commonSuffix } from '../src/adl/text/reparse.ts';
import { EditedDocument } from '../src/adl/model/value-update.ts';
import { MovedDiagnostics } from '../src/adl/index.ts';
import { VALID, character, characterNames } from './support/adl.ts';
import { bigAdl, genModel, renderAdl } from './support/gen.ts';

// A fixed number of runs (with the suite's fixed seed, tests/support/fixed-seed.ts), the same on any machine.
const RUNS = 100;

const sp = (s: Span | null) => (s ? [s.from, s.to] : null);

function mapOf(m: TextMap, length: number) {
  const out: number[] = [];
  for (let i = -1; i <= length; i++) out.push(m.start(i), m.end(i));
  return out;
}

function piece(p: Piece) {
  return [p.text, p.from, p.to, sp(p.span), sp(p.mark), p.name, sp(p.nameSpan), p.kind, p.input, sp(p.inputSpan),
    p.x, p.y, sp(p.xSpan), sp(p.ySpan), p.num, sp(p.restSpan)];
}

function entry(e: PropEntry) {
  return [e.index, e.key, e.value, sp(e.keySpan), sp(e.valueSpan), sp(e.span), mapOf(e.keyMap, e.key.length), mapOf(e.valueMap, e.value.length)];
}

/** Windows of a text of this length: all of it, a third, a point, the end. */
function windows(length: number): [number, number][] {
  const third = Math.floor(length / 3);
  return [[0, length], [third, 2 * third], [third, third], [length, length]];
}

/** Everything the editor, the stage and the CLI read from a document, as plain data. */
function snapshot(doc: AdlDocument) {
  const { props, model: m } = doc;
  const indexOf = (e: PropEntry) => {
    // Entries the model points at are the document's own (the editor compares them by identity).
    if (props.entries[e.index] !== e) throw new Error(`entry ${e.key} is not the document's`);
    return e.index;
  };
  const pieceIn = (p: Piece, e: PropEntry) => {
    const keyed = m.table.get(e.key.toUpperCase());
    if (keyed && keyed.entry === e && !keyed.pieces.includes(p)) throw new Error(`piece ${p.text} is not its entry's`);
    return piece(p);
  };
  return {
    text: doc.text,
    refused: doc.refused,
    diagnostics: doc.diagnostics.map((d) => ({ ...d })),
    entries: props.entries.map(entry),
    map: [...props.map].map(([k, e]) => [k, indexOf(e)]),
    comments: props.comments.map(sp),
    // The comments in a window, found without listing them all, are those the list holds there.
    commentsIn: windows(doc.text.length).map(([a, b]) => {
      const found = props.commentsIn(a, b).map(sp), listed = props.comments.filter((c) => c.to >= a && c.from <= b).map(sp);
      if (JSON.stringify(found) !== JSON.stringify(listed)) throw new Error(`commentsIn(${a}, ${b}) gave ${JSON.stringify(found)}, the list ${JSON.stringify(listed)}`);
      return found;
    }),
    commentCount: props.commentCount === props.comments.length ? props.commentCount : 'commentCount differs from the list',
    errors: props.errors.map((e) => [e.code, e.message, sp(e.span)]),
    inspect: inspectModel(doc),
    properties: inspectProperties(doc),
    model: [m.spritesheet, m.extension, m.sizeW, m.sizeH, m.originX, m.frameWidth, m.frameHeight, m.rows, m.cols],
    table: [...m.table].map(([k, t]) => [k, t.key, indexOf(t.entry), t.pieces.map(piece)]),
    // Lookups agree with iteration (the table may be layered over the previous one's).
    tableLookups: [...m.table].every(([k, t]) => m.table.get(k) === t && m.table.has(k)) && m.table.size === [...m.table.keys()].length,
    parts: m.parts.map((p) => [p.name, p.anchorX, p.anchorY, p.file, piece(p.piece)]),
    partByName: [...m.partByName].map(([k, p]) => [k, m.parts.indexOf(p)]),
    skeletons: [...m.skeletons].map(([k, s]) => [k, s.name, indexOf(s.entry), s.used,
      s.joints.map((j) => [j.name, j.x, j.y, pieceIn(j.piece, s.entry)])]),
    animations: [...m.animations].map(([k, a]) => [k, a.name, indexOf(a.entry), a.delay, a.row, a.skeleton, a.frameCount,
      [...a.frames].map(([n, f]) => [n, f.key, f.number, indexOf(f.entry), f.moves.map((mv) => [mv.joint, mv.dx, mv.dy, pieceIn(mv.piece, f.entry)])])]),
    layouts: listViews(m).slice(0, 40).map((v) => {
      const l = layoutFrame(m, v);
      return l && [l.frameWidth, l.frameHeight, l.originX, l.joints.map((j) => [j.joint, j.x, j.y, j.col, j.row, j.part?.name, j.left, j.top])];
    }),
  };
}

// Edits: what an artist types, and what breaks the line structure (continuations, comments, line ends).
const INSERTS = [
  '\\', '\\\\', '\n', '\r\n', '\r', ';', ';;', '#', '!', ' ', '  ', '\t', '\f', '=', ':', ',', '_', '0', '1', '-', '7,',
  'A', 'x', 'é', '\ufeff', '\\u0041', '\\u00', '\\u', '\\\n', '\\\r\n', '\\\n  ', ' \\\n', 'HEAD 1,2', ';ALL 0,1', 'SKELETON ',
  'ANIM_', '_2', 'DELAY 0.1;', 'ROW 1;',
];
const LINES = [
  'ANIM_IDLE_3=HEAD 0,1', '# note', '! note\\', 'SKELETON_STAND=HEAD 0,32;TORSO 0,22', 'anim_idle_1=', 'ANIM_IDLE_0=',
  'ANIM_WALK=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_WALK_2=ALL 1,1', 'BODYPARTS=HEAD 1,1', 'CONFIG=SIZE 4,5;ORIGINX 2',
  '\\', '   ', '', 'X_12=', 'S_2ND=1', 'KEY=a;\\', '  #a\\',
];
const LINE_ENDS = ['\n', '\r\n', '\r'];

type Edit = { at: number; del: number; kind: number; token: string; from: number };
const edit: fc.Arbitrary<Edit> = fc.record({
  at: fc.nat(),
  del: fc.oneof(fc.constant(0), fc.nat(3), fc.nat(40)),
  kind: fc.nat(9),
  token: fc.oneof(fc.constantFrom(...INSERTS), fc.tuple(fc.constantFrom(...LINES), fc.constantFrom(...LINE_ENDS)).map(([l, e]) => l + e)),
  from: fc.nat(),
});

function apply(t: string, e: Edit): string {
  const i = e.at % (t.length + 1);
  const del = Math.min(e.del, t.length - i);
  if (e.kind === 0) {
    // Move a piece of the text elsewhere: whole lines change places, keys repeat.
    const j = e.from % (t.length + 1);
    return t.slice(0, i) + t.slice(j, j + e.del) + t.slice(i);
  }
  if (e.kind === 1) {
    // Delete the line around i.
    const a = Math.max(t.lastIndexOf('\n', i - 1) + 1, 0);
    const b = t.indexOf('\n', i);
    return t.slice(0, a) + (b < 0 ? '' : t.slice(b + 1));
  }
  if (e.kind <= 4) return t.slice(0, i) + t.slice(i + Math.min(del, 3));
  return t.slice(0, i) + e.token + t.slice(i + (e.kind <= 6 ? 0 : del));
}

/**
 * editAdl for the edit that turned `before` into `after`, its range widened by up to `wl` and `wr`
 * unchanged characters (an editor's change need not be the smallest). `built` counts the times
 * the whole text was asked for.
 */
function viaEdit(prev: AdlDocument, before: string, after: string, wl = 0, wr = 0, built = { n: 0 }): AdlDocument {
  const p = commonPrefix(before, after);
  const s = commonSuffix(before, after, Math.min(before.length, after.length) - p);
  const from = p - Math.min(wl, p);
  const to = before.length - s + Math.min(wr, s);
  const source = { length: after.length, slice: (a: number, b: number) => after.slice(a, b) };
  return editAdl(prev, from, to, after.length - before.length + (to - from), source, () => {
    built.n++;
    return after;
  });
}

/** Loads each text with and without the previous document and compares what comes out. */
function checkChain(start: string, edits: Edit[], peek: boolean[]) {
  let prev = loadAdl(start);
  let prevEdited = prev;
  const first = peek[0] ? snapshot(prev) : null;
  const firstDoc = prev;
  let text = start;
  edits.forEach((e, k) => {
    const before = text;
    text = apply(text, e);
    // The same step told as an edit of the text, chained on documents made that way.
    const edited = viaEdit(prevEdited, before, text, e.at % 4, e.from % 4);
    const incremental = loadAdl(text, prev);
    // Sometimes read the fresh result first, sometimes the incremental one: lazy parts must not care.
    const fresh = loadAdl(text);
    if (peek[k + 1]) expect(snapshot(incremental)).toEqual(snapshot(fresh));
    else {
      const b = snapshot(fresh);
      expect(snapshot(incremental)).toEqual(b);
    }
    expect(snapshot(edited)).toEqual(snapshot(fresh));
    prev = incremental;
    prevEdited = edited;
  });
  // The documents reused along the way are unchanged.
  if (first) expect(snapshot(firstDoc)).toEqual(first);
}

const TOKENS = [
  'SPRITESHEET', 'EXTENSION', 'CONFIG', 'BODYPARTS', 'SKELETON', 'SKELETON_STAND', 'ANIM_RUN', 'ANIM_RUN_1', 'ANIM_RUN_2',
  'anim_run_3', 'ANIM_X_0', 'ANIM_RUN2_1', 'WALK_1', '_2ND', 'DELAY', 'ROW', 'SIZE', 'ORIGINX', 'ALL', 'HEAD', 'HELD_ITEM',
  '=', ':', ';', ' ', '  ', '\t', '\\', '\\\n', '\\\r\n', '\\u', '\\u0041', '\n', '\r', '\r\n', '0', '1', '-7', '48', '0.15',
  '.5', '2147483648', ',', '.', '#', '!', '_', '\ufeff', 'é',
];
const header = 'SPRITESHEET=a/\nEXTENSION=.tga\nCONFIG=SIZE 48,56;ORIGINX 29\nBODYPARTS=HEAD 1,1;TORSO 2,2\nSKELETON_STAND=HEAD 0,3;TORSO 1,1\n';
const soup = fc.array(fc.constantFrom(...TOKENS), { maxLength: 100 }).map((ts) => header + ts.join(''));
const valid = fc.tuple(genModel, fc.integer()).map(([m, seed]) => renderAdl(m, seed));
const damaged = fc.tuple(valid, fc.array(edit, { maxLength: 4 })).map(([t, es]) => es.reduce(apply, t));
const edits = fc.array(edit, { minLength: 1, maxLength: 4 });
const peeks = fc.array(fc.boolean(), { minLength: 5, maxLength: 5 });
const options = { numRuns: RUNS };

describe('loadAdl(text, previous) is loadAdl(text)', () => {
  it('on valid generated files under random edits', () => {
    fc.assert(fc.property(valid, edits, peeks, checkChain), options);
  });

  it('on damaged files under random edits', () => {
    fc.assert(fc.property(damaged, edits, peeks, checkChain), options);
  });

  it('on token soup under random edits', () => {
    fc.assert(fc.property(soup, edits, peeks, checkChain), options);
  });

  it('on our test characters and a regular file under random edits', () => {
    const starts = [...characterNames().map(character), VALID, bigAdl(3, 4, 5)];
    fc.assert(fc.property(fc.constantFrom(...starts), edits, peeks, checkChain), options);
  });

  it('on the same text, and from an unrelated previous document', () => {
    fc.assert(fc.property(valid, soup, (a, b) => {
      const doc = loadAdl(a);
      expect(loadAdl(a, doc)).toBe(doc);
      expect(snapshot(loadAdl(b, doc))).toEqual(snapshot(loadAdl(b)));
      expect(snapshot(loadAdl('', doc))).toEqual(snapshot(loadAdl('')));
      expect(snapshot(loadAdl(a, loadAdl('')))).toEqual(snapshot(loadAdl(a)));
    }), { numRuns: 60 });
  });
});

// Same-length edits inside frame values: a drag step, a nudge, a digit typed over. These take the
// frame-only path (src/adl/model/value-update.ts) when nothing else can be touched; either way the result
// must be a fresh load's.
type Overwrite = { frame: number; at: number; chars: string };
const OVERWRITE_CHARS = ['0', '1', '7', '9', '-', ',', ';', ' ', 'A', 'x', '#', '=', ':', '\\', 'é', '\t'];
const overwrite: fc.Arbitrary<Overwrite> = fc.record({
  frame: fc.nat(),
  at: fc.nat(),
  chars: fc.array(fc.constantFrom(...OVERWRITE_CHARS), { minLength: 1, maxLength: 3 }).map((cs) => cs.join('')),
});

/** Overwrites characters inside the value of one frame line (ANIM_X_N=…), or of a skeleton's, keeping the length. */
function overwriteFrame(t: string, w: Overwrite, lineRe = /^ANIM_[A-Z]+_[0-9]+=([^\r\n]+)$/gm): string {
  const lines = [...t.matchAll(lineRe)];
  if (lines.length === 0) return t;
  const line = lines[w.frame % lines.length]!;
  const valueFrom = line.index! + line[0].length - line[1]!.length;
  const len = Math.min(w.chars.length, line[1]!.length);
  const i = valueFrom + (w.at % (line[1]!.length - len + 1));
  return t.slice(0, i) + w.chars.slice(0, len) + t.slice(i + len);
}

const SKELETON_LINE = /^SKELETON[A-Z_]*=([^\r\n]+)$/gim;

/** A rest-pose drag step: one digit of a skeleton's numbers becomes another. */
type Digit = { line: number; at: number; to: number };
const digit: fc.Arbitrary<Digit> = fc.record({ line: fc.nat(), at: fc.nat(), to: fc.integer({ min: 0, max: 9 }) });

function overwriteDigit(t: string, d: Digit): string {
  const lines = [...t.matchAll(SKELETON_LINE)];
  if (lines.length === 0) return t;
  const line = lines[d.line % lines.length]!;
  const valueFrom = line.index! + line[0].length - line[1]!.length;
  const digits = [...line[1]!.matchAll(/[0-9]/g)].map((m) => valueFrom + m.index!);
  if (digits.length === 0) return t;
  const i = digits[d.at % digits.length]!;
  return t.slice(0, i) + String(d.to) + t.slice(i + 1);
}

function checkOverwrites(start: string, steps: (Overwrite | Digit | Edit)[]) {
  let prev = loadAdl(start);
  let prevEdited = prev;
  let text = start;
  for (const step of steps) {
    const before = text;
    // Overwrites land in a frame, or (one in three) in a skeleton: the rest pose's drag.
    text = 'chars' in step ? overwriteFrame(text, step, step.frame % 3 === 2 ? SKELETON_LINE : undefined)
      : 'to' in step ? overwriteDigit(text, step) : apply(text, step);
    const incremental = loadAdl(text, prev);
    const edited = viaEdit(prevEdited, before, text, 'at' in step ? step.at % 3 : 0, 'line' in step ? step.line % 3 : 1);
    const fresh = snapshot(loadAdl(text));
    expect(snapshot(incremental)).toEqual(fresh);
    expect(snapshot(edited)).toEqual(fresh);
    prev = incremental;
    prevEdited = edited;
  }
}

describe('loadAdl(text, previous) after same-length edits of frame and skeleton values', () => {
  const steps = fc.array(fc.oneof({ weight: 4, arbitrary: overwrite }, { weight: 2, arbitrary: digit }, { weight: 1, arbitrary: edit }), { minLength: 1, maxLength: 6 });

  it('is loadAdl(text): valid generated files, our test characters, damaged files', () => {
    const starts = [...characterNames().map(character), VALID, bigAdl(3, 4, 5)];
    fc.assert(fc.property(fc.oneof(valid, fc.constantFrom(...starts), damaged), steps, checkOverwrites), options);
  });

  it('reads only that frame again when a digit changes (the model shares everything else)', () => {
    const text = bigAdl(40, 24, 20);
    const doc = loadAdl(text);
    const at = text.indexOf('ANIM_T_5=');
    const digit = text.slice(at).search(/[0-9],/) + at;
    const edited = text.slice(0, digit) + (text[digit] === '3' ? '4' : '3') + text.slice(digit + 1);
    const next = loadAdl(edited, doc);
    expect(next.model.skeletons).toBe(doc.model.skeletons);
    expect(next.model.parts).toBe(doc.model.parts);
    expect(next.model.animations.get('ANIM_S')).toBe(doc.model.animations.get('ANIM_S'));
    expect(next.model.animations.get('ANIM_T')).not.toBe(doc.model.animations.get('ANIM_T'));
    expect(snapshot(next)).toEqual(snapshot(loadAdl(edited)));
    // A change of length takes the whole model again.
    const longer = text.slice(0, digit) + '12' + text.slice(digit + 1);
    expect(loadAdl(longer, doc).model.skeletons).not.toBe(doc.model.skeletons);
  });

  it('reads only that skeleton again when one of its numbers changes (a rest-pose drag step)', () => {
    const text = bigAdl(40, 24, 20);
    const doc = loadAdl(text);
    const line = text.search(/^SKELETON[A-Z_]*=/m);
    const digit = text.slice(line).search(/[0-9],/) + line;
    const edited = text.slice(0, digit) + (text[digit] === '3' ? '4' : '3') + text.slice(digit + 1);
    const next = loadAdl(edited, doc);
    expect(next.model.animations).toBe(doc.model.animations);
    expect(next.model.parts).toBe(doc.model.parts);
    expect(next.diagnostics).toBe(doc.diagnostics);
    expect(next.model.skeletons).not.toBe(doc.model.skeletons);
    expect(snapshot(next)).toEqual(snapshot(loadAdl(edited)));
    // A joint renamed is read in full.
    const renamed = text.slice(0, line) + text.slice(line).replace(/=([A-Z])/, (_, c: string) => `=${c === 'Q' ? 'R' : 'Q'}`);
    expect(loadAdl(renamed, doc).model.animations).not.toBe(doc.model.animations);
  });
});

describe('loadAdl(text, previous): what later loads keep of unchanged lines', () => {
  const text = bigAdl(40, 24, 20);
  /** The first frame of the first animation, before every edit below. */
  const firstFrame = (doc: AdlDocument) => [...doc.model.animations.values()][0]!.frames.get(1);
  /** A digit of frame 5 of ANIM_T made two digits: the length changes, so the whole model is read. */
  const longer = (t: string) => {
    const at = t.indexOf('ANIM_T_5=');
    const digit = t.slice(at).search(/[0-9],/) + at;
    return t.slice(0, digit) + '12' + t.slice(digit + 1);
  };

  it('keeps the frames before the edit, checked against the very same joint set, through a full reading', () => {
    const doc = loadAdl(text);
    const edited = longer(text);
    const next = loadAdl(edited, doc);
    expect(next.model.skeletons).not.toBe(doc.model.skeletons);
    expect(firstFrame(next)).toBeDefined();
    expect(firstFrame(next)).toBe(firstFrame(doc));
    expect(snapshot(next)).toEqual(snapshot(loadAdl(edited)));
  });

  it('keeps them after a rest-pose drag step too (the skeleton line changed, its joint names did not)', () => {
    const doc = loadAdl(text);
    const line = text.search(/^SKELETON[A-Z_]*=/m);
    const digit = text.slice(line).search(/[0-9],/) + line;
    const dragged = text.slice(0, digit) + (text[digit] === '3' ? '4' : '3') + text.slice(digit + 1);
    const step = loadAdl(dragged, doc);
    const edited = longer(dragged);
    const next = loadAdl(edited, step);
    expect(firstFrame(next)).toBe(firstFrame(doc));
    expect(snapshot(next)).toEqual(snapshot(loadAdl(edited)));
  });
});

describe('editAdl: an edit of a text held elsewhere', () => {
  it('never builds the whole text for drag steps in a frame and in a rest pose, which then reads as the edited text', () => {
    let text = bigAdl(40, 24, 20);
    let doc = loadAdl(text);
    const built = { n: 0 };
    const frame = text.indexOf('ANIM_T_5=');
    const skeleton = text.search(/^SKELETON[A-Z_]*=/m);
    // Steps on a digit of each, each from the document the last step made.
    for (const at of [frame, skeleton, frame, frame, skeleton]) {
      const digit = text.slice(at).search(/[0-9],/) + at;
      const next = text.slice(0, digit) + (text[digit] === '3' ? '4' : '3') + text.slice(digit + 1);
      doc = viaEdit(doc, text, next, 0, 0, built);
      text = next;
    }
    expect(built.n).toBe(0);
    expect(doc.text).toBe(text);
    expect(built.n).toBe(1);
    expect(snapshot(doc)).toEqual(snapshot(loadAdl(text)));
    // A step that changes the length reads the whole model, from the whole text.
    const longer = text.slice(0, frame + 12) + '12' + text.slice(frame + 13);
    expect(snapshot(viaEdit(doc, text, longer, 0, 0, built))).toEqual(snapshot(loadAdl(longer)));
    expect(built.n).toBe(2);
  });
});

describe('incremental reading', () => {
  it('finds the common prefix and suffix of long texts', () => {
    const base = bigAdl(2, 24, 20);
    fc.assert(fc.property(fc.nat(), fc.nat(), fc.string({ maxLength: 3 }), fc.nat(300), (a, d, ins, cut) => {
      const i = a % (base.length + 1);
      const other = base.slice(0, i) + ins + base.slice(Math.min(base.length, i + (d % 4)));
      const shorter = base.slice(cut);
      for (const [x, y] of [[base, other], [other, base], [base, shorter], [shorter, base]] as const) {
        let p = 0;
        while (p < Math.min(x.length, y.length) && x[p] === y[p]) p++;
        const max = Math.min(x.length, y.length) - p;
        let s = 0;
        while (s < max && x[x.length - 1 - s] === y[y.length - 1 - s]) s++;
        expect([commonPrefix(x, y), commonSuffix(x, y, max)]).toEqual([p, s]);
      }
    }), { numRuns: 200 });
  });

  it('reads again only the lines around a one-character edit', () => {
    const text = bigAdl(40, 24, 20);
    const doc = loadAdl(text);
    const middle = text.indexOf('ANIM_T_5=');
    const edited = text.slice(0, middle + 14) + '1' + text.slice(middle + 14);
    const next = loadAdl(edited, doc);
    const before = doc.props.entries, after = next.props.entries;
    const fresh = after.filter((e, i) => e.core !== before[i]!.core);
    expect(fresh.map((e) => e.key)).toEqual(['ANIM_T_5']);
    // Lines before the edit are the same objects; lines after it share their core, moved by one.
    expect(after[10]).toBe(before[10]);
    expect(after.at(-1)!.shift).toBe(1);
    expect(snapshot(next)).toEqual(snapshot(loadAdl(edited)));
  });
});

// Issue 21.6: edits that move entries without changing any (typing in a comment, blanks between
// lines, a key's spaces) take a path that re-reads the model from its table and moves the
// diagnostics; what comes out must be what a full read gives, and the path must be taken.
describe('editAdl: edits that only move entries', () => {
  const COMMENT_TOKENS = [' ', 'a', 'Z', '1', 'é', '#', '!', '=', ':', ';', '\t', '\\', '\\\\', 'x y', 'ANIM_RUN=', '\\u0041'];
  type Small = { line: number; at: number; kind: number; token: string; del: number };
  const small: fc.Arbitrary<Small> = fc.record({
    line: fc.nat(), at: fc.nat(), kind: fc.nat(3), token: fc.constantFrom(...COMMENT_TOKENS), del: fc.integer({ min: 1, max: 3 }),
  });
  /** Documents with comments, blank lines and repeated keys among their lines. */
  const withComments = fc.tuple(fc.oneof(valid, fc.constantFrom(VALID, bigAdl(3, 4, 5), ...characterNames().map(character))), fc.array(fc.tuple(fc.nat(), fc.constantFrom(
    '# a comment', '! another', '   # indented', '', '   ', '#', 'ANIM_RUN_2=HEAD 1,-1', 'SKELETON_STAND=HEAD 0,1',
  )), { maxLength: 12 })).map(([t, adds]) => {
    const lines = t.split('\n');
    for (const [at, l] of adds) lines.splice(at % (lines.length + 1), 0, l);
    return lines.join('\n');
  });

  /** One small edit of the line `line` (mod the count): inside a comment after its marker, blanks, or a key's characters. */
  function smallEdit(t: string, e: Small): { from: number; to: number; text: string } {
    const starts = [0];
    for (let i = 0; i < t.length; i++) if (t[i] === '\n') starts.push(i + 1);
    // Mostly comment and blank lines (the edits this path is for); any line for a replaced character.
    const quiet = starts.filter((a, i) => /^\s*([#!]|$)/.test(t.slice(a, i + 1 < starts.length ? starts[i + 1]! - 1 : t.length)));
    const pool = e.kind === 3 || quiet.length === 0 ? starts : quiet;
    const n = starts.indexOf(pool[e.line % pool.length]!);
    const a = starts[n]!, b = n + 1 < starts.length ? starts[n + 1]! - 1 : t.length;
    const line = t.slice(a, b);
    const marker = line.search(/[#!]/);
    const inComment = marker >= 0 && line.slice(0, marker).trim() === '';
    const lo = inComment ? a + marker + 1 : a;
    const at = lo + (e.at % (b - lo + 1));
    if (e.kind === 0) return { from: at, to: Math.min(b, at + e.del), text: '' };
    if (e.kind === 1) return { from: at, to: at, text: inComment ? e.token : ' ' };
    if (e.kind === 2) return { from: at, to: at, text: e.token };
    return { from: at, to: Math.min(b, at + 1), text: e.token };
  }

  it('read as a full read does, chained as the editor chains them (fixed seed)', () => {
    let moved = 0, total = 0;
    fc.assert(fc.property(withComments, fc.array(small, { minLength: 1, maxLength: 6 }), (start, steps) => {
      let text = start;
      let doc = loadAdl(text);
      for (const step of steps) {
        const { from, to, text: ins } = smallEdit(text, step);
        const next = text.slice(0, from) + ins + text.slice(to);
        const source = { length: next.length, slice: (x: number, y: number) => next.slice(x, y) };
        const removed = step.kind % 2 === 0 ? text.slice(from, to) : undefined;
        const edited = editAdl(doc, from, to, ins.length, source, () => next, removed);
        const fresh = loadAdl(next);
        expect(snapshot(edited)).toEqual(snapshot(fresh));
        if (ins.length !== to - from) {
          total++;
          if (edited instanceof EditedDocument) moved++;
        }
        doc = edited;
        text = next;
      }
    }), { seed: 2106, numRuns: 150 });
    // Most of these edits change no entry: the path must be taken, not only be correct when it is.
    expect(moved).toBeGreaterThan(total / 4);
  });

  it('moves the diagnostics of 2,000 repeated keys without checking them again when a comment grows', () => {
    const text = '# top\n' + VALID + 'ANIM_RUN_2=HEAD 1,-1\n'.repeat(2000);
    const doc = loadAdl(text);
    const at = text.indexOf('\n');
    const next = text.slice(0, at) + 'x' + text.slice(at);
    const source = { length: next.length, slice: (x: number, y: number) => next.slice(x, y) };
    let built = 0;
    const edited = editAdl(doc, at, at, 1, source, () => {
      built++;
      return next;
    }, '');
    expect(built).toBe(0);
    expect(edited.diagnostics.length).toBe(doc.diagnostics.length);
    expect(edited.diagnostics.filter((d) => d.code === 'duplicate-key').length).toBe(1999);
    expect(snapshot(edited)).toEqual(snapshot(loadAdl(next)));
    // A line break added changes the line numbers the messages name: read in full.
    const broken = text.slice(0, at) + '\n' + text.slice(at);
    const source2 = { length: broken.length, slice: (x: number, y: number) => broken.slice(x, y) };
    expect(snapshot(editAdl(doc, at, at, 1, source2, () => broken, ''))).toEqual(snapshot(loadAdl(broken)));
  });

  it('keeps moved diagnostics, their counts and their first ones as a full read gives them, through chained edits (fixed seed)', () => {
    // Repeated keys (a warning each) between comment lines; edits mostly in the comments, so the
    // diagnostics are only moved, and they are noted as moves, not listed again.
    const lines = fc.array(fc.constantFrom('ANIM_RUN_2=HEAD 1,-1', 'ANIM_RUN_2=HEAD 0,1;TAIL 1,1', '# note', '! other', '', '  # indented'), { minLength: 5, maxLength: 40 });
    const step = fc.record({ line: fc.nat(), at: fc.nat(), del: fc.integer({ min: 0, max: 3 }), text: fc.constantFrom('', 'x', 'ab', ' '), head: fc.integer({ min: 0, max: 30 }) });
    let noted = 0, total = 0;
    fc.assert(fc.property(lines, fc.array(step, { minLength: 1, maxLength: 12 }), (body, steps) => {
      let text = '# top\n' + VALID + body.join('\n') + '\n';
      let doc = loadAdl(text);
      for (const st of steps) {
        const starts = [0];
        for (let i = 0; i < text.length; i++) if (text[i] === '\n') starts.push(i + 1);
        const n = st.line % (starts.length - 1);
        const a = starts[n]!, b = starts[n + 1]! - 1;
        const marker = text.slice(a, b).search(/[#!]/);
        // After a comment's marker, else anywhere in the line (an entry changed: a full reading).
        const lo = marker >= 0 ? a + marker + 1 : a;
        const from = lo + (st.at % (b - lo + 1));
        const to = Math.min(b, from + st.del);
        const next = text.slice(0, from) + st.text + text.slice(to);
        const source = { length: next.length, slice: (x: number, y: number) => next.slice(x, y) };
        const edited = editAdl(doc, from, to, st.text.length, source, () => next);
        const fresh = loadAdl(next);
        // The first ones and the counts before the whole list is asked for (which lists it).
        expect(diagnosticsHead(edited, st.head)).toEqual(fresh.diagnostics.slice(0, st.head));
        const { errorCodes, ...counts } = diagnosticCounts(edited);
        const full = countDiagnostics(fresh.diagnostics);
        expect(counts).toEqual({ total: full.total, errors: full.errors, warnings: full.warnings, infos: full.infos });
        expect([...errorCodes].sort()).toEqual([...full.errorCodes].sort());
        if (st.text.length !== to - from) {
          total++;
          if (edited instanceof EditedDocument && edited.listed instanceof MovedDiagnostics) noted++;
        }
        // Every other step lists them all before the next edit, the others leave the moves noted.
        if (st.head % 2 === 0) expect(edited.diagnostics).toEqual(fresh.diagnostics);
        expect(snapshot(edited)).toEqual(snapshot(fresh));
        doc = edited;
        text = next;
      }
    }), { seed: 2112, numRuns: 120 });
    // The noted path must be taken, not only be right when it is.
    expect(noted).toBeGreaterThan(total / 4);
  });
});

// Issue 21.6: after an edit the entries after it are not made again, only noted as moved
// (text/entry-list.ts), and made one at a time when asked for. Asked for one by one, or all at
// once, at any step of a long chain of edits, they must be a full re-read's: line breaks, a BOM,
// edits at the start and at the end, inside continued lines.
describe('entries moved lazily through chains of edits', () => {
  type Step = { where: number; at: number; del: number; token: string; look: number; whole: boolean };
  const TOKENS = ['x', '1', ' ', '\n', '\r\n', '\r', '\\', '\\\n', '\\\r\n', '\ufeff', '#', '!', '=', 'ANIM_RUN_2=HEAD 1,1\n', '# c\n', '\\u0041', '\\u00', ''];
  const step: fc.Arbitrary<Step> = fc.record({
    where: fc.nat(4), at: fc.nat(), del: fc.oneof(fc.constant(0), fc.nat(2), fc.nat(30)),
    token: fc.constantFrom(...TOKENS), look: fc.nat(5), whole: fc.boolean(),
  });
  // Continued lines, comments, CR and CRLF line ends and repeated keys among the lines.
  const body = fc.array(fc.constantFrom(
    'ANIM_RUN_2=HEAD 1,-1', 'KEY=a;\\', '  b;\\', 'c', '# note', '! n\\', '', '   ', 'ANIM_RUN_2=HEAD 0,1\r', 'X=1\r\n', 'BAD=\\u00zz',
  ), { minLength: 0, maxLength: 60 }).map((ls) => VALID + ls.join('\n'));

  /** Where a step edits: the start, the end, inside a continued line, just after a line break, anywhere. */
  function place(t: string, s: Step): number {
    if (s.where === 0) return 0;
    if (s.where === 1) return t.length;
    const marks = [...t.matchAll(s.where === 2 ? /\\\r?\n/g : /\n/g)].map((m) => m.index! + m[0].length - (s.where === 2 ? 1 : 0));
    return marks.length && s.where < 4 ? marks[s.at % marks.length]! : s.at % (t.length + 1);
  }

  it('are a full read\'s, asked for one by one or all at once (fixed seed)', () => {
    fc.assert(fc.property(body, fc.array(step, { minLength: 1, maxLength: 40 }), (start, steps) => {
      let text = start;
      let doc = loadAdl(text);
      for (const s of steps) {
        const from = place(text, s);
        const to = Math.min(text.length, from + s.del);
        const next = text.slice(0, from) + s.token + text.slice(to);
        const source = { length: next.length, slice: (x: number, y: number) => next.slice(x, y) };
        // As the editor edits (editAdl), or from the whole text (loadAdl with the previous document).
        doc = s.at % 3 === 0 ? loadAdl(next, doc) : editAdl(doc, from, to, s.token.length, source, () => next);
        text = next;
        // Most steps look at nothing, so the moves pile up unmade over many edits.
        if (s.look > 1) continue;
        const props = doc.props, fresh = loadAdl(next).props;
        expect(props.entryCount).toBe(fresh.entries.length);
        if (s.whole) {
          expect(props.entries.map(entry)).toEqual(fresh.entries.map(entry));
        } else {
          // A few, one by one; each is the same object when asked again and in the whole list.
          const picks = [0, s.at % (fresh.entries.length + 1), fresh.entries.length - 1].filter((i) => i >= 0 && i < fresh.entries.length);
          const got = picks.map((i) => props.entryAt(i)!);
          expect(got.map(entry)).toEqual(picks.map((i) => entry(fresh.entries[i]!)));
          expect(picks.map((i) => props.entryAt(i))).toEqual(got);
          picks.forEach((i, k) => expect(props.entries[i]).toBe(got[k]));
        }
        expect(props.entryAt(props.entryCount)).toBeUndefined();
        const keys: string[] = [];
        props.forEachKey((k) => keys.push(k));
        expect(keys).toEqual(fresh.entries.map((e) => e.key));
        expect(props.errors.map((e) => [e.code, sp(e.span)])).toEqual(fresh.errors.map((e) => [e.code, sp(e.span)]));
        expect(props.comments.map(sp)).toEqual(fresh.comments.map(sp));
      }
      expect(snapshot(doc)).toEqual(snapshot(loadAdl(text)));
    }), { seed: 2116, numRuns: 150 });
  });

  it('keep the cores of the lines after 30 keystrokes before them, moved by the 30 characters', () => {
    const text = '# top\n' + VALID + 'ANIM_RUN_2=HEAD 1,-1\n'.repeat(3000);
    const doc = loadAdl(text);
    let t = text, d = doc;
    // Typing in the first line's comment, 30 keys: each entry after it is moved, not re-read.
    for (let k = 0; k < 30; k++) {
      const next = t.slice(0, 5) + 'x' + t.slice(5);
      d = editAdl(d, 5, 5, 1, { length: next.length, slice: (x, y) => next.slice(x, y) }, () => next, '');
      t = next;
    }
    const last = d.props.entryAt(d.props.entryCount - 1)!;
    expect(last.core).toBe(doc.props.entryAt(doc.props.entryCount - 1)!.core);
    expect(last.shift).toBe(30);
    expect(snapshot(d)).toEqual(snapshot(loadAdl(t)));
  });
});
