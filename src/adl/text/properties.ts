import { Entry, type PropError } from './entry.ts';
import { EntryList } from './entry-list.ts';
import { LineReader } from './line-reader.ts';
import { SpanList } from './span-list.ts';
import type { Span } from './span.ts';

export type { PropEntry, PropError } from './entry.ts';

export interface PropertiesResult {
  /** Every entry in source order, duplicates included (the lexer's entries, read-only). Made when first asked for after an edit: on a path per keystroke use entryAt and entryCount. */
  readonly entries: readonly Entry[];
  /** How many entries. */
  readonly entryCount: number;
  /** Entry i of `entries`, the same object, without making the others. */
  entryAt(i: number): Entry | undefined;
  /** Calls `f` with every entry's key, in order, without making the entries. */
  forEachKey(f: (key: string) => void): void;
  /** Key to entry, the last one winning as in Java. */
  readonly map: ReadonlyMap<string, Entry>;
  /** Comment lines (`#` or `!` first), for highlighting. Made when first asked for after an edit: on a path per keystroke use commentCount and commentsIn. */
  readonly comments: readonly Span[];
  /** How many comment lines. */
  readonly commentCount: number;
  /** The comment lines that reach [from, to] (both ends included), in order. */
  commentsIn(from: number, to: number): readonly Span[];
  /** Malformed `\u` escapes: Properties.load throws on the first of them. */
  readonly errors: readonly PropError[];
}

/**
 * Reads a .properties text exactly as `java.util.Properties.load(Reader)` does
 * (the logic of its LineReader.readLine and load0), keeping source spans. Never throws.
 */
export function parseProperties(text: string): PropertiesResult {
  const entries: Entry[] = [];
  const comments: Span[] = [];
  lex(text, 0, entries, comments, null, false);
  return new Result(EntryList.of(entries), SpanList.of(comments));
}

/** A lexer's result; the key map, the errors and (after edits) the entries are made when first read. */
export class Result implements PropertiesResult {
  private built: Map<string, Entry> | null = null;
  private errs: PropError[] | null = null;

  constructor(readonly list: EntryList, readonly spans: SpanList) {}

  get comments(): readonly Span[] {
    return this.spans.all();
  }

  get commentCount(): number {
    return this.spans.length;
  }

  commentsIn(from: number, to: number): readonly Span[] {
    return this.spans.within(from, to);
  }

  get entries(): readonly Entry[] {
    return this.list.all();
  }

  get entryCount(): number {
    return this.list.length;
  }

  entryAt(i: number): Entry | undefined {
    return this.list.at(i);
  }

  forEachKey(f: (key: string) => void): void {
    this.list.forEachCore((e) => f(e.key));
  }

  get map(): ReadonlyMap<string, Entry> {
    if (!this.built) {
      this.built = new Map();
      for (const e of this.entries) this.built.set(e.key, e);
    }
    return this.built;
  }

  get errors(): readonly PropError[] {
    if (this.errs) return this.errs;
    const errors: PropError[] = [];
    this.list.forEachCore((e, shift) => {
      const errs = e.core.errors;
      if (!errs) return;
      for (const x of errs) errors.push(shift ? { ...x, span: { from: x.span.from + shift, to: x.span.to + shift } } : x);
    });
    return (this.errs = errors);
  }
}

/**
 * Reads entries from offset `start` (where the reader begins a logical line) into `entries` and
 * `comments`. After each entry, `stop(offset)` may end the reading where it begins the next one;
 * returns that offset, or -1 when the text ran out. With `detach`, keys and values are copied:
 * entries read after an edit outlive their text, which must not stay in memory for them. The
 * entries are numbered from `first` on (the number of entries before them), and placed `shift`
 * further on (the offset of `text` in a longer one it was sliced from).
 */
export function lex(
  text: string, start: number, entries: Entry[], comments: Span[], stop: ((offset: number) => boolean) | null, detach: boolean, first = 0, shift = 0,
): number {
  const reader = new LineReader(text, start, comments, detach);
  for (;;) {
    const core = reader.readEntry();
    if (!core) return -1;
    entries.push(new Entry(core, shift, first + entries.length));
    if (stop && stop(reader.off)) return reader.off;
  }
}
