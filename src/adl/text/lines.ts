// Line numbers of source offsets, for messages ("given again on line 12") and the CLI's
// line:column positions: the line starts are found once, when first asked for, then each offset
// is a binary search (a 5 MB line with many marks stays fast). CRLF, CR and LF each end a line.
export class LineFinder {
  private starts: number[] | null = null;

  constructor(private readonly text: string) {}

  /** The 1-based line of a source offset. */
  line(offset: number): number {
    return this.index(offset) + 1;
  }

  /** The 1-based line and column (in UTF-16 units) of a source offset. */
  position(offset: number): { line: number; column: number } {
    const i = this.index(offset);
    return { line: i + 1, column: offset - this.starts![i]! + 1 };
  }

  private index(offset: number): number {
    const starts = (this.starts ??= lineStarts(this.text));
    let lo = 0, hi = starts.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (starts[mid]! <= offset) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  }
}

function lineStarts(text: string): number[] {
  const starts = [0];
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c === 10 || (c === 13 && text.charCodeAt(i + 1) !== 10)) starts.push(i + 1);
  }
  return starts;
}
