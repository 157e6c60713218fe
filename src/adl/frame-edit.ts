// The common edit of a drag, a nudge or a digit typed over: one frame's value changes and no
// offset moves. Its frame alone is read again; everything else in the model is the previous one's.
import { hasSkeletonPiece } from './animations.ts';
import { DiagnosticSink, sortDiagnostics, type Diagnostic } from './diagnostics.ts';
import { keyedOf, type Entry } from './entry.ts';
import { jointsOf, readFrame } from './frame-scan.ts';
import type { AdlDocument } from './model.ts';
import type { PropertiesResult } from './properties.ts';

const idOf = (code: string, from: number, to: number) => `${code}@${from}:${to}`;

/** A copy in the same order; forEach allocates nothing per entry, where `new Map(map)` makes a pair for each. */
function copyMap<K, V>(map: ReadonlyMap<K, V>): Map<K, V> {
  const out = new Map<K, V>();
  map.forEach((v, k) => out.set(k, v));
  return out;
}

/**
 * The document for `text` when it differs from `previous.text` only inside one frame's value,
 * with the same length; null when the edit may reach anything else (loadAdl then reads the
 * whole model). Observably the same as a fresh load (tests/incremental.test.ts).
 */
export function frameValueEdit(text: string, previous: AdlDocument, props: PropertiesResult): AdlDocument | null {
  if (text.length !== previous.text.length) return null;
  const olds = previous.props.entries as Entry[], news = props.entries as Entry[];
  const m = previous.model;
  // Repeated keys make the table something other than one entry per key.
  if (olds.length !== news.length || m.table.size !== olds.length || props.comments.length !== previous.props.comments.length) return null;
  let at = -1;
  for (let i = 0; i < news.length; i++) {
    if (news[i] === olds[i]) continue;
    if (at >= 0) return null;
    at = i;
  }
  if (at < 0) return null;
  const e = news[at]!, o = olds[at]!;
  if (e.core.key !== o.core.key || e.core.errors || o.core.errors) return null;
  const key = o.core.upperKey;
  const keyed = m.table.get(key);
  const info = o.core.scan;
  if (!keyed || keyed.entry !== o || !info || info.kind !== 'number' || !info.frame) return null;
  const anim = m.animations.get(info.anim);
  if (!anim || anim.frames.get(info.n)?.entry !== o) return null;
  // A frame key that is also read as something else (an animation, a skeleton) is left to the full load.
  if (m.animations.has(key) || m.skeletons.has(key) || key.startsWith('SKELETON') || hasSkeletonPiece(e.core.value)) return null;
  const joints = jointsOf(m, anim);
  const oldMemo = o.core.frame;
  if (!oldMemo || oldMemo.context !== joints.context) return null;

  e.core.scan = info;
  const next = keyedOf(e);
  const sink = new DiagnosticSink();
  const frame = readFrame(anim, next, joints, sink);
  // The old frame's own reports leave; every other diagnostic stays where it is.
  const gone = new Set(oldMemo.reports.map((r) => idOf(r.code, r.from + o.shift, r.to + o.shift)));
  const kept = gone.size ? previous.diagnostics.filter((d) => !gone.has(idOf(d.code, d.from, d.to))) : previous.diagnostics;
  const diagnostics: Diagnostic[] = sink.list.length || gone.size ? sortDiagnostics([...kept, ...sink.list]) : previous.diagnostics;
  const table = copyMap(m.table).set(key, next);
  const animations = copyMap(m.animations).set(anim.name, { ...anim, frames: copyMap(anim.frames).set(info.n, frame) });
  return {
    text, props, model: { ...m, table, animations }, diagnostics,
    refused: diagnostics.some((d) => d.severity === 'error'),
  };
}
