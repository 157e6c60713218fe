import type { Diagnostic } from '../model/diagnostics.ts';
import type { AdlDocument } from '../model/model.ts';
import { splitPieces, type Piece } from '../text/pieces.ts';
import type { PropEntry } from '../text/properties.ts';
import { normalizeChanges, type TextChange } from './changes.ts';
import { bodypartsFixes, type ImageSizes, type QuickFix } from './bodyparts.ts';
import { anchorInsideFix } from './anchor-fix.ts';
import { pieceLayout } from './piece-edits.ts';
import { nameFixes } from './fix-names.ts';
import { frameStyle, insertFrameLines } from './frames.ts';
import { newAnimation } from './animations.ts';

export interface QuickFixOptions {
  /** Part image sizes by joint name, for generating BODYPARTS anchors at image centres. */
  imageSizes?: ImageSizes;
  /** The image each part is drawn with, by BODYPARTS name (for an anchor outside its image). */
  partSizes?: ImageSizes;
}

const same = (a: { from: number; to: number }, b: { from: number; to: number } | null) => !!b && a.from === b.from && a.to === b.to;

/** The pieces (of any entry, ignored duplicates included) the test picks out. */
function findPiece(doc: AdlDocument, d: Diagnostic, test: (p: Piece) => boolean): { entry: PropEntry; piece: Piece } | null {
  for (const entry of doc.props.entries) {
    if (d.from < entry.span.from || d.from > entry.span.to) continue;
    const piece = splitPieces(entry).find(test);
    if (piece) return { entry, piece };
  }
  return null;
}

/** Changes deleting (or replacing) decoded chars [a, b) of a value one by one, so continuations between them stay. */
function charChanges(entry: PropEntry, a: number, b: number, pick: (c: string, i: number) => string | null): TextChange[] {
  const out: TextChange[] = [];
  for (let i = a; i < b; i++) {
    const insert = pick(entry.value[i]!, i);
    if (insert === null) continue;
    const s = entry.valueMap.span(i, i + 1);
    const prev = out[out.length - 1];
    if (prev && prev.to === s.from && insert === '' && prev.insert === '') prev.to = s.to;
    else out.push({ from: s.from, to: s.to, insert });
  }
  return out;
}

function pieceFix(doc: AdlDocument, d: Diagnostic): QuickFix[] {
  switch (d.code) {
    case 'empty-piece': {
      const hit = findPiece(doc, d, (p) => p.text === '' && same(d, p.mark));
      return hit ? [{ title: 'Remove the extra ";"', changes: [{ ...hit.piece.mark, insert: '' }] }] : [];
    }
    case 'space-after-semicolon': {
      const hit = findPiece(doc, d, (p) => p.name === '' && p.input !== null && p.span.from === d.from);
      if (!hit) return [];
      const { inputStart } = pieceLayout(hit.piece);
      return [{ title: 'Remove the space after ";"', changes: charChanges(hit.entry, hit.piece.from, inputStart, () => '') }];
    }
    case 'space-in-vector': {
      const hit = findPiece(doc, d, (p) => p.inputSpan?.from === d.from && p.input !== null);
      if (!hit) return [];
      const { piece, entry } = hit;
      const vector = piece.text.slice(piece.name.length).replace(/ +/g, '');
      const changes = charChanges(entry, pieceLayout(piece).inputStart, piece.to, (c) => (c === ' ' ? '' : null));
      return [{ title: `Write ${vector} without spaces`, changes }];
    }
    case 'tab-in-piece': {
      const hit = findPiece(doc, d, (p) => same(d, p.span));
      if (!hit) return [];
      const { piece, entry } = hit;
      const t = piece.text;
      const first = t.search(/[^\s]/);
      const last = t.length - 1 - [...t].reverse().join('').search(/[^\s]/);
      // A tab inside the piece separates like a space; one at either end is dropped.
      const changes = charChanges(entry, piece.from, piece.to, (c, i) => {
        if (c !== '\t') return null;
        const k = i - piece.from;
        return first < 0 || k < first || k > last ? '' : ' ';
      });
      return [{ title: 'Replace the tab with a space', changes }];
    }
    case 'piece-extra-text': {
      const hit = findPiece(doc, d, (p) => p.restSpan?.from === d.from);
      if (!hit) return [];
      const { piece, entry } = hit;
      const span = entry.valueMap.span(pieceLayout(piece).inputEnd, piece.to);
      return [{ title: 'Remove the text the game ignores', changes: [{ ...span, insert: '' }] }];
    }
    case 'bodypart-case': {
      const hit = findPiece(doc, d, (p) => same(d, p.nameSpan));
      if (!hit) return [];
      const name = hit.piece.name.toUpperCase();
      return [{ title: `Write ${name}`, changes: [{ ...hit.piece.nameSpan, insert: name }] }];
    }
    default:
      return [];
  }
}

const MAX_INSERTED_FRAMES = 256;

function frameMissingFix(doc: AdlDocument, d: Diagnostic): QuickFix[] {
  for (const anim of doc.model.animations.values()) {
    const at = (anim.frames.get(anim.frameCount)?.entry ?? anim.entry).keySpan;
    if (!same(d, at)) continue;
    // Thousands of missing frames mean a stray frame number, not frames to write.
    if (anim.frameCount - anim.frames.size > MAX_INSERTED_FRAMES) return [];
    const missing: number[] = [];
    for (let n = 1; n <= anim.frameCount; n++) if (!anim.frames.has(n)) missing.push(n);
    if (missing.length === 0) continue;
    const changes: TextChange[] = [];
    for (let i = 0; i < missing.length; ) {
      let j = i;
      while (j + 1 < missing.length && missing[j + 1] === missing[j]! + 1) j++;
      const after = missing[i]! - 1;
      const style = frameStyle(doc, anim, after);
      const lines = missing.slice(i, j + 1).map((n) => `${style.indent}${style.prefix}${n}${style.sep}`);
      changes.push(insertFrameLines(doc, anim, after, lines).change);
      i = j + 1;
    }
    const names = missing.map((n) => `${anim.name}_${n}`).join(', ');
    return [{ title: `Add ${names} as empty frame${missing.length === 1 ? '' : 's'}`, changes }];
  }
  return [];
}

const PLAYER_CODES = new Set<string>(['player-run-missing', 'player-idle-missing', 'layer-run-missing', 'layer-idle-missing']);

/** The animation the game asks for, as the New animation command writes one: one empty frame, the first skeleton, the next free ROW. */
function playerAnimationFix(doc: AdlDocument, d: Diagnostic): QuickFix[] {
  const name = d.subject;
  if (!name || doc.model.animations.has(name)) return [];
  const r = newAnimation(doc, name);
  if (!r.ok) return [];
  const skel = [...doc.model.skeletons.values()].sort((a, b) => a.entry.index - b.entry.index)[0]!;
  return [{ title: `Add ${name} (one frame of ${skel.name})`, changes: r.changes }];
}

/**
 * The quick fixes for a diagnostic, each a titled set of changes to the original text; empty
 * when there is none. Each fix removes its diagnostic and touches nothing else.
 */
export function quickFixes(doc: AdlDocument, d: Diagnostic, options: QuickFixOptions = {}): QuickFix[] {
  let fixes: QuickFix[];
  if (d.code === 'frame-missing') fixes = frameMissingFix(doc, d);
  else if (d.code === 'reserved-key-case') {
    const e = doc.props.entries.find((x) => same(d, x.keySpan));
    fixes = e ? [{ title: `Write ${e.key.toUpperCase()}`, changes: [{ ...e.keySpan, insert: e.key.toUpperCase() }] }] : [];
  } else if (d.code === 'missing-reserved-key') {
    // The core names the missing key only in its message.
    fixes = d.subject === 'BODYPARTS' ? bodypartsFixes(doc, options.imageSizes) : [];
  } else if (PLAYER_CODES.has(d.code)) fixes = playerAnimationFix(doc, d);
  else if (d.code === 'anchor-outside-image') fixes = anchorInsideFix(doc, d, options.partSizes);
  // Name and separator slips first (fix-names.ts), then the piece fixes (the extra text's removal).
  else fixes = [...nameFixes(doc, d), ...pieceFix(doc, d)];
  return fixes.map((f) => ({ title: f.title, changes: normalizeChanges(f.changes) })).filter((f) => f.changes.length > 0);
}
