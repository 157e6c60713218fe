// Animation edits from the timeline and the stage: DELAY in seconds, deleting an animation with
// its frames, and a frame's pose copied as text and pasted into another frame. Each returns the
// changes of one transaction; the text keeps its comments, order and spacing elsewhere.
import { loadAdl } from '../model/load.ts';
import type { AdlDocument, Frame } from '../model/model.ts';
import type { PropEntry } from '../text/properties.ts';
import { done, fail, type EditResult, type TextChange } from './changes.ts';
import { frameOwnMove, setFrameMove } from './drag.ts';
import { appendPiece, unsafeReason } from './piece-edits.ts';
import { entryLines } from './text.ts';

/** Seconds as written in a DELAY: at most 4 decimals, no trailing zeros, a digit before the point. */
export function secondsText(s: number): string {
  return (Math.round(s * 10000) / 10000).toFixed(4).replace(/0+$/, '').replace(/\.$/, '.0');
}

/** Sets an animation's DELAY (the last DELAY piece, the one the game keeps), or adds one. */
export function setDelay(doc: AdlDocument, animation: string, seconds: number): EditResult {
  const anim = doc.model.animations.get(animation.toUpperCase());
  if (!anim) return fail(`There is no animation ${animation}.`);
  if (!Number.isFinite(seconds) || seconds < 0) return fail('DELAY is a number of seconds, 0 or more (e.g. 0.15).');
  const keyed = doc.model.table.get(anim.name)!;
  const piece = keyed.pieces.filter((p) => p.name.toUpperCase() === 'DELAY').pop();
  const value = secondsText(seconds);
  if (piece?.inputSpan) {
    if (doc.text.slice(piece.inputSpan.from, piece.inputSpan.to) === value) return done([]);
    const unsafe = unsafeReason(doc, anim.entry, [piece.span], `DELAY of ${anim.name}`);
    if (unsafe) return fail(unsafe);
    return done([{ ...piece.inputSpan, insert: value }], piece.inputSpan.from);
  }
  const change = appendPiece(doc.text, anim.entry, keyed.pieces, `DELAY ${value}`);
  return done([change], change.from);
}

/** The changes deleting whole lines of entries; the file's last line takes the break before it. */
function deleteLines(text: string, entries: PropEntry[]): TextChange[] {
  return entries.map((e) => {
    const lines = entryLines(text, e);
    if (lines.to === text.length && lines.from > 0 && !/[\r\n]$/.test(text)) {
      const before = text[lines.from - 1] === '\n' && text[lines.from - 2] === '\r' ? 2 : 1;
      return { from: lines.from - before, to: lines.to, insert: '' };
    }
    return { ...lines, insert: '' };
  });
}

/** Deletes an animation's line and every frame line of it (ignored duplicates too). */
export function deleteAnimation(doc: AdlDocument, animation: string): EditResult {
  const anim = doc.model.animations.get(animation.toUpperCase());
  if (!anim) return fail(`There is no animation ${animation}.`);
  if (doc.model.animations.size <= 1) return fail(`${anim.name} is the only animation: the game refuses a file without one.`);
  const prefix = anim.name + '_';
  const entries = doc.props.entries.filter((e) => {
    const k = e.key.toUpperCase();
    return k === anim.name || (k.startsWith(prefix) && /^[0-9]+$/.test(k.slice(prefix.length)));
  });
  const changes = deleteLines(doc.text, entries);
  const r = done(changes);
  return r.ok ? done(r.changes, Math.min(...r.changes.map((c) => c.from))) : r;
}

export interface Move {
  joint: string;
  dx: number;
  dy: number;
}

/** A frame's net moves, one per joint (ALL included) in the order they first appear, 0,0 left out. */
export function frameMoves(frame: Frame): Move[] {
  const out: Move[] = [];
  for (const m of frame.moves) {
    if (out.some((o) => o.joint === m.joint)) continue;
    const { dx, dy } = frameOwnMove(frame, m.joint);
    if (dx !== 0 || dy !== 0) out.push({ joint: m.joint, dx, dy });
  }
  return out;
}

/** Moves as a frame's value is written: `HEAD 1,-1;LEG_FRONT 1,1`. */
export function movesText(moves: readonly Move[]): string {
  return moves.map((m) => `${m.joint} ${m.dx},${m.dy}`).join(';');
}

/** Reads moves back from text such as movesText gives (or a frame line `ANIM_RUN_2=…`); null if it is not one. */
export function parseMoves(text: string): Move[] | null {
  const value = text.trim().replace(/^[A-Za-z_]+_[0-9]+\s*[=:]\s*/, '');
  if (value === '') return [];
  const out: Move[] = [];
  for (const piece of value.split(';')) {
    const m = /^\s*([A-Za-z_][A-Za-z0-9_]*) (-?[0-9]+),(-?[0-9]+)\s*$/.exec(piece);
    if (!m) return null;
    out.push({ joint: m[1]!.toUpperCase(), dx: Number(m[2]), dy: Number(m[3]) });
  }
  return out;
}

/**
 * Pastes moves into a frame. 'pose' makes the frame exactly these moves (other joints back to
 * their skeleton place); 'merge' sets only the joints given. One change over the frame's text.
 */
export function pasteMoves(doc: AdlDocument, animation: string, frame: number, moves: readonly Move[], mode: 'pose' | 'merge'): EditResult {
  const anim = doc.model.animations.get(animation.toUpperCase());
  const f = anim?.frames.get(frame);
  if (!anim || !f) return fail(`${animation.toUpperCase()}_${frame} does not exist.`);
  const want = new Map(moves.map((m) => [m.joint.toUpperCase(), m]));
  const steps: Move[] = [];
  if (mode === 'pose') for (const m of frameMoves(f)) if (!want.has(m.joint)) steps.push({ joint: m.joint, dx: 0, dy: 0 });
  steps.push(...want.values());
  // Each move is written as a drag would write it, on the text the last one left.
  let cur = doc;
  for (const m of steps) {
    const r = setFrameMove(cur, anim.name, frame, m.joint, m.dx, m.dy);
    if (!r.ok) return r;
    if (r.changes.length === 0) continue;
    let text = cur.text;
    for (const c of [...r.changes].reverse()) text = text.slice(0, c.from) + c.insert + text.slice(c.to);
    cur = loadAdl(text);
  }
  if (cur === doc) return done([]);
  // The whole paste as one change: the span where the texts differ.
  const a = doc.text, b = cur.text;
  let start = 0;
  while (start < a.length && start < b.length && a[start] === b[start]) start++;
  let endA = a.length, endB = b.length;
  while (endA > start && endB > start && a[endA - 1] === b[endB - 1]) { endA--; endB--; }
  return done([{ from: start, to: endA, insert: b.slice(start, endB) }], f.entry.span.from);
}
