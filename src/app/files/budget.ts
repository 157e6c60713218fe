// The decoded-image budget as the file features apply it: what the held images take now, and a
// ledger for the images about to be decoded (src/io/budget.ts has the rule and the figure).
import type { RgbaImage } from '../../adl/index.ts';
import { decodedBytes } from '../../adl/index.ts';
import { imageBudget, type BudgetLedger } from '../../io/budget.ts';
import type { HeldImages } from './assets.ts';

/** Bytes of the artist's decoded images (each image once), leaving out the parts named in except. */
export function heldImageBytes(held: HeldImages, except: ReadonlySet<string> = new Set()): number {
  const seen = new Set<RgbaImage>();
  const keep = (image: RgbaImage | undefined | null) => { if (image) seen.add(image); };
  for (const [part, image] of held.parts.images) if (!except.has(part)) keep(image);
  for (const l of held.layers) for (const image of l.images.images.values()) keep(image);
  for (const e of held.equipment.values()) keep(e.image);
  for (const u of held.unused ?? []) keep(u.image);
  let total = 0;
  for (const image of seen) total += decodedBytes(image.width, image.height);
  return total;
}

/** A ledger starting from what held takes (or nothing, for a restore that replaces it all). */
export function ledgerFor(held: HeldImages | null, except?: ReadonlySet<string>): BudgetLedger {
  return { used: held ? heldImageBytes(held, except) : 0, limit: imageBudget() };
}
