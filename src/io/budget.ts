// The editor's ledger of the core's budget for decoded images (DECODED_IMAGE_BUDGET): an image
// that would take the total over it is refused, and said so, before its pixels are decoded.
import { DECODED_IMAGE_BUDGET, decodedBytes, formatBytes, imageHeaderSize } from '../adl/index.ts';

/**
 * The budget in force: DECODED_IMAGE_BUDGET, or a lower one a test sets on the page before it
 * starts (`window.__adlImageBudget`), so the production path is what the test runs.
 */
export function imageBudget(): number {
  const override = (globalThis as { __adlImageBudget?: unknown }).__adlImageBudget;
  return typeof override === 'number' && override > 0 && override < DECODED_IMAGE_BUDGET ? override : DECODED_IMAGE_BUDGET;
}

/** What an image decode may still take: `used` bytes are held already, `limit` is the budget. */
export interface BudgetLedger {
  used: number;
  limit: number;
}

/** Why an image of these bytes cannot be decoded within the ledger, or null (and it is counted). */
export function spendBudget(ledger: BudgetLedger | undefined, bytes: Uint8Array): string | null {
  if (!ledger) return null;
  const size = imageHeaderSize(bytes);
  if (!size) return null;
  const cost = decodedBytes(size.width, size.height);
  if (ledger.used + cost > ledger.limit) {
    return `not loaded: decoded, this ${size.width} × ${size.height} image takes ${formatBytes(cost)}, and with the ${formatBytes(ledger.used)} already held it would pass the ${formatBytes(ledger.limit)} budget for decoded images`;
  }
  ledger.used += cost;
  return null;
}
