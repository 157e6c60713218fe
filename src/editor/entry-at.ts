// Where a source position sits in the core's reading of the text: which entry, which piece, and
// what kind of key it belongs to. Shared by highlighting, completion and hover.
import { splitPieces, type AdlDocument, type Piece, type PropEntry } from '../adl/index.ts';

export type EntryKind = 'reserved' | 'config' | 'bodyparts' | 'skeleton' | 'animation' | 'frame' | 'other';

const RESERVED = new Set(['SPRITESHEET', 'EXTENSION']);
const FRAME_KEY = /^ANIM_[A-Z]+_[0-9]+$/;
const ANIM_KEY = /^ANIM_[A-Z]+$/;

/** The last entry whose logical line starts at or before pos (entries are in source order). */
export function entryBefore(doc: AdlDocument, pos: number): PropEntry | null {
  // entryAt, not the whole list: after an edit the entries are made when asked for (one per keystroke, not 100,000).
  const props = doc.props;
  let lo = 0, hi = props.entryCount - 1, found = -1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (props.entryAt(mid)!.span.from <= pos) {
      found = mid;
      lo = mid + 1;
    } else hi = mid - 1;
  }
  return found >= 0 ? props.entryAt(found)! : null;
}

/** The entry whose logical line contains pos (its end included, where typing continues it). */
export function entryAt(doc: AdlDocument, pos: number): PropEntry | null {
  const e = entryBefore(doc, pos);
  return e && pos <= e.span.to ? e : null;
}

/** Index of the first entry whose logical line ends at or after pos. */
export function firstEntryFrom(doc: AdlDocument, pos: number): number {
  const props = doc.props;
  let lo = 0, hi = props.entryCount;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (props.entryAt(mid)!.span.to < pos) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

/** The entry's pieces: the model's when it is the winning entry for its key, else split afresh. */
export function piecesOf(doc: AdlDocument, entry: PropEntry): readonly Piece[] {
  const keyed = doc.model.table.get(entry.key.toUpperCase());
  return keyed && keyed.entry === entry ? keyed.pieces : splitPieces(entry);
}

/** What role a key plays in the model (by its shape when the model could not place it). */
export function entryKind(doc: AdlDocument, entry: PropEntry): EntryKind {
  const upper = entry.key.toUpperCase();
  if (RESERVED.has(entry.key)) return 'reserved';
  if (entry.key === 'CONFIG') return 'config';
  if (entry.key === 'BODYPARTS') return 'bodyparts';
  const m = doc.model;
  if (m.animations.has(upper) || ANIM_KEY.test(upper)) return 'animation';
  if (m.skeletons.has(upper) || upper.startsWith('SKELETON')) return 'skeleton';
  if (FRAME_KEY.test(upper)) return 'frame';
  return 'other';
}

/** The animation a frame key belongs to (`ANIM_RUN_2` → `ANIM_RUN`). */
export function frameAnimation(key: string): string | null {
  const upper = key.toUpperCase();
  return FRAME_KEY.test(upper) ? upper.slice(0, upper.lastIndexOf('_')) : null;
}

/** The piece whose source range contains pos (its end included). */
export function pieceAt(pieces: readonly Piece[], pos: number): Piece | null {
  for (const p of pieces) {
    if (pos >= p.span.from && pos <= p.span.to) return p;
  }
  return null;
}

/** Joint names an entry's pieces may use at pos: the skeleton's joints for a frame, and so on. */
export function jointsForFrame(doc: AdlDocument, frameKey: string): string[] | null {
  const anim = frameAnimation(frameKey);
  const a = anim ? doc.model.animations.get(anim) : undefined;
  const skel = a?.skeleton ? doc.model.skeletons.get(a.skeleton) : undefined;
  return skel ? skel.joints.map((j) => j.name) : null;
}
