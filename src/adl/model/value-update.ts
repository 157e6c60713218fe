// The common edits of a drag, a nudge or a digit typed over: one frame's value, or one used
// skeleton's joint positions, changes and no offset moves. Only that entry is read again;
// everything else in the model is the previous one's.
import { hasSkeletonPiece, jointOf } from './read-animations.ts';
import { MovedDiagnostics } from './diagnostic-list.ts';
import { DiagnosticSink, sortDiagnostics, type Diagnostic } from './diagnostics.ts';
import type { Entry } from '../text/entry.ts';
import { keyedOf, memoOf, type Keyed } from './line-memo.ts';
import { jointsOf, readFrame } from './read-frames.ts';
import { RESERVED_KEYS, type AdlDocument, type AdlModel, type KeyedEntry, type Skeleton } from './model.ts';
import { withEntry } from './overlay-map.ts';
import type { Piece } from '../text/pieces.ts';
import type { PropertiesResult } from '../text/properties.ts';
import { rereadRange } from '../text/reparse.ts';

const idOf = (code: string, from: number, to: number) => `${code}@${from}:${to}`;

/** A document made by one of these edits; its text is built when first read (a drag step never joins the lines: bench/NOTES.md). */
export class EditedDocument implements AdlDocument {
  private built: string | null = null;

  constructor(
    /** The text's length, known without building it. */
    readonly length: number,
    private readonly whole: () => string,
    readonly props: PropertiesResult,
    readonly model: AdlModel,
    /** The diagnostics, or (after an edit that only moved them) how they moved, listed when first read. */
    readonly listed: readonly Diagnostic[] | MovedDiagnostics,
    readonly refused: boolean,
  ) {}

  get text(): string {
    return (this.built ??= this.whole());
  }

  get diagnostics(): readonly Diagnostic[] {
    return this.listed instanceof MovedDiagnostics ? this.listed.all() : this.listed;
  }
}

const lengthOf = (doc: AdlDocument) => (doc instanceof EditedDocument ? doc.length : doc.text.length);

/** The one entry an edit of the same length changed (new and old), when it kept its key and has no lexer error. */
function changedEntry(length: number, previous: AdlDocument, props: PropertiesResult): { e: Entry; o: Entry; keyed: KeyedEntry } | null {
  if (length !== lengthOf(previous)) return null;
  const olds = previous.props, news = props;
  const m = previous.model;
  const n = news.entryCount;
  // Repeated keys make the table something other than one entry per key.
  if (olds.entryCount !== n || m.table.size !== n || props.commentCount !== previous.props.commentCount) return null;
  // After a re-read of the same length, only the lines read again can differ (the others are the same objects).
  const range = rereadRange(olds, news);
  let at = -1;
  for (let i = range ? range.from : 0; i < (range ? range.to : n); i++) {
    if (news.entryAt(i) === olds.entryAt(i)) continue;
    if (at >= 0) return null;
    at = i;
  }
  if (at < 0) return null;
  const e = news.entryAt(at)!, o = olds.entryAt(at)!;
  if (e.core.key !== o.core.key || e.core.errors || o.core.errors) return null;
  const keyed = m.table.get(memoOf(o).upper);
  return keyed && keyed.entry === o ? { e, o, keyed } : null;
}

/**
 * The document for a text (`length` long, built by `text` when asked for) that differs from
 * `previous.text` only inside one frame's value or one used skeleton's numbers, with the same
 * length; null when the edit may reach anything else (loadAdl then reads the whole model).
 * Observably the same as a fresh load (tests/incremental.test.ts).
 */
export function valueEdit(length: number, text: () => string, previous: AdlDocument, props: PropertiesResult): AdlDocument | null {
  const changed = changedEntry(length, previous, props);
  if (!changed) return null;
  const key = memoOf(changed.o).upper;
  // A key read as more than one thing (an animation, a skeleton, a reserved key, a frame) is left to the full load.
  if (hasSkeletonPiece(changed.e.core.value) || hasSkeletonPiece(changed.o.core.value) || previous.model.animations.has(key)) return null;
  return frameValueEdit(length, text, previous, props, changed) ?? skeletonValueEdit(length, text, previous, props, changed);
}

/** A frame's value: that frame is checked again against its skeleton. */
function frameValueEdit(length: number, text: () => string, previous: AdlDocument, props: PropertiesResult, { e, o }: { e: Entry; o: Entry }): AdlDocument | null {
  const m = previous.model;
  const old = memoOf(o);
  const key = old.upper;
  const info = old.scan;
  if (!info || info.kind !== 'number' || !info.frame) return null;
  const anim = m.animations.get(info.anim);
  if (!anim || anim.frames.get(info.n)?.entry !== o) return null;
  if (m.skeletons.has(key) || key.startsWith('SKELETON')) return null;
  const joints = jointsOf(m, anim);
  const oldMemo = old.frame;
  if (!oldMemo || oldMemo.context !== joints.context) return null;

  memoOf(e).scan = info;
  const next = keyedOf(e);
  const sink = new DiagnosticSink();
  const frame = readFrame(anim, next, joints, sink);
  // The old frame's own reports leave; every other diagnostic stays where it is.
  const gone = new Set(oldMemo.reports.map((r) => idOf(r.code, r.from + o.shift, r.to + o.shift)));
  const kept = gone.size ? previous.diagnostics.filter((d) => !gone.has(idOf(d.code, d.from, d.to))) : previous.diagnostics;
  const diagnostics: readonly Diagnostic[] = sink.list.length || gone.size ? sortDiagnostics([...kept, ...sink.list]) : previous.diagnostics;
  const table = withEntry(m.table, key, next);
  const animations = withEntry(m.animations, anim.name, { ...anim, frames: withEntry(anim.frames, info.n, frame) });
  return new EditedDocument(length, text, props, { ...m, table, animations }, diagnostics, diagnostics.some((d) => d.severity === 'error'));
}

/** Every piece a joint the loader accepts without a word: NAME x,y, numbers in range, nothing after. */
const plainJoint = (p: Piece) => p.kind === 'ivec2' && !Number.isNaN(p.x) && !Number.isNaN(p.y) && !/\s/.test(p.name) && !p.restSpan;

/**
 * A used skeleton's numbers: the same joints, by name and place, at other positions. Every check
 * of a skeleton looks at its names only (or at pieces that are not plain joints, excluded here), so
 * the diagnostics stay as they are, and so do the frames (checked against the joint names).
 */
function skeletonValueEdit(length: number, text: () => string, previous: AdlDocument, props: PropertiesResult, { e, o, keyed }: { e: Entry; o: Entry; keyed: KeyedEntry }): AdlDocument | null {
  const m = previous.model;
  const old = memoOf(o);
  const key = old.upper;
  const skeleton = m.skeletons.get(key);
  if (!skeleton || !skeleton.used || skeleton.entry !== o || old.scan?.kind !== 'none' || (RESERVED_KEYS as readonly string[]).includes(key)) return null;
  // Only the value's text changed: the key, the separator and the line stay where they were.
  if (e.keySpan.from !== o.keySpan.from || e.valueSpan.from !== o.valueSpan.from || e.valueSpan.to !== o.valueSpan.to) return null;
  const before = keyed.pieces;
  const next: Keyed = keyedOf(e);
  const after = next.pieces;
  if (after.length !== before.length || !before.every(plainJoint) || !after.every(plainJoint)) return null;
  for (let i = 0; i < after.length; i++) {
    const a = after[i]!, b = before[i]!;
    if (a.name !== b.name || a.nameSpan.from !== b.nameSpan.from) return null;
  }
  const line = memoOf(e);
  line.scan = old.scan;
  line.anim = false;
  // The same joint names: the frames keep their readings (read-frames.ts jointSet).
  line.joints = old.joints;
  const moved: Skeleton = { ...skeleton, entry: e, joints: after.map(jointOf) };
  const table = withEntry(m.table, key, next);
  const skeletons = withEntry(m.skeletons, key, moved);
  return new EditedDocument(length, text, props, { ...m, table, skeletons }, previous.diagnostics, previous.refused);
}
