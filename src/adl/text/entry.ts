// Entries as the lexer hands them out. What the lexer read from one logical line (an EntryCore)
// never changes, so after an edit every unchanged line keeps its core: a later document only
// wraps it in a new Entry with the offset it moved by, and the model layer memoises its per-line
// results on the core (see loadAdl's `previous`).
import type { Recorded } from '../model/diagnostics.ts';
import type { FrameKeyInfo } from '../model/read-frames.ts';
import type { Frame, KeyedEntry } from '../model/model.ts';
import { splitPieces, type Piece } from './pieces.ts';
import type { PropEntry, PropError } from './properties.ts';
import { TextMap, type Span } from './span.ts';

/** A frame's checks against one skeleton, kept for the next document with the same joints. */
export interface FrameMemo {
  /** The skeleton and its joint names the checks ran against. */
  context: string;
  /** What the checks reported, in the core's own offsets. */
  reports: readonly Recorded[];
  /** Indices of the pieces accepted as moves; null: all of them. */
  accepted: readonly number[] | null;
}

/** What an animation's own value says (its SKELETON reference is resolved per document). */
export interface AnimMemo {
  /** Index of the piece named SKELETON (the last, in any case). */
  skeleton: number;
  /** The reference upper-cased; null when it is not a name. */
  ref: string | null;
  delay: number | null;
  row: number | null;
  /** The DELAY and ROW checks' reports, in the core's own offsets. */
  reports: readonly Recorded[];
}

/** One logical line as read, in the offsets of the text it was read from. */
export class EntryCore {
  /** Memos of the model layer: the upper-cased key, its frame-key reading, its animation reading (false: none), a frame's checks. */
  upper: string | null = null;
  scan: FrameKeyInfo | null = null;
  anim: AnimMemo | false | null = null;
  frame: FrameMemo | null = null;

  constructor(
    readonly key: string,
    readonly value: string,
    /** Maps back to the source; null for plain text, which maps linearly from keyFrom (valueFrom). */
    readonly keyMap: TextMap | null,
    readonly valueMap: TextMap | null,
    readonly keyFrom: number,
    readonly keyTo: number,
    readonly valueFrom: number,
    readonly valueTo: number,
    readonly from: number,
    readonly to: number,
    /** Where the reader started and stopped for this line (comments and blank lines before it included). */
    readonly readFrom: number,
    readonly readTo: number,
    readonly errors: PropError[] | null,
  ) {}

  get upperKey(): string {
    return (this.upper ??= this.key.toUpperCase());
  }
}

/** An entry of one document: a core placed `shift` characters from where it was read. */
export class Entry implements PropEntry {
  readonly key: string;
  readonly value: string;
  private kmap: TextMap | null = null;
  private vmap: TextMap | null = null;
  private split: Piece[] | null = null;
  /** The model's table entry for this entry, made once. */
  keyed: Keyed | null = null;

  constructor(
    readonly core: EntryCore,
    readonly shift: number,
    readonly index: number,
  ) {
    this.key = core.key;
    this.value = core.value;
  }

  get keySpan(): Span {
    return { from: this.core.keyFrom + this.shift, to: this.core.keyTo + this.shift };
  }

  get valueSpan(): Span {
    return { from: this.core.valueFrom + this.shift, to: this.core.valueTo + this.shift };
  }

  get span(): Span {
    return { from: this.core.from + this.shift, to: this.core.to + this.shift };
  }

  get keyMap(): TextMap {
    const { keyMap, keyFrom, key } = this.core;
    return (this.kmap ??= keyMap ? keyMap.shifted(this.shift) : TextMap.linear(keyFrom + this.shift, key.length));
  }

  get valueMap(): TextMap {
    const { valueMap, valueFrom, value } = this.core;
    return (this.vmap ??= valueMap ? valueMap.shifted(this.shift) : TextMap.linear(valueFrom + this.shift, value.length));
  }

  get readFrom(): number {
    return this.core.readFrom + this.shift;
  }

  get readTo(): number {
    return this.core.readTo + this.shift;
  }

  /** The value's pieces, split when first asked for and then shared. */
  get pieces(): Piece[] {
    return (this.split ??= splitPieces(this));
  }
}

/** An entry of the model's table; its pieces are split when first read. */
export class Keyed implements KeyedEntry {
  /** The frame made of it by the last load, reused when nothing it depends on changed. */
  frame: Frame | null = null;

  constructor(readonly key: string, readonly entry: Entry) {}

  get pieces(): Piece[] {
    return this.entry.pieces;
  }
}

/** The table's entry for a winning entry, made once per entry (its key is the entry's, upper-cased). */
export function keyedOf(entry: Entry): Keyed {
  return (entry.keyed ??= new Keyed(entry.core.upperKey, entry));
}

/** The core of an entry of a loaded document (all of them come from the lexer). */
export function coreOf(entry: PropEntry): EntryCore {
  return (entry as Entry).core;
}

/** How far an entry of a loaded document sits from where its core was read. */
export function shiftOf(entry: PropEntry): number {
  return (entry as Entry).shift;
}

/** Whether two entries are one logical line read once, perhaps moved since (a re-read kept it). */
export function sameLine(a: PropEntry, b: PropEntry): boolean {
  return a === b || (a instanceof Entry && b instanceof Entry && a.core === b.core);
}
