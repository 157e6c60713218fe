// A document's entries after edits, held as runs of earlier lists instead of one array: an edit
// keeps the entries before it, adds the re-read ones, and notes that those after it moved (by
// characters and by index), without wrapping each of them again. Typing in a file of 107,000
// lines made 107,000 entries per keystroke; now an entry after the edit is made when asked for
// (once per list, so it stays the same object), and an edit costs what it touched.
import { Entry } from './entry.ts';

/** Entries src[lo, hi) at list index (src index + offset), each `shift` characters further on. */
interface Run {
  readonly src: readonly Entry[];
  readonly lo: number;
  readonly hi: number;
  readonly offset: number;
  readonly shift: number;
  /** The entries made for this run, by src index; null when src's own entries are the list's. Shared by runs placed alike. */
  readonly made: Map<number, Entry> | null;
}

/** Past this many runs (edits in many places) the list is made again as one array. */
const MAX_RUNS = 24;

export class EntryList {
  /** Every entry, once asked for. */
  private built: readonly Entry[] | null = null;
  /** The list index where each run begins. */
  private readonly starts: number[];

  private constructor(private readonly runs: readonly Run[], readonly length: number) {
    this.starts = runs.map((r) => r.lo + r.offset);
  }

  /** The list of these entries (each numbered with its place in it, as the lexer numbers them). */
  static of(entries: readonly Entry[]): EntryList {
    const list = new EntryList(entries.length ? [{ src: entries, lo: 0, hi: entries.length, offset: 0, shift: 0, made: null }] : [], entries.length);
    list.built = entries;
    return list;
  }

  /** Entry i (0 <= i < length), the same object each time. */
  at(i: number): Entry | undefined {
    if (i < 0 || i >= this.length) return undefined;
    if (this.built) return this.built[i];
    const runs = this.runs, starts = this.starts;
    let lo = 0, hi = runs.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (starts[mid]! <= i) lo = mid;
      else hi = mid - 1;
    }
    const r = runs[lo]!;
    const k = i - r.offset;
    const e = r.src[k]!;
    if (!r.made) return e;
    let m = r.made.get(k);
    if (!m) r.made.set(k, (m = new Entry(e.core, e.shift + r.shift, i)));
    return m;
  }

  /** Every entry, in order (made once). */
  all(): readonly Entry[] {
    if (this.built) return this.built;
    const out: Entry[] = [];
    for (const r of this.runs) {
      const made = r.made;
      for (let k = r.lo; k < r.hi; k++) {
        const e = r.src[k]!;
        if (!made) {
          out.push(e);
          continue;
        }
        let m = made.get(k);
        if (!m) made.set(k, (m = new Entry(e.core, e.shift + r.shift, k + r.offset)));
        out.push(m);
      }
    }
    return (this.built = out);
  }

  /** Calls `f` with each entry's core and where it sits now (its shift), without making the entries. */
  forEachCore(f: (e: Entry, shift: number) => void): void {
    for (const r of this.runs) for (let k = r.lo; k < r.hi; k++) {
      const e = r.src[k]!;
      f(e, e.shift + r.shift);
    }
  }

  /**
   * The list after an edit: its first `kept` entries, then `fresh` (numbered from `kept` on),
   * then, when j >= 0, its entries from index j on, `delta` characters further on.
   */
  edited(kept: number, fresh: readonly Entry[], j: number, delta: number): EntryList {
    const runs: Run[] = [];
    this.clip(0, kept, 0, 0, runs);
    if (fresh.length) runs.push({ src: fresh, lo: 0, hi: fresh.length, offset: kept, shift: 0, made: null });
    const moved = kept + fresh.length - (j < 0 ? this.length : j);
    if (j >= 0) this.clip(j, this.length, moved, delta, runs);
    const list = new EntryList(runs, this.length + moved);
    return runs.length > MAX_RUNS ? EntryList.of(list.all()) : list;
  }

  /** Pushes the runs for list indices [a, b), moved `by` places and `delta` characters. */
  private clip(a: number, b: number, by: number, delta: number, out: Run[]): void {
    if (a >= b) return;
    for (const r of this.runs) {
      const lo = Math.max(r.lo, a - r.offset), hi = Math.min(r.hi, b - r.offset);
      if (lo >= hi) continue;
      const offset = r.offset + by, shift = r.shift + delta;
      let made = r.made;
      if (by !== 0 || delta !== 0) {
        // src's own entries fit where their own index and shift put them; else they are made.
        made = shift === 0 && r.src[lo]!.index === lo + offset ? null : new Map();
      }
      out.push({ src: r.src, lo, hi, offset, shift, made });
    }
  }
}
