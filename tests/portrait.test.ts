// ADL-ENGINE.md §8, the portrait: the core's buildPortrait against the spec's numbers, its edges,
// the crash it predicts, and every fixture character against a naive implementation below.
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { decodeImage } from '../src/adl/index.ts';
import type { RgbaImage } from '../src/adl/index.ts';
import { buildPortrait, gameDiagnostics, loadAdl, portraitDiagnostics, portraitFile, withGameDiagnostics, type PortraitPart } from '../src/adl/index.ts';
import { partImage, pixel, solid } from './fixtures/sheet/characters.ts';

const adl = (bodyparts: string) => loadAdl([
  'SPRITESHEET=s/c_', 'EXTENSION=.tga', 'CONFIG=SIZE 48,56;ORIGINX 29', `BODYPARTS=${bodyparts}`,
  'SKELETON_STAND=HEAD 0,32;HAIR 0,32;HAIR_FORE 0,32', 'ANIM_IDLE=DELAY 1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_IDLE_1=',
  'ANIM_RUN=DELAY 1;ROW 2;SKELETON SKELETON_STAND', 'ANIM_RUN_1=',
].join('\n'));
const lookup = (m: Partial<Record<PortraitPart, RgbaImage>>) => (n: PortraitPart) => m[n];
const RED: [number, number, number, number] = [200, 0, 0, 255];

describe('buildPortrait', () => {
  it('centres a 10 × 12 head: drawX = 19, drawY = 18', () => {
    const p = buildPortrait(adl('HEAD 5,6').model, lookup({ HEAD: solid(10, 12, RED) }));
    if (!p.ok) throw new Error(p.reason);
    expect([p.image.width, p.image.height]).toEqual([48, 48]);
    expect(pixel(p.image, 18, 18)[3]).toBe(0);
    expect(pixel(p.image, 19, 18)).toEqual(RED);
    expect(pixel(p.image, 28, 29)).toEqual(RED);
    expect(pixel(p.image, 29, 29)[3]).toBe(0);
    expect(pixel(p.image, 28, 30)[3]).toBe(0);
    expect(pixel(p.image, 19, 17)[3]).toBe(0);
  });
  it('an odd margin truncates: a 9 × 7 head goes to (19, 20)', () => {
    const p = buildPortrait(adl('HEAD 0,0').model, lookup({ HEAD: solid(9, 7, RED) }));
    if (!p.ok) throw new Error(p.reason);
    expect(pixel(p.image, 18, 20)[3]).toBe(0);
    expect(pixel(p.image, 19, 20)).toEqual(RED);
    expect(pixel(p.image, 19, 19)[3]).toBe(0);
  });
  it('a head larger than 48 × 48 truncates toward zero: 51 wide gives drawX -1 (not -2), 53 tall drawY -2', () => {
    const head = partImage(7, 51, 53, { margin: 0, translucent: 0 });
    const p = buildPortrait(adl('HEAD 25,26').model, lookup({ HEAD: head }));
    if (!p.ok) throw new Error(p.reason);
    for (const [x, y] of [[0, 0], [47, 47], [10, 30]] as const) expect(pixel(p.image, x, y)).toEqual(pixel(head, x + 1, y + 2));
  });
  it('HAIR then HAIR_FORE at (drawX - ox, drawY - oy), anchors relative to HEAD', () => {
    const model = adl('HEAD 5,6;HAIR 7,9;HAIR_FORE 4,2').model;
    const p = buildPortrait(model, lookup({ HEAD: solid(10, 12, RED), HAIR: solid(3, 3, [0, 200, 0, 255]), HAIR_FORE: solid(2, 2, [0, 0, 200, 255]) }));
    if (!p.ok) throw new Error(p.reason);
    // HAIR: ox = 2, oy = 3 → (17, 15); HAIR_FORE: ox = -1, oy = -4 → (20, 22), drawn last.
    expect(pixel(p.image, 17, 15)).toEqual([0, 200, 0, 255]);
    expect(pixel(p.image, 16, 15)[3]).toBe(0);
    expect(pixel(p.image, 19, 17)).toEqual([0, 200, 0, 255]);
    expect(pixel(p.image, 20, 22)).toEqual([0, 0, 200, 255]);
    expect(pixel(p.image, 21, 23)).toEqual([0, 0, 200, 255]);
    expect(pixel(p.image, 22, 22)).toEqual(RED);
  });
  it('translucent hair over the head blends by SourceOver with truncating division', () => {
    const p = buildPortrait(adl('HEAD 0,0;HAIR 0,0').model, lookup({ HEAD: solid(4, 4, [200, 100, 50, 200]), HAIR: solid(4, 4, [10, 20, 250, 100]) }));
    if (!p.ok) throw new Error(p.reason);
    // da' = 200 - trunc(200*100/255) = 122; a = 222; r = trunc((200*122 + 10*100)/222) = 114 …
    expect(pixel(p.image, 22, 22)).toEqual([114, 63, 140, 222]);
  });
  it('no HEAD image: no portrait, even with a HAIR image', () => {
    const p = buildPortrait(adl('HEAD 0,0;HAIR 0,0').model, lookup({ HAIR: solid(4, 4, RED) }));
    expect(p).toEqual({ ok: false, crash: false, reason: 'There is no HEAD image, so the game shows no portrait.' });
  });
  it('a HAIR image without a HAIR entry is the game\'s crash, not a portrait', () => {
    const p = buildPortrait(adl('HEAD 0,0').model, lookup({ HEAD: solid(4, 4, RED), HAIR: solid(4, 4, RED) }));
    expect(p.ok).toBe(false);
    expect(!p.ok && p.crash).toBe(true);
  });
});

describe('portraitDiagnostics', () => {
  const codes = (bp: string, m: Partial<Record<PortraitPart, RgbaImage>>) => {
    const doc = adl(bp);
    return portraitDiagnostics(doc.model, lookup(m)).map((d) => `${d.subject} ${doc.text.slice(d.from, d.to)}`);
  };
  const img = solid(2, 2, RED);
  it('HEAD, HAIR and HAIR_FORE images without entries are errors at BODYPARTS', () => {
    expect(codes('TORSO 0,0', { HEAD: img, HAIR: img, HAIR_FORE: img })).toEqual(['HEAD BODYPARTS', 'HAIR BODYPARTS', 'HAIR_FORE BODYPARTS']);
    const d = portraitDiagnostics(adl('HEAD 0,0').model, lookup({ HEAD: img, HAIR: img }))[0]!;
    expect(d.severity).toBe('error');
    expect(d.code).toBe('portrait-part-missing');
    expect(d.message).toContain('s/c_hair.tga');
    expect(d.message).toContain('the game crashes when the player\'s sprite is created');
  });
  it('entries without images are fine, and a lower-case "hair" entry does not count', () => {
    expect(codes('HEAD 0,0;HAIR 0,0;HAIR_FORE 0,0', { HEAD: img })).toEqual([]);
    expect(codes('HEAD 0,0;hair 0,0', { HEAD: img, HAIR: img })).toEqual(['HAIR BODYPARTS']);
    expect(codes('TORSO 0,0', {})).toEqual([]);
  });
  it('a file the game refuses never gets a portrait: a broken HEAD piece is its own error, not a crash', () => {
    const doc = adl('HEAD 6, 13');
    expect(doc.refused).toBe(true);
    const images = lookup({ HEAD: img });
    expect(gameDiagnostics(doc.model, { fileName: 'c.properties', images }).map((d) => d.code)).toContain('portrait-part-missing');
    expect(gameDiagnostics(doc.model, { fileName: 'c.properties', images, refused: true }).map((d) => d.code)).not.toContain('portrait-part-missing');
    expect(withGameDiagnostics(doc, { fileName: 'c.properties', images }).map((d) => d.code)).not.toContain('portrait-part-missing');
    expect(withGameDiagnostics(adl('TORSO 0,0'), { fileName: 'c.properties', images }).map((d) => d.code)).toContain('portrait-part-missing');
  });
  it('names the file the game opens', () => {
    expect(portraitFile(adl('HEAD 0,0').model, 'HAIR_FORE')).toBe('s/c_hair_fore.tga');
  });
});

// ---- The naive reference: per-pixel float math from the spec's words, nothing from src/ but decoding.

type Px = [number, number, number, number];

function naivePortrait(headAnchor: [number, number], layers: { image: RgbaImage; anchor: [number, number] }[], head: RgbaImage): Px[] {
  const out: Px[] = Array.from({ length: 48 * 48 }, () => [0, 0, 0, 0]);
  // "integer division truncating toward zero"
  const drawX = (48 - head.width) / 2 < 0 ? Math.ceil((48 - head.width) / 2) : Math.floor((48 - head.width) / 2);
  const drawY = (48 - head.height) / 2 < 0 ? Math.ceil((48 - head.height) / 2) : Math.floor((48 - head.height) / 2);
  const paint = (img: RgbaImage, left: number, top: number) => {
    for (let y = 0; y < img.height; y++) {
      for (let x = 0; x < img.width; x++) {
        const tx = left + x, ty = top + y;
        if (tx < 0 || ty < 0 || tx >= 48 || ty >= 48) continue;
        const o = (y * img.width + x) * 4;
        const s: Px = [img.data[o]!, img.data[o + 1]!, img.data[o + 2]!, img.data[o + 3]!];
        const d = out[ty * 48 + tx]!;
        if (s[3] === 0) continue;
        const kept = d[3] - Math.floor((d[3] * s[3]) / 255);
        const a = kept + s[3];
        out[ty * 48 + tx] = [0, 1, 2].map((c) => Math.floor((d[c]! * kept + s[c]! * s[3]) / a)).concat(a) as Px;
      }
    }
  };
  paint(head, drawX, drawY);
  for (const l of layers) paint(l.image, drawX - (l.anchor[0] - headAnchor[0]), drawY - (l.anchor[1] - headAnchor[1]));
  return out;
}

const ROOT = fileURLToPath(new URL('..', import.meta.url));

/** Every ADL file of a character in the repository: the demo and whatever tests/fixtures holds. */
function fixtureCharacters(): string[] {
  const out: string[] = [];
  const walk = (dir: string) => {
    for (const name of readdirSync(dir)) {
      const p = join(dir, name);
      if (statSync(p).isDirectory()) walk(p);
      else if (name.toLowerCase().endsWith('.properties')) out.push(p);
    }
  };
  for (const dir of ['public/demo', 'tests/fixtures']) if (existsSync(join(ROOT, dir))) walk(join(ROOT, dir));
  return out.sort();
}

/** The line's value in the file, continuations joined (enough for SPRITESHEET and EXTENSION). */
function rawValue(text: string, key: string): string | null {
  const m = new RegExp(`^${key}\\s*[=:]\\s*(.*)$`, 'm').exec(text);
  return m ? m[1]!.trim() : null;
}

/** The image at SPRITESHEET + name + EXTENSION under the nearest folder above the file that has it. */
function findImage(file: string, sheet: string, ext: string, name: string): RgbaImage | null {
  for (let dir = dirname(file); ; dir = dirname(dir)) {
    const p = join(dir, sheet + name + ext);
    if (existsSync(p)) {
      const r = decodeImage(new Uint8Array(readFileSync(p)), p);
      return r.ok ? r.image : null;
    }
    if (dirname(dir) === dir || !dir.startsWith(ROOT)) return null;
  }
}

describe('every fixture character\'s portrait matches the naive reference', () => {
  const files = fixtureCharacters();
  it('finds the demo character at least', () => expect(files.some((f) => f.endsWith('kit.properties'))).toBe(true));
  it.each(files.map((f) => [f.slice(ROOT.length)] as const))('%s', (rel) => {
    const file = join(ROOT, rel);
    const text = readFileSync(file, 'utf8');
    const doc = loadAdl(text);
    const sheet = rawValue(text, 'SPRITESHEET'), ext = rawValue(text, 'EXTENSION');
    if (sheet === null || ext === null) return;
    const images = new Map<string, RgbaImage>();
    // The image files beside the character, else (fixtures whose parts the tests generate, as the
    // golden tests do) a generated, partly translucent picture for each name BODYPARTS lists.
    const generated = !['HEAD', 'HAIR', 'HAIR_FORE'].some((n) => findImage(file, sheet, ext, n.toLowerCase()));
    ['HEAD', 'HAIR', 'HAIR_FORE'].forEach((n, i) => {
      const img = generated
        ? (text.includes(`${n} `) && doc.model.parts.some((x) => x.name === n) ? partImage(rel.length * 7 + i, 14 + 9 * i, 12 + 5 * i, { translucent: 0.4 }) : null)
        : findImage(file, sheet, ext, n.toLowerCase());
      if (img) images.set(n, img);
    });
    const p = buildPortrait(doc.model, (n) => images.get(n));
    const head = images.get('HEAD');
    const anchor = (n: string): [number, number] | null => {
      const part = doc.model.parts.find((x) => x.name === n);
      return part ? [part.anchorX, part.anchorY] : null;
    };
    if (!head) {
      expect(p.ok).toBe(false);
      return;
    }
    if (['HEAD', 'HAIR', 'HAIR_FORE'].some((n) => images.has(n) && !anchor(n))) {
      expect(p.ok).toBe(false);
      return;
    }
    const layers = ['HAIR', 'HAIR_FORE'].filter((n) => images.has(n)).map((n) => ({ image: images.get(n)!, anchor: anchor(n)! }));
    const want = naivePortrait(anchor('HEAD')!, layers, head);
    if (!p.ok) throw new Error(p.reason);
    const got: Px[] = [];
    for (let i = 0; i < 48 * 48; i++) got.push([...p.image.data.subarray(i * 4, i * 4 + 4)] as Px);
    expect(got).toEqual(want);
    // The portrait is not empty: the head is in it.
    expect(got.some((x) => x[3] > 0)).toBe(true);
  });
});

describe('the naive reference agrees on made-up characters with translucent hair and big heads', () => {
  it.each([[10, 12], [48, 48], [51, 53], [1, 1], [60, 20]] as const)('head %i × %i', (w, h) => {
    const doc = adl('HEAD 5,6;HAIR 7,9;HAIR_FORE -3,20');
    const head = partImage(w * 100 + h, w, h), hair = partImage(3, 14, 9, { translucent: 0.6 }), fore = partImage(4, 30, 5, { translucent: 0.9 });
    const p = buildPortrait(doc.model, lookup({ HEAD: head, HAIR: hair, HAIR_FORE: fore }));
    if (!p.ok) throw new Error(p.reason);
    const want = naivePortrait([5, 6], [{ image: hair, anchor: [7, 9] }, { image: fore, anchor: [-3, 20] }], head);
    const got: Px[] = [];
    for (let i = 0; i < 48 * 48; i++) got.push([...p.image.data.subarray(i * 4, i * 4 + 4)] as Px);
    expect(got).toEqual(want);
  });
});
