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

/** How far an export is, as the worker tells the page: the share done, from 0 to 1. */
export interface ExportProgress {
  progress: number;
}

/** Builds the export from the text, as the page would from its model; `progress` hears the share encoded. */
export function runExportJob(job: ExportJob, progress?: (share: number) => void): ExportResult {
  return buildExport(loadAdl(job.text).model, job.images, job.adlFileName, job.request, progress && ((done, total) => progress(done / total)));
}
