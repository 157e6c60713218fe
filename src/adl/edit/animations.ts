import type { AdlDocument } from '../model/model.ts';
import type { PropEntry } from '../text/properties.ts';
import { done, fail, mapOffset, type EditResult, type TextChange } from './changes.ts';
import { endsInContinuation, escapeValueText, lineEnding, lineStart } from './text.ts';

const ANIM_NAME = /^ANIM_[A-Z]+$/;

/** Matches the frame keys of an animation (its key may hold regex characters). */
function frameKeyPattern(anim: string): RegExp {
  return new RegExp(`^${anim.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}_[0-9]+$`);
}

/** Why `name` cannot name a new animation (bad form, or the key or its frame keys taken), or null. */
export function animationNameProblem(doc: AdlDocument, name: string, except?: string): string | null {
  const upper = name.toUpperCase();
  if (!ANIM_NAME.test(upper)) {
    return `"${name}" cannot name an animation: the game only finds frames of names made of ANIM_ and letters (no digits, no second "_").`;
  }
  if (upper === except) return null;
  const frameKey = frameKeyPattern(upper);
  for (const key of doc.model.table.keys()) {
    if (key === upper) return `${upper} is already used in this file.`;
    if (frameKey.test(key)) return `${key} already exists, so ${upper} would take it as a frame.`;
  }
  return null;
}

/** The first free name among base, baseB, …, baseZ, baseBA, … (letters only, as animation names must be). */
function freeName(doc: AdlDocument, base: string): string {
  for (let i = 0; ; i++) {
    let suffix = '';
    for (let k = i; k > 0; k = Math.floor(k / 26)) suffix = String.fromCharCode(65 + (k % 26)) + suffix;
    const name = base + suffix;
    if (!animationNameProblem(doc, name)) return name;
  }
}

/** The row after the highest one in use, so a new animation never draws over another. */
function nextRow(doc: AdlDocument): number {
  let max = 0;
  for (const a of doc.model.animations.values()) if (a.row !== null) max = Math.max(max, a.row);
  return max + 1;
}

/** The change appending whole lines at the end of the text, in its line ending. */
function appendLines(doc: AdlDocument, lines: string[]): { change: TextChange; lineAt: number } {
  const text = doc.text;
  const eol = lineEnding(text);
  const endsWithBreak = /[\r\n]$/.test(text);
  // A blank line ends a continuation that would otherwise swallow the first new line.
  let prefix = text === '' || endsWithBreak ? '' : eol;
  if (endsInContinuation(text, doc.props)) prefix += eol;
  const insert = prefix + lines.join(eol) + (endsWithBreak ? eol : '');
  return { change: { from: text.length, to: text.length, insert }, lineAt: prefix.length };
}

/**
 * A new animation appended at the end: `NAME=DELAY 0.2;ROW k;SKELETON S` with an empty first
 * frame, on the row after the highest, using the skeleton listed first in the file.
 */
export function newAnimation(doc: AdlDocument, name?: string): EditResult {
  const animName = name ?? freeName(doc, 'ANIM_NEW');
  const problem = animationNameProblem(doc, animName);
  if (problem) return fail(problem);
  const skel = [...doc.model.skeletons.values()].sort((a, b) => a.entry.index - b.entry.index)[0];
  if (!skel) return fail('There is no skeleton to animate yet: add one such as SKELETON_STAND=HEAD 0,32;TORSO 0,22 first.');
  const lines = [`${animName}=DELAY 0.2;ROW ${nextRow(doc)};SKELETON ${escapeValueText(skel.entry.key)}`, `${animName}_1=`];
  const { change, lineAt } = appendLines(doc, lines);
  return done([change], change.from + lineAt);
}

/** The live entries of an animation and its frames (frame 0 included), in text order. */
function animationEntries(doc: AdlDocument, anim: string): PropEntry[] {
  const frameKey = frameKeyPattern(anim);
  return [...doc.model.table.values()]
    .filter((k) => k.key === anim || frameKey.test(k.key))
    .map((k) => k.entry)
    .sort((a, b) => a.index - b.index);
}

/** The span of the part of a key to rename: the whole key, or what precedes a frame's last `_`. */
function namePart(entry: PropEntry, anim: string): { from: number; to: number } {
  return entry.key.toUpperCase() === anim ? entry.keySpan : entry.keyMap.span(0, entry.key.lastIndexOf('_'));
}

/**
 * Copies an animation and all its frames under a new name (default NAMECOPY) on the next free
 * row, right after the original's last line; the copied lines keep their formatting.
 */
export function duplicateAnimation(doc: AdlDocument, animation: string, newName?: string): EditResult {
  const anim = doc.model.animations.get(animation.toUpperCase());
  if (!anim) return fail(`There is no animation ${animation}.`);
  const name = newName ?? freeName(doc, anim.name + 'COPY');
  const problem = animationNameProblem(doc, name);
  if (problem) return fail(problem);
  const pieces = doc.model.table.get(anim.name)!.pieces;
  const row = pieces.filter((p) => p.name.toUpperCase() === 'ROW').pop();
  if (!row || row.kind !== 'float') return fail(`Fix the ROW of ${anim.name} first: the copy needs a row of its own.`);
  const entries = animationEntries(doc, anim.name);
  if (entries.some((e) => doc.diagnostics.some((d) => d.code === 'bad-unicode-escape' && d.from >= e.span.from && d.from < e.span.to))) {
    return fail(`Cannot copy ${anim.name}: one of its lines has a malformed \\u escape. Fix that first.`);
  }
  const text = doc.text;
  const eol = lineEnding(text);
  const copies = entries.map((e) => {
    const start = lineStart(text, e.span.from);
    const subs = [{ ...namePart(e, anim.name), insert: name }];
    if (e === anim.entry) subs.push({ ...row.inputSpan!, insert: String(nextRow(doc)) });
    let out = text.slice(start, e.span.to);
    for (const s of subs.sort((a, b) => b.from - a.from)) out = out.slice(0, s.from - start) + s.insert + out.slice(s.to - start);
    return out;
  });
  const at = Math.max(...entries.map((e) => e.span.to));
  const insert = copies.map((c) => eol + c).join('');
  const first = entries[0]!;
  return done([{ from: at, to: at, insert }], at + eol.length + (first.span.from - lineStart(text, first.span.from)));
}

/** Renames an animation: its key and every frame key (only the name part; case as given). */
export function renameAnimation(doc: AdlDocument, oldName: string, newName: string): EditResult {
  const anim = doc.model.animations.get(oldName.toUpperCase());
  if (!anim) return fail(`There is no animation ${oldName}.`);
  const problem = animationNameProblem(doc, newName, anim.name);
  if (problem) return fail(problem);
  const frameKey = frameKeyPattern(anim.name);
  // Ignored duplicates are renamed too, so they stay ignored.
  const changes = doc.props.entries
    .filter((e) => e.key.toUpperCase() === anim.name || frameKey.test(e.key.toUpperCase()))
    .map((e) => ({ ...namePart(e, anim.name), insert: newName }))
    .filter((c) => doc.text.slice(c.from, c.to) !== newName);
  const result = done(changes);
  return result.ok ? done(result.changes, mapOffset(result.changes, anim.entry.keySpan.from)) : result;
}
