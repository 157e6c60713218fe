import type { AdlDocument } from '../model/model.ts';
import type { Piece } from '../text/pieces.ts';
import type { PropEntry } from '../text/properties.ts';
import { done, fail, type EditResult, type TextChange } from './changes.ts';

const JOINT_NAME = /^[A-Z0-9_]+$/;
/** Names that mean something else in a value: a joint so named would break the file. */
const RESERVED_NAMES = new Set(['ALL', 'SKELETON', 'DELAY', 'ROW']);

/** Why `name` (upper-cased) cannot name a joint, or null. */
export function jointNameProblem(name: string): string | null {
  if (!JOINT_NAME.test(name)) return `"${name}" cannot name a joint: use letters, digits and "_" only.`;
  if (RESERVED_NAMES.has(name)) return `${name} has a meaning of its own in ADL and cannot name a joint.`;
  return null;
}

/** Every skeleton entry and every frame entry (frame 0 included) of the live table. */
function jointEntries(doc: AdlDocument): { entry: PropEntry; pieces: readonly Piece[] }[] {
  const out: { entry: PropEntry; pieces: readonly Piece[] }[] = [];
  const frameOf = new Set([...doc.model.animations.keys()]);
  for (const keyed of doc.model.table.values()) {
    const cut = keyed.key.lastIndexOf('_');
    const isFrame = cut > 0 && /^[0-9]+$/.test(keyed.key.slice(cut + 1)) && frameOf.has(keyed.key.slice(0, cut));
    if (isFrame || doc.model.skeletons.has(keyed.key)) out.push({ entry: keyed.entry, pieces: keyed.pieces });
  }
  return out;
}

/**
 * Renames a joint everywhere: its BODYPARTS part (matched exactly, as the engine does), every
 * skeleton piece and every frame piece (any case). The new name is written in upper case; a
 * name already in use is refused.
 */
export function renameJoint(doc: AdlDocument, oldName: string, newName: string): EditResult {
  const from = oldName.toUpperCase();
  const to = newName.toUpperCase();
  const problem = jointNameProblem(to);
  if (problem) return fail(problem);
  const bodyparts = doc.model.table.get('BODYPARTS');
  const bpPieces = bodyparts?.pieces ?? [];
  if (to !== from) {
    const inSkeleton = [...doc.model.skeletons.values()].find((s) => s.joints.some((j) => j.name === to));
    if (inSkeleton) return fail(`${to} is already a joint of ${inSkeleton.name}.`);
    if (bpPieces.some((p) => p.name.toUpperCase() === to)) return fail(`${to} is already a body part in BODYPARTS.`);
  }
  const touched: PropEntry[] = [];
  const changes: TextChange[] = [];
  const rename = (entry: PropEntry, p: Piece) => {
    changes.push({ ...p.nameSpan, insert: to });
    if (!touched.includes(entry)) touched.push(entry);
  };
  let partRenamed = false;
  for (const p of bpPieces) {
    if (p.name !== from && p.name !== oldName) continue;
    rename(bodyparts!.entry, p);
    partRenamed = true;
  }
  for (const { entry, pieces } of jointEntries(doc)) {
    for (const p of pieces) if (p.name.toUpperCase() === from) rename(entry, p);
  }
  if (changes.length === 0) return fail(`No joint or body part is named ${oldName}.`);
  const bad = doc.diagnostics.find((d) => d.code === 'bad-unicode-escape' && touched.some((e) => d.from >= e.span.from && d.from < e.span.to));
  if (bad) return fail(`Cannot rename ${from}: a line that uses it has a malformed \\u escape. Fix that first.`);
  const note = partRenamed && to !== from
    ? `The part's image is now ${doc.model.spritesheet ?? ''}${to.toLowerCase()}${doc.model.extension ?? ''}: rename the image file too.`
    : undefined;
  return done(changes.filter((c) => doc.text.slice(c.from, c.to) !== c.insert), undefined, note);
}
