import { bench, describe } from 'vitest';
import { decodePng, decodeTga, encodePng, encodeTga } from '../src/adl/index.ts';
import type { RgbaImage } from '../src/adl/index.ts';

/** Sprite-like content: transparent background, flat-coloured blobs with shading, some noise. */
function sprite(width: number, height: number): RgbaImage {
  const data = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const o = (y * width + x) * 4;
      const cx = (x % 32) - 16, cy = (y % 32) - 16;
      if (cx * cx + cy * cy < 140) {
        data[o] = 120 + ((x >> 5) * 13) % 100;
        data[o + 1] = 80 + (cy & 7) * 8;
        data[o + 2] = 60 + ((x * 7 + y * 3) % 5);
        data[o + 3] = 255;
      }
    }
  }
  return { width, height, data };
}

for (const [label, w, h] of [['sheet 1024 × 512', 1024, 512], ['part 32 × 32', 32, 32]] as const) {
  const img = sprite(w, h);
  const tga = encodeTga(img);
  const png = encodePng(img);
  describe(`${label} (TGA ${tga.length} B, PNG ${png.length} B)`, () => {
    bench('encodeTga', () => { encodeTga(img); });
    bench('decodeTga', () => { decodeTga(tga); });
    bench('encodePng', () => { encodePng(img); });
    bench('decodePng', () => { decodePng(png); });
  });
}
