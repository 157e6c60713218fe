import { deflateSync } from 'node:zlib';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { decodeImage, encodePng, encodeTga, MAX_IMAGE_PIXELS, MAX_IMAGE_SIDE, type DecodeResult } from '../src/adl/index.ts';
import { writePng } from './fixtures/codecs/png-writer.ts';
import { writeTga } from './fixtures/codecs/tga-writer.ts';

const image = { width: 3, height: 2, data: new Uint8Array([1, 2, 3, 0, 4, 5, 6, 7, 8, 9, 10, 255, 11, 12, 13, 14, 15, 16, 17, 0, 18, 19, 20, 21]) };
const png = encodePng(image);
const tga = encodeTga(image);

function errorOf(r: DecodeResult): string {
  if (r.ok) throw new Error('expected a failure');
  return r.error;
}

describe('decodeImage: sniffing by content', () => {
  it('exports the limits', () => {
    expect(MAX_IMAGE_SIDE).toBe(8192);
    expect(MAX_IMAGE_PIXELS).toBe(16 * 1024 * 1024);
  });
  it('decodes a PNG named .tga as PNG, and a TGA named .png as TGA', () => {
    expect(decodeImage(png, 'arm.tga')).toEqual({ ok: true, image, format: 'png' });
    expect(decodeImage(tga, 'arm.png')).toEqual({ ok: true, image, format: 'tga' });
    expect(decodeImage(tga)).toEqual({ ok: true, image, format: 'tga' });
  });
  it('decodes every TGA type without relying on a name', () => {
    for (const imageType of [2, 3, 10, 11] as const) {
      const r = decodeImage(writeTga({ imageType, width: 1, height: 1, bpp: 8, pixels: [[42]] }));
      expect(r).toEqual({ ok: true, format: 'tga', image: { width: 1, height: 1, data: new Uint8Array([42, 42, 42, 255]) } });
    }
    const mapped = writeTga({ imageType: 9, width: 1, height: 1, bpp: 8, map: { bits: 24, entries: [[1, 2, 3]] }, pixels: [[0]] });
    expect(decodeImage(mapped)).toMatchObject({ ok: true, format: 'tga' });
  });
  it('names empty, unknown and unsupported files plainly', () => {
    expect(errorOf(decodeImage(new Uint8Array(0), 'x.tga'))).toBe('the file is empty');
    expect(errorOf(decodeImage(new TextEncoder().encode('hello, this is not a picture')))).toBe('not a TGA or PNG image');
    expect(errorOf(decodeImage(new Uint8Array([0xff, 0xd8, 0xff, 0xe0, 0, 0x10])))).toBe('this is a JPEG image; only TGA and PNG are supported');
    expect(errorOf(decodeImage(new TextEncoder().encode('GIF89a......')))).toBe('this is a GIF image; only TGA and PNG are supported');
    expect(errorOf(decodeImage(png.subarray(0, 5)))).toBe('truncated: the file ends inside the PNG signature');
  });
  it('gives the TGA reason when the file looks or is named like a TGA', () => {
    const type4 = tga.slice(0, tga.length - 26); // without the engine's footer
    type4[2] = 4;
    expect(errorOf(decodeImage(type4))).toBe('not a TGA or PNG image');
    expect(errorOf(decodeImage(type4, 'leg.TGA'))).toBe('TGA image type 4 is not supported (the game reads types 1, 2, 3, 9, 10 and 11)');
    const bpp = tga.slice(0, tga.length - 26);
    bpp[16] = 12;
    expect(errorOf(decodeImage(bpp))).toBe('TGA with 12 bits per pixel is not supported (8, 15, 16, 24 or 32)');
    const footer = tga.slice();
    footer[2] = 4; // the engine's signature at the end marks it as a TGA
    expect(errorOf(decodeImage(footer))).toMatch(/^TGA image type 4/);
    expect(errorOf(decodeImage(tga.subarray(0, 12)))).toBe('truncated: the file is 12 bytes, shorter than a TGA header (18 bytes)');
  });
  it('reports truncation and size limits without throwing', () => {
    expect(errorOf(decodeImage(tga.subarray(0, 30)))).toBe('truncated: the file ends after 3 of 6 pixels');
    expect(errorOf(decodeImage(png.subarray(0, 40)))).toMatch(/^truncated: /);
    const cut = writePng({ width: 20, height: 20, colorType: 6, depth: 8, samples: Array.from({ length: 400 }, (_, i) => [i, i >> 1, 3, 255]), zlib: (raw) => deflateSync(raw).subarray(0, 30) });
    expect(errorOf(decodeImage(cut, 'head.tga'))).toBe('truncated: the PNG image data ends early');
    const huge = writeTga({ imageType: 2, width: 60000, height: 60000, bpp: 32, pixels: [] });
    expect(errorOf(decodeImage(huge))).toBe('image is 60000 × 60000; the limit is 8192 × 8192');
  });
});

describe('decodeImage allocates no more than the image needs', () => {
  it('a zip bomb: a 1 × 1 PNG whose data inflates to 64 MB gives its one pixel, and the rest is never held', () => {
    const bomb = writePng({ width: 1, height: 1, colorType: 6, depth: 8, samples: [[1, 2, 3, 4]], zlib: (raw) => deflateSync(Buffer.concat([raw, Buffer.alloc(64 * 1024 * 1024)]), { level: 9 }) });
    expect(bomb.length).toBeLessThan(100_000);
    const before = process.memoryUsage().arrayBuffers;
    expect(decodeImage(bomb)).toEqual({ ok: true, format: 'png', image: { width: 1, height: 1, data: new Uint8Array([1, 2, 3, 4]) } });
    // What the decoder allocated and did not free yet: a buffer grown with the stream would be 64 MB.
    expect(process.memoryUsage().arrayBuffers - before).toBeLessThan(1024 * 1024);
  });
});

/** decodeImage must return a well-formed result for anything. */
function checkResult(r: DecodeResult): void {
  if (r.ok) {
    expect(r.image.data.length).toBe(r.image.width * r.image.height * 4);
    expect(r.image.width * r.image.height).toBeLessThanOrEqual(MAX_IMAGE_PIXELS);
  } else {
    expect(r.error.length).toBeGreaterThan(0);
  }
}

describe('decodeImage never throws', () => {
  const noisy = { width: 9, height: 7, data: Uint8Array.from({ length: 9 * 7 * 4 }, (_, i) => (i * 151) & 255) };
  const seeds = [
    encodePng(noisy),
    encodeTga(noisy),
    writePng({ width: 9, height: 7, colorType: 3, depth: 4, interlace: true, filter: 'cycle', samples: Array.from({ length: 63 }, (_, i) => [i % 16]), palette: Array.from({ length: 16 }, (_, i) => [i, i, i] as [number, number, number]), trns: [0, 9] }),
    writePng({ width: 9, height: 7, colorType: 0, depth: 16, interlace: true, filter: 'cycle', samples: Array.from({ length: 63 }, (_, i) => [i * 1000]), trns: [0] }),
    writeTga({ imageType: 10, width: 9, height: 7, bpp: 24, pixels: Array.from({ length: 63 }, (_, i) => [i >> 3, 0, 0]) }),
    writeTga({ imageType: 9, width: 9, height: 7, bpp: 8, map: { bits: 16, entries: [[1, 2], [3, 4]] }, pixels: Array.from({ length: 63 }, (_, i) => [i % 3]) }),
  ];

  it('on arbitrary bytes up to 2 KB', () => {
    fc.assert(
      fc.property(fc.uint8Array({ maxLength: 2048 }), fc.constantFrom(undefined, 'a.tga', 'a.png'), (bytes, name) => {
        checkResult(decodeImage(bytes, name));
      }),
      { numRuns: 300 },
    );
  });
  it('on arbitrary bytes behind a PNG signature or a plausible TGA header', () => {
    fc.assert(
      fc.property(fc.uint8Array({ maxLength: 512 }), fc.constantFrom(...seeds.map((s) => s.subarray(0, 18)), png.subarray(0, 33)), (tail, head) => {
        checkResult(decodeImage(Uint8Array.from([...head, ...tail])));
      }),
      { numRuns: 300 },
    );
  });
  it('on mutated valid files (byte changes, cuts, insertions)', () => {
    const edit = fc.oneof(
      fc.record({ kind: fc.constant('set' as const), at: fc.nat(), value: fc.integer({ min: 0, max: 255 }) }),
      fc.record({ kind: fc.constant('cut' as const), at: fc.nat(), value: fc.nat() }),
      fc.record({ kind: fc.constant('insert' as const), at: fc.nat(), value: fc.integer({ min: 0, max: 255 }) }),
    );
    fc.assert(
      fc.property(fc.integer({ min: 0, max: seeds.length - 1 }), fc.array(edit, { minLength: 1, maxLength: 6 }), (seed, edits) => {
        let b = [...seeds[seed]!];
        for (const e of edits) {
          const at = e.at % (b.length + 1);
          if (e.kind === 'set' && at < b.length) b[at] = e.value;
          else if (e.kind === 'cut') b = b.slice(0, at);
          else if (e.kind === 'insert') b.splice(at, 0, e.value);
        }
        checkResult(decodeImage(Uint8Array.from(b), 'part.tga'));
      }),
      { numRuns: 300 },
    );
  });
});
