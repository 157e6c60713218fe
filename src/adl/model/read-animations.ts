// Animations and the skeletons they name (ADL-ENGINE.md §3). What an animation's own value says
// is kept on its entry's core; the references between keys are resolved for each loaded text.
import { Recorder, type DiagnosticSink } from './diagnostics.ts';
import type { AnimationDraft, ModelDraft } from './draft.ts';
import { keyedFor, type AnimMemo } from './line-memo.ts';
import { firstWithPrefix, readFrames, type FrameScan } from './read-frames.ts';
import type { Joint, KeyedEntry, Skeleton } from './model.ts';
import { floatToInt, type Piece } from '../text/pieces.ts';
import { checkVectorPiece, printable } from './piece-checks.ts';

const ANIM_NAME = /^ANIM_[A-Z]+$/;

/**
 * Whether some piece of a value is named SKELETON in any case, read on the text: a name starting
 * with an ASCII character other than s/S cannot upper-case to SKELETON.
 */
export function hasSkeletonPiece(v: string): boolean {
  for (let start = 0; ;) {
    let end = v.indexOf(';', start);
    if (end < 0) end = v.length;
    const c = v.charCodeAt(start);
    if (start < end && (c === 0x53 || c === 0x73 || c >= 0x80)) {
      let sp = start;
      while (sp < end && v.charCodeAt(sp) !== 0x20) sp++;
      if (v.slice(start, sp).toUpperCase() === 'SKELETON') return true;
    }
    if (end === v.length) return false;
    start = end + 1;
  }
}

/** An animation's reading of its own value: any key with a piece named SKELETON is one. */
function animMemo(keyed: KeyedEntry, shift: number): AnimMemo | false {
  if (!hasSkeletonPiece(keyed.entry.value)) return false;
  const pieces = keyed.pieces;
  // The engine keeps the last piece of each name (any case).
  const byName = new Map<string, number>();
  pieces.forEach((p, i) => byName.set(p.name.toUpperCase(), i));
  const skeleton = byName.get('SKELETON')!;
  const skel = pieces[skeleton]!;
  const ref = skel.kind !== 'string' || skel.input === '' ? null : skel.input!.toUpperCase();
  const sink = new Recorder(shift);
  const span = keyed.entry.keySpan;
  const label = printable(keyed.entry.key);
  let delay: number | null = null, row: number | null = null;
  const d = pieces[byName.get('DELAY') ?? -1];
  if (!d) sink.add('anim-delay-missing', span, `${label} needs DELAY seconds (e.g. DELAY 0.15): the game fails to load without it.`);
  else if (d.kind !== 'float') sink.add('anim-delay-invalid', d.inputSpan ?? d.span, `DELAY needs a number of seconds such as 0.15 (digits before the point: 0.5, not .5), but has "${d.input ?? ''}": the game fails to load this file.`);
  else {
    delay = d.num;
    if (delay < 0) sink.add('delay-negative', d.inputSpan!, `A negative DELAY is taken as the game's shortest, 0.0625 s (1/16 s) per frame.`);
    else if (delay < 0.0625) sink.add('delay-clamped', d.inputSpan!, `The game shows a frame at least 0.0625 s (1/16 s); DELAY ${d.input} plays as 0.0625.`);
  }
  const r = pieces[byName.get('ROW') ?? -1];
  if (!r) sink.add('anim-row-missing', span, `${label} needs ROW n, its row in the sheet starting at 1: the game fails to load without it.`);
  else if (r.kind !== 'float') sink.add('anim-row-invalid', r.inputSpan ?? r.span, `ROW needs a whole number starting at 1, but has "${r.input ?? ''}": the game fails to load this file.`);
  else {
    const num = r.num;
    row = floatToInt(num);
    if (!Number.isInteger(num)) sink.add('row-fraction', r.inputSpan!, `The game drops the fraction: ROW ${r.input} is row ${row}.`);
    if (row < 1) sink.add('row-below-one', r.inputSpan!, `Rows start at 1; ROW ${row} lies above the sheet and is never drawn.`);
  }
  return { skeleton, ref, delay, row, reports: sink.reports };
}

export function readAnimations(model: ModelDraft, scan: FrameScan, sink: DiagnosticSink) {
  for (const keyed of model.table.values()) {
    const line = keyedFor(keyed).memo;
    const shift = keyed.entry.shift;
    const memo = (line.anim ??= animMemo(keyed, shift));
    if (!memo) continue;
    const anim: AnimationDraft = {
      name: keyed.key, entry: keyed.entry, delay: memo.delay, row: memo.row, skeleton: null,
      frameCount: 0, frames: new Map(),
    };
    model.animations.set(keyed.key, anim);
    readSkeletonRef(model, anim, keyed, memo, sink);
    sink.replay(memo.reports, shift);
    if (memo.row !== null) model.rows = Math.max(model.rows, memo.row);
    const found = scan.anims.get(keyed.key);
    if (found === undefined) {
      const label = printable(keyed.entry.key);
      const lookalike = firstWithPrefix(scan, keyed.key + '_');
      if (!ANIM_NAME.test(keyed.key) && lookalike) {
        sink.add('anim-bad-name', keyed.entry.keySpan,
          `The game finds frames only for animations named ANIM_ followed by letters (no digits, no second "_"); ${label} never finds ${lookalike}, so the game fails to load this file. Rename it, e.g. ANIM_${keyed.key.replace(/^ANIM_/, '').replace(/[^A-Z]/g, '')}.`);
      } else {
        sink.add('anim-no-frames', keyed.entry.keySpan, `${label} has no frames: add ${keyed.key}_1= (an empty frame shows the skeleton as it is).`);
      }
      continue;
    }
    anim.frameCount = Math.max(found.count, 0);
    readFrames(model, anim, found.frames, sink);
  }
}

/** A skeleton's joint read from its piece (NAME x,y). */
export const jointOf = (p: Piece): Joint => ({ name: p.name.toUpperCase(), x: p.x, y: p.y, piece: p });

function readSkeletonRef(model: ModelDraft, anim: AnimationDraft, animKeyed: KeyedEntry, memo: AnimMemo, sink: DiagnosticSink) {
  const name = memo.ref;
  if (name === null) {
    const skel = animKeyed.pieces[memo.skeleton]!;
    sink.add('skeleton-ref-invalid', skel.inputSpan ?? skel.span, 'SKELETON needs the name of a skeleton key, e.g. SKELETON SKELETON_STAND: the game fails to load this file.');
    return;
  }
  const keyed = model.table.get(name);
  if (!keyed) {
    const skel = animKeyed.pieces[memo.skeleton]!;
    sink.add('skeleton-missing', skel.inputSpan!, `There is no key ${skel.input}: the game fails to load this file. Define ${name}=JOINT x,y;… or fix the name.`);
    return;
  }
  anim.skeleton = name;
  if (model.skeletons.has(name)) return;
  const joints: Joint[] = [];
  keyed.pieces.forEach((p, i) => {
    if (!checkVectorPiece(p, i === keyed.pieces.length - 1, () => `skeleton ${printable(keyed.entry.key)}`, sink)) return;
    joints.push(jointOf(p));
  });
  const skeleton: Skeleton = { name, entry: keyed.entry, joints, used: true };
  model.skeletons.set(name, skeleton);
}

/** Keys named SKELETON_* that no animation uses still get a rest pose in the editor. */
export function readUnusedSkeletons(model: ModelDraft) {
  for (const keyed of model.table.values()) {
    if (!keyed.key.startsWith('SKELETON') || model.skeletons.has(keyed.key) || model.animations.has(keyed.key)) continue;
    const joints: Joint[] = [];
    for (const p of keyed.pieces) {
      if (p.kind === 'ivec2' && !Number.isNaN(p.x) && !Number.isNaN(p.y)) joints.push(jointOf(p));
    }
    if (joints.length > 0) model.skeletons.set(keyed.key, { name: keyed.key, entry: keyed.entry, joints, used: false });
  }
}
