import type { AdlDocument, Animation } from '../model/model.ts';
import type { PropEntry } from '../text/properties.ts';
import type { Span } from '../text/span.ts';
import { frameNumbers } from '../render/layout.ts';
import { done, fail, mapOffset, type EditResult, type TextChange } from './changes.ts';
import { emptySeparator, entryLines, indentOf, lineEnding, lineStart, separatorOf } from './text.ts';

/**
 * Every entry whose key is frame n of the animation, in any case, ignored duplicates included:
 * renumbering only the live one would let an ignored copy take its place.
 */
function frameEntries(doc: AdlDocument, anim: string, n: number): PropEntry[] {
  const key = `${anim}_${n}`;
  return doc.props.entries.filter((e) => e.key.toUpperCase() === key);
}

/** The source span of the number after a key's last `_`. */
function keyDigits(entry: PropEntry): Span {
  return entry.keyMap.span(entry.key.lastIndexOf('_') + 1, entry.key.length);
}

/** Changes giving frames lo..hi of an animation the number m + delta: only the key digits. */
function renumberChanges(doc: AdlDocument, anim: string, lo: number, hi: number, delta: number): TextChange[] {
  const changes: TextChange[] = [];
  const animation = doc.model.animations.get(anim.toUpperCase());
  const numbers = animation ? frameNumbers(animation).filter((m) => m >= lo && m <= hi) : [];
  for (const m of numbers) {
    for (const e of frameEntries(doc, anim, m)) changes.push({ ...keyDigits(e), insert: String(m + delta) });
  }
  return changes;
}

function findAnimation(doc: AdlDocument, animation: string): Animation | string {
  return doc.model.animations.get(animation.toUpperCase()) ?? `There is no animation ${animation}.`;
}

/** The key prefix (`ANIM_RUN_`, case as written), separator and indent new frame lines copy from frame `near`. */
export function frameStyle(doc: AdlDocument, anim: Animation, near = 1): { prefix: string; sep: string; indent: string } {
  const like = (anim.frames.get(near) ?? [...anim.frames.values()][0])?.entry;
  if (!like) return { prefix: anim.entry.key + '_', sep: emptySeparator(separatorOf(doc.text, anim.entry)), indent: indentOf(doc.text, anim.entry) };
  return {
    prefix: like.key.slice(0, like.key.lastIndexOf('_') + 1),
    sep: emptySeparator(separatorOf(doc.text, like)),
    indent: indentOf(doc.text, like),
  };
}

/**
 * The change inserting new frame lines (`lines`, without line breaks) where frame `after` ends,
 * (which must exist), or before the first frame / after the animation's line when `after` is 0. Returns the insertion and
 * the offset (in the change's insert text) where the first line starts.
 */
export function insertFrameLines(doc: AdlDocument, anim: Animation, after: number, lines: string[]): { change: TextChange; lineAt: number } {
  const text = doc.text;
  const eol = lineEnding(text);
  if (after >= 1) {
    // Right at the end of the entry's text, so a trailing backslash stays with the last line.
    const at = anim.frames.get(after)!.entry.span.to;
    return { change: { from: at, to: at, insert: lines.map((l) => eol + l).join('') }, lineAt: eol.length };
  }
  const first = anim.frames.get(1) ?? [...anim.frames.values()].sort((a, b) => a.number - b.number)[0];
  if (first) {
    const at = lineStart(text, first.entry.span.from);
    return { change: { from: at, to: at, insert: lines.map((l) => l + eol).join('') }, lineAt: 0 };
  }
  const at = anim.entry.span.to;
  return { change: { from: at, to: at, insert: lines.map((l) => eol + l).join('') }, lineAt: eol.length };
}

function checkFrame(anim: Animation, n: number): string | null {
  if (anim.frames.has(n)) return null;
  return n === 0 ? 'Frame 0 is never shown; frames count from 1.' : `${anim.name}_${n} does not exist.`;
}

/** Inserts an empty frame n+1 after frame n (n = 0: before frame 1); later frames are renumbered in place. */
export function addFrameAfter(doc: AdlDocument, animation: string, n: number): EditResult {
  const anim = findAnimation(doc, animation);
  if (typeof anim === 'string') return fail(anim);
  if (!Number.isInteger(n) || n < 0 || n > anim.frameCount) return fail(`${anim.name} has frames 1 to ${anim.frameCount}.`);
  if (n > 0) {
    const bad = checkFrame(anim, n);
    if (bad) return fail(bad);
  }
  const style = frameStyle(doc, anim, n);
  const line = `${style.indent}${style.prefix}${n + 1}${style.sep}`;
  const { change, lineAt } = insertFrameLines(doc, anim, n, [line]);
  const changes = [change, ...renumberChanges(doc, anim.name, n + 1, anim.frameCount, 1)];
  return withSelection(changes, change, lineAt + line.length);
}

/** Inserts a copy of frame n as frame n+1; later frames are renumbered in place. */
export function duplicateFrame(doc: AdlDocument, animation: string, n: number): EditResult {
  const anim = findAnimation(doc, animation);
  if (typeof anim === 'string') return fail(anim);
  const bad = checkFrame(anim, n);
  if (bad) return fail(bad);
  const text = doc.text;
  const entry = anim.frames.get(n)!.entry;
  const digits = keyDigits(entry);
  const copy = text.slice(lineStart(text, entry.span.from), digits.from) + String(n + 1) + text.slice(digits.to, entry.span.to);
  const { change, lineAt } = insertFrameLines(doc, anim, n, [copy]);
  const changes = [change, ...renumberChanges(doc, anim.name, n + 1, anim.frameCount, 1)];
  return withSelection(changes, change, lineAt + indentOf(text, entry).length);
}

/** Deletes frame n (its whole lines, continuation lines included); later frames are renumbered. */
export function deleteFrame(doc: AdlDocument, animation: string, n: number): EditResult {
  const anim = findAnimation(doc, animation);
  if (typeof anim === 'string') return fail(anim);
  const bad = checkFrame(anim, n);
  if (bad) return fail(bad);
  if (anim.frameCount <= 1) return fail(`${anim.name} needs at least one frame; the game refuses an animation without frames.`);
  const text = doc.text;
  const changes: TextChange[] = frameEntries(doc, anim.name, n).map((e) => {
    const lines = entryLines(text, e);
    // The last line of the file has no line break after it: take the one before it instead.
    if (lines.to === text.length && lines.from > 0 && !/[\r\n]$/.test(text)) {
      const before = text[lines.from - 1] === '\n' && text[lines.from - 2] === '\r' ? 2 : 1;
      return { from: lines.from - before, to: lines.to, insert: '' };
    }
    return { ...lines, insert: '' };
  });
  changes.push(...renumberChanges(doc, anim.name, n + 1, anim.frameCount, -1));
  const at = Math.min(...changes.map((c) => c.from));
  const result = done(changes);
  return result.ok ? done(result.changes, mapOffset(result.changes, at)) : result;
}

/** Swaps frame n with frame n+dir by swapping the numbers in their keys; the text order stays. */
export function moveFrame(doc: AdlDocument, animation: string, n: number, dir: -1 | 1): EditResult {
  const anim = findAnimation(doc, animation);
  if (typeof anim === 'string') return fail(anim);
  const bad = checkFrame(anim, n);
  if (bad) return fail(bad);
  const m = n + dir;
  if (m < 1 || m > anim.frameCount) return fail(`${anim.name}_${n} is already the ${dir < 0 ? 'first' : 'last'} frame.`);
  const bad2 = checkFrame(anim, m);
  if (bad2) return fail(bad2);
  const changes = [
    ...frameEntries(doc, anim.name, n).map((e) => ({ ...keyDigits(e), insert: String(m) })),
    ...frameEntries(doc, anim.name, m).map((e) => ({ ...keyDigits(e), insert: String(n) })),
  ];
  return done(changes);
}

/** A result whose cursor goes `offset` characters into the text `change` inserts. */
function withSelection(changes: TextChange[], change: TextChange, offset: number): EditResult {
  const result = done(changes);
  if (!result.ok) return result;
  return done(result.changes, mapOffset(result.changes, change.from) + offset);
}
