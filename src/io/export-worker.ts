// The export worker: composes and encodes off the page, so a large sheet does not freeze it.
import { runExportJob, type ExportJob } from './export-job.ts';

const scope = self as unknown as { onmessage: ((e: MessageEvent<ExportJob>) => void) | null; postMessage(m: unknown, t: Transferable[]): void };

scope.onmessage = (e) => {
  const r = runExportJob(e.data);
  scope.postMessage(r, r.ok ? [r.bytes.buffer as ArrayBuffer] : []);
};
