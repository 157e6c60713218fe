/** A range of source offsets (UTF-16 code units into the document text), `to` exclusive. */
export interface Span {
  from: number;
  to: number;
}

/**
 * Maps positions in a decoded string (a key or value after escapes and continuations)
 * back to source offsets. Plain runs map linearly; only escaped or continued text needs tables.
 */
export class TextMap {
  /** Source offset where decoded char i starts; null for a linear map. */
  private readonly starts: Int32Array | null;
  /** Source offset just after decoded char i. */
  private readonly ends: Int32Array | null;

  constructor(
    private readonly base: number,
    private readonly length: number,
    starts: Int32Array | null = null,
    ends: Int32Array | null = null,
    private readonly endOffset: number = base + length,
    /** Added to the tables' offsets: a map reused after an edit earlier in the text. */
    private readonly shift: number = 0,
  ) {
    this.starts = starts;
    this.ends = ends;
  }

  /** The same map for text that moved by `delta` (the tables are shared, not copied). */
  shifted(delta: number): TextMap {
    if (delta === 0) return this;
    return new TextMap(this.base + delta, this.length, this.starts, this.ends, this.endOffset + delta, this.shift + delta);
  }

  /** A map where decoded char i sits at source offset base + i. */
  static linear(base: number, length: number): TextMap {
    return new TextMap(base, length);
  }

  /** Source offset of the start of decoded char i (i may equal the length: the end). */
  start(i: number): number {
    if (i >= this.length) return this.endOffset;
    if (i < 0) i = 0;
    return this.starts ? this.starts[i]! + this.shift : this.base + i;
  }

  /** Source offset just after decoded char i. */
  end(i: number): number {
    if (i >= this.length) return this.endOffset;
    if (i < 0) return this.start(0);
    return this.ends ? this.ends[i]! + this.shift : this.base + i + 1;
  }

  /** The source range of decoded chars [a, b). An empty range sits where char a would start. */
  span(a: number, b: number): Span {
    if (b <= a) {
      const at = this.start(a);
      return { from: at, to: at };
    }
    return { from: this.start(a), to: this.end(b - 1) };
  }
}
