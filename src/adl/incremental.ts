// Re-reading a text after an edit: only the lines around the change are read again; the others
// keep their cores (entry.ts), moved by the edit's length where they come after it.
import { Entry } from './entry.ts';
import { finish, lex, parseProperties, type PropertiesResult } from './properties.ts';

/** Whether a[i, i+len) equals b[j, j+len), compared natively (a character loop is 100x slower). */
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
 * parseProperties(text), reusing `prev` (the result for `prevText`). The reader starts a logical
 * line knowing nothing but its offset, so: lines it finished before the first changed character
 * are kept as they are; reading restarts after the last of them and stops at the first line start
 * after the change that, moved back by the edit's length, is a line start of `prev` too. From
 * there on it would read what it read before.
 */
export function reparseProperties(text: string, prevText: string, prev: PropertiesResult): PropertiesResult {
  const old = prev.entries;
  if (!old.every((e) => e instanceof Entry)) return parseProperties(text);
  const olds = old as Entry[];
  const p = commonPrefix(prevText, text);
  const s = commonSuffix(prevText, text, Math.min(prevText.length, text.length) - p);
  const delta = text.length - prevText.length;
  // Lines read to an end before p (strictly: a line read to the end of the text also saw that end).
  let lo = 0, hi = olds.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (olds[mid]!.readTo < p) lo = mid + 1;
    else hi = mid;
  }
  const kept = lo;
  const restart = kept > 0 ? olds[kept - 1]!.readTo : 0;
  const comments = prev.comments.filter((c) => c.from < restart);
  // Old line starts, the reader's last start (after the last entry) included, are where it may resume.
  const tail = olds.length > 0 ? olds[olds.length - 1]!.readTo : 0;
  let j = kept;
  let resumeAt = -1;
  const unchangedFrom = text.length - s;
  const stop = (offset: number): boolean => {
    if (offset < unchangedFrom) return false;
    const before = offset - delta;
    while (j < olds.length && olds[j]!.readFrom < before) j++;
    if (j < olds.length ? olds[j]!.readFrom === before : tail === before) {
      resumeAt = before;
      return true;
    }
    return false;
  };
  const fresh: Entry[] = [];
  lex(text, restart, fresh, comments, stop, true, kept);
  let entries: Entry[];
  if (resumeAt >= 0 && delta === 0 && kept + fresh.length === j) {
    // As many entries as before and none moved (a drag step): one copy, the re-read ones in place.
    // Growing an array of 5,000 by pushes allocated it two or three times over.
    entries = olds.slice();
    for (let i = 0; i < fresh.length; i++) entries[kept + i] = fresh[i]!;
  } else {
    entries = olds.slice(0, kept);
    for (const e of fresh) entries.push(e);
    if (resumeAt >= 0) {
      for (let k = j; k < olds.length; k++) {
        const e = olds[k]!;
        entries.push(delta === 0 && e.index === entries.length ? e : new Entry(e.core, e.shift + delta, entries.length));
      }
    }
  }
  if (resumeAt >= 0) {
    for (const c of prev.comments) {
      if (c.from >= resumeAt) comments.push(delta === 0 ? c : { from: c.from + delta, to: c.to + delta });
    }
  }
  return finish(entries, comments);
}
