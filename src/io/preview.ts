// What the stage draws beyond the document: equipment previews (HELD_ITEM, HEADGEAR) and the
// glow/emissive sibling layers. Composed by the core's composeFrame (one compositing path), never exported.
import { blendOnto, composeFrame, HELD_ITEM, type AdlModel, type Part, type PartImages, type Piece, type RgbaImage, type View } from '../adl/index.ts';
import type { LayerKind } from './files.ts';

/** The joint the game draws a worn hat or helmet at. */
export const HEADGEAR = 'HEADGEAR';
/** The stand-in part's piece: it is written nowhere. */
const NO_PIECE = { text: HEADGEAR } as unknown as Piece;

/** The equipment slots the preview offers, in the order the panel shows them. */
export const EQUIPMENT_SLOTS = [HELD_ITEM, HEADGEAR] as const;
export type EquipmentSlot = (typeof EQUIPMENT_SLOTS)[number];

/** A sibling ADL (`fofu_glow`, `fofu_emsv`) read for display over the main layer. */
export interface PreviewLayer {
  kind: LayerKind;
  model: AdlModel;
  images: PartImages;
}

export interface PreviewExtras {
  /** Drawn at HELD_ITEM with its bottom-left on the joint (ADL-ENGINE.md §4.5). */
  heldItem?: RgbaImage | null;
  /** Drawn at HEADGEAR: with the HEADGEAR part's anchor if BODYPARTS has one, else centred on the joint. */
  headgear?: RgbaImage | null;
  /** Visible sibling layers, drawn over the main frame in this order. */
  layers?: readonly PreviewLayer[];
}

/** True when extras would change nothing. */
export function isEmptyPreview(extras: PreviewExtras | null | undefined): boolean {
  return !extras || (!extras.heldItem && !extras.headgear && !(extras.layers && extras.layers.length > 0));
}

/**
 * The model the preview composes with a hat worn: the hat is HEADGEAR's part image, placed by the
 * HEADGEAR part's anchor, or where BODYPARTS has no HEADGEAR, by an anchor at the image's centre
 * pixel (so the hat's centre sits on the joint). Display only: the document's model is unchanged.
 */
function wearing(model: AdlModel, hat: RgbaImage): AdlModel {
  if (model.partByName.has(HEADGEAR)) return model;
  const part: Part = { name: HEADGEAR, anchorX: Math.floor(hat.width / 2), anchorY: Math.floor(hat.height / 2), file: '', piece: NO_PIECE };
  return { ...model, partByName: new Map(model.partByName).set(HEADGEAR, part) };
}

/**
 * Composes a frame with the core's composeFrame, the held item and the hat drawn in paint order at
 * their joints, and the sibling layers blended over the result; without extras it is composeFrame itself.
 */
export function composePreview(model: AdlModel, view: View, images: PartImages, extras: PreviewExtras | null | undefined): RgbaImage | null {
  if (isEmptyPreview(extras)) return composeFrame(model, view, images);
  const hat = extras!.headgear ?? null;
  const frame = hat
    ? composeFrame(wearing(model, hat), view, new Map(images).set(HEADGEAR, hat), { heldItem: extras!.heldItem ?? null })
    : composeFrame(model, view, images, { heldItem: extras!.heldItem ?? null });
  if (!frame) return null;
  for (const layer of extras!.layers ?? []) {
    const own = layerView(model, view, layer.model);
    const over = own && composeFrame(layer.model, own, layer.images);
    if (over) blendOnto(frame, over, 0, 0);
  }
  return frame;
}

/** A frame is held max(DELAY, 1/16) s in the game. */
const heldFor = (delay: number | null): number => Math.max(delay ?? 0, 0.0625);

/**
 * What a layer shows while the body shows `view` (ADL-ENGINE.md §8, layers in step): the game
 * tells both the same animation at the same moment and each counts its own frames with its own
 * DELAY, so at the moment the body's frame n starts, the layer is at the frame its own timing
 * gives for that time. A layer without the animation is not drawn (null), as in the game.
 */
export function layerView(model: AdlModel, view: View, layer: AdlModel): View | null {
  if (view.kind === 'skeleton') return layer.skeletons.has(view.skeleton) ? view : null;
  const body = model.animations.get(view.animation), own = layer.animations.get(view.animation);
  if (!body || !own || own.frameCount < 1) return null;
  const elapsed = (view.frame - 1) * heldFor(body.delay);
  // The small allowance keeps 3 × 0.1 / 0.1 at 3 in floating point.
  const steps = Math.floor(elapsed / heldFor(own.delay) + 1e-9);
  return { kind: 'animation', animation: view.animation, frame: (steps % own.frameCount) + 1 };
}

/** Which slots the model's used skeletons have a joint for. */
export function slotsInModel(model: Pick<AdlModel, 'skeletons'>): Set<EquipmentSlot> {
  const out = new Set<EquipmentSlot>();
  for (const s of model.skeletons.values()) {
    for (const j of s.joints) if ((EQUIPMENT_SLOTS as readonly string[]).includes(j.name)) out.add(j.name as EquipmentSlot);
  }
  return out;
}
