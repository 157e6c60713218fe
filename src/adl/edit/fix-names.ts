// Quick fixes for the usual slips in names and separators: a misspelt joint in a frame (the
// nearest joints of that animation's skeleton), a SKELETON naming no skeleton (use an existing
// one, or create it as a copy), and two pieces written without the `;` between them.
import type { Diagnostic } from '../model/diagnostics.ts';
import type { AdlDocument } from '../model/model.ts';
import { splitPieces, type Piece } from '../text/pieces.ts';
import type { PropEntry } from '../text/properties.ts';
import type { QuickFix } from './bodyparts.ts';
import { pieceLayout } from './piece-edits.ts';
import { afterBreak, entryLines, lineEnd, lineEnding } from './text.ts';

/** How many names a fix list offers at most. */
const MAX_NAMES = 3;

/**
 * The optimal-string-alignment (restricted Damerau-Levenshtein) distance: insertions, deletions,
 * substitutions and swaps of two neighbours (`RIHGT` → `RIGHT` is one) each cost 1.
 */
export function editDistance(a: string, b: string): number {
  const m = a.length, n = b.length;
  let prev2 = new Array<number>(n + 1).fill(0);
  let prev = Array.from({ length: n + 1 }, (_, j) => j);
  for (let i = 1; i <= m; i++) {
    const cur = new Array<number>(n + 1).fill(0);
    cur[0] = i;
    for (let j = 1; j <= n; j++) {
      const cost = a[i - 1] === b[j - 1] ? 0 : 1;
      let v = Math.min(prev[j]! + 1, cur[j - 1]! + 1, prev[j - 1]! + cost);
      if (i > 1 && j > 1 && a[i - 1] === b[j - 2] && a[i - 2] === b[j - 1]) v = Math.min(v, prev2[j - 2]! + 1);
      cur[j] = v;
    }
    prev2 = prev;
    prev = cur;
  }
  return prev[n]!;
}

/**
 * The candidates nearest to `name` (case ignored), nearest first, at most MAX_NAMES; a candidate
 * farther than half the name's length is no suggestion, unless there is nothing nearer.
 */
export function nearestNames(name: string, candidates: readonly string[]): string[] {
  const upper = name.toUpperCase();
  const scored = [...new Set(candidates)].map((c) => ({ c, d: editDistance(upper, c.toUpperCase()) }));
  scored.sort((x, y) => x.d - y.d || x.c.localeCompare(y.c));
  const near = scored.filter((s) => s.d <= Math.max(2, Math.ceil(upper.length / 2)));
  return (near.length > 0 ? near : scored).slice(0, MAX_NAMES).map((s) => s.c);
}

function pieceWhere(doc: AdlDocument, d: Diagnostic, test: (p: Piece) => boolean): { entry: PropEntry; piece: Piece } | null {
  for (const entry of doc.props.entries) {
    if (d.from < entry.span.from || d.from > entry.span.to) continue;
    const piece = splitPieces(entry).find(test);
    if (piece) return { entry, piece };
  }
  return null;
}

const sameSpan = (d: Diagnostic, s: { from: number; to: number } | null) => !!s && s.from === d.from && s.to === d.to;

/** `LEG_RIHGT` in a frame: "Change to LEG_RIGHT", for the nearest joints of the frame's skeleton. */
function unknownJointFixes(doc: AdlDocument, d: Diagnostic): QuickFix[] {
  const hit = pieceWhere(doc, d, (p) => sameSpan(d, p.nameSpan));
  if (!hit) return [];
  const key = hit.entry.key.toUpperCase();
  const anim = doc.model.animations.get(key.slice(0, key.lastIndexOf('_')));
  const skel = anim?.skeleton ? doc.model.skeletons.get(anim.skeleton) : undefined;
  if (!skel) return [];
  const names = nearestNames(hit.piece.name, skel.joints.map((j) => j.name).filter((n) => n !== 'ALL'));
  return names.map((n) => ({ title: `Change to ${n}`, changes: [{ ...hit.piece.nameSpan, insert: n }] }));
}

/**
 * `SKELETON SKELETON_WALK` with no such key: "Use SKELETON_STAND" for the nearest skeletons, and
 * "Create SKELETON_WALK as a copy of SKELETON_STAND" (the fullest), written after that skeleton.
 */
function missingSkeletonFixes(doc: AdlDocument, d: Diagnostic): QuickFix[] {
  const hit = pieceWhere(doc, d, (p) => sameSpan(d, p.inputSpan));
  const wanted = hit?.piece.input?.trim();
  if (!hit || !wanted) return [];
  const skeletons = [...doc.model.skeletons.values()];
  const names = nearestNames(wanted, skeletons.map((s) => s.name));
  const fixes: QuickFix[] = names.map((n) => ({ title: `Use ${n}`, changes: [{ ...hit.piece.inputSpan!, insert: n }] }));
  // The copy starts from the fullest skeleton (most joints, the first of equals): a new pose is
  // most often the standing one moved, not the nearest name.
  const source = skeletons.reduce<(typeof skeletons)[number] | undefined>((best, s) => (!best || s.joints.length > best.joints.length ? s : best), undefined);
  if (source && /^[A-Za-z0-9_]+$/.test(wanted)) {
    const text = doc.text;
    const lines = entryLines(text, source.entry);
    const copy = wanted + text.slice(source.entry.keySpan.to, lineEnd(text, source.entry.span.to));
    // After the copied entry's last line; at the end of a text without a final break, add one first.
    const at = lines.to;
    const ended = afterBreak(text, lineEnd(text, source.entry.span.to)) !== lineEnd(text, source.entry.span.to);
    const eol = lineEnding(text);
    fixes.push({
      title: `Create ${wanted} as a copy of ${source.name}`,
      changes: [{ from: at, to: at, insert: ended ? copy + eol : eol + copy }],
    });
  }
  return fixes;
}

/** `HEAD 0,1 TORSO 0,2`: the game ignores `TORSO 0,2`; a `;` in place of the blank makes it a piece. */
function missingSemicolonFixes(doc: AdlDocument, d: Diagnostic): QuickFix[] {
  const hit = pieceWhere(doc, d, (p) => p.restSpan?.from === d.from);
  if (!hit) return [];
  const { piece, entry } = hit;
  const start = pieceLayout(piece).inputEnd;
  const rest = entry.value.slice(start, piece.to);
  const m = /^([ \t\f]+)([^\s;]+ +-?\d+,-?\d+)/.exec(rest);
  if (!m) return [];
  const gap = entry.valueMap.span(start, start + m[1]!.length);
  const next = m[2]!.split(' ')[0]!;
  return [{ title: `Insert ";" before ${next}`, changes: [{ ...gap, insert: ';' }] }];
}

/** The fixes of this module for a diagnostic (empty for codes it does not handle). */
export function nameFixes(doc: AdlDocument, d: Diagnostic): QuickFix[] {
  switch (d.code) {
    case 'frame-unknown-joint': return unknownJointFixes(doc, d);
    case 'skeleton-missing': return missingSkeletonFixes(doc, d);
    case 'piece-extra-text': return missingSemicolonFixes(doc, d);
    default: return [];
  }
}
