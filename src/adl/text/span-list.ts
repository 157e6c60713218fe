// A document's comment lines after edits, held as runs of earlier lists (as EntryList holds the
// entries): an edit keeps the comments before it, adds the re-read ones, and notes that those
// after it moved, without copying them. A file of 107,000 comment lines copied all of them on
// every keystroke.
import type { Span } from './span.ts';

/** Spans src[lo, hi), each `shift` characters further on. */
interface Run {
  readonly src: readonly Span[];
  readonly lo: number;
  readonly hi: number;
  readonly shift: number;
}

/** Past this many runs (edits in many places) the list is made again as one array. */
const MAX_RUNS = 24;

/** Spans in text order that do not overlap (comment lines), so both ends ascend. */
export class SpanList {
  /** Every span, once asked for. */
  private built: readonly Span[] | null = null;

  private constructor(private readonly runs: readonly Run[], readonly length: number) {}

  static of(spans: readonly Span[]): SpanList {
    const list = new SpanList(spans.length ? [{ src: spans, lo: 0, hi: spans.length, shift: 0 }] : [], spans.length);
    list.built = spans;
    return list;
  }

  /** Every span, in order (made once). */
  all(): readonly Span[] {
    if (this.built) return this.built;
    const out: Span[] = [];
    for (const r of this.runs) for (let k = r.lo; k < r.hi; k++) out.push(moved(r.src[k]!, r.shift));
    return (this.built = out);
  }

  /** The spans that reach [from, to] (end `to` included, as a decoration's range is), in order. */
  within(from: number, to: number): Span[] {
    const out: Span[] = [];
    for (const r of this.runs) {
      if (r.src[r.hi - 1]!.to + r.shift < from) continue;
      for (let k = first(r, (s) => s.to + r.shift < from); k < r.hi; k++) {
        const s = r.src[k]!;
        if (s.from + r.shift > to) return out;
        out.push(moved(s, r.shift));
      }
    }
    return out;
  }

  /**
   * The list after an edit: its spans that begin before `restart`, then `fresh` (in the new
   * text's offsets), then, when resumeAt >= 0, its spans from old offset resumeAt on, `delta`
   * characters further on.
   */
  edited(restart: number, fresh: readonly Span[], resumeAt: number, delta: number): SpanList {
    const runs: Run[] = [];
    let length = 0;
    const keep = (r: Run, lo: number, hi: number, shift: number) => {
      if (lo >= hi) return;
      runs.push({ src: r.src, lo, hi, shift });
      length += hi - lo;
    };
    for (const r of this.runs) {
      if (r.src[r.lo]!.from + r.shift >= restart) break;
      keep(r, r.lo, first(r, (s) => s.from + r.shift < restart), r.shift);
    }
    if (fresh.length) keep({ src: fresh, lo: 0, hi: fresh.length, shift: 0 }, 0, fresh.length, 0);
    if (resumeAt >= 0) {
      for (const r of this.runs) {
        if (r.src[r.hi - 1]!.from + r.shift < resumeAt) continue;
        keep(r, first(r, (s) => s.from + r.shift < resumeAt), r.hi, r.shift + delta);
      }
    }
    const list = new SpanList(runs, length);
    return runs.length > MAX_RUNS ? SpanList.of(list.all()) : list;
  }
}

function moved(s: Span, shift: number): Span {
  return shift === 0 ? s : { from: s.from + shift, to: s.to + shift };
}

/** The first index of the run whose span fails `before` (hi when none does). */
function first(r: Run, before: (s: Span) => boolean): number {
  let lo = r.lo, hi = r.hi;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (before(r.src[mid]!)) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}
