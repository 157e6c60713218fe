import { Recorder, type DiagnosticSink, type Reporter } from './diagnostics.ts';
import type { AnimationDraft, ModelDraft } from './draft.ts';
import { keyedFor, type FrameKeyInfo } from './line-memo.ts';
import type { AdlModel, Animation, Frame, FrameMove, KeyedEntry, Skeleton } from './model.ts';
import { plainVectorName } from '../text/pieces.ts';
import type { PropEntry } from '../text/properties.ts';
import { checkVectorPiece, printable } from './piece-checks.ts';

// Frames as the engine finds them: every key with `_digits` is scanned (ADL-ENGINE.md §3).
const FRAME_SUFFIX = /_[0-9]+/;
const FRAME_KEY = /^ANIM_[A-Z]+_[0-9]+$/;
const JAVA_INT = /^[+-]?[0-9]+$/;

/** What the scan of `_digits` keys found for one animation (or stray key). */
export interface Found {
  /** The highest frame number. */
  count: number;
  /** Frame keys spelled as the engine looks them up (`ANIM_RUN_1`, not `_01`), one per number, in table order. */
  frames: KeyedEntry[] | null;
}

/** What the scan of `_digits` keys found. */
export interface FrameScan {
  anims: Map<string, Found>;
  /** Every scanned key, sorted, to find look-alikes by prefix (made when first needed). */
  sorted: string[] | null;
  table: AdlModel['table'];
}

const NOT_SCANNED: FrameKeyInfo = { kind: 'none', n: 0, anim: '', frame: false };
const BAD_NUMBER: FrameKeyInfo = { kind: 'bad', n: 0, anim: '', frame: false };

function frameKeyInfo(key: string): FrameKeyInfo {
  if (!FRAME_SUFFIX.test(key)) return NOT_SCANNED;
  const cut = key.lastIndexOf('_');
  const tail = key.slice(cut + 1);
  const parsed = JAVA_INT.test(tail) ? Number(tail) : NaN;
  if (!(parsed >= -2147483648 && parsed <= 2147483647)) return BAD_NUMBER;
  const n = parsed | 0;
  const isFrame = FRAME_KEY.test(key);
  return { kind: 'number', n, anim: isFrame ? key.slice(0, cut) : key, frame: isFrame && tail === String(n) };
}

/** Every key with `_digits` is scanned for a frame number; this sets cols and frame counts. */
export function scanFrameKeys(model: ModelDraft, sink: DiagnosticSink): FrameScan {
  const scan: FrameScan = { anims: new Map(), sorted: null, table: model.table };
  for (const keyed of model.table.values()) {
    const { key, entry } = keyed;
    const memo = keyedFor(keyed).memo;
    const info = (memo.scan ??= frameKeyInfo(key));
    if (info.kind === 'none') continue;
    if (info.kind === 'bad') {
      const cut = key.lastIndexOf('_');
      const tailSpan = entry.keyMap.span(cut + 1, key.length);
      sink.add('frame-number-invalid', tailSpan.from < tailSpan.to ? tailSpan : entry.keySpan,
        `The game reads every key containing "_" and digits as a frame, and "${printable(key.slice(cut + 1))}" after the last "_" of ${printable(entry.key)} is not a whole number, so it fails to load this file. Rename the key.`);
      continue;
    }
    const { n, anim } = info;
    let found = scan.anims.get(anim);
    if (!found) scan.anims.set(anim, (found = { count: n, frames: null }));
    else if (n > found.count) found.count = n;
    if (n > model.cols) model.cols = n;
    if (info.frame) (found.frames ??= []).push(keyed);
  }
  return scan;
}

/** The first scanned key starting with `prefix`, by binary search. */
export function firstWithPrefix(scan: FrameScan, prefix: string): string | undefined {
  const sorted = (scan.sorted ??= [...scan.table.values()].filter((k) => keyedFor(k).memo.scan?.kind === 'number').map((k) => k.key).sort());
  let lo = 0, hi = sorted.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (sorted[mid]! < prefix) lo = mid + 1;
    else hi = mid;
  }
  const k = sorted[lo];
  return k !== undefined && k.startsWith(prefix) ? k : undefined;
}

/**
 * A frame whose moves are built when first read: the checks run at load, but a large file has
 * hundreds of thousands of moves and the editor looks at a few frames at a time.
 */
class LoadedFrame implements Frame {
  private built: FrameMove[] | null = null;

  constructor(
    readonly key: string,
    readonly number: number,
    private readonly keyed: KeyedEntry,
    /** Indices of the pieces the game accepts as moves, in order; null: all. */
    readonly accepted: readonly number[] | null,
    /** Upper-cased joint name to the skeleton's own string, shared by the moves. */
    readonly jointNames: ReadonlyMap<string, string> | null,
  ) {}

  get entry(): PropEntry {
    return this.keyed.entry;
  }

  get moves(): FrameMove[] {
    if (!this.built) {
      const pieces = this.keyed.pieces;
      const chosen = this.accepted ? this.accepted.map((i) => pieces[i]!) : pieces;
      this.built = chosen.map((p) => {
        const upper = p.name.toUpperCase();
        return { joint: upper === 'ALL' ? 'ALL' : this.jointNames?.get(upper) ?? upper, dx: p.x, dy: p.y, piece: p };
      });
    }
    return this.built;
  }
}

const NONE: readonly number[] = [];

/** A skeleton's joint names, and a text naming it and them: frames checked against the same text check the same. */
export interface JointSet {
  names: ReadonlyMap<string, string> | null;
  context: string;
}

const NO_SKELETON: JointSet = { names: null, context: '' };

/**
 * A skeleton's joint set, kept in the memo of its line (the skeleton's table entry): later loads
 * of an unchanged skeleton line give the very same set, so its frames' readings are kept.
 */
function jointSet(model: AdlModel, skeleton: Skeleton): JointSet {
  const line = keyedFor(model.table.get(skeleton.name)!).memo;
  const kept = line.joints;
  if (kept?.skeleton === skeleton) return kept.set;
  const names = new Map(skeleton.joints.map((j) => [j.name, j.name]));
  const context = JSON.stringify([skeleton.name, ...names.keys()]);
  const set = kept?.set.context === context ? kept.set : { names, context };
  line.joints = { skeleton, set };
  return set;
}

const numberOf = (keyed: KeyedEntry) => keyedFor(keyed).memo.scan!.n;

/** The frames numbered from 1 to count, ascending (usually they already are). */
function frameOrder(found: readonly KeyedEntry[] | null, count: number): KeyedEntry[] {
  const list: KeyedEntry[] = [];
  let ascending = true, last = 0;
  for (const keyed of found ?? []) {
    const n = numberOf(keyed);
    if (n < 1 || n > count) continue;
    if (n < last) ascending = false;
    last = n;
    list.push(keyed);
  }
  return ascending ? list : list.sort((a, b) => numberOf(a) - numberOf(b));
}

/** The joint set an animation's frames are checked against. */
export function jointsOf(model: AdlModel, anim: Animation): JointSet {
  return anim.skeleton ? jointSet(model, model.skeletons.get(anim.skeleton)!) : NO_SKELETON;
}

/** Checks one frame of `anim` (its report replayed into sink) and returns it; the checks are kept on its core. */
export function readFrame(anim: Animation, k: KeyedEntry, joints: JointSet, sink: DiagnosticSink): Frame {
  const keyed = keyedFor(k);
  const line = keyed.memo;
  const n = line.scan!.n;
  const shift = keyed.entry.shift;
  let memo = line.frame;
  if (!memo || memo.context !== joints.context) {
    const rec = new Recorder(shift);
    memo = line.frame = { context: joints.context, accepted: checkFrame(keyed, anim, joints.names, rec), reports: rec.reports };
  }
  sink.replay(memo.reports, shift);
  let frame = keyed.frame;
  if (!(frame instanceof LoadedFrame && frame.number === n && frame.accepted === memo.accepted && frame.jointNames === joints.names)) {
    keyed.frame = frame = new LoadedFrame(keyed.key, n, keyed, memo.accepted, joints.names);
  }
  return frame;
}

/** Reads an animation's frames 1..frameCount, checking each move against its skeleton. */
export function readFrames(model: AdlModel, anim: AnimationDraft, found: readonly KeyedEntry[] | null, sink: DiagnosticSink) {
  const joints = jointsOf(model, anim);
  // Walk the frames that exist, not 1..count: a stray `_2147483647` makes the count huge.
  const frames = frameOrder(found, anim.frameCount);
  for (const k of frames) anim.frames.set(numberOf(k), readFrame(anim, k, joints, sink));
  const missingCount = anim.frameCount - frames.length;
  if (missingCount > 0) {
    const first: number[] = [];
    for (let n = 1; first.length < 3 && n <= anim.frameCount; n++) if (!anim.frames.has(n)) first.push(n);
    const last = anim.frames.get(anim.frameCount);
    const names = first.map((n) => `${anim.name}_${n}`);
    const list = missingCount > 3 ? `${names.join(', ')} and ${missingCount - 3} more` : names.join(', ');
    sink.add('frame-missing', last ? last.entry.keySpan : anim.entry.keySpan,
      `${list} ${missingCount === 1 ? 'is' : 'are'} missing: the game needs every frame from 1 to ${anim.frameCount} and fails to load this file. Add ${names[0]}= (empty is fine).`);
  }
}

/** A frame's checks; returns the indices of the accepted pieces (null: all). */
function checkFrame(keyed: KeyedEntry, anim: Animation, jointNames: ReadonlyMap<string, string> | null, sink: Reporter): readonly number[] | null {
  const v = keyed.entry.value;
  // One piece with an empty name is no change; otherwise each must be JOINT dx,dy or ALL dx,dy.
  if (!v.includes(';') && (v === '' || v.charCodeAt(0) === 0x20)) return NONE;
  const label = () => `frame ${printable(keyed.entry.key)}`;
  let accepted: number[] | null = null;
  for (let i = 0, start = 0; ; i++) {
    let end = v.indexOf(';', start);
    if (end < 0) end = v.length;
    const isLast = end === v.length;
    // Most pieces are plain moves of known joints: those are checked on the text itself.
    const upper = plainVectorName(v, start, end);
    let ok = upper !== null && (jointNames === null || upper === 'ALL' || jointNames.has(upper));
    if (!ok) {
      const p = keyed.pieces[i]!;
      ok = checkVectorPiece(p, isLast, label, sink);
      if (ok && jointNames) {
        const name = p.name.toUpperCase();
        if (name !== 'ALL' && !jointNames.has(name)) {
          sink.add('frame-unknown-joint', p.nameSpan,
            `${p.name} is not a joint of ${anim.skeleton}: the game fails to load this file. Use one of: ${[...jointNames.keys()].join(', ')}, or ALL.`);
          ok = false;
        }
      }
    }
    // All pieces until some piece is left out.
    if (!ok && !accepted) accepted = Array.from({ length: i }, (_, k) => k);
    else if (ok && accepted) accepted.push(i);
    if (isLast) return accepted;
    start = end + 1;
  }
}
