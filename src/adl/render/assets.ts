import { DIAGNOSTIC_CODES, type Diagnostic } from '../model/diagnostics.ts';
import type { AdlModel, Part } from '../model/model.ts';

/** Where a part's image is looked for, relative to the assets folder. */
export interface PartImageRef {
  /** The BODYPARTS name, as written. */
  name: string;
  part: Part;
  /** SPRITESHEET + lower-case name + EXTENSION: the file the game loads. */
  path: string;
  /** That path's last segment, tried directly in the assets folder when the path is absent. */
  fallback: string;
}

/** What became of one part's image. */
export interface PartImageStatus {
  /** The BODYPARTS name, as written. */
  name: string;
  /** The file read, or for a missing image the path where the game expects it. */
  path: string;
  status: 'loaded' | 'missing' | 'unreadable';
  /** Why an unreadable image could not be used. */
  error?: string;
}

/** The last segment of a path ('/' or '\' separated). */
export function baseName(path: string): string {
  return path.slice(Math.max(path.lastIndexOf('/'), path.lastIndexOf('\\')) + 1);
}

/** SPRITESHEET's folder part (`mods/basegame/sprites/fofu/`), or '' when it names none. */
export function spritesheetFolder(model: AdlModel): string {
  const sheet = model.spritesheet ?? '';
  return sheet.slice(0, sheet.length - baseName(sheet).length);
}

/** Every BODYPARTS part with the image file the game loads for it, in BODYPARTS order. */
export function partImageRefs(model: AdlModel): PartImageRef[] {
  return model.parts.map((part) => ({ name: part.name, part, path: part.file, fallback: baseName(part.file) }));
}

/** Parts that equipment fills (a held item, headgear): an image of their own is optional. */
export const EQUIPMENT_PARTS: ReadonlySet<string> = new Set(['HELD_ITEM', 'HEADGEAR']);

export const isEquipmentSlot = (name: string): boolean => EQUIPMENT_PARTS.has(name);

/**
 * Warnings for parts whose image is missing or unreadable (an info for an empty equipment slot), at the part's name in BODYPARTS:
 * the game skips such parts, so the sheet lacks them.
 */
export function partImageDiagnostics(model: AdlModel, statuses: readonly PartImageStatus[]): Diagnostic[] {
  const out: Diagnostic[] = [];
  for (const s of statuses) {
    if (s.status === 'loaded') continue;
    const part = model.partByName.get(s.name);
    const at = part ? part.piece.nameSpan : { from: 0, to: 0 };
    const slot = s.status === 'missing' && isEquipmentSlot(s.name);
    const code = slot ? 'equipment-slot-empty' : s.status === 'missing' ? 'part-image-missing' : 'part-image-unreadable';
    const message = slot
      ? `${s.name}: no image at ${s.path}, which is normal for an equipment slot: the game draws the equipped item there, and nothing otherwise.`
      : s.status === 'missing'
      ? `${s.name}: no image at ${s.path}; the game skips this part.`
      : `${s.name}: the image ${s.path} cannot be read (${s.error ?? 'unknown error'}); the game skips this part.`;
    out.push({ severity: DIAGNOSTIC_CODES[code], code, message, from: at.from, to: at.to });
  }
  return out;
}
