// Entries as the lexer hands them out. What the lexer read from one logical line (an EntryCore)
// never changes, so after an edit every unchanged line keeps its core: a later document only
// wraps it in a new Entry with the offset it moved by. Each has a slot (`memo`) where a reader of
// the line keeps what it derived from it (the model layer: model/line-memo.ts); the text layer
// never reads it and knows nothing of what is in it.
import { splitPieces, type Piece } from './pieces.ts';
import { TextMap, type Span } from './span.ts';

/** One `key=value` entry of a .properties text, as java.util.Properties.load reads it. */
export interface PropEntry {
  /** Key after escapes are resolved (case kept). */
  readonly key: string;
  /** Value after escapes and continuations are resolved. */
  readonly value: string;
  readonly keyMap: TextMap;
  readonly valueMap: TextMap;
  readonly keySpan: Span;
  readonly valueSpan: Span;
  /** The whole logical line: its first character to its last (a final continuation `\` included). */
  readonly span: Span;
  /** Position among all entries, in source order. */
  readonly index: number;
}

/** A defect of the properties layer itself (the JVM's load throws on it). */
export interface PropError {
  readonly code: 'bad-unicode-escape';
  readonly message: string;
  readonly span: Span;
}

/** One logical line as read, in the offsets of the text it was read from. */
export class EntryCore {
  /** A reader's memo of this line (a property, not a WeakMap: a load touches every line). */
  memo: unknown = null;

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
    readonly errors: readonly PropError[] | null,
  ) {}
}

/** An entry of one document: a core placed `shift` characters from where it was read. */
export class Entry implements PropEntry {
  readonly key: string;
  readonly value: string;
  private kmap: TextMap | null = null;
  private vmap: TextMap | null = null;
  private split: Piece[] | null = null;
  /** A reader's memo of this entry, as the core's. */
  memo: unknown = null;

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

/** Whether two entries are one logical line read once, perhaps moved since (a re-read kept it). */
export function sameLine(a: PropEntry, b: PropEntry): boolean {
  return a === b || (a instanceof Entry && b instanceof Entry && a.core === b.core);
}
