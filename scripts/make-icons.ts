// Draws the app's icons (public/icons/*.png): Kit, the demo character's fox head, as pixel art on
// the app's background, written with the core's PNG encoder. tests/hosting.test.ts checks the
// committed files are what this draws. Run: npx tsx scripts/make-icons.ts
import { mkdirSync, writeFileSync } from 'node:fs';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { encodePng } from '../src/adl/index.ts';
import { blankImage, type RgbaImage } from '../src/adl/index.ts';

type Rgb = [number, number, number];
const hex = (h: string): Rgb => [parseInt(h.slice(1, 3), 16), parseInt(h.slice(3, 5), 16), parseInt(h.slice(5, 7), 16)];

/** The app's colours (src/app/styles.css --bg, --panel-2) and Kit's (scripts/make-demo.ts). */
export const BACKGROUND = '#0e1016';
const TILE = hex('#1a1e29');
const PALETTE: Record<string, Rgb> = {
  o: hex('#2a1a2e'), M: hex('#ef8a3f'), F: hex('#ffb56b'), I: hex('#ffcdb2'),
  W: hex('#fff4e4'), E: hex('#1c1226'), H: hex('#ffffff'), R: hex('#e8495f'), r: hex('#a82e48'),
};

/** The left half of the head, mirrored for the right; '.' shows the background. */
const HALF = [
  '........',
  '.oo.....',
  '.oMo....',
  '.oIMo...',
  '.oIIMooo',
  '.oIMMFFF',
  'oMMMFFFF',
  'oMMEHFFF',
  'oMMEEFFF',
  'oMMMFFWW',
  '.oMWWWWW',
  '.oWWWWWo',
  '..oWWWWW',
  '...ooooo',
  '.oRRRRRR',
  '.orrrrrr',
];
export const SPRITE = HALF.map((row) => row + [...row].reverse().join(''));

export interface Icon {
  file: string;
  size: number;
  purpose: 'any' | 'maskable';
}

export const ICONS: Icon[] = [
  { file: 'icons/icon-192.png', size: 192, purpose: 'any' },
  { file: 'icons/icon-512.png', size: 512, purpose: 'any' },
  // Masks may cut anything outside the centre circle of 80 % of the width: the head stays inside.
  { file: 'icons/icon-maskable-512.png', size: 512, purpose: 'maskable' },
];

export function drawIcon(icon: Icon): RgbaImage {
  const { size } = icon;
  const img = blankImage(size, size);
  const put = (x: number, y: number, [r, g, b]: Rgb) => {
    const i = (y * size + x) * 4;
    img.data[i] = r; img.data[i + 1] = g; img.data[i + 2] = b; img.data[i + 3] = 255;
  };
  const bg = hex(BACKGROUND);
  // 'any': a rounded tile on transparent corners; 'maskable': the background to every edge.
  const radius = Math.round(size * 0.18);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      if (icon.purpose === 'maskable') { put(x, y, bg); continue; }
      const dx = Math.max(radius - x, x - (size - 1 - radius), 0);
      const dy = Math.max(radius - y, y - (size - 1 - radius), 0);
      if (dx * dx + dy * dy <= radius * radius) put(x, y, bg);
    }
  }
  // A lighter square behind the head on the plain icons, to read as a framed sprite.
  const cells = SPRITE.length;
  const scale = icon.purpose === 'maskable' ? Math.floor((size * 0.56) / cells) : Math.floor((size * 0.8) / cells);
  const at = Math.floor((size - cells * scale) / 2);
  if (icon.purpose === 'any') {
    const pad = scale;
    for (let y = at - pad; y < at + cells * scale + pad; y++) for (let x = at - pad; x < at + cells * scale + pad; x++) put(x, y, TILE);
  }
  SPRITE.forEach((row, cy) => [...row].forEach((ch, cx) => {
    const colour = PALETTE[ch];
    if (!colour) return;
    for (let y = 0; y < scale; y++) for (let x = 0; x < scale; x++) put(at + cx * scale + x, at + cy * scale + y, colour);
  }));
  return img;
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  const out = fileURLToPath(new URL('../public/', import.meta.url));
  mkdirSync(out + 'icons', { recursive: true });
  for (const icon of ICONS) writeFileSync(out + icon.file, encodePng(drawIcon(icon)));
  console.log(`wrote ${ICONS.map((i) => i.file).join(', ')}`);
}
