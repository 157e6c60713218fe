// A total budget for decoded images: each part image costs width × height × 4 bytes once decoded
// (and as much again on the stage), so 30 images of 4096 × 4096 take gigabytes and can crash the
// tab at every start. An image that would take the total over the budget is refused, and said so,
// before its pixels are decoded.

/** Most bytes of decoded RGBA the editor holds for the artist's images (parts, layers, previews). */
export const DECODED_IMAGE_BUDGET = 512 * 1024 * 1024;

/**
 * The budget in force: DECODED_IMAGE_BUDGET, or a lower one a test sets on the page before it
 * starts (`window.__adlImageBudget`), so the production path is what the test runs.
 */
export function imageBudget(): number {
  const override = (globalThis as { __adlImageBudget?: unknown }).__adlImageBudget;
  return typeof override === 'number' && override > 0 && override < DECODED_IMAGE_BUDGET ? override : DECODED_IMAGE_BUDGET;
}

export const rgbaBytes = (width: number, height: number): number => width * height * 4;

export function formatMiB(bytes: number): string {
  const mib = bytes / (1024 * 1024);
  return `${mib >= 10 || Number.isInteger(mib) ? Math.round(mib) : mib.toFixed(1)} MiB`;
}

/** Width and height from a PNG's IHDR or a TGA's header, without decoding; null if neither. */
export function imageDimensions(b: Uint8Array): { width: number; height: number } | null {
  if (b.length >= 24 && b[0] === 0x89 && b[1] === 0x50 && b[2] === 0x4e && b[3] === 0x47) {
    const v = new DataView(b.buffer, b.byteOffset, b.byteLength);
    return { width: v.getUint32(16), height: v.getUint32(20) };
  }
  if (b.length >= 18) return { width: b[12]! | (b[13]! << 8), height: b[14]! | (b[15]! << 8) };
  return null;
}

/** What an image decode may still take: `used` bytes are held already, `limit` is the budget. */
export interface BudgetLedger {
  used: number;
  limit: number;
}

/** Why an image of these bytes cannot be decoded within the ledger, or null (and it is counted). */
export function spendBudget(ledger: BudgetLedger | undefined, bytes: Uint8Array): string | null {
  if (!ledger) return null;
  const size = imageDimensions(bytes);
  if (!size) return null;
  const cost = rgbaBytes(size.width, size.height);
  if (ledger.used + cost > ledger.limit) {
    return `not loaded: decoded, this ${size.width} × ${size.height} image takes ${formatMiB(cost)}, and with the ${formatMiB(ledger.used)} already held it would pass the ${formatMiB(ledger.limit)} budget for decoded images`;
  }
  ledger.used += cost;
  return null;
}
