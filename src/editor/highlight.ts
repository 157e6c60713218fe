// Syntax colouring from the core's own reading of the text (not a separate grammar), so a `#`
// line reached through a continuation is coloured as value, exactly as the game reads it.
import { RangeSetBuilder, type ChangeSet, type Range, type Text } from '@codemirror/state';
import { Decoration, ViewPlugin, type DecorationSet, type EditorView, type ViewUpdate } from '@codemirror/view';
import { rereadRange, sameLine, type AdlDocument, type Piece, type Span } from '../adl/index.ts';
import { entryKind, firstEntryFrom, piecesOf, type EntryKind } from './entry-at.ts';
import { adlField } from './state.ts';

const mark = (cls: string) => Decoration.mark({ class: cls });
const MARKS = {
  comment: mark('cm-adl-comment'),
  reserved: mark('cm-adl-reserved'),
  skeleton: mark('cm-adl-skeleton'),
  animation: mark('cm-adl-anim'),
  frame: mark('cm-adl-frame'),
  key: mark('cm-adl-key'),
  word: mark('cm-adl-word'),
  joint: mark('cm-adl-joint'),
  number: mark('cm-adl-number'),
  ref: mark('cm-adl-ref'),
  path: mark('cm-adl-path'),
};

const WORDS: Partial<Record<EntryKind, Set<string>>> = {
  config: new Set(['SIZE', 'ORIGINX']),
  animation: new Set(['DELAY', 'ROW', 'SKELETON']),
  frame: new Set(['ALL']),
};

function keyMark(kind: EntryKind): Decoration {
  switch (kind) {
    case 'reserved': case 'config': case 'bodyparts': return MARKS.reserved;
    case 'skeleton': return MARKS.skeleton;
    case 'animation': return MARKS.animation;
    case 'frame': return MARKS.frame;
    default: return MARKS.key;
  }
}

function push(out: Range<Decoration>[], d: Decoration, s: Span | null) {
  if (s && s.to > s.from) out.push(d.range(s.from, s.to));
}

function pieceMarks(out: Range<Decoration>[], kind: EntryKind, p: Piece) {
  const words = WORDS[kind];
  const upper = p.name.toUpperCase();
  if (words && (kind === 'frame' ? words.has(upper) : words.has(p.name) || (kind === 'animation' && words.has(upper)))) {
    push(out, MARKS.word, p.nameSpan);
  } else if (kind === 'bodyparts' || kind === 'skeleton' || kind === 'frame') {
    push(out, MARKS.joint, p.nameSpan);
  }
  if (p.kind === 'ivec2') {
    push(out, MARKS.number, p.xSpan);
    push(out, MARKS.number, p.ySpan);
  } else if (p.kind === 'float') {
    push(out, MARKS.number, p.inputSpan);
  } else if (p.kind === 'string' && kind === 'animation') {
    push(out, MARKS.ref, p.inputSpan);
  }
}

/** Decorations for the text between from and to. */
export function adlDecorations(doc: AdlDocument, from: number, to: number): Range<Decoration>[] {
  const out: Range<Decoration>[] = [];
  for (const c of doc.props.commentsIn(from, to)) push(out, MARKS.comment, c);
  const props = doc.props;
  for (let i = firstEntryFrom(doc, from); i < props.entryCount; i++) {
    const e = props.entryAt(i)!;
    if (e.span.from > to) break;
    const kind = entryKind(doc, e);
    push(out, keyMark(kind), e.keySpan);
    if (kind === 'reserved') {
      push(out, MARKS.path, e.valueSpan);
      continue;
    }
    for (const p of piecesOf(doc, e)) pieceMarks(out, kind, p);
  }
  return out;
}

/** The decorations of the given ranges of the text, in order. */
export function decorationsFor(doc: AdlDocument, visible: readonly { from: number; to: number }[]): DecorationSet {
  const ranges: Range<Decoration>[] = [];
  for (const { from, to } of visible) ranges.push(...adlDecorations(doc, from, to));
  ranges.sort((a, b) => a.from - b.from || a.to - b.to);
  const builder = new RangeSetBuilder<Decoration>();
  let last = -1, lastTo = -1;
  for (const r of ranges) {
    if (r.from === last && r.to === lastTo) continue; // visible ranges can overlap at their edges
    builder.add(r.from, r.to, r.value);
    last = r.from;
    lastTo = r.to;
  }
  return builder.finish();
}

const sameKeys = (a: ReadonlyMap<string, unknown>, b: ReadonlyMap<string, unknown>) => {
  if (a === b) return true;
  if (a.size !== b.size) return false;
  const ib = b.keys();
  for (const k of a.keys()) if (ib.next().value !== k) return false;
  return true;
};

/**
 * Where a line of `text` begins and ends around [from, to] (any of the reader's line breaks). The
 * editor's document has the core's lines: its text is them joined by \n.
 */
function linesAround(text: Text | string, from: number, to: number): { from: number; to: number } {
  if (typeof text !== 'string') return { from: text.lineAt(from).from, to: text.lineAt(to).to };
  // lastIndexOf reads a negative start as 0: at 0 it would find a line break at 0 itself.
  const start = from === 0 ? 0 : Math.max(text.lastIndexOf('\n', from - 1), text.lastIndexOf('\r', from - 1)) + 1;
  const lf = text.indexOf('\n', to), cr = text.indexOf('\r', to);
  const end = lf < 0 ? (cr < 0 ? text.length : cr) : cr < 0 ? lf : Math.min(lf, cr);
  return { from: start, to: end };
}

/**
 * The decorations after an edit from those before it: moved through the changes, and made again
 * only over the lines the edit touched and the entries it re-read (the text elsewhere is the same,
 * and so is its reading). Null when the edit may colour anything else: entries or comments came or
 * went, or an animation or skeleton name changed (it decides how keys elsewhere are coloured). A drag move rewrites one number, and
 * colouring the whole screen again cost as much as the rest of the editor's update. `text` is the
 * new text (the editor passes its document, whose lines need not be joined).
 */
export function patchDecorations(
  decorations: DecorationSet, before: AdlDocument, after: AdlDocument, changes: ChangeSet, text: Text | string = after.text,
): DecorationSet | null {
  const a = before.props, b = after.props;
  if (a.entryCount !== b.entryCount || a.commentCount !== b.commentCount) return null;
  if (!sameKeys(before.model.animations, after.model.animations) || !sameKeys(before.model.skeletons, after.model.skeletons)) return null;
  let from = Infinity, to = -1;
  changes.iterChangedRanges((_fa, _ta, fromB, toB) => {
    const r = linesAround(text, fromB, toB);
    from = Math.min(from, r.from);
    to = Math.max(to, r.to);
  });
  // After a re-read only the lines read again can differ; else every entry is compared.
  const reread = rereadRange(a, b);
  for (let i = reread ? reread.from : 0; i < (reread ? reread.to : b.entryCount); i++) {
    const x = a.entryAt(i)!, y = b.entryAt(i)!;
    if (sameLine(x, y)) continue;
    from = Math.min(from, y.span.from);
    to = Math.max(to, y.span.to);
  }
  if (to < 0) return decorations.map(changes);
  const inside = (f: number, t: number) => f >= from && t <= to;
  const add = adlDecorations(after, from, to).filter((r) => inside(r.from, r.to));
  return decorations.map(changes).update({ filter: (f, t) => !inside(f, t), filterFrom: from, filterTo: to, add, sort: true });
}

/** Colours only what is on screen, so a 5,000-line file costs no more than a short one. */
export const adlHighlight = ViewPlugin.fromClass(
  class {
    decorations: DecorationSet;
    constructor(view: EditorView) {
      this.decorations = decorationsFor(view.state.field(adlField), view.visibleRanges);
    }
    update(u: ViewUpdate) {
      const doc = u.state.field(adlField), before = u.startState.field(adlField);
      if (!u.docChanged && !u.viewportChanged && doc === before) return;
      const patched = u.docChanged && !u.viewportChanged ? patchDecorations(this.decorations, before, doc, u.changes, u.state.doc) : null;
      this.decorations = patched ?? decorationsFor(doc, u.view.visibleRanges);
    }
  },
  { decorations: (v) => v.decorations },
);
