// The export worker: composes and encodes off the page, so a large sheet does not freeze it.
import { runExportJob, type ExportJob, type ExportProgress } from './export-job.ts';

const scope = self as unknown as { onmessage: ((e: MessageEvent<ExportJob>) => void) | null; postMessage(m: unknown, t: Transferable[]): void };

scope.onmessage = (e) => {
  // The share done, told when it has grown by a percent (the page shows it on its progress bar).
  let told = 0;
  const progress = (share: number) => {
    if (share - told < 0.01 && share < 1) return;
    told = share;
    scope.postMessage({ progress: share } satisfies ExportProgress, []);
  };
  const r = runExportJob(e.data, progress);
  scope.postMessage(r, r.ok ? [r.bytes.buffer as ArrayBuffer] : []);
};
