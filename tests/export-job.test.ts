// The export worker's job gives the bytes the core's direct encode gives, for every export kind;
// the worker script's message handler is run here in Node with a stand-in `self`.
import { afterEach, describe, expect, it } from 'vitest';
import { loadAdl } from '../src/adl/index.ts';
import { runExportJob, type ExportJob } from '../src/io/export-job.ts';
import { buildExport, type ExportRequest, type ExportResult } from '../src/io/exporter.ts';
import { EXPORT_ADL, picture } from './fixtures/export-kit.ts';

const ADL = EXPORT_ADL;

const images = new Map([['BODY', picture(4, 3, 1)], ['HEAD', picture(3, 3, 2)], ['TAIL', picture(2, 2, 3)]]);

const REQUESTS: ExportRequest[] = [
  { kind: 'sheet-tga' }, { kind: 'sheet-png' },
  { kind: 'frame-png', view: { kind: 'animation', animation: 'ANIM_RUN', frame: 2 } },
  { kind: 'animation-gif', animation: 'ANIM_RUN' }, { kind: 'animation-apng', animation: 'ANIM_RUN' },
];

const bytesOf = (r: ExportResult): Uint8Array => {
  if (!r.ok) throw new Error(r.error);
  return r.bytes;
};

describe('export job', () => {
  for (const request of REQUESTS) {
    it(`${request.kind}: the same bytes and name as the direct encode`, () => {
      const direct = buildExport(loadAdl(ADL).model, images, 'kit.properties', request);
      const job = runExportJob({ text: ADL, images, adlFileName: 'kit.properties', request });
      expect(bytesOf(job)).toEqual(bytesOf(direct));
      expect(job.ok && job.name).toBe(direct.ok && direct.name);
      expect(bytesOf(direct).length).toBeGreaterThan(20);
    });
  }

  for (const request of REQUESTS) {
    it(`${request.kind}: tells the share encoded, rising to all of it`, () => {
      const shares: number[] = [];
      const job = runExportJob({ text: ADL, images, adlFileName: 'kit.properties', request }, (s) => shares.push(s));
      expect(job.ok).toBe(true);
      expect(shares.length).toBeGreaterThan(0);
      expect(shares[shares.length - 1]).toBe(1);
      for (let i = 1; i < shares.length; i++) expect(shares[i]).toBeGreaterThan(shares[i - 1]!);
      // An animation tells each frame: ANIM_RUN has 3.
      if (request.kind.startsWith('animation')) expect(shares).toEqual([1 / 3, 2 / 3, 1]);
    });
  }

  it('says why when the file cannot be exported', () => {
    const r = runExportJob({ text: ADL, images, adlFileName: null, request: { kind: 'animation-gif', animation: 'ANIM_NOPE' } });
    expect(r.ok).toBe(false);
  });
});

describe('export worker script', () => {
  const g = globalThis as unknown as { self?: unknown };
  afterEach(() => { delete g.self; });

  it('answers a posted job with the direct encode\'s bytes, the buffer transferred', async () => {
    const posted: { message: unknown; transfer: Transferable[] }[] = [];
    const fake: { onmessage: ((e: { data: ExportJob }) => void) | null; postMessage(m: unknown, t: Transferable[]): void } = {
      onmessage: null,
      postMessage: (message, transfer) => posted.push({ message, transfer }),
    };
    g.self = fake;
    await import('../src/io/export-worker.ts');
    const request: ExportRequest = { kind: 'sheet-png' };
    fake.onmessage!({ data: { text: ADL, images, adlFileName: 'kit.properties', request } });
    // The progress first (this small sheet is encoded in one step), then the result.
    expect(posted.map((p) => p.message).slice(0, -1)).toEqual([{ progress: 1 }]);
    const last = posted[posted.length - 1]!;
    const r = last.message as ExportResult;
    expect(bytesOf(r)).toEqual(bytesOf(buildExport(loadAdl(ADL).model, images, 'kit.properties', request)));
    expect(last.transfer).toEqual([bytesOf(r).buffer]);
  });
});
