// Generates the demo character "Kit" that ADL Studio opens on: body-part images drawn here as
// character grids, written as TGA with the core's encoder, plus the ADL and a file list.
// Run: npx tsx scripts/make-demo.ts [--preview out.png]   (the preview is the sheet at 6×)
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { encodePng, encodeTga } from '../src/adl/index.ts';
import { blankImage, type RgbaImage } from '../src/adl/index.ts';

type Rgba = [number, number, number, number];

const hex = (h: string, a = 255): Rgba => [parseInt(h.slice(1, 3), 16), parseInt(h.slice(3, 5), 16), parseInt(h.slice(5, 7), 16), a];

/** One palette for every part; '.' is transparent. Translucent entries exercise the game's blending. */
const PALETTE: Record<string, Rgba> = {
  o: hex('#2a1a2e'), // outline
  F: hex('#ffb56b'), M: hex('#ef8a3f'), D: hex('#b85a2a'), // fur: light, mid, dark
  W: hex('#fff4e4'), w: hex('#e3c9b0'), // white fur
  I: hex('#ffcdb2'), // inner ear
  E: hex('#1c1226'), H: hex('#ffffff'), // eye, highlight
  T: hex('#4bb0a6'), t: hex('#348077'), U: hex('#235a58'), // tunic
  R: hex('#e8495f'), r: hex('#a82e48'), // scarf
  L: hex('#6b4430'), Y: hex('#f7d36b'), // belt, buckle
  P: hex('#5d4c7d'), p: hex('#40345a'), // trousers
  B: hex('#8a5a3c'), b: hex('#5b3a28'), // boots
  s: hex('#100a18', 56), S: hex('#100a18', 96), // shadow (translucent)
  g: hex('#b4ffe6', 48), G: hex('#b4ffe6', 120), c: hex('#8ff0cf'), C: hex('#f2fffa'), // wisp glow
};

interface PartArt {
  name: string;
  anchor: [number, number];
  rows: string[];
  /** Darken every colour but the outline (the far arm and leg). */
  shade?: number;
}

const HEAD = [
  '...oo....oo.....',
  '..oIMo..oIMo....',
  '..oIMMooIMMo....',
  '.oMMMMMMMMMMo...',
  '.oFFFMMMMMMMMo..',
  'oFFMMMMMMMMMMo..',
  'oDMMMMMMMMEHMMo.',
  'oDMMMMMMMMEEMMMo',
  'oDMMMMMMMWWWWWWo',
  'oDDMMMMMWWWWWWEo',
  '.oDDMMMWWWWWWoo.',
  '.oDDDwWWWWWoo...',
  '..ooDwwwwoo.....',
  '....oooo........',
];

const TORSO = [
  '..ooooooo.',
  '.oRRRRRRRo',
  'orrRRRRRRo',
  'oUTTrRRTTo',
  'oUTTTrTTTo',
  'oUTTTTTTTo',
  'oUtTTTTTTo',
  'oLLLLLYLLo',
  'oUttTTTTto',
  '.oooooooo.',
];

const ARM = [
  'oTTo',
  'oTTo',
  'oTto',
  'oTto',
  'otto',
  'oMMo',
  'oFMo',
  '.oo.',
];

const LEG = [
  'oPPPo.',
  'oPPpo.',
  'oPPpo.',
  'oPppo.',
  'oBBBo.',
  'oBBBBo',
  'obbbbo',
  '.oooo.',
];

const TAIL = [
  '....ooo....',
  '..ooWWMoo..',
  '.oWWWMMMMo.',
  'oWWFMMMMMMo',
  'oWFMMMMMDDo',
  '.oWMMMDDDo.',
  '..oooDDDo..',
  '.....ooo...',
];

const SHADOW = [
  '..ssssssssss..',
  'ssSSSSSSSSSSss',
  '..ssssssssss..',
];

const WISP = [
  '..ggg..',
  '.gGGGg.',
  'gGGcGGg',
  'gGcCcGg',
  'gGGcGGg',
  '.gGGGg.',
  '..ggg..',
];

const PARTS: PartArt[] = [
  { name: 'HEAD', anchor: [6, 13], rows: HEAD },
  { name: 'TORSO', anchor: [4, 9], rows: TORSO },
  { name: 'ARM_FRONT', anchor: [1, 0], rows: ARM },
  { name: 'ARM_BACK', anchor: [1, 0], rows: ARM, shade: 0.72 },
  { name: 'LEG_FRONT', anchor: [2, 0], rows: LEG },
  { name: 'LEG_BACK', anchor: [2, 0], rows: LEG, shade: 0.72 },
  { name: 'TAIL', anchor: [10, 4], rows: TAIL },
  { name: 'SHADOW', anchor: [7, 2], rows: SHADOW },
  { name: 'WISP', anchor: [3, 3], rows: WISP },
];

function draw(art: PartArt): RgbaImage {
  const h = art.rows.length, w = Math.max(...art.rows.map((r) => r.length));
  const img = blankImage(w, h);
  art.rows.forEach((row, y) => {
    for (let x = 0; x < row.length; x++) {
      const ch = row[x]!;
      if (ch === '.') continue;
      const c = PALETTE[ch];
      if (!c) throw new Error(`${art.name}: no colour for "${ch}" at ${x},${y}`);
      const k = art.shade && ch !== 'o' ? art.shade : 1;
      img.data.set([Math.round(c[0] * k), Math.round(c[1] * k), Math.round(c[2] * k), c[3]], (y * w + x) * 4);
    }
  });
  return img;
}

const SHEET = 'demo/kit/kit_';

/** The demo ADL: kept readable, it is the first thing a user sees. */
export const DEMO_ADL = `# Kit, the demo character of ADL Studio. Edit anything: the stage follows as you type.
# Coordinates in SKELETON and frames are pixels from the origin (the feet), x right, y UP.
SPRITESHEET=${SHEET}
EXTENSION=.tga
# A frame is (24 + 32) x (40 + 16) pixels; the origin column is 28.
CONFIG=SIZE 24,40;ORIGINX 28

# Each image's anchor: the pixel that sits on its joint (from the image's top-left, y down).
BODYPARTS=HEAD 6,13;\\
          TORSO 4,9;\\
          ARM_FRONT 1,0;\\
          ARM_BACK 1,0;\\
          LEG_FRONT 2,0;\\
          LEG_BACK 2,0;\\
          TAIL 10,4;\\
          SHADOW 7,2;\\
          WISP 3,3

# Paint order: the first joint listed ends on top, the last is painted first.
SKELETON_STAND=WISP 13,24;\\
               ARM_FRONT 2,15;\\
               HELD_ITEM 3,9;\\
               HEAD 0,17;\\
               TORSO 0,7;\\
               LEG_FRONT 1,7;\\
               LEG_BACK -1,7;\\
               ARM_BACK -2,15;\\
               TAIL -3,8;\\
               SHADOW 0,0

# Idle: breathing, the tail sways, the wisp bobs.
ANIM_IDLE=DELAY 0.3;ROW 1;SKELETON SKELETON_STAND
ANIM_IDLE_1=
ANIM_IDLE_2=WISP 0,1;TAIL 0,1
ANIM_IDLE_3=HEAD 0,-1;TORSO 0,-1;ARM_FRONT 0,-1;ARM_BACK 0,-1;HELD_ITEM 0,-1;WISP 0,2;TAIL -1,1
ANIM_IDLE_4=HEAD 0,-1;ARM_FRONT 0,-1;ARM_BACK 0,-1;HELD_ITEM 0,-1;WISP 0,1;TAIL -1,0

# Walk: eight frames, the legs pass each other, the arms swing against them.
ANIM_WALK=DELAY 0.1;ROW 2;SKELETON SKELETON_STAND
ANIM_WALK_1=LEG_FRONT 2,0;LEG_BACK -2,0;ARM_FRONT -1,0;ARM_BACK 1,0;HELD_ITEM -1,0
ANIM_WALK_2=ALL 0,1;LEG_FRONT 1,-1;LEG_BACK -1,0;WISP 0,-1
ANIM_WALK_3=LEG_FRONT 0,0;LEG_BACK 0,1;ARM_FRONT 1,0;ARM_BACK -1,0;HELD_ITEM 1,0;TAIL 0,1
ANIM_WALK_4=ALL 0,1;LEG_FRONT -1,-1;LEG_BACK 1,0;ARM_FRONT 1,0;ARM_BACK -1,0;HELD_ITEM 1,0;WISP 0,-1
ANIM_WALK_5=LEG_FRONT -2,0;LEG_BACK 2,0;ARM_FRONT 1,0;ARM_BACK -1,0;HELD_ITEM 1,0
ANIM_WALK_6=ALL 0,1;LEG_FRONT -1,0;LEG_BACK 1,-1;WISP 0,-1
ANIM_WALK_7=LEG_FRONT 0,1;LEG_BACK 0,0;ARM_FRONT -1,0;ARM_BACK 1,0;HELD_ITEM -1,0;TAIL 0,1
ANIM_WALK_8=ALL 0,1;LEG_FRONT 1,0;LEG_BACK -1,-1;ARM_FRONT -1,0;ARM_BACK 1,0;HELD_ITEM -1,0;WISP 0,-1

# Run: longer strides, a lean forward, the tail streams out behind.
ANIM_RUN=DELAY 0.08;ROW 3;SKELETON SKELETON_STAND
ANIM_RUN_1=HEAD 1,-1;ARM_FRONT -2,0;ARM_BACK 2,1;HELD_ITEM -2,0;LEG_FRONT 3,1;LEG_BACK -3,0;TAIL -1,2;WISP -1,2
ANIM_RUN_2=ALL 0,1;HEAD 1,-1;LEG_FRONT 1,1;LEG_BACK -1,-1;TAIL -1,3;WISP -1,1
ANIM_RUN_3=HEAD 1,-1;ARM_FRONT 2,1;ARM_BACK -2,0;HELD_ITEM 2,1;LEG_FRONT -3,0;LEG_BACK 3,1;TAIL -1,2;WISP -1,2
ANIM_RUN_4=ALL 0,1;HEAD 1,-1;LEG_FRONT -1,-1;LEG_BACK 1,1;TAIL -1,3;WISP -1,1
`;

function main() {
  const root = join(dirname(fileURLToPath(import.meta.url)), '..', 'public');
  const files: string[] = [];
  const images = new Map<string, RgbaImage>();
  for (const art of PARTS) {
    const file = `${SHEET}${art.name.toLowerCase()}.tga`;
    const image = draw(art);
    images.set(art.name, image);
    mkdirSync(dirname(join(root, file)), { recursive: true });
    writeFileSync(join(root, file), encodeTga(image));
    files.push(file);
  }
  writeFileSync(join(root, 'demo', 'kit.properties'), DEMO_ADL);
  const manifest = { name: 'Kit', adl: 'demo/kit.properties', files };
  writeFileSync(join(root, 'demo', 'demo.json'), JSON.stringify(manifest, null, 2) + '\n');
  const at = process.argv.indexOf('--preview');
  if (at > 0 && process.argv[at + 1]) void preview(process.argv[at + 1]!, images);
  console.log(`wrote ${files.length} images, demo/kit.properties and demo/demo.json under ${root}`);
}

/** A look at the whole sheet, scaled up, on a mid-grey background. */
async function preview(out: string, images: Map<string, RgbaImage>) {
  const { loadAdl, composeFrame, blendOnto } = await import('../src/adl/index.ts');
  const doc = loadAdl(DEMO_ADL);
  for (const d of doc.diagnostics) console.log(`${d.severity} ${d.code}: ${d.message}`);
  const { frameWidth: fw, frameHeight: fh } = doc.model;
  const cols = doc.model.cols, rows = doc.model.rows, scale = 6;
  const sheet = blankImage(cols * fw, rows * fh);
  for (let i = 0; i < sheet.data.length; i += 4) sheet.data.set([96, 104, 112, 255], i);
  for (const anim of doc.model.animations.values()) {
    for (let n = 1; n <= anim.frameCount; n++) {
      const f = composeFrame(doc.model, { kind: 'animation', animation: anim.name, frame: n }, images);
      if (f) blendOnto(sheet, f, (n - 1) * fw, (anim.row! - 1) * fh);
    }
  }
  const big = blankImage(sheet.width * scale, sheet.height * scale);
  for (let y = 0; y < big.height; y++) {
    for (let x = 0; x < big.width; x++) {
      const s = (((y / scale) | 0) * sheet.width + ((x / scale) | 0)) * 4;
      big.data.set(sheet.data.subarray(s, s + 4), (y * big.width + x) * 4);
    }
  }
  writeFileSync(out, encodePng(big));
}

main();
