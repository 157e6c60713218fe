// The export menu: the sheet (TGA as the engine writes it, or PNG), the frame on stage, and the
// animation on stage as GIF or APNG, all built by the same core calls as `adl export`. The
// equipment preview and sibling layers are never part of an export.
import type { ExportRequest } from '../../io/exporter.ts';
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
  const { buildExport, downloadBytes } = await import('../../io/exporter.ts');
  const r = buildExport(studio.doc.model, studio.partImages, ctx.displayName(), request);
  if (!r.ok) {
    ctx.notices.show({ kind: 'error', key: 'export', title: `${item.label}: nothing exported`, lines: [{ text: r.error }] });
    return false;
  }
  downloadBytes(r.bytes, r.name, r.mime);
  ctx.notices.show({ kind: 'ok', key: 'export', title: `Exported ${r.name}` });
  return true;
}
