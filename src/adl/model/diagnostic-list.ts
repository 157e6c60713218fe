// A document's diagnostics after edits that only moved them (typing in a comment of a file with
// 100,000 problems): the list before the edits and, by index, how far each suffix moved. Moving
// 100,000 diagnostics on every keystroke made typing slow with the number of problems; the
// editor needs only the counts and the first marks, which this gives without the whole list.
import type { Diagnostic, DiagnosticCode } from './diagnostics.ts';

/** How many diagnostics of each severity, and which codes are errors (the game's verdict reads them). */
export interface DiagnosticCounts {
  total: number;
  errors: number;
  warnings: number;
  infos: number;
  errorCodes: ReadonlySet<DiagnosticCode>;
}

const counted = new WeakMap<readonly Diagnostic[], DiagnosticCounts>();

/** The counts of a list (kept per list: the same list is counted once). */
export function countDiagnostics(list: readonly Diagnostic[]): DiagnosticCounts {
  let c = counted.get(list);
  if (c) return c;
  let errors = 0, warnings = 0;
  const errorCodes = new Set<DiagnosticCode>();
  for (const d of list) {
    if (d.severity === 'error') {
      errors++;
      errorCodes.add(d.code);
    } else if (d.severity === 'warning') warnings++;
  }
  c = { total: list.length, errors, warnings, infos: list.length - errors - warnings, errorCodes };
  counted.set(list, c);
  return c;
}

/** A diagnostic `delta` further on (a literal of the sink's shape: spreading 100,000 of them took a second). */
export function movedDiagnostic(d: Diagnostic, delta: number): Diagnostic {
  const m: Diagnostic = { severity: d.severity, code: d.code, message: d.message, from: d.from + delta, to: d.to + delta };
  if (d.subject !== undefined) m.subject = d.subject;
  return m;
}

/**
 * `base` (sorted by position, as sortDiagnostics leaves it) with the diagnostics from index
 * `at[k]` on moved by `by[k]` more (`at` ascending, one step per index). Stays sorted: a move
 * that would reorder is not made this way (see moveAfter).
 */
export class MovedDiagnostics {
  private built: Diagnostic[] | null = null;

  private constructor(
    private readonly base: readonly Diagnostic[],
    private readonly at: readonly number[],
    private readonly by: readonly number[],
    readonly counts: DiagnosticCounts,
  ) {}

  /** A list as a starting point, or null when its positions do not rise with the index. */
  static of(list: readonly Diagnostic[] | MovedDiagnostics): MovedDiagnostics | null {
    if (list instanceof MovedDiagnostics) return list;
    for (let i = 1; i < list.length; i++) if (list[i]!.from < list[i - 1]!.from) return null;
    return new MovedDiagnostics(list, [], [], countDiagnostics(list));
  }

  get length(): number {
    return this.base.length;
  }

  /** How far diagnostic i has moved. */
  private shiftOf(i: number): number {
    let s = 0;
    for (let k = 0; k < this.at.length && this.at[k]! <= i; k++) s += this.by[k]!;
    return s;
  }

  /**
   * The list with every diagnostic at or after offset `to` moved by `delta` (load.ts's movedEdit:
   * an edit of [from, to) that moved what follows it), or null when that would change their
   * order: a diagnostic before `to` would then come after a moved one.
   */
  moveAfter(to: number, delta: number): MovedDiagnostics | null {
    const n = this.base.length;
    // The first one at or after `to`: positions rise with the index.
    let lo = 0, hi = n;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (this.base[mid]!.from + this.shiftOf(mid) < to) lo = mid + 1;
      else hi = mid;
    }
    if (lo === n) return this;
    if (lo > 0 && delta < 0 && this.base[lo - 1]!.from + this.shiftOf(lo - 1) >= this.base[lo]!.from + this.shiftOf(lo) + delta) return null;
    const at = this.at.slice(), by = this.by.slice();
    let k = 0;
    while (k < at.length && at[k]! < lo) k++;
    if (at[k] === lo) by[k]! += delta;
    else {
      at.splice(k, 0, lo);
      by.splice(k, 0, delta);
    }
    return new MovedDiagnostics(this.base, at, by, this.counts);
  }

  /** The first `count` diagnostics, each where it is now. */
  head(count: number): Diagnostic[] {
    if (this.built) return this.built.length > count ? this.built.slice(0, count) : this.built;
    return this.slice(Math.min(count, this.base.length));
  }

  /** The whole list (built once). */
  all(): Diagnostic[] {
    return (this.built ??= this.slice(this.base.length));
  }

  private slice(n: number): Diagnostic[] {
    const out = new Array<Diagnostic>(n);
    let k = 0, s = 0;
    for (let i = 0; i < n; i++) {
      while (k < this.at.length && this.at[k] === i) s += this.by[k++]!;
      const d = this.base[i]!;
      out[i] = s === 0 ? d : movedDiagnostic(d, s);
    }
    return out;
  }
}
