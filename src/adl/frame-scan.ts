import type { DiagnosticSink } from './diagnostics.ts';
import type { AdlModel, Animation, Frame, FrameMove, KeyedEntry } from './model.ts';
import type { Piece } from './pieces.ts';
import type { PropEntry } from './properties.ts';
import { checkVectorPiece, printable } from './vectors.ts';

// Frames as the engine finds them: every key with `_digits` is scanned (ADL-ENGINE.md §3).
const FRAME_SUFFIX = /_[0-9]+/;
const FRAME_KEY = /^ANIM_[A-Z]+_[0-9]+$/;
const JAVA_INT = /^[+-]?[0-9]+$/;

/** What the scan of `_digits` keys found. */
export interface FrameScan {
  /** Animation (or stray key) to its highest frame number. */
  counts: Map<string, number>;
  /** Animation to its frame keys spelled as the engine looks them up (`ANIM_RUN_1`, not `_01`). */
  frames: Map<string, Map<number, KeyedEntry>>;
  /** Every scanned key, sorted, to find look-alikes by prefix. */
  sorted: string[];
}

/** Every key with `_digits` is scanned for a frame number; this sets cols and frame counts. */
export function scanFrameKeys(model: AdlModel, sink: DiagnosticSink): FrameScan {
  const scan: FrameScan = { counts: new Map(), frames: new Map(), sorted: [] };
  for (const keyed of model.table.values()) {
    const { key, entry } = keyed;
    if (!FRAME_SUFFIX.test(key)) continue;
    const cut = key.lastIndexOf('_');
    const tail = key.slice(cut + 1);
    const parsed = JAVA_INT.test(tail) ? Number(tail) : NaN;
    if (!(parsed >= -2147483648 && parsed <= 2147483647)) {
      const tailSpan = entry.keyMap.span(cut + 1, key.length);
      sink.add('frame-number-invalid', tailSpan.from < tailSpan.to ? tailSpan : entry.keySpan,
        `The game reads every key containing "_" and digits as a frame, and "${printable(key.slice(cut + 1))}" after the last "_" of ${printable(entry.key)} is not a whole number, so it fails to load this file. Rename the key.`);
      continue;
    }
    const n = parsed | 0;
    scan.sorted.push(key);
    const isFrame = FRAME_KEY.test(key);
    const anim = isFrame ? key.slice(0, cut) : key;
    scan.counts.set(anim, Math.max(scan.counts.get(anim) ?? n, n));
    model.cols = Math.max(model.cols, n);
    if (isFrame && tail === String(n)) {
      let frames = scan.frames.get(anim);
      if (!frames) scan.frames.set(anim, (frames = new Map()));
      frames.set(n, keyed);
    }
  }
  scan.sorted.sort();
  return scan;
}

/** The first scanned key starting with `prefix`, by binary search. */
export function firstWithPrefix(sorted: string[], prefix: string): string | undefined {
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
    readonly entry: PropEntry,
    /** The pieces the game accepts as moves, in order. */
    private readonly accepted: readonly Piece[],
    /** Upper-cased joint name to the skeleton's own string, shared by the moves. */
    private readonly jointNames: ReadonlyMap<string, string> | null,
  ) {}

  get moves(): FrameMove[] {
    if (!this.built) {
      this.built = this.accepted.map((p) => {
        const upper = p.name.toUpperCase();
        return { joint: upper === 'ALL' ? 'ALL' : this.jointNames?.get(upper) ?? upper, dx: p.x, dy: p.y, piece: p };
      });
    }
    return this.built;
  }
}

const NO_PIECES: readonly Piece[] = [];

/** Reads an animation's frames 1..frameCount, checking each move against its skeleton. */
export function readFrames(model: AdlModel, anim: Animation, found: Map<number, KeyedEntry> | undefined, sink: DiagnosticSink) {
  const joints = anim.skeleton ? model.skeletons.get(anim.skeleton)!.joints : null;
  const jointNames = joints ? new Map(joints.map((j) => [j.name, j.name])) : null;
  // Walk the frames that exist, not 1..count: a stray `_2147483647` makes the count huge.
  const numbers = [...(found?.keys() ?? [])].filter((n) => n >= 1 && n <= anim.frameCount).sort((a, b) => a - b);
  for (const n of numbers) {
    const keyed = found!.get(n)!;
    const pieces = keyed.pieces;
    // One piece with an empty name is no change; otherwise each must be JOINT dx,dy or ALL dx,dy.
    const empty = pieces.length === 1 && pieces[0]!.name === '';
    let accepted: Piece[] | null = null;
    if (!empty) {
      const label = () => `frame ${printable(keyed.entry.key)}`;
      for (let i = 0; i < pieces.length; i++) {
        const p = pieces[i]!;
        let ok = checkVectorPiece(p, i === pieces.length - 1, label, sink);
        if (ok && jointNames) {
          const upper = p.name.toUpperCase();
          if (upper !== 'ALL' && !jointNames.has(upper)) {
            sink.add('frame-unknown-joint', p.nameSpan,
              `${p.name} is not a joint of ${anim.skeleton}: the game fails to load this file. Use one of: ${[...jointNames.keys()].join(', ')}, or ALL.`);
            ok = false;
          }
        }
        // Keep the list shared with the entry until some piece is left out.
        if (!ok && !accepted) accepted = pieces.slice(0, i);
        else if (ok && accepted) accepted.push(p);
      }
    }
    const moves = empty ? NO_PIECES : accepted ?? pieces;
    anim.frames.set(n, new LoadedFrame(keyed.key, n, keyed.entry, moves, jointNames));
  }
  const missingCount = anim.frameCount - numbers.length;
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
