// Syntax colouring from the core's own reading of the text (not a separate grammar), so a `#`
// line reached through a continuation is coloured as value, exactly as the game reads it.
import { RangeSetBuilder, type Range } from '@codemirror/state';
import { Decoration, ViewPlugin, type DecorationSet, type EditorView, type ViewUpdate } from '@codemirror/view';
import type { AdlDocument, Piece, Span } from '../adl/index.ts';
import { entryKind, firstEntryFrom, piecesOf, type EntryKind } from './context.ts';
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
  for (const c of doc.props.comments) {
    if (c.to >= from && c.from <= to) push(out, MARKS.comment, c);
  }
  const entries = doc.props.entries;
  for (let i = firstEntryFrom(doc, from); i < entries.length; i++) {
    const e = entries[i]!;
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

function build(view: EditorView): DecorationSet {
  const doc = view.state.field(adlField);
  const ranges: Range<Decoration>[] = [];
  for (const { from, to } of view.visibleRanges) ranges.push(...adlDecorations(doc, from, to));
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

/** Colours only what is on screen, so a 5,000-line file costs no more than a short one. */
export const adlHighlight = ViewPlugin.fromClass(
  class {
    decorations: DecorationSet;
    constructor(view: EditorView) {
      this.decorations = build(view);
    }
    update(u: ViewUpdate) {
      if (u.docChanged || u.viewportChanged || u.state.field(adlField) !== u.startState.field(adlField)) {
        this.decorations = build(u.view);
      }
    }
  },
  { decorations: (v) => v.decorations },
);
