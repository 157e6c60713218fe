// One export as the export worker runs it: the document's text and part images in, the export's
// bytes out. Plain data only (structured clone), so the worker and a test in Node run the same code.
import { loadAdl } from '../adl/index.ts';
import type { RgbaImage } from '../adl/index.ts';
import { buildExport, type ExportRequest, type ExportResult } from './exporter.ts';

export interface ExportJob {
  text: string;
  images: Map<string, RgbaImage>;
  adlFileName: string | null;
  request: ExportRequest;
}

/** Builds the export from the text, as the page would from its model. */
export function runExportJob(job: ExportJob): ExportResult {
  return buildExport(loadAdl(job.text).model, job.images, job.adlFileName, job.request);
}
