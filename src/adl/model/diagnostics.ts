import type { Span } from '../text/span.ts';

export type Severity = 'error' | 'warning' | 'info';

/** A problem found in an ADL text, with the exact source range of its cause. */
export interface Diagnostic {
  severity: Severity;
  /** Stable identifier, e.g. `missing-reserved-key`; tests and quick fixes key on it. */
  code: DiagnosticCode;
  message: string;
  from: number;
  to: number;
  /** What the problem is about, where the code alone does not say (the missing key's name). */
  subject?: string;
}

/** Every diagnostic the core can report, with its severity. Errors are what the game refuses. */
export const DIAGNOSTIC_CODES = {
  // Rejected by the loader (ADL-ENGINE.md §6).
  'bad-unicode-escape': 'error',
  'missing-reserved-key': 'error',
  'reserved-key-case': 'error',
  'config-size-missing': 'error',
  'config-size-invalid': 'error',
  'config-originx-missing': 'error',
  'config-originx-invalid': 'error',
  'frame-size-invalid': 'error',
  'empty-piece': 'error',
  'space-after-semicolon': 'error',
  'space-in-vector': 'error',
  'tab-in-piece': 'error',
  'vector-expected': 'error',
  'number-out-of-range': 'error',
  'skeleton-missing': 'error',
  'skeleton-ref-invalid': 'error',
  'anim-delay-missing': 'error',
  'anim-delay-invalid': 'error',
  'anim-row-missing': 'error',
  'anim-row-invalid': 'error',
  'anim-no-frames': 'error',
  'anim-bad-name': 'error',
  'frame-missing': 'error',
  'frame-unknown-joint': 'error',
  'frame-number-invalid': 'error',
  'no-animation': 'error',
  // Loads, but surprises (§7).
  'byte-order-mark': 'warning',
  'frame-zero': 'warning',
  'sheet-widened': 'warning',
  'row-shared': 'warning',
  'row-below-one': 'warning',
  'delay-clamped': 'warning',
  'delay-negative': 'warning',
  'bodypart-case': 'warning',
  'bodypart-unused': 'warning',
  'bodypart-duplicate': 'warning',
  'joint-no-bodypart': 'info',
  'part-image-missing': 'warning',
  'equipment-slot-empty': 'info',
  'part-image-unreadable': 'warning',
  'anchor-outside-image': 'warning',
  'duplicate-key': 'warning',
  'duplicate-key-case': 'warning',
  'originx-fraction': 'warning',
  'row-fraction': 'warning',
  'originx-outside': 'warning',
  'joint-named-all': 'warning',
  'joint-duplicate': 'warning',
  'piece-extra-text': 'warning',
  'name-whitespace': 'warning',
  'key-unused': 'info',
  // Loads, but the game around the loader fails or drifts (§8); need the file's name, images or siblings.
  'player-run-missing': 'error',
  'player-idle-missing': 'warning',
  'layer-run-missing': 'warning',
  'layer-idle-missing': 'warning',
  'portrait-part-missing': 'error',
  'layer-anim-missing': 'warning',
  'layer-anim-extra': 'warning',
  'layer-frames-differ': 'warning',
  'layer-delay-differs': 'warning',
  'layer-skeleton-differs': 'warning',
} as const satisfies Record<string, Severity>;

export type DiagnosticCode = keyof typeof DIAGNOSTIC_CODES;

/** A report as it was made, before the sink dropped repeats: replayed later in the same order. */
export interface Recorded {
  code: DiagnosticCode;
  from: number;
  to: number;
  message: string;
  subject: string | undefined;
}

/** Where checks report what they find. */
export interface Reporter {
  add(code: DiagnosticCode, span: Span, message: string, subject?: string): void;
}

const NO_REPORTS: readonly Recorded[] = [];

/** Keeps reports to replay them later, with `shift` taken off their offsets (the entry's own offsets). */
export class Recorder implements Reporter {
  private list: Recorded[] | null = null;

  constructor(private readonly shift: number) {}

  add(code: DiagnosticCode, span: Span, message: string, subject?: string): void {
    (this.list ??= []).push({ code, from: span.from - this.shift, to: span.to - this.shift, message, subject });
  }

  get reports(): readonly Recorded[] {
    return this.list ?? NO_REPORTS;
  }
}

/** Collects diagnostics, each with the severity its code carries. */
export class DiagnosticSink implements Reporter {
  readonly list: Diagnostic[] = [];
  private readonly seen = new Set<string>();

  /** Adds a diagnostic; the same code on the same range is reported once (`;;` is one slip). */
  add(code: DiagnosticCode, span: Span, message: string, subject?: string): void {
    const id = `${code}@${span.from}:${span.to}`;
    if (this.seen.has(id)) return;
    this.seen.add(id);
    const d: Diagnostic = { severity: DIAGNOSTIC_CODES[code], code, message, from: span.from, to: span.to };
    if (subject !== undefined) d.subject = subject;
    this.list.push(d);
  }

  /** Reports recorded ones, moved by `shift`, as if they were made now. */
  replay(list: readonly Recorded[], shift: number): void {
    for (const r of list) this.add(r.code, { from: r.from + shift, to: r.to + shift }, r.message, r.subject);
  }

  get hasError(): boolean {
    return this.list.some((d) => d.severity === 'error');
  }
}

/** Sorts by position, then errors before warnings before infos. */
export function sortDiagnostics(list: Diagnostic[]): Diagnostic[] {
  const rank: Record<Severity, number> = { error: 0, warning: 1, info: 2 };
  return list.sort((a, b) => a.from - b.from || rank[a.severity] - rank[b.severity] || a.to - b.to);
}
