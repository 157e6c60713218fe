// The stage's selection and the editor's cursor follow each other. Selecting a joint on stage puts
// the cursor on the piece that defines it in the view shown (the frame's own piece for that joint
// if there is one, else the skeleton's); putting the cursor on a joint or part name in the text
// selects it on stage.
import { Annotation, type Extension } from '@codemirror/state';
import { EditorView } from '@codemirror/view';
import type { AdlDocument, Piece, PropEntry, View } from '../adl/index.ts';
import { entryAt, entryKind, frameAnimation, piecesOf } from './entry-at.ts';
import { adlField } from './state.ts';

/** Marks a cursor move made by the stage, which the editor → stage direction ignores. */
export const fromStage = Annotation.define<boolean>();

/** The piece defining a joint in a view (see above), or null when the view has no such joint. */
export function definingPiece(doc: AdlDocument, view: View, joint: string): Piece | null {
  const name = joint.toUpperCase();
  const m = doc.model;
  let skeleton: string | null;
  if (view.kind === 'animation') {
    const anim = m.animations.get(view.animation);
    const own = anim?.frames.get(view.frame)?.moves.find((mv) => mv.joint === name);
    if (own) return own.piece;
    skeleton = anim?.skeleton ?? null;
  } else skeleton = view.skeleton;
  const skel = skeleton ? m.skeletons.get(skeleton) : undefined;
  // The last copy of a twice-listed joint is the one the engine moves and draws.
  return skel?.joints.filter((j) => j.name === name).pop()?.piece ?? null;
}

/**
 * The view a line of the text is about: an `ANIM_X_N` line frame N of ANIM_X (when that frame
 * exists), a `SKELETON_…` line that rest pose; null for any other line.
 */
export function viewOfEntry(doc: AdlDocument, entry: PropEntry): View | null {
  const kind = entryKind(doc, entry);
  const m = doc.model;
  if (kind === 'skeleton') {
    const name = entry.key.toUpperCase();
    return m.skeletons.has(name) ? { kind: 'skeleton', skeleton: name } : null;
  }
  if (kind !== 'frame') return null;
  const anim = m.animations.get(frameAnimation(entry.key) ?? '');
  const n = Number(entry.key.slice(entry.key.lastIndexOf('_') + 1));
  return anim && n >= 1 && n <= anim.frameCount ? { kind: 'animation', animation: anim.name, frame: n } : null;
}

/** The view of the line the position is on (see viewOfEntry). */
export function viewAtPosition(doc: AdlDocument, pos: number): View | null {
  const entry = entryAt(doc, pos);
  return entry ? viewOfEntry(doc, entry) : null;
}

/** Names in a value that are not joints. */
const NOT_JOINTS = new Set(['ALL', 'SKELETON', 'DELAY', 'ROW', '']);

/**
 * The joint or part whose name the position is on (its end included), as the stage names it: a
 * BODYPARTS name as written, a skeleton or frame joint upper-cased; null elsewhere.
 */
export function jointAtPosition(doc: AdlDocument, pos: number): string | null {
  const entry = entryAt(doc, pos);
  if (!entry) return null;
  const kind = entryKind(doc, entry);
  if (kind !== 'bodyparts' && kind !== 'skeleton' && kind !== 'frame') return null;
  const piece = piecesOf(doc, entry).find((p) => pos >= p.nameSpan.from && pos <= p.nameSpan.to);
  if (!piece) return null;
  const name = kind === 'bodyparts' ? piece.name : piece.name.toUpperCase();
  return NOT_JOINTS.has(name.toUpperCase()) ? null : name;
}

/** Whether a name is a BODYPARTS part or a joint of some skeleton (not text half typed). */
export function isKnownJoint(doc: AdlDocument, name: string): boolean {
  const upper = name.toUpperCase();
  if (doc.model.parts.some((p) => p.name === name)) return true;
  let found = false;
  doc.model.skeletons.forEach((s) => {
    if (!found && s.joints.some((j) => j.name === upper)) found = true;
  });
  return found;
}

/**
 * Calls `select` with the joint under the cursor whenever the user moves the cursor onto one.
 * Typing moves the cursor too, but a name being typed (`AL`, `LEG_RIHGT`) is not a selection.
 */
export function cursorSelectsJoint(select: (joint: string) => void): Extension {
  return EditorView.updateListener.of((u) => {
    if (!u.selectionSet || u.docChanged || u.transactions.some((t) => t.annotation(fromStage))) return;
    const sel = u.state.selection.main;
    if (!sel.empty) return;
    const doc = u.state.field(adlField);
    const joint = jointAtPosition(doc, sel.head);
    if (joint && isKnownJoint(doc, joint)) select(joint);
  });
}

/**
 * Calls `show` with the view of the line the user moved the cursor to (an `ANIM_X_N` line, a
 * `SKELETON_…` line): the stage follows the text. Edits are followed by the app (followEdit).
 */
export function cursorShowsView(show: (view: View) => void): Extension {
  return EditorView.updateListener.of((u) => {
    if (!u.selectionSet || u.docChanged || u.transactions.some((t) => t.annotation(fromStage))) return;
    const view = viewAtPosition(u.state.field(adlField), u.state.selection.main.head);
    if (view) show(view);
  });
}
