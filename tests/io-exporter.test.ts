import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it, vi } from 'vitest';
import { loadAdl } from '../src/adl/index.ts';
import { runExport } from '../src/cli/export.ts';
import { buildExport, downloadBytes, type DownloadHost } from '../src/io/exporter.ts';
import { loadImages, type SourceFile } from '../src/io/importer.ts';
import { encodePart, put } from './fixtures/sheet/files.ts';
import { EXPORT_ADL, picture } from './fixtures/export-kit.ts';

const tmp = mkdtempSync(join(tmpdir(), 'adl-io-export-'));
afterAll(() => rmSync(tmp, { recursive: true, force: true }));

const ADL = EXPORT_ADL;

/** A game tree on disk, and the same part files as the editor would receive them from a drop. */
function game(): { file: string; assets: string; sources: SourceFile[] } {
  const assets = join(tmp, 'game');
  const file = put(assets, 'chars/kit.properties', ADL);
  const parts: [string, Uint8Array][] = [
    ['kit_body.tga', encodePart(picture(3, 2, 1), 'engine-tga')],
    ['kit_head.tga', encodePart(picture(3, 3, 2), 'png')],
    ['kit_tail.tga', encodePart(picture(2, 2, 3), 'rle-tga-top-left')],
  ];
  const sources = parts.map(([name, bytes]) => {
    put(assets, `mods/test/sprites/kit/${name}`, bytes);
    return { path: `kit/${name}`, size: bytes.length, read: async () => bytes };
  });
  return { file, assets, sources };
}

async function cli(file: string, assets: string, out: string, ...extra: string[]): Promise<Uint8Array> {
  let stderr = '';
  const code = await runExport([file, '--assets', assets, '-o', out, ...extra], { stdout: () => {}, stderr: (s) => (stderr += s) });
  expect(code, stderr).toBe(0);
  return new Uint8Array(readFileSync(out));
}

describe('buildExport', () => {
  it('writes the same bytes as adl export, named after the ADL file', async () => {
    const g = game();
    const model = loadAdl(ADL).model;
    const { images } = await loadImages(model, g.sources);
    expect(images.size).toBe(3);
    const tga = buildExport(model, images, 'kit.properties', { kind: 'sheet-tga' });
    expect(tga).toMatchObject({ ok: true, name: 'kit.tga', mime: 'image/x-tga' });
    expect(tga.ok && tga.bytes).toEqual(await cli(g.file, g.assets, join(tmp, 'sheet.tga')));
    const png = buildExport(model, images, 'kit.properties', { kind: 'sheet-png' });
    expect(png).toMatchObject({ ok: true, name: 'kit.png' });
    expect(png.ok && png.bytes).toEqual(await cli(g.file, g.assets, join(tmp, 'sheet.png')));
    const frame = buildExport(model, images, 'kit.properties', { kind: 'frame-png', view: { kind: 'animation', animation: 'ANIM_RUN', frame: 2 } });
    expect(frame).toMatchObject({ ok: true, name: 'kit_ANIM_RUN_2.png' });
    expect(frame.ok && frame.bytes).toEqual(await cli(g.file, g.assets, join(tmp, 'f.png'), '--anim', 'ANIM_RUN', '--frame', '2'));
  });

  it('names animations and says why something cannot be exported', () => {
    const model = loadAdl(ADL).model;
    const gif = buildExport(model, new Map(), 'kit.properties', { kind: 'animation-gif', animation: 'ANIM_RUN' });
    expect(gif).toMatchObject({ ok: true, name: 'kit_ANIM_RUN.gif', mime: 'image/gif' });
    expect(buildExport(model, new Map(), null, { kind: 'animation-apng', animation: 'ANIM_IDLE' })).toMatchObject({ ok: true, name: 'untitled_ANIM_IDLE.png', mime: 'image/png' });
    expect(buildExport(model, new Map(), 'kit.properties', { kind: 'animation-gif', animation: 'ANIM_X' }))
      .toEqual({ ok: false, error: 'ANIM_X cannot be exported: there is no animation named ANIM_X.' });
    const none = loadAdl('SPRITESHEET=a_\nEXTENSION=.tga\nCONFIG=SIZE 1,1;ORIGINX 0\nBODYPARTS=A 0,0').model;
    expect(buildExport(none, new Map(), 'a.properties', { kind: 'sheet-tga' })).toEqual({ ok: false, error: 'No sheet can be built: there is no animation.' });
    expect(buildExport(model, new Map(), 'a.properties', { kind: 'frame-png', view: { kind: 'skeleton', skeleton: 'NOPE' } }))
      .toEqual({ ok: false, error: 'This frame cannot be built (its animation or skeleton is broken).' });
  });
});

describe('downloadBytes', () => {
  it('clicks a hidden link whose name is a property, then revokes the URL', () => {
    vi.useFakeTimers();
    const clicked: { href: string; download: string }[] = [];
    const a = {
      href: '', download: '', rel: '', style: { display: '' },
      click() { clicked.push({ href: this.href, download: this.download }); },
      remove: vi.fn(),
    };
    const append = vi.fn();
    const revoke = vi.fn();
    const host = {
      document: { createElement: () => a, body: { append } },
      URL: { createObjectURL: () => 'blob:x', revokeObjectURL: revoke },
    } as unknown as DownloadHost;
    downloadBytes(new Uint8Array([1]), '<img src=x onerror=alert(1)>.tga', 'image/x-tga', host);
    expect(clicked).toEqual([{ href: 'blob:x', download: '<img src=x onerror=alert(1)>.tga' }]);
    expect(append).toHaveBeenCalledWith(a);
    expect(a.remove).toHaveBeenCalled();
    expect(revoke).not.toHaveBeenCalled();
    vi.advanceTimersByTime(60_000);
    expect(revoke).toHaveBeenCalledWith('blob:x');
    vi.useRealTimers();
  });
});
