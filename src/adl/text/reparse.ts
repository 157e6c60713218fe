// Re-reading a text after an edit: only the lines around the change are read again; the others
// keep their cores (entry.ts), moved by the edit's length where they come after it.
import { Entry } from './entry.ts';
import { EntryList } from './entry-list.ts';
import { SpanList } from './span-list.ts';
import { lex, Result, type PropertiesResult } from './properties.ts';
import type { Span } from './span.ts';

/** Whether a[i, i+len) equals b[j, j+len), compared natively (far faster than a character loop). */
function same(a: string, i: number, b: string, j: number, len: number): boolean {
  return a.slice(i, i + len) === b.slice(j, j + len);
}

/** Length of the common prefix of a and b. */
export function commonPrefix(a: string, b: string): number {
  const n = Math.min(a.length, b.length);
  let i = 0, step = 256;
  while (i < n) {
    const s = Math.min(step, n - i);
    if (same(a, i, b, i, s)) {
      i += s;
      if (step < 65536) step *= 2;
    } else if (s <= 32) break;
    else step = s >> 2;
  }
  while (i < n && a.charCodeAt(i) === b.charCodeAt(i)) i++;
  return i;
}

/** Length of the common suffix of a and b, at most `max`. */
export function commonSuffix(a: string, b: string, max: number): number {
  const na = a.length, nb = b.length;
  let i = 0, step = 256;
  while (i < max) {
    const s = Math.min(step, max - i);
    if (same(a, na - i - s, b, nb - i - s, s)) {
      i += s;
      if (step < 65536) step *= 2;
    } else if (s <= 32) break;
    else step = s >> 2;
  }
  while (i < max && a.charCodeAt(na - 1 - i) === b.charCodeAt(nb - 1 - i)) i++;
  return i;
}

/**
 * For results assemble() made from `prev`: its entries [0, kept) kept, `count` read again, then
 * (j >= 0) its entries from j on moved by `delta`, each of them read from at or after old
 * offset `after` (movedOnly and rereadRange need look at the re-read ones only).
 */
export interface Reread {
  readonly prev: PropertiesResult;
  readonly kept: number;
  readonly count: number;
  readonly j: number;
  readonly delta: number;
  readonly after: number;
}

/** A re-read's result, which knows how it was made (per result, not in a module-level map). */
class RereadResult extends Result {
  constructor(list: EntryList, comments: SpanList, readonly reread: Reread) {
    super(list, comments);
  }
}

/** How `next` was made from `prev` by a re-read, or null when it was not (read afresh, or from another). */
export function rereadOf(prev: PropertiesResult, next: PropertiesResult): Reread | null {
  const r = next instanceof RereadResult ? next.reread : null;
  return r && r.prev === prev ? r : null;
}

/** A result's entries as a list (a result is always the lexer's). */
const listOf = (r: PropertiesResult): EntryList => (r instanceof Result ? r.list : EntryList.of(r.entries));
/** A result's comment lines as a list. */
const spansOf = (r: PropertiesResult): SpanList => (r instanceof Result ? r.spans : SpanList.of(r.comments));

/** First index in [lo, hi) whose entry fails `before`, for entries in text order. */
function firstNot(olds: EntryList, lo: number, hi: number, before: (e: Entry) => boolean): number {
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (before(olds.at(mid)!)) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

/**
 * parseProperties(text), reusing `prev` (the result for `prevText`). The reader starts a logical
 * line knowing nothing but its offset, so: lines it finished before the first changed character
 * are kept as they are; reading restarts after the last of them and stops at the first line start
 * after the change that, moved back by the edit's length, is a line start of `prev` too. From
 * there on it would read what it read before.
 */
export function reparseProperties(text: string, prevText: string, prev: PropertiesResult): PropertiesResult {
  const olds = listOf(prev);
  const p = commonPrefix(prevText, text);
  const s = commonSuffix(prevText, text, Math.min(prevText.length, text.length) - p);
  const delta = text.length - prevText.length;
  // Lines read to an end before p (strictly: a line read to the end of the text also saw that end).
  const kept = firstNot(olds, 0, olds.length, (e) => e.readTo < p);
  const restart = kept > 0 ? olds.at(kept - 1)!.readTo : 0;
  const comments: Span[] = [];
  // Old line starts, the reader's last start (after the last entry) included, are where it may resume.
  const tail = olds.length > 0 ? olds.at(olds.length - 1)!.readTo : 0;
  let j = kept;
  let resumeAt = -1;
  const unchangedFrom = text.length - s;
  const stop = (offset: number): boolean => {
    if (offset < unchangedFrom) return false;
    const before = offset - delta;
    while (j < olds.length && olds.at(j)!.readFrom < before) j++;
    if (j < olds.length ? olds.at(j)!.readFrom === before : tail === before) {
      resumeAt = before;
      return true;
    }
    return false;
  };
  const fresh: Entry[] = [];
  lex(text, restart, fresh, comments, stop, true, kept);
  return assemble(prev, olds, kept, fresh, resumeAt >= 0 ? j : -1, delta, restart, comments, resumeAt);
}

/**
 * The entries and comments after a re-read: the `kept` first old entries, the `fresh` ones, then
 * from old entry `j` on (none when j < 0) the old ones moved by `delta`; the old comments before
 * `restart`, the fresh ones (`comments`, among the fresh entries), then with the old entries the
 * old comments from `resumeAt` (old offsets) on.
 */
function assemble(prev: PropertiesResult, olds: EntryList, kept: number, fresh: Entry[], j: number, delta: number, restart: number, comments: Span[], resumeAt: number): PropertiesResult {
  return new RereadResult(olds.edited(kept, fresh, j, delta), spansOf(prev).edited(restart, comments, j >= 0 ? resumeAt : -1, delta),
    { prev, kept, count: fresh.length, j, delta, after: j >= 0 && j < olds.length ? olds.at(j)!.readFrom : Infinity });
}

/** A text read in pieces: the editor's document, whose lines need not be joined for an edit. */
export interface TextSource {
  readonly length: number;
  slice(from: number, to: number): string;
}

/**
 * reparseProperties for an edit known by its range (old [from, to) became `inserted` characters),
 * reading only the lines it touched, sliced from `text`: a drag step then never joins the whole
 * text. The re-read starts as there; it ends at the first old line start at or after the edit,
 * and the result must be what a reading of the whole text would give, so this answers null
 * (read the whole text) when the end of that slice could read differently there: no line break
 * (the edit ran up to it), a line continued by a backslash, or a last line that is no longer an
 * entry's (a comment is read with the entry after it).
 */
export function reparseEdit(text: TextSource, prev: PropertiesResult, from: number, to: number, inserted: number): PropertiesResult | null {
  const olds = listOf(prev);
  const delta = inserted - (to - from);
  const kept = firstNot(olds, 0, olds.length, (e) => e.readTo < from);
  const restart = kept > 0 ? olds.at(kept - 1)!.readTo : 0;
  const j = firstNot(olds, kept, olds.length, (e) => e.readFrom < to);
  const end = j < olds.length ? olds.at(j)!.readFrom + delta : text.length;
  const slice = text.slice(restart, end);
  const fresh: Entry[] = [];
  const local: Span[] = [];
  lex(slice, 0, fresh, local, null, true, kept, restart);
  if (j < olds.length) {
    const last = fresh[fresh.length - 1];
    if (!last || last.readTo !== end || !endsLine(slice)) return null;
  }
  const comments = local.map((c) => ({ from: c.from + restart, to: c.to + restart }));
  return assemble(prev, olds, kept, fresh, j < olds.length ? j : -1, delta, restart, comments, j < olds.length ? olds.at(j)!.readFrom : 0);
}

/**
 * Whether the entries after an edit of old [from, to) (`delta` characters longer) are the old
 * ones with those read again unchanged but for their place: the same keys and values, every
 * one of them wholly after the edit and moved by `delta`, the ones before it the same objects.
 * Then everything read from the entries (model and diagnostics) only moves with them.
 */
export function movedOnly(prev: PropertiesResult, next: PropertiesResult, to: number, delta: number): boolean {
  if (prev.entryCount !== next.entryCount) return false;
  // Of a re-read, only the lines read again need a look: those before are the same objects, and
  // those after were moved as a whole (when they all lie after the edit).
  const r = rereadOf(prev, next);
  const start = r ? r.kept : 0;
  const end = r && (r.j < 0 || (r.delta === delta && r.after >= to)) ? r.kept + r.count : next.entryCount;
  let i = start;
  while (i < end && next.entryAt(i) === prev.entryAt(i)) i++;
  for (; i < end; i++) {
    const e = next.entryAt(i)!, o = prev.entryAt(i)!;
    const a = e.core, b = o.core, s = e.shift, t = o.shift + delta;
    if (b.from + o.shift < to) return false;
    if (a === b) {
      if (s !== t) return false;
      continue;
    }
    // A line read again: plain text only (no escapes or lexer errors, whose maps would need comparing).
    if (a.key !== b.key || a.value !== b.value || a.errors || b.errors || a.keyMap || b.keyMap || a.valueMap || b.valueMap) return false;
    if (a.from + s !== b.from + t || a.to + s !== b.to + t || a.keyFrom + s !== b.keyFrom + t || a.keyTo + s !== b.keyTo + t ||
      a.valueFrom + s !== b.valueFrom + t || a.valueTo + s !== b.valueTo + t) return false;
  }
  return true;
}

/**
 * The index range [from, to) outside which `next`'s entries are `prev`'s lines at the same
 * index (sameLine, perhaps moved), when both have as many entries; null when that is not known
 * without comparing them all.
 */
export function rereadRange(prev: PropertiesResult, next: PropertiesResult): { from: number; to: number } | null {
  const r = rereadOf(prev, next);
  return r && prev.entryCount === next.entryCount ? { from: r.kept, to: r.kept + r.count } : null;
}

/**
 * Whether `s` ends with a line break that ends a logical line: not after an odd run of
 * backslashes (a continuation, which a reading of the whole text would follow onto the next line).
 */
function endsLine(s: string): boolean {
  let i = s.length - 1;
  const c = s.charCodeAt(i);
  if (c !== 0x0a && c !== 0x0d) return false;
  i--;
  if (c === 0x0a && s.charCodeAt(i) === 0x0d) i--;
  let n = 0;
  while (i >= 0 && s.charCodeAt(i) === 0x5c) {
    n++;
    i--;
  }
  return n % 2 === 0;
}
