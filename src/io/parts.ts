// The rows of the parts panel: one per BODYPARTS part, with what the game expects and what is loaded.
import { isEquipmentSlot } from '../adl/index.ts';
import type { AdlModel } from '../adl/index.ts';
import { expectedImage } from './match.ts';

/** What the editor holds for one part's image. */
export type PartImageState =
  | { state: 'loaded'; path: string; warning?: string }
  | { state: 'unreadable'; path: string; error: string };

export interface PartRow {
  /** BODYPARTS name as written. */
  name: string;
  /** The path the game opens (SPRITESHEET + lower-case name + EXTENSION) and its base name. */
  expectedPath: string;
  expectedFile: string;
  image: 'loaded' | 'missing' | 'unreadable';
  /** A joint of some skeleton that an animation uses has this exact name. */
  used: boolean;
  /** `loaded`, `missing`, `filled by equipment`, `unreadable: why`, or `not used by any skeleton`. */
  status: string;
  /** An equipment slot (HEADGEAR, HELD_ITEM) without an image of its own: equipment fills it. */
  equipment?: boolean;
  /** The loaded or refused file, and any naming warning from matching. */
  path?: string;
  warning?: string;
}

/** One row per part (first of each name), in BODYPARTS order; unused parts say so whatever their image. */
export function partRows(model: Pick<AdlModel, 'parts' | 'skeletons'>, images: ReadonlyMap<string, PartImageState>): PartRow[] {
  const joints = new Set<string>();
  for (const s of model.skeletons.values()) if (s.used) for (const j of s.joints) joints.add(j.name);
  const rows: PartRow[] = [];
  const seen = new Set<string>();
  for (const part of model.parts) {
    if (seen.has(part.name)) continue;
    seen.add(part.name);
    const { path, base } = expectedImage(part);
    const held = images.get(part.name);
    const used = joints.has(part.name);
    const image = held ? held.state : 'missing';
    let status: string = image;
    if (held?.state === 'unreadable') status = `unreadable: ${held.error}`;
    // Equipment fills HEADGEAR and HELD_ITEM in the game: no image of their own is normal.
    const equipment = image === 'missing' && isEquipmentSlot(part.name);
    if (equipment) status = 'filled by equipment';
    if (!used) status = 'not used by any skeleton';
    const row: PartRow = { name: part.name, expectedPath: path, expectedFile: base, image, used, status };
    if (equipment) row.equipment = true;
    if (held) row.path = held.path;
    if (held?.state === 'loaded' && held.warning) row.warning = held.warning;
    rows.push(row);
  }
  return rows;
}

