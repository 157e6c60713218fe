import type { DiagnosticSink } from './diagnostics.ts';
import { keyedFor } from './line-memo.ts';
import { RESERVED_KEYS, type AdlModel } from './model.ts';
import { printable } from './piece-checks.ts';

/** Warnings that need the whole model: things that load but surprise (ADL-ENGINE.md §7). */
export function crossChecks(model: AdlModel, sink: DiagnosticSink): void {
  const usedKeys = new Set<string>(RESERVED_KEYS);
  let maxFrames = 0;
  const rows = new Map<number, string>();
  for (const anim of model.animations.values()) {
    usedKeys.add(anim.name);
    if (anim.skeleton) usedKeys.add(anim.skeleton);
    maxFrames = Math.max(maxFrames, anim.frameCount);
    const zero = model.table.get(`${anim.name}_0`);
    if (zero) {
      usedKeys.add(zero.key);
      sink.add('frame-zero', zero.entry.keySpan, `Frames count from 1: the game never shows ${printable(zero.entry.key)}.`);
    }
    if (anim.row !== null) {
      const first = rows.get(anim.row);
      if (first) {
        sink.add('row-shared', anim.entry.keySpan,
          `${anim.name} and ${first} both use ROW ${anim.row}: in the sheet their frames are drawn over each other.`);
      } else rows.set(anim.row, anim.name);
    }
  }
  for (const keyed of model.table.values()) {
    const { key, entry } = keyed;
    // A frame of an animation: readFrames took every frame key from 1 to the highest number.
    const scan = keyedFor(keyed).memo.scan;
    if (scan?.frame && scan.n >= 1 && model.animations.has(scan.anim)) continue;
    // A reserved key behind a byte-order mark already has its error.
    if (usedKeys.has(key) || (key.charCodeAt(0) === 0xfeff && usedKeys.has(key.slice(1)))) continue;
    const m = /_([0-9]+)$/.exec(key);
    if (m && model.animations.size > 0 && Number(m[1]) > maxFrames && Number(m[1]) === model.cols) {
      sink.add('sheet-widened', entry.keySpan,
        `The game counts "_${m[1]}" at the end of ${printable(entry.key)} as a frame number, so the sheet is ${model.cols} frames wide instead of ${maxFrames}. Rename the key if that is not meant.`);
    }
    if (!model.skeletons.has(key) || !model.skeletons.get(key)!.used) {
      const what = model.skeletons.has(key) ? 'no animation uses this skeleton' : 'the game does not use this key';
      sink.add('key-unused', entry.keySpan, `${printable(entry.key)}: ${what}.`);
    }
  }
  const jointsUsed = new Set<string>();
  // Names written in BODYPARTS, broken pieces included: their own error says what is wrong.
  const partNames = new Set(model.table.get('BODYPARTS')?.pieces.map((p) => p.name));
  for (const skel of model.skeletons.values()) {
    if (!skel.used) continue;
    const seen = new Set<string>();
    for (const j of skel.joints) {
      jointsUsed.add(j.name);
      if (j.name === 'ALL') {
        sink.add('joint-named-all', j.piece.nameSpan, 'A joint named ALL cannot be moved on its own: in a frame, ALL moves every joint.');
      }
      if (seen.has(j.name)) {
        sink.add('joint-duplicate', j.piece.nameSpan, `${j.name} is listed twice in ${skel.name}; a frame's move applies only to the copy listed last.`);
      }
      seen.add(j.name);
      if (model.table.has('BODYPARTS') && !partNames.has(j.name) && j.name !== 'ALL') {
        sink.add('joint-no-bodypart', j.piece.nameSpan,
          `${j.name} has no BODYPARTS entry, so nothing is drawn there (fine for slots such as HEADGEAR or HAIR that equipment fills).`);
      }
    }
  }
  // Unknown while an animation's skeleton is broken or absent: that error says enough.
  const skeletonsKnown = model.animations.size > 0 && [...model.animations.values()].every((a) => a.skeleton !== null);
  for (const part of model.parts) {
    if (skeletonsKnown && part.name === part.name.toUpperCase() && !jointsUsed.has(part.name)) {
      sink.add('bodypart-unused', part.piece.nameSpan, `${printable(part.name)} is in BODYPARTS but no skeleton used by an animation has this joint, so it is never drawn.`);
    }
  }
}
