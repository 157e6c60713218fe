// The images the editor holds besides the text: the bundled library (the demo's files, by path),
// the artist's part images (by BODYPARTS name), equipment previews and sibling layers. Turned
// into the editor's AssetSet, which lives outside undo history.
import type { RgbaImage } from '../../adl/index.ts';
import type { AdlModel } from '../../adl/index.ts';
import type { AssetSet, SiblingSource } from '../../editor/state.ts';
import type { LayerKind } from '../../io/files.ts';
import { emptyImageSet, type PartImageSet } from '../../io/importer.ts';
import type { PartImageState } from '../../io/parts.ts';
import type { EquipmentSlot, PreviewExtras } from '../../io/preview.ts';
import type { SessionEquipment, SessionLayer, SessionUnused } from '../../io/session.ts';
import type { UnusedImage } from '../../io/unused.ts';

/** Images found by path, as the game finds them (the demo character's files). */
export interface Library {
  images: ReadonlyMap<string, RgbaImage>;
  unreadable: ReadonlyMap<string, string>;
}

export interface EquipmentItem {
  slot: EquipmentSlot;
  /** The dropped file's name. */
  name: string;
  image: RgbaImage;
  bytes: Uint8Array;
}

/** A glow or emissive sibling: its own text and images, drawn over the main layer when visible. */
export interface LayerDoc {
  kind: LayerKind;
  fileName: string | null;
  text: string;
  model: AdlModel;
  images: PartImageSet;
  visible: boolean;
}

export interface HeldImages {
  library: Library;
  parts: PartImageSet;
  equipment: ReadonlyMap<EquipmentSlot, EquipmentItem>;
  layers: readonly LayerDoc[];
  /** Images that match no part, kept until they do (src/io/unused.ts); none when absent. */
  unused?: readonly UnusedImage[];
}

export const EMPTY_LIBRARY: Library = { images: new Map(), unreadable: new Map() };

export function emptyHeld(library: Library = EMPTY_LIBRARY): HeldImages {
  return { library, parts: emptyImageSet(), equipment: new Map(), layers: [], unused: [] };
}

/** The editor's asset set for these images (always ready: nothing is still loading). */
const siblingSources = new WeakMap<LayerDoc, SiblingSource>();

/** A held layer as the studio compares it with the document (the same object while the layer is unchanged). */
function siblingSource(l: LayerDoc): SiblingSource {
  let s = siblingSources.get(l);
  if (!s) siblingSources.set(l, (s = { kind: l.kind, fileName: l.fileName, text: l.text, model: l.model, byPart: l.images.images }));
  return s;
}

export function toAssetSet(held: HeldImages, fileName: string | null = null): AssetSet {
  const unreadableByPart = new Map<string, string>();
  for (const [part, s] of held.parts.states) if (s.state === 'unreadable') unreadableByPart.set(part, s.error);
  const layers = held.layers.filter((l) => l.visible).map((l) => ({ kind: l.kind, model: l.model, images: l.images.images }));
  const preview: PreviewExtras = {
    heldItem: held.equipment.get('HELD_ITEM')?.image ?? null,
    headgear: held.equipment.get('HEADGEAR')?.image ?? null,
    layers,
  };
  return {
    images: held.library.images, unreadable: held.library.unreadable, ready: true,
    byPart: held.parts.images, unreadableByPart, preview, fileName, siblings: held.layers.map(siblingSource),
  };
}

/**
 * Each part's image state as the stage finds it: the artist's image, else the library's file at
 * the part's path, else the artist's unreadable file, else the library's (so a bad drop never
 * hides a good image).
 */
export function partStates(model: Pick<AdlModel, 'parts'>, held: HeldImages): Map<string, PartImageState> {
  const out = new Map<string, PartImageState>();
  for (const part of model.parts) {
    if (out.has(part.name)) continue;
    const mine = held.parts.states.get(part.name);
    if (mine?.state === 'loaded') out.set(part.name, mine);
    else if (held.library.images.has(part.file)) out.set(part.name, { state: 'loaded', path: part.file });
    else if (mine) out.set(part.name, mine);
    else {
      const error = held.library.unreadable.get(part.file);
      if (error !== undefined) out.set(part.name, { state: 'unreadable', path: part.file, error });
    }
  }
  return out;
}

export function sessionEquipment(held: HeldImages): SessionEquipment[] {
  return [...held.equipment.values()].map((e) => ({ slot: e.slot, name: e.name, bytes: e.bytes }));
}

export function sessionLayers(held: HeldImages): SessionLayer[] {
  return held.layers.map((l) => ({ kind: l.kind, fileName: l.fileName, text: l.text, images: l.images.files, visible: l.visible }));
}

export function sessionUnused(held: HeldImages): SessionUnused[] {
  return (held.unused ?? []).map((u) => ({ name: u.name, bytes: u.bytes }));
}
