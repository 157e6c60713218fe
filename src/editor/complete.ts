// Completion from the model: keys at the start of an entry, the words each key takes, skeleton
// names after `SKELETON `, and inside a frame the joints of that animation's own skeleton.
import type { Completion, CompletionContext, CompletionResult } from '@codemirror/autocomplete';
import { RESERVED_KEYS, type AdlDocument } from '../adl/index.ts';
import { entryAt, entryKind, frameAnimation, jointsForFrame, pieceAt, piecesOf } from './entry-at.ts';
import { adlField } from './state.ts';

const WORD = /[A-Za-z0-9_]*/;
const VALID = /^[A-Za-z0-9_]*$/;

const KEY_INFO: Record<string, string> = {
  SPRITESHEET: 'Path prefix of the part images, e.g. mods/basegame/sprites/name/name_',
  EXTENSION: 'Image file extension, e.g. .tga',
  CONFIG: 'Frame size and origin: SIZE w,h;ORIGINX n',
  BODYPARTS: 'Each part image and its anchor: NAME x,y;…',
};

function keyOptions(doc: AdlDocument): Completion[] {
  // The keys without the entries: after an edit those are made only when asked for (a 107,000-line file).
  const present = new Set<string>();
  doc.props.forEachKey((k) => present.add(k));
  const out: Completion[] = [];
  for (const k of RESERVED_KEYS) {
    if (!present.has(k)) out.push({ label: k, apply: `${k}=`, type: 'keyword', detail: 'required', info: KEY_INFO[k], boost: 10 });
  }
  out.push({ label: 'SKELETON_', type: 'class', detail: 'a skeleton: JOINT x,y;…', boost: 5 });
  out.push({ label: 'ANIM_', type: 'class', detail: 'an animation: DELAY s;ROW n;SKELETON name', boost: 5 });
  for (const a of doc.model.animations.values()) {
    const next = `${a.name}_${a.frameCount + 1}`;
    out.push({ label: next, apply: `${next}=`, type: 'function', detail: `frame ${a.frameCount + 1} of ${a.name}` });
  }
  return out;
}

function skeletonNames(doc: AdlDocument): Completion[] {
  const names = new Set<string>(doc.model.skeletons.keys());
  doc.props.forEachKey((k) => {
    const upper = k.toUpperCase();
    if (upper.startsWith('SKELETON')) names.add(upper);
  });
  return [...names].map((n) => ({ label: n, type: 'class', detail: `${doc.model.skeletons.get(n)?.joints.length ?? 0} joints` }));
}

function words(list: [string, string][]): Completion[] {
  return list.map(([label, detail]) => ({ label, apply: `${label} `, type: 'keyword', detail }));
}

/** Joint names a skeleton may list: the BODYPARTS names plus the game's equipment slots. */
function skeletonJointOptions(doc: AdlDocument): Completion[] {
  const names = new Set(doc.model.parts.map((p) => p.name).filter((n) => n === n.toUpperCase()));
  const out: Completion[] = [...names].map((n) => ({ label: n, apply: `${n} `, type: 'variable', detail: 'body part' }));
  for (const slot of ['HEADGEAR', 'HELD_ITEM']) {
    if (!names.has(slot)) out.push({ label: slot, apply: `${slot} `, type: 'variable', detail: 'equipment slot' });
  }
  return out;
}

function frameJointOptions(doc: AdlDocument, key: string): Completion[] {
  const anim = frameAnimation(key);
  let joints = jointsForFrame(doc, key);
  if (!joints) joints = [...new Set([...doc.model.skeletons.values()].flatMap((s) => s.joints.map((j) => j.name)))];
  const skel = anim ? doc.model.animations.get(anim)?.skeleton : null;
  const out: Completion[] = [...new Set(joints)].map((n) => ({
    label: n, apply: `${n} `, type: 'variable', detail: skel ? `joint of ${skel}` : 'joint',
  }));
  out.push({ label: 'ALL', apply: 'ALL ', type: 'keyword', detail: 'moves every joint', boost: -1 });
  return out;
}

/** The completion source for ADL. */
export function adlCompletions(context: CompletionContext): CompletionResult | null {
  const doc = context.state.field(adlField);
  const word = context.matchBefore(WORD);
  if (!word) return null;
  const from = word.from;
  const line = context.state.doc.lineAt(context.pos);
  const entry = entryAt(doc, context.pos);
  // A fresh line, or still inside the key: offer keys.
  if (!entry || context.pos <= entry.keySpan.to) {
    const before = line.text.slice(0, context.pos - line.from);
    if (entry && entry.keySpan.from > context.pos) return null;
    if (!entry && /[^\sA-Za-z0-9_]/.test(before)) return null;
    if (word.from === word.to && !context.explicit && before.trim() !== '') return null;
    return { from, options: keyOptions(doc), validFor: VALID };
  }
  const pieces = piecesOf(doc, entry);
  const piece = pieceAt(pieces, context.pos);
  if (!piece) return null;
  const kind = entryKind(doc, entry);
  const inName = context.pos <= piece.nameSpan.to && piece.nameSpan.from <= from;
  if (!inName) {
    // The input after a name: only SKELETON takes a name there.
    if (kind === 'animation' && piece.name.toUpperCase() === 'SKELETON' && piece.inputSpan && from >= piece.inputSpan.from) {
      return { from, options: skeletonNames(doc), validFor: VALID };
    }
    return null;
  }
  switch (kind) {
    case 'config':
      return { from, options: words([['SIZE', 'w,h: drawing area (frame is w+32 × h+16)'], ['ORIGINX', 'n: column of the feet']]), validFor: VALID };
    case 'animation':
      return {
        from,
        options: words([['DELAY', 'seconds per frame (at least 0.0625)'], ['ROW', 'row in the sheet, from 1'], ['SKELETON', 'the skeleton key to use']]),
        validFor: VALID,
      };
    case 'frame':
      return { from, options: frameJointOptions(doc, entry.key), validFor: VALID };
    case 'skeleton':
      return { from, options: skeletonJointOptions(doc), validFor: VALID };
    default:
      return null;
  }
}
