// What the model layer read from one logical line, kept in the memo slot of the line's core while
// it lives: an edit keeps the core of every line it did not touch (text/entry.ts), so the next
// load finds these readings again instead of redoing them. The lexer only holds the slot.
import type { Entry } from '../text/entry.ts';
import type { Piece } from '../text/pieces.ts';
import type { Recorded } from './diagnostics.ts';
import type { Frame, KeyedEntry, Skeleton } from './model.ts';

/** What a key says as a frame key; it depends on the key alone. */
export interface FrameKeyInfo {
  /** No `_digits`: not scanned; `bad`: the tail after the last `_` is not an int. */
  readonly kind: 'none' | 'bad' | 'number';
  readonly n: number;
  /** The animation the number counts for (the key itself when it is not ANIM_ + letters + _n). */
  readonly anim: string;
  /** A frame as the engine looks it up (`ANIM_RUN_1`, not `_01`). */
  readonly frame: boolean;
}

/** A frame's checks against one skeleton, kept for the next document with the same joints. */
export interface FrameMemo {
  /** The skeleton and its joint names the checks ran against. */
  readonly context: string;
  /** What the checks reported, in the core's own offsets. */
  readonly reports: readonly Recorded[];
  /** Indices of the pieces accepted as moves; null: all of them. */
  readonly accepted: readonly number[] | null;
}

/** What an animation's own value says (its SKELETON reference is resolved per document). */
export interface AnimMemo {
  /** Index of the piece named SKELETON (the last, in any case). */
  readonly skeleton: number;
  /** The reference upper-cased; null when it is not a name. */
  readonly ref: string | null;
  readonly delay: number | null;
  readonly row: number | null;
  /** The DELAY and ROW checks' reports, in the core's own offsets. */
  readonly reports: readonly Recorded[];
}

/** A skeleton line's joint names as its frames are checked against them (read-frames.ts JointSet). */
export interface JointsMemo {
  /** The skeleton (of one document) the set was last given for. */
  readonly skeleton: Skeleton;
  readonly set: { readonly names: ReadonlyMap<string, string> | null; readonly context: string };
}

/** The model's readings of one line: its key upper-cased, as a frame key, as an animation (false: none), as a frame, as a skeleton. */
export class LineMemo {
  readonly upper: string;
  scan: FrameKeyInfo | null = null;
  anim: AnimMemo | false | null = null;
  frame: FrameMemo | null = null;
  joints: JointsMemo | null = null;

  constructor(key: string) {
    this.upper = key.toUpperCase();
  }
}

/** The memo of an entry's line, made when first asked for. */
export function memoOf(entry: Entry): LineMemo {
  const core = entry.core;
  const memo = core.memo;
  return memo instanceof LineMemo ? memo : (core.memo = new LineMemo(core.key));
}

/** An entry of the model's table; its pieces are split when first read. */
export class Keyed implements KeyedEntry {
  /** The frame made of it by the last load, reused when nothing it depends on changed. */
  frame: Frame | null = null;

  constructor(readonly key: string, readonly entry: Entry, readonly memo: LineMemo) {}

  get pieces(): readonly Piece[] {
    return this.entry.pieces;
  }
}

/** The table's entry for a winning entry, made once per entry (its key is the entry's, upper-cased). */
export function keyedOf(entry: Entry): Keyed {
  const keyed = entry.memo;
  if (keyed instanceof Keyed) return keyed;
  const memo = memoOf(entry);
  return (entry.memo = new Keyed(memo.upper, entry, memo));
}

/** The Keyed of a table entry (every one is, but the model's public type does not say so). */
export function keyedFor(k: KeyedEntry): Keyed {
  return k instanceof Keyed ? k : keyedOf(k.entry);
}
