import { bench, describe } from 'vitest';
import { decodePng, decodeTga, encodePng, encodeTga } from '../src/adl/index.ts';
import type { RgbaImage } from '../src/adl/index.ts';
import { loadAdl } from '../src/adl/index.ts';
import { composeSheet } from '../src/adl/index.ts';
import { bigCharacter, partImage } from './fixtures/sheet/characters.ts';

// The yardstick: 8 rows × 16 frames × 20 parts of 32 × 32; goal under 30 ms a sheet.
const doc = loadAdl(bigCharacter(8, 16, 20, 32));
if (doc.refused) throw new Error('benchmark character does not load');
const images = new Map<string, RgbaImage>();
doc.model.parts.forEach((p, i) => images.set(p.name, partImage(i + 1, 32, 32, { translucent: 0.1, margin: 3 })));
const sheet = composeSheet(doc.model, images)!;
const tga = encodeTga(sheet);
const png = encodePng(sheet);

describe(`sheet assembly, 8 × 16 frames of 80 × 72, 20 parts of 32 × 32 (${sheet.width} × ${sheet.height})`, () => {
  bench('composeSheet', () => { composeSheet(doc.model, images); });
});

describe(`assembled sheet codecs (TGA ${tga.length} B, PNG ${png.length} B)`, () => {
  bench('encodeTga', () => { encodeTga(sheet); });
  bench('decodeTga', () => { decodeTga(tga); });
  bench('encodePng', () => { encodePng(sheet); });
  bench('decodePng', () => { decodePng(png); });
});
