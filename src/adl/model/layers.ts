// Layers in step (ADL-ENGINE.md §8): the game tells the main file and its glow and emissive
// siblings the same animation name at the same moments, and each counts its own frames with its
// own DELAY. Any difference shows on screen; each is a warning on the layer file.
import { DIAGNOSTIC_CODES, type Diagnostic, type DiagnosticCode } from './diagnostics.ts';
import { MIN_DELAY, type AdlModel, type Animation, type Skeleton } from './model.ts';
import { LAYER_WORD } from './player.ts';

const held = (delay: number): number => Math.max(delay, MIN_DELAY);

function warn(code: DiagnosticCode, at: { from: number; to: number }, message: string, subject?: string): Diagnostic {
  const d: Diagnostic = { severity: DIAGNOSTIC_CODES[code], code, message, from: at.from, to: at.to };
  if (subject !== undefined) d.subject = subject;
  return d;
}

const byIndex = <T extends { entry: { index: number } }>(list: Iterable<T>): T[] => [...list].sort((a, b) => a.entry.index - b.entry.index);

/** How a layer's joint sits against the body's: "2 px higher and 1 px to the left". */
function offsetWords(dx: number, dy: number): string {
  const parts: string[] = [];
  if (dy !== 0) parts.push(`${Math.abs(dy)} px ${dy > 0 ? 'higher' : 'lower'}`);
  if (dx !== 0) parts.push(`${Math.abs(dx)} px to the ${dx > 0 ? 'right' : 'left'}`);
  return parts.join(' and ');
}

/**
 * How the layer (`kind`) drifts from the main file: animations missing from either, frame counts
 * and DELAYs that differ, skeletons with other joints or positions. Offsets are in the layer's text.
 */
export function layerDriftDiagnostics(layer: AdlModel, main: AdlModel, kind: 'glow' | 'emsv'): Diagnostic[] {
  const word = LAYER_WORD[kind];
  const out: Diagnostic[] = [];
  if (layer.animations.size === 0 || main.animations.size === 0) return out;
  const layerAnims = byIndex(layer.animations.values());
  const firstKey = layerAnims[0]!.entry.keySpan;
  for (const anim of byIndex(main.animations.values())) {
    if (layer.animations.has(anim.name)) continue;
    out.push(warn('layer-anim-missing', firstKey,
      `The body has ${anim.name} but the ${word} layer does not: while the game plays ${anim.name}, the ${word} layer is not drawn.`, anim.name));
  }
  const skeletonsSeen = new Set<string>();
  for (const anim of layerAnims) {
    const body = main.animations.get(anim.name);
    if (!body) {
      out.push(warn('layer-anim-extra', anim.entry.keySpan,
        `The ${word} layer has ${anim.name} but the body does not: the body is not drawn (or, for ANIM_RUN, the game crashes) while this layer plays it.`, anim.name));
      continue;
    }
    frameDrift(anim, body, word, out);
    delayDrift(anim, body, layer, main, word, out);
    if (anim.skeleton && body.skeleton && !skeletonsSeen.has(`${anim.skeleton}\n${body.skeleton}`)) {
      skeletonsSeen.add(`${anim.skeleton}\n${body.skeleton}`);
      const mine = layer.skeletons.get(anim.skeleton), theirs = main.skeletons.get(body.skeleton);
      if (mine && theirs) skeletonDrift(mine, theirs, anim.name, word, out);
    }
  }
  return out;
}

function frameDrift(anim: Animation, body: Animation, word: string, out: Diagnostic[]): void {
  if (anim.frameCount === body.frameCount || anim.frameCount < 1 || body.frameCount < 1) return;
  const way = anim.frameCount < body.frameCount ? 'runs ahead' : 'lags behind';
  out.push(warn('layer-frames-differ', anim.entry.keySpan,
    `The ${word} layer has ${anim.frameCount} frame${anim.frameCount === 1 ? '' : 's'} of ${anim.name}, the body ${body.frameCount}: the ${word} ${way}` +
    ` (it starts over after ${anim.frameCount} while the body plays ${body.frameCount}).`, anim.name));
}

/** The DELAY piece as the model reads it (the last one named DELAY, any case). */
const delayPiece = (model: AdlModel, anim: string) => model.table.get(anim)?.pieces.filter((p) => p.name.toUpperCase() === 'DELAY').pop();

function delayDrift(anim: Animation, body: Animation, layer: AdlModel, main: AdlModel, word: string, out: Diagnostic[]): void {
  if (anim.delay === null || body.delay === null || held(anim.delay) === held(body.delay)) return;
  const piece = delayPiece(layer, anim.name);
  const at = piece?.inputSpan ?? anim.entry.keySpan;
  // As written: the game reads DELAY as a 32-bit float, whose value prints with noise.
  const mine = piece?.input ?? String(anim.delay), theirs = delayPiece(main, body.name)?.input ?? String(body.delay);
  const way = held(anim.delay) < held(body.delay) ? 'runs ahead (its frames change faster)' : 'lags behind (its frames change slower)';
  out.push(warn('layer-delay-differs', at,
    `The ${word} layer's ${anim.name} has DELAY ${mine}, the body's ${theirs}: the ${word} ${way}.`, anim.name));
}

function skeletonDrift(mine: Skeleton, theirs: Skeleton, anim: string, word: string, out: Diagnostic[]): void {
  const bodyJoints = new Map(theirs.joints.map((j) => [j.name, j]));
  const myJoints = new Set(mine.joints.map((j) => j.name));
  const same = mine.name === theirs.name ? mine.name : `${mine.name} (the body's ${theirs.name})`;
  for (const j of mine.joints) {
    const b = bodyJoints.get(j.name);
    if (!b) {
      out.push(warn('layer-skeleton-differs', j.piece.nameSpan,
        `${j.name} is a joint of the ${word} layer's ${same} for ${anim} but not of the body's: the ${word} layer draws a part the body does not have there.`, j.name));
    } else if (b.x !== j.x || b.y !== j.y) {
      out.push(warn('layer-skeleton-differs', j.piece.inputSpan ?? j.piece.nameSpan,
        `${j.name} is at ${j.x},${j.y} in the ${word} layer's ${same}, at ${b.x},${b.y} in the body's: the ${word} layer is drawn ${offsetWords(j.x - b.x, j.y - b.y)} than the body.`, j.name));
    }
  }
  const lacking = theirs.joints.filter((j) => !myJoints.has(j.name)).map((j) => j.name);
  if (lacking.length > 0) {
    out.push(warn('layer-skeleton-differs', mine.entry.keySpan,
      `The ${word} layer's ${same} lacks ${lacking.join(', ')}, which the body's has: the ${word} layer draws nothing there.`, lacking.join(',')));
  }
}
