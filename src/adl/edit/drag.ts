import type { View } from '../render/layout.ts';
import type { AdlDocument, Animation, Frame, Part, Skeleton } from '../model/model.ts';
import type { Piece } from '../text/pieces.ts';
import type { Span } from '../text/span.ts';
import { done, fail, mapOffset, type EditResult, type TextChange } from './changes.ts';
import { appendPiece, removePieces, unsafeReason, vectorChanges } from './piece-edits.ts';
import { escapeValueText, intText, isJavaInt } from './text.ts';

function badNumbers(...ns: number[]): EditResult | null {
  return ns.every(isJavaInt) ? null : fail('Positions must be whole numbers from -2147483648 to 2147483647.');
}

function findSkeleton(doc: AdlDocument, name: string): Skeleton | string {
  return doc.model.skeletons.get(name.toUpperCase()) ?? `There is no skeleton ${name}.`;
}

/** Pieces of an entry named `joint` (any case) that the loader rejected: their value is unknown. */
function brokenCopies(pieces: readonly Piece[], healthy: readonly Piece[], joint: string): Piece[] {
  return pieces.filter((p) => p.name.toUpperCase() === joint && !healthy.includes(p));
}

/**
 * Rest-pose drag: sets a joint's x,y in its SKELETON entry. For a twice-listed joint this is the
 * last copy, the one frames move (the engine searches the reversed list).
 */
export function setJointPosition(doc: AdlDocument, skeleton: string, joint: string, x: number, y: number): EditResult {
  const skel = findSkeleton(doc, skeleton);
  if (typeof skel === 'string') return fail(skel);
  const name = joint.toUpperCase();
  const target = skel.joints.filter((j) => j.name === name).pop();
  const pieces = doc.model.table.get(skel.name)!.pieces;
  const broken = brokenCopies(pieces, skel.joints.map((j) => j.piece), name);
  if (broken.length > 0) {
    return fail(`Cannot move ${name}: ${skel.entry.key} lists it ${target ? 'again ' : ''}in a form the game rejects. Fix ${target ? 'that copy' : 'it'} first.`);
  }
  if (!target) return fail(`${joint} is not a joint of ${skel.name}.`);
  const bad = badNumbers(x, y);
  if (bad) return bad;
  const unsafe = unsafeReason(doc, skel.entry, [target.piece.span], `${name} in ${skel.entry.key}`);
  if (unsafe) return fail(unsafe);
  const changes = vectorChanges(target.piece, x, y);
  return done(changes, mapOffset(changes, target.piece.span.from));
}

/** Shift+drag in a rest pose: moves every joint of the skeleton by dx,dy. */
export function moveSkeleton(doc: AdlDocument, skeleton: string, dx: number, dy: number): EditResult {
  const skel = findSkeleton(doc, skeleton);
  if (typeof skel === 'string') return fail(skel);
  const bad = badNumbers(dx, dy, ...skel.joints.flatMap((j) => [j.x + dx, j.y + dy]));
  if (bad) return bad;
  const unsafe = unsafeReason(doc, skel.entry, skel.joints.map((j) => j.piece.span), skel.entry.key);
  if (unsafe) return fail(unsafe);
  return done(skel.joints.flatMap((j) => vectorChanges(j.piece, j.x + dx, j.y + dy)));
}

/** The net move a frame gives a joint (`ALL` for the frame's ALL pieces): the sum of its pieces. */
export function frameOwnMove(frame: Frame, joint: string): { dx: number; dy: number } {
  const name = joint.toUpperCase();
  let dx = 0, dy = 0;
  for (const m of frame.moves) {
    if (m.joint !== name) continue;
    dx += m.dx;
    dy += m.dy;
  }
  return { dx, dy };
}

function findFrame(doc: AdlDocument, animation: string, frame: number): { anim: Animation; frame: Frame } | string {
  const anim = doc.model.animations.get(animation.toUpperCase());
  if (!anim) return `There is no animation ${animation}.`;
  const f = anim.frames.get(frame);
  if (f) return { anim, frame: f };
  return frame === 0 ? `Frame 0 is never shown; frames count from 1.` : `${anim.name}_${frame} does not exist.`;
}

/** How to write a joint's name in a new frame piece: as this animation or its skeleton spells it. */
function spelling(doc: AdlDocument, anim: Animation, name: string): string {
  for (const f of anim.frames.values()) {
    const m = f.moves.find((mv) => mv.joint === name);
    if (m) return m.piece.name;
  }
  const skel = anim.skeleton ? doc.model.skeletons.get(anim.skeleton) : undefined;
  return skel?.joints.filter((j) => j.name === name).pop()?.piece.name ?? name;
}

/**
 * Sets a frame's own net move for a joint (or `ALL`) to dx,dy. Several pieces for one joint add
 * up: the first is set so the sum is right and the others are kept; a move to 0,0 removes every
 * piece for the joint; with no piece, `JOINT dx,dy` is appended; an emptied frame is `KEY=`.
 */
export function setFrameMove(doc: AdlDocument, animation: string, frame: number, joint: string, dx: number, dy: number): EditResult {
  const found = findFrame(doc, animation, frame);
  if (typeof found === 'string') return fail(found);
  const { anim, frame: f } = found;
  const name = joint.toUpperCase();
  if (name !== 'ALL') {
    const skel = anim.skeleton ? doc.model.skeletons.get(anim.skeleton) : undefined;
    if (!skel) return fail(`${anim.name} has no usable skeleton, so its joints are unknown.`);
    if (!skel.joints.some((j) => j.name === name)) return fail(`${joint} is not a joint of ${skel.name}.`);
  }
  const bad = badNumbers(dx, dy);
  if (bad) return bad;
  const text = doc.text;
  const entry = f.entry;
  const all = doc.model.table.get(f.key)!.pieces;
  const pieces = all.length === 1 && all[0]!.text === '' ? [] : all;
  const label = `${name} in ${entry.key}`;
  if (brokenCopies(pieces, f.moves.map((m) => m.piece), name).length > 0) {
    return fail(`Cannot move ${name} in ${entry.key}: a piece for it there is in a form the game rejects. Fix it first.`);
  }
  const mine = pieces.map((p, i) => ({ p, i })).filter(({ p }) => p.name.toUpperCase() === name);
  const own = frameOwnMove(f, name);
  if (own.dx === dx && own.dy === dy) return done([]);
  let changes: TextChange[];
  let spans: Span[];
  let at: number;
  let extra = 0;
  if (mine.length === 0) {
    const lastPiece = all[all.length - 1]!;
    spans = [lastPiece.span, lastPiece.mark];
    const piece = `${escapeValueText(spelling(doc, anim, name))} ${intText(dx)},${intText(dy)}`;
    changes = [appendPiece(text, entry, all, piece)];
    at = changes[0]!.from;
    extra = changes[0]!.insert.length - piece.length;
  } else if (dx === 0 && dy === 0) {
    spans = mine.map(({ p }) => p.span);
    changes = removePieces(text, entry, pieces, new Set(mine.map(({ i }) => i)));
    at = mine[0]!.p.span.from;
  } else {
    const first = mine[0]!.p;
    const needX = dx - (own.dx - first.x), needY = dy - (own.dy - first.y);
    const bad2 = badNumbers(needX, needY);
    if (bad2) return bad2;
    spans = [first.span];
    at = first.span.from;
    changes = needX === 0 && needY === 0
      ? removePieces(text, entry, pieces, new Set([mine[0]!.i]))
      : vectorChanges(first, needX, needY);
  }
  const unsafe = unsafeReason(doc, entry, spans, label);
  if (unsafe) return fail(unsafe);
  const list = done(changes);
  return list.ok ? done(list.changes, mapOffset(list.changes, at) + extra) : list;
}

/** Alt+drag: sets a BODYPARTS anchor (pixels from the image's top-left, y down). */
export function setPartAnchor(doc: AdlDocument, part: string, anchorX: number, anchorY: number): EditResult {
  const p = doc.model.partByName.get(part);
  const bp = doc.model.table.get('BODYPARTS');
  if (!p) {
    const broken = bp?.pieces.some((q) => q.name === part);
    return fail(broken ? `Cannot move ${part}: its BODYPARTS piece is in a form the game rejects. Fix it first.` : `There is no body part ${part} in BODYPARTS.`);
  }
  const bad = badNumbers(anchorX, anchorY);
  if (bad) return bad;
  const unsafe = unsafeReason(doc, bp!.entry, [p.piece.span], `${part} in BODYPARTS`);
  if (unsafe) return fail(unsafe);
  const changes = vectorChanges(p.piece, anchorX, anchorY);
  return done(changes, mapOffset(changes, p.piece.span.from));
}

/**
 * The anchor that moves a part's image by dx,dy in ADL space (right, up) while its joint stays:
 * the image's left is col - anchorX and its top row - anchorY (y down), so the anchor moves
 * by (-dx, +dy).
 */
export function anchorForImageMove(part: Part, dxAdl: number, dyAdl: number): { anchorX: number; anchorY: number } {
  return { anchorX: part.anchorX - dxAdl, anchorY: part.anchorY + dyAdl };
}

/** What a drag or nudge moves: a joint, the whole frame (Shift: ALL) or a part's image (Alt). */
export type DragTarget =
  | { kind: 'joint'; joint: string }
  | { kind: 'all' }
  | { kind: 'anchor'; part: string };

/**
 * The edit for a drag by dx,dy ADL pixels (y up) from `doc`. A drag passes its snapshot and the
 * pointer's total delta on every step; an arrow-key nudge passes the current document and 1 or
 * 10. In a rest pose a joint moves in the SKELETON and ALL moves every joint; in a frame the
 * frame's own move changes; an anchor edit is the same in every view.
 */
export function dragEdit(doc: AdlDocument, view: View, target: DragTarget, dx: number, dy: number): EditResult {
  if (target.kind === 'anchor') {
    const part = doc.model.partByName.get(target.part);
    if (!part) return fail(`There is no body part ${target.part} in BODYPARTS.`);
    const a = anchorForImageMove(part, dx, dy);
    return setPartAnchor(doc, target.part, a.anchorX, a.anchorY);
  }
  if (view.kind === 'skeleton') {
    if (target.kind === 'all') return moveSkeleton(doc, view.skeleton, dx, dy);
    const skel = findSkeleton(doc, view.skeleton);
    if (typeof skel === 'string') return fail(skel);
    const j = skel.joints.filter((k) => k.name === target.joint.toUpperCase()).pop();
    if (!j) return fail(`${target.joint} is not a joint of ${skel.name}.`);
    return setJointPosition(doc, view.skeleton, target.joint, j.x + dx, j.y + dy);
  }
  const found = findFrame(doc, view.animation, view.frame);
  if (typeof found === 'string') return fail(found);
  const joint = target.kind === 'all' ? 'ALL' : target.joint;
  const own = frameOwnMove(found.frame, joint);
  return setFrameMove(doc, view.animation, view.frame, joint, own.dx + dx, own.dy + dy);
}

/** Pixels an arrow key moves the selection: 1, or 10 with Shift. */
export function nudgeStep(shift: boolean): number {
  return shift ? 10 : 1;
}
