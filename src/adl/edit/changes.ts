/**
 * One replacement in the document, CodeMirror's ChangeSpec shape: offsets into the ORIGINAL
 * text, `to` exclusive. A list of them is sorted and non-overlapping.
 */
export interface TextChange {
  from: number;
  to: number;
  insert: string;
}

/** What every edit returns: the changes for one transaction, or why nothing can be written. */
export type EditResult =
  | {
      ok: true;
      changes: TextChange[];
      /** Where to put the cursor, as an offset into the text AFTER the changes. */
      selection?: number;
      /** Something the artist should know, e.g. that a renamed part now needs another image file. */
      note?: string;
    }
  | { ok: false; reason: string };

/** A refusal with an artist-readable reason. */
export function fail(reason: string): EditResult {
  return { ok: false, reason };
}

/** A successful edit; the changes are sorted and checked for overlap here. */
export function done(changes: TextChange[], selection?: number, note?: string): EditResult {
  const sorted = normalizeChanges(changes);
  const result: EditResult = { ok: true, changes: sorted };
  if (selection !== undefined) result.selection = selection;
  if (note !== undefined) result.note = note;
  return result;
}

/** Sorts changes and drops no-ops; throws on overlap, which would be a bug in an edit. */
export function normalizeChanges(changes: TextChange[]): TextChange[] {
  const list = changes
    .filter((c) => c.from !== c.to || c.insert !== '')
    .sort((a, b) => a.from - b.from || a.to - b.to);
  for (let i = 1; i < list.length; i++) {
    const prev = list[i - 1]!;
    const cur = list[i]!;
    // Two insertions at one point are ambiguous for CodeMirror too; edits merge them instead.
    if (cur.from < prev.to || (cur.from === prev.from && prev.from === prev.to && cur.from === cur.to)) {
      throw new Error(`overlapping changes at ${prev.from}-${prev.to} and ${cur.from}-${cur.to}`);
    }
  }
  return list;
}

/** Applies changes (offsets into `text`) and returns the new text. */
export function applyChanges(text: string, changes: readonly TextChange[]): string {
  const list = normalizeChanges([...changes]);
  let out = '';
  let at = 0;
  for (const c of list) {
    if (c.from < at || c.to > text.length || c.from > c.to) throw new Error(`bad change ${c.from}-${c.to}`);
    out += text.slice(at, c.from) + c.insert;
    at = c.to;
  }
  return out + text.slice(at);
}

/**
 * Maps an offset of the original text into the changed text. An offset inside a replaced
 * range goes to the end of its insertion; at an insertion point it stays before it unless
 * `after` is set.
 */
export function mapOffset(changes: readonly TextChange[], pos: number, after = false): number {
  let delta = 0;
  for (const c of changes) {
    if (c.from > pos || (c.from === pos && c.to === pos && !after)) break;
    if (c.to > pos || (c.to === pos && c.from === pos)) return c.from + delta + c.insert.length;
    delta += c.insert.length - (c.to - c.from);
  }
  return pos + delta;
}

/**
 * The one change that turns `a` into `b` (common prefix and suffix kept). A drag computes each
 * step against its snapshot; this turns "snapshot + step" into a change of the current text.
 */
export function diffTexts(a: string, b: string): TextChange[] {
  if (a === b) return [];
  let start = 0;
  const max = Math.min(a.length, b.length);
  while (start < max && a.charCodeAt(start) === b.charCodeAt(start)) start++;
  let endA = a.length, endB = b.length;
  while (endA > start && endB > start && a.charCodeAt(endA - 1) === b.charCodeAt(endB - 1)) {
    endA--;
    endB--;
  }
  return [{ from: start, to: endA, insert: b.slice(start, endB) }];
}
