import { HELD_ITEM, type AdlModel, type Animation, type Part } from '../model/model.ts';

/** What to lay out: an animation's frame, or a skeleton in its rest pose. */
export type View =
  | { kind: 'animation'; animation: string; frame: number }
  | { kind: 'skeleton'; skeleton: string };

/** One joint of a laid-out frame, in paint order. */
export interface PlacedJoint {
  joint: string;
  /** Joint position in ADL space (origin-relative, y up) after the frame's moves. */
  x: number;
  y: number;
  /** The frame pixel (column, row from the top) the joint sits on. */
  col: number;
  row: number;
  /** The BODYPARTS part drawn at this joint, if any. */
  part: Part | null;
  /** Frame pixel where the part image's top-left goes (meaningful when part or item is set). */
  left: number;
  top: number;
  /** True when this is HELD_ITEM drawn with an item: bottom-left anchored, the part's anchor ignored. */
  heldItem: boolean;
}

export interface FrameLayout {
  frameWidth: number;
  frameHeight: number;
  originX: number;
  /** Paint order: the first is drawn first (at the bottom). */
  joints: PlacedJoint[];
}

export interface LayoutOptions {
  /** Size of the held item, when one is previewed: HELD_ITEM is then drawn bottom-left anchored. */
  heldItem?: { width: number; height: number } | null;
}

/**
 * Lays out one frame as the game does (ADL-ENGINE.md §4): the skeleton reversed, the frame's
 * moves applied cumulatively, each part's anchor put on its joint. The one placement function
 * shared by the stage, the exporter and the CLI. Returns null when the view cannot be built.
 */
export function layoutFrame(model: AdlModel, view: View, options: LayoutOptions = {}): FrameLayout | null {
  const { frameWidth, frameHeight } = model;
  const originX = model.originX ?? 0;
  if (frameWidth <= 0 || frameHeight <= 0) return null;
  let skeletonName: string | null;
  let moves: readonly { joint: string; dx: number; dy: number }[] = [];
  if (view.kind === 'animation') {
    const anim = model.animations.get(view.animation);
    if (!anim) return null;
    skeletonName = anim.skeleton;
    moves = anim.frames.get(view.frame)?.moves ?? [];
  } else {
    skeletonName = view.skeleton;
  }
  const skeleton = skeletonName ? model.skeletons.get(skeletonName) : undefined;
  if (!skeleton) return null;
  const joints = skeleton.joints.slice().reverse().map((j) => ({ joint: j.name, x: j.x, y: j.y }));
  // The engine searches the reversed list, so a twice-listed joint moves its last copy.
  const byName = new Map<string, (typeof joints)[number]>();
  for (const j of joints) if (!byName.has(j.joint)) byName.set(j.joint, j);
  for (const m of moves) {
    if (m.joint === 'ALL') {
      for (const j of joints) {
        j.x += m.dx;
        j.y += m.dy;
      }
    } else {
      const j = byName.get(m.joint);
      if (j) {
        j.x += m.dx;
        j.y += m.dy;
      }
    }
  }
  const item = options.heldItem ?? null;
  return {
    frameWidth, frameHeight, originX,
    joints: joints.map(({ joint, x, y }) => {
      const part = model.partByName.get(joint) ?? null;
      const col = originX + x;
      const row = frameHeight - 1 - y;
      if (joint === HELD_ITEM && item) {
        return { joint, x, y, col, row, part, left: col, top: frameHeight - 1 - y - item.height, heldItem: true };
      }
      return {
        joint, x, y, col, row, part,
        left: part ? col - part.anchorX : col,
        top: part ? row - part.anchorY : row,
        heldItem: false,
      };
    }),
  };
}

/** Every view of a model: each animation's frames, then each skeleton's rest pose. */
export function listViews(model: AdlModel): View[] {
  const views: View[] = [];
  for (const anim of model.animations.values()) {
    // The frames that exist (all of 1..frameCount in a file the game loads).
    for (const n of anim.frames.keys()) views.push({ kind: 'animation', animation: anim.name, frame: n });
  }
  for (const s of model.skeletons.keys()) views.push({ kind: 'skeleton', skeleton: s });
  return views;
}

/**
 * The numbers of an animation's frames that exist, ascending (1..frameCount in a file the game
 * loads). Loop over these, never 1..frameCount: a stray key can make frameCount 2^31 - 1.
 */
export function frameNumbers(anim: Animation): number[] {
  return [...anim.frames.keys()].sort((a, b) => a - b);
}

/** How long the game holds each frame of an animation, in seconds. */
export function frameSeconds(delay: number | null): number {
  return Math.max(delay ?? 0.0625, 0.0625);
}
