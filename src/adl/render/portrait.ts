// The game's portrait (its "mugshot", shown in menus and save lists), ADL-ENGINE.md §8: HEAD
// centred in 48 × 48, then HAIR and HAIR_FORE placed by their anchors relative to HEAD's.
import { blendOnto } from './compose.ts';
import { DIAGNOSTIC_CODES, type Diagnostic } from '../model/diagnostics.ts';
import { blankImage, type RgbaImage } from './image.ts';
import type { AdlModel } from '../model/model.ts';

export const PORTRAIT_SIZE = 48;
/** The names the portrait is built from, in drawing order. */
export const PORTRAIT_PARTS = ['HEAD', 'HAIR', 'HAIR_FORE'] as const;
export type PortraitPart = (typeof PORTRAIT_PARTS)[number];

/** The image found for a name by the part file lookup, whether or not BODYPARTS has the name. */
export type PortraitImages = (name: PortraitPart) => RgbaImage | null | undefined;

/** The file the game opens for a name: SPRITESHEET + lower-case name + EXTENSION; null without them. */
export function portraitFile(model: Pick<AdlModel, 'spritesheet' | 'extension'>, name: PortraitPart): string | null {
  if (model.spritesheet === null || model.extension === null) return null;
  return model.spritesheet + name.toLowerCase() + model.extension;
}

export type Portrait =
  | { ok: true; image: RgbaImage }
  | { ok: false; reason: string; crash: boolean };

/**
 * The portrait as the game builds it. No HEAD image: no portrait. A HEAD image without a HEAD
 * entry in BODYPARTS, or a HAIR/HAIR_FORE image without its entry, crashes the game instead.
 */
export function buildPortrait(model: Pick<AdlModel, 'partByName'>, images: PortraitImages): Portrait {
  const head = images('HEAD');
  if (!head) return { ok: false, reason: 'There is no HEAD image, so the game shows no portrait.', crash: false };
  const missing = PORTRAIT_PARTS.filter((n) => images(n) && !model.partByName.has(n));
  if (missing.length > 0) {
    return { ok: false, crash: true, reason: `${missing.join(' and ')} ${missing.length === 1 ? 'has' : 'have'} an image but no BODYPARTS entry: the game crashes when the player's sprite is created.` };
  }
  const headPart = model.partByName.get('HEAD')!;
  const out = blankImage(PORTRAIT_SIZE, PORTRAIT_SIZE);
  // Integer division truncating toward zero, as the game's Int arithmetic does.
  const drawX = Math.trunc((PORTRAIT_SIZE - head.width) / 2);
  const drawY = Math.trunc((PORTRAIT_SIZE - head.height) / 2);
  blendOnto(out, head, drawX, drawY);
  for (const name of ['HAIR', 'HAIR_FORE'] as const) {
    const image = images(name);
    if (!image) continue;
    const part = model.partByName.get(name)!;
    blendOnto(out, image, drawX - (part.anchorX - headPart.anchorX), drawY - (part.anchorY - headPart.anchorY));
  }
  return { ok: true, image: out };
}

/**
 * Errors for the portrait's crash, once the images are known: at the BODYPARTS key (or the
 * file's start) for each of HEAD, HAIR, HAIR_FORE that has an image but no BODYPARTS entry.
 */
export function portraitDiagnostics(model: AdlModel, images: PortraitImages): Diagnostic[] {
  const out: Diagnostic[] = [];
  const bp = model.table.get('BODYPARTS');
  const at = bp ? bp.entry.keySpan : { from: 0, to: 0 };
  for (const name of PORTRAIT_PARTS) {
    if (!images(name) || model.partByName.has(name)) continue;
    const file = portraitFile(model, name) ?? name.toLowerCase();
    const why = name === 'HEAD' ? 'the portrait reads HEAD\'s anchor' : `the portrait reads ${name}'s anchor because its image ${file} exists`;
    out.push({
      severity: DIAGNOSTIC_CODES['portrait-part-missing'], code: 'portrait-part-missing', from: at.from, to: at.to, subject: name,
      message: `${name} has an image (${file}) but no BODYPARTS entry: the game crashes when the player's sprite is created (${why}). Add ${name} to BODYPARTS.`,
    });
  }
  return out;
}
