// The editor's exports, built by the same core calls as `adl export`, so the bytes are the CLI's.
import { encodeAnimation } from '../adl/index.ts';
import { encodePng, encodeTga, type EncodeProgress } from '../adl/index.ts';
import { composeFrame, type PartImages } from '../adl/index.ts';
import type { View } from '../adl/index.ts';
import type { AdlModel } from '../adl/index.ts';
import { composeSheet, sheetProblem } from '../adl/index.ts';
import { exportFileName, type ExportKind } from './files.ts';

/** What to export; the equipment preview is never part of it (it is not in the document). */
export type ExportRequest =
  | { kind: 'sheet-tga' | 'sheet-png' }
  | { kind: 'frame-png'; view: View }
  | { kind: 'animation-gif' | 'animation-apng'; animation: string };

export type ExportResult = { ok: true; name: string; mime: string; bytes: Uint8Array } | { ok: false; error: string };

const MIME: Record<ExportKind, string> = {
  'sheet-tga': 'image/x-tga',
  'sheet-png': 'image/png',
  'frame-png': 'image/png',
  'animation-gif': 'image/gif',
  // image/png, not image/apng: the file is named .png, and some browsers fix up names from the type.
  'animation-apng': 'image/png',
};

/**
 * Builds one export's bytes and download name (after the ADL file), or says why it cannot.
 * `progress` hears how far the encoding is (rows of a picture, frames of an animation).
 */
export function buildExport(model: AdlModel, images: PartImages, adlFileName: string | null, request: ExportRequest, progress?: EncodeProgress): ExportResult {
  const name = (view?: View): string => exportFileName(adlFileName, request.kind, view);
  const mime = MIME[request.kind];
  try {
    switch (request.kind) {
      case 'sheet-tga':
      case 'sheet-png': {
        const problem = sheetProblem(model);
        if (problem) return { ok: false, error: `No sheet can be built: ${problem}.` };
        const sheet = composeSheet(model, images);
        if (!sheet) return { ok: false, error: 'No sheet can be built from this file.' };
        return { ok: true, name: name(), mime, bytes: request.kind === 'sheet-tga' ? encodeTga(sheet, progress) : encodePng(sheet, progress) };
      }
      case 'frame-png': {
        const frame = composeFrame(model, request.view, images);
        if (!frame) return { ok: false, error: 'This frame cannot be built (its animation or skeleton is broken).' };
        return { ok: true, name: name(request.view), mime, bytes: encodePng(frame, progress) };
      }
      case 'animation-gif':
      case 'animation-apng': {
        const r = encodeAnimation(model, request.animation, images, request.kind === 'animation-gif' ? 'gif' : 'apng', {}, progress);
        if (!r.ok) return { ok: false, error: `${request.animation} cannot be exported: ${r.error}.` };
        return { ok: true, name: name({ kind: 'animation', animation: request.animation, frame: 1 }), mime, bytes: r.bytes };
      }
    }
  } catch (e) {
    // Encoders refuse impossible sizes with a RangeError; say so rather than fail silently.
    return { ok: false, error: `The export failed: ${e instanceof Error ? e.message : String(e)}.` };
  }
}

/** What downloading needs of `document` and `URL`. */
export interface DownloadHost {
  document: Pick<Document, 'createElement' | 'body'>;
  URL: Pick<typeof URL, 'createObjectURL' | 'revokeObjectURL'>;
}

/** Offers bytes as a file download through a temporary link; the name is set as a property, never as markup. */
export function downloadBytes(bytes: Uint8Array, name: string, mime: string, host: DownloadHost = { document, URL }): void {
  const url = host.URL.createObjectURL(new Blob([bytes as BlobPart], { type: mime }));
  const a = host.document.createElement('a');
  a.href = url;
  a.download = name;
  a.rel = 'noopener';
  a.style.display = 'none';
  host.document.body.append(a);
  a.click();
  a.remove();
  // Revoking at once can cancel the download in some browsers; a minute is plenty.
  setTimeout(() => host.URL.revokeObjectURL(url), 60_000);
}
