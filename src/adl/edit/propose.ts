// "New character from images": a proposed ADL text from part image file names and sizes alone
// (pure; the app shows it assembled before anything is written). Choices, documented for artists:
// - SPRITESHEET is the images' folder plus their common prefix up to its last `_` or `-`
//   (`bob/bob_head.png`, `bob/bob_torso.png` -> `bob/bob_`); EXTENSION is the most common one,
//   the files with another one are named in `notes` (the game would not find them).
// - A part's name is the rest of the file name, upper-cased (the game opens the lower-case name).
// - Anchors: bottom centre, so a part stands on its joint; a head (or hair, face) is centred.
// - SKELETON_STAND: legs below the origin side by side, the torso on them, the head on the torso,
//   arms at the torso's sides hanging from its top; any other name stands to the right, side by
//   side, where it can be seen and moved. Paint order (first on top): others, head, front arm,
//   torso, front leg, back leg, back arm.
// - CONFIG fits the assembled pose with 16 px free on each side (frame = SIZE + 32 x SIZE + 16).
// - ANIM_IDLE and ANIM_RUN, one frame each (a player character needs both, ADL-ENGINE.md §8).

export interface ImageFile {
  /** Path as imported, folders with `/` (`bob/bob_head.png`). */
  path: string;
  width: number;
  height: number;
}

export interface ProposedPart {
  path: string;
  name: string;
  width: number;
  height: number;
  anchorX: number;
  anchorY: number;
  /** Joint in SKELETON_STAND (ADL space: y up, origin at the feet). */
  x: number;
  y: number;
}

export interface Proposal {
  spritesheet: string;
  extension: string;
  size: { width: number; height: number };
  originX: number;
  /** In SKELETON order: the first is painted on top. */
  parts: ProposedPart[];
  /** What the artist should know (files the game would not find as named, renamed parts). */
  notes: string[];
  /** The images whose extension is not EXTENSION (the game would not open them as they are). */
  otherExtension: string[];
  text: string;
}

type Kind = 'head' | 'torso' | 'arm' | 'leg' | 'other';

const dirOf = (p: string) => (p.includes('/') ? p.slice(0, p.lastIndexOf('/') + 1) : '');
const fileOf = (p: string) => p.slice(p.lastIndexOf('/') + 1);
const extOf = (f: string) => (f.includes('.') ? f.slice(f.lastIndexOf('.')) : '');
const stem = (f: string) => (f.includes('.') ? f.slice(0, f.lastIndexOf('.')) : f);

function commonPrefix(names: readonly string[]): string {
  if (names.length === 0) return '';
  let p = names[0]!;
  for (const n of names) while (!n.startsWith(p)) p = p.slice(0, -1);
  // Cut back to a separator, and never take a whole name (a part needs a name).
  const shortest = Math.min(...names.map((n) => n.length));
  if (p.length >= shortest) p = p.slice(0, shortest - 1);
  const cut = Math.max(p.lastIndexOf('_'), p.lastIndexOf('-'));
  return cut >= 0 ? p.slice(0, cut + 1) : '';
}

/** A name the BODYPARTS list can hold: letters, digits and `_`, upper case. */
export function partNameOf(raw: string): string {
  const n = raw.toUpperCase().replace(/[^A-Z0-9_]+/g, '_').replace(/^_+|_+$/g, '');
  return n === '' ? 'PART' : n;
}

function kindOf(name: string): Kind {
  const words = name.split('_');
  const has = (...w: string[]) => words.some((x) => w.includes(x));
  if (has('HEAD', 'FACE', 'HAIR')) return 'head';
  if (has('TORSO', 'BODY', 'CHEST', 'TRUNK')) return 'torso';
  if (has('ARM', 'HAND')) return 'arm';
  if (has('LEG', 'FOOT', 'FEET')) return 'leg';
  return 'other';
}

/** Back (behind, viewer's left) or front; unqualified limbs alternate, the first in front. */
const isBack = (name: string) => name.split('_').some((w) => w === 'LEFT' || w === 'BACK' || w === 'L');
const isFront = (name: string) => name.split('_').some((w) => w === 'RIGHT' || w === 'FRONT' || w === 'R');

/**
 * The proposal for these images. `names` overrides the part name of a path (the dialog's fields);
 * duplicate names get a number.
 */
export function proposeCharacter(files: readonly ImageFile[], names: ReadonlyMap<string, string> = new Map()): Proposal {
  const notes: string[] = [];
  const dirs = [...new Set(files.map((f) => dirOf(f.path)))];
  const dir = dirs.length === 1 ? dirs[0]! : commonPrefix(dirs.map((d) => d)).replace(/[^/]*$/, '');
  const exts = new Map<string, number>();
  for (const f of files) exts.set(extOf(fileOf(f.path)), (exts.get(extOf(fileOf(f.path))) ?? 0) + 1);
  const extension = [...exts.entries()].sort((a, b) => b[1] - a[1] || (a[0] < b[0] ? -1 : 1))[0]?.[0] ?? '.png';
  const stems = files.map((f) => stem(fileOf(f.path)));
  const prefix = commonPrefix(stems);
  const spritesheet = dir + prefix;

  const taken = new Set<string>();
  const base = files.map((f, i) => {
    const given = names.get(f.path);
    let name = partNameOf(given ?? stems[i]!.slice(prefix.length));
    for (let k = 2; taken.has(name); k++) name = `${partNameOf(given ?? stems[i]!.slice(prefix.length))}_${k}`;
    taken.add(name);
    const expected = `${spritesheet}${name.toLowerCase()}${extension}`;
    if (f.path !== expected) notes.push(`${f.path}: the game opens ${expected} for ${name}; rename the file to match.`);
    const kind = kindOf(name);
    const anchorX = Math.floor(f.width / 2);
    const anchorY = kind === 'head' ? Math.floor(f.height / 2) : f.height - 1;
    return { path: f.path, name, width: f.width, height: f.height, anchorX, anchorY, kind, x: 0, y: 0, rank: 0 };
  });

  const of = (k: Kind) => base.filter((p) => p.kind === k);
  const legs = of('leg');
  const torsos = of('torso');
  const legH = Math.max(0, ...legs.map((p) => p.height));
  const torsoW = Math.max(0, ...torsos.map((p) => p.width));
  const torsoH = Math.max(0, ...torsos.map((p) => p.height));
  // Which limbs are in front: named so, else alternating (the first unqualified one in front).
  const sides = (list: typeof base) => {
    let alt = 0;
    return list.map((p) => (isBack(p.name) ? 'back' : isFront(p.name) ? 'front' : alt++ % 2 === 0 ? 'front' : 'back'));
  };
  // Legs: under the origin, back one to the left of x = 0, front one from x = 0 (one leg: centred).
  sides(legs).forEach((side, i) => {
    const p = legs[i]!;
    p.y = 0;
    p.x = legs.length === 1 ? 0 : side === 'back' ? p.anchorX - p.width : p.anchorX;
    p.rank = side === 'back' ? 4 : 3;
  });
  // Torso(s): standing on the legs, centred.
  for (const p of torsos) { p.x = 0; p.y = legH; p.rank = 2; }
  const torsoLeft = -Math.floor(torsoW / 2);
  const torsoRight = torsoW - 1 - Math.floor(torsoW / 2);
  const top = legH + torsoH; // first row above the torso
  // Heads: their lowest row on the torso's top.
  for (const p of of('head')) { p.x = 0; p.y = top + (p.height - 1 - p.anchorY); p.rank = 1; }
  // Arms: beside the torso, their top row one below the torso's top.
  const arms = of('arm');
  sides(arms).forEach((side, i) => {
    const p = arms[i]!;
    const armTop = Math.max(top - 2, p.height - 1);
    p.y = armTop - p.anchorY;
    p.x = side === 'back' ? torsoLeft - (p.width - p.anchorX) : torsoRight + 1 + p.anchorX;
    p.rank = side === 'back' ? 5 : 1.5;
  });
  // Everything else: standing on the ground to the right of the body, 2 px apart.
  const placed = base.filter((p) => p.kind !== 'other');
  let right = placed.length ? Math.max(...placed.map((p) => p.x - p.anchorX + p.width - 1)) : -1;
  for (const p of of('other')) {
    p.x = right + 3 + p.anchorX;
    p.y = 0;
    p.rank = 0;
    right = p.x - p.anchorX + p.width - 1;
  }

  const parts = base.map((p, i) => ({ p, i })).sort((a, b) => a.p.rank - b.p.rank || a.i - b.i).map(({ p }) => p);
  const minX = Math.min(...parts.map((p) => p.x - p.anchorX));
  const maxX = Math.max(...parts.map((p) => p.x - p.anchorX + p.width - 1));
  const maxY = Math.max(...parts.map((p) => p.y + p.anchorY));
  const minY = Math.min(...parts.map((p) => p.y - (p.height - 1 - p.anchorY)));
  const size = { width: Math.max(1, maxX - minX + 1), height: Math.max(1, maxY + 1 - Math.min(0, minY)) };
  const originX = 16 - minX;

  for (const [ext, n] of exts) {
    if (ext !== extension) notes.push(`${n} image${n === 1 ? '' : 's'} with ${ext || 'no extension'}: the game opens ${extension} files only (EXTENSION), so convert ${n === 1 ? 'it' : 'them'}.`);
  }
  const out = parts.map(({ kind: _k, rank: _r, ...rest }) => rest);
  const join = (key: string, pieces: string[]) => key + '=' + pieces.join(';\\\n' + ' '.repeat(key.length + 1));
  const text = [
    `# Made from ${files.length} image${files.length === 1 ? '' : 's'} by "New character from images".`,
    '# Coordinates in SKELETON and frames are pixels from the origin (the feet), x right, y UP.',
    `SPRITESHEET=${spritesheet}`,
    `EXTENSION=${extension}`,
    `CONFIG=SIZE ${size.width},${size.height};ORIGINX ${originX}`,
    '',
    "# Each image's anchor: the pixel that sits on its joint (from the image's top-left, y down):",
    '# bottom centre, so a part stands on its joint; a head is centred.',
    join('BODYPARTS', out.map((p) => `${p.name} ${p.anchorX},${p.anchorY}`)),
    '',
    '# Paint order: the first joint listed ends on top, the last is painted first.',
    join('SKELETON_STAND', out.map((p) => `${p.name} ${p.x},${p.y}`)),
    '',
    '# The game plays ANIM_IDLE standing and ANIM_RUN walking: one frame each to start from.',
    'ANIM_IDLE=DELAY 0.5;ROW 1;SKELETON SKELETON_STAND',
    'ANIM_IDLE_1=',
    'ANIM_RUN=DELAY 0.1;ROW 2;SKELETON SKELETON_STAND',
    'ANIM_RUN_1=',
    '',
  ].join('\n');
  const otherExtension = files.filter((f) => extOf(fileOf(f.path)) !== extension).map((f) => f.path);
  return { spritesheet, extension, size, originX, parts: out, notes, otherExtension, text };
}
