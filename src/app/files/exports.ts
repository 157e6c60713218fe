// The export menu: the sheet (TGA as the engine writes it, or PNG), the frame on stage, and the
// animation on stage as GIF or APNG, all built by the same core calls as `adl export`. The
// equipment preview and sibling layers are never part of an export.
import type { ExportJob, ExportProgress } from '../../io/export-job.ts';
import type { ExportRequest, ExportResult } from '../../io/exporter.ts';
import { h } from '../dom.ts';
import type { FilesContext } from './context.ts';

export interface ExportItem {
  id: string;
  label: string;
  request: (ctx: FilesContext) => ExportRequest | string;
}

function animationOnStage(ctx: FilesContext): string | ExportRequest {
  const view = ctx.host.resolved().view;
  if (!view || view.kind !== 'animation') return 'Pick an animation (not a rest pose) to export it.';
  return { kind: 'animation-gif', animation: view.animation };
}

export const EXPORTS: ExportItem[] = [
  { id: 'export-sheet-tga', label: 'Export sheet as TGA', request: () => ({ kind: 'sheet-tga' }) },
  { id: 'export-sheet-png', label: 'Export sheet as PNG', request: () => ({ kind: 'sheet-png' }) },
  {
    id: 'export-frame-png', label: 'Export frame as PNG',
    request: (ctx) => {
      const view = ctx.host.resolved().view;
      return view ? { kind: 'frame-png', view } : 'Nothing is on stage to export.';
    },
  },
  { id: 'export-animation-gif', label: 'Export animation as GIF', request: animationOnStage },
  {
    id: 'export-animation-apng', label: 'Export animation as APNG',
    request: (ctx) => {
      const r = animationOnStage(ctx);
      return typeof r === 'string' || r.kind !== 'animation-gif' ? r : { kind: 'animation-apng', animation: r.animation };
    },
  },
];

/** Builds one export and offers it as a download; says why when it cannot. */
export async function runExport(ctx: FilesContext, item: ExportItem): Promise<boolean> {
  const request = item.request(ctx);
  if (typeof request === 'string') {
    ctx.notices.show({ kind: 'error', key: 'export', title: `${item.label}: nothing exported`, lines: [{ text: request }] });
    return false;
  }
  const studio = ctx.studio();
  if (studio.refused) {
    // As `adl export`: nothing is written for a file the game would refuse.
    const errors = studio.diagnostics.filter((d) => d.severity === 'error').length;
    ctx.notices.show({ kind: 'error', key: 'export', title: `${item.label}: nothing exported`, lines: [{ text: `The game would refuse this file (${errors} error${errors === 1 ? '' : 's'}, see Problems); fix ${errors === 1 ? 'it' : 'them'} to export.` }] });
    return false;
  }
  // The encoders load on the first export, not with the page.
  const { downloadBytes } = await import('../../io/exporter.ts');
  const r = await inWorker(ctx, item, { text: ctx.text(), images: new Map(studio.partImages), adlFileName: ctx.displayName(), request });
  if (r === null) {
    ctx.notices.show({ kind: 'ok', key: 'export', title: `${item.label}: cancelled`, lines: [{ text: 'Nothing was downloaded.' }] });
    return false;
  }
  if (!r.ok) {
    ctx.notices.show({ kind: 'error', key: 'export', title: `${item.label}: nothing exported`, lines: [{ text: r.error }] });
    return false;
  }
  downloadBytes(r.bytes, r.name, r.mime);
  ctx.notices.show({ kind: 'ok', key: 'export', title: `Exported ${r.name}` });
  return true;
}

/**
 * Runs the export in a worker (the page keeps drawing), with a progress line and Cancel, which
 * ends the worker; null when cancelled. Without workers it runs here, as before.
 */
async function inWorker(ctx: FilesContext, item: ExportItem, job: ExportJob): Promise<ExportResult | null> {
  if (typeof Worker !== 'function') {
    const { runExportJob } = await import('../../io/export-job.ts');
    return runExportJob(job);
  }
  const worker = new Worker(new URL('../../io/export-worker.ts', import.meta.url), { type: 'module', name: 'export' });
  return new Promise((resolve) => {
    const what = item.label.replace(/^Export /, '').replace(/ as .*$/, '');
    const el = ctx.notices.show({
      kind: 'info', key: 'export', sticky: true, title: `Exporting ${what}…`,
      actions: [{ label: 'Cancel', run: () => finish(null) }],
    });
    // Indeterminate until the encoder tells its first step (rows or frames done), then the percentage.
    const bar = h('progress', { class: 'export-progress', 'aria-label': `Exporting ${what}` });
    el.append(bar);
    function finish(r: ExportResult | null) {
      worker.terminate();
      ctx.notices.dismiss('export');
      resolve(r);
    }
    worker.onmessage = (e: MessageEvent<ExportResult | ExportProgress>) => {
      const m = e.data;
      if ('progress' in m) {
        bar.max = 100;
        bar.value = Math.round(m.progress * 100);
        bar.setAttribute('aria-valuetext', `${bar.value}%`);
      } else finish(m);
    };
    worker.onerror = (e) => {
      e.preventDefault();
      finish({ ok: false, error: `The export failed: ${e.message || 'the export worker stopped'}.` });
    };
    worker.postMessage(job);
  });
}
