// Generated ADL: a model the game would load, rendered to text with random but legal
// formatting, and what the engine makes of it computed independently of the core.
import fc from 'fast-check';
import type { InspectModel } from '../../src/adl/index.ts';

export interface GenJoint {
  name: string;
  x: number;
  y: number;
}

export interface GenAnimation {
  name: string;
  /** As written: a decimal the engine reads as a float. */
  delay: string;
  row: string;
  skeleton: number;
  /** Each frame's moves; a joint name or ALL. */
  frames: { joint: string; dx: number; dy: number }[][];
}

export interface GenModel {
  spritesheet: string;
  extension: string;
  sizeW: number;
  sizeH: number;
  originX: string;
  parts: GenJoint[];
  skeletons: { name: string; joints: GenJoint[] }[];
  animations: GenAnimation[];
}

/** mulberry32: a small seeded generator for formatting choices. */
export function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const letters = (min: number, max: number) => fc.string({ unit: fc.constantFrom(...'ABCDEFGHIJKLMNOPQRSTUVWXYZ'), minLength: min, maxLength: max });
const jointName = fc.tuple(letters(1, 6), fc.constantFrom('', '_0', '_REST', '_1_L')).map(([a, b]) => a + b).filter((n) => n !== 'ALL');
const coord = fc.integer({ min: -60, max: 60 });
const joint = fc.record({ name: jointName, x: coord, y: coord });

/** An arbitrary model the game loads without error. */
export const genModel: fc.Arbitrary<GenModel> = fc
  .record({
    spritesheet: fc.constantFrom('mods/basegame/sprites/fofu/fofu_', 'mods/x/y/', 'sprites/a_b-c_'),
    extension: fc.constantFrom('.tga', '.png', '.TGA'),
    sizeW: fc.integer({ min: 1, max: 200 }),
    sizeH: fc.integer({ min: 1, max: 200 }),
    origin: fc.tuple(fc.integer({ min: 0, max: 231 }), fc.constantFrom('', '.0', '.5', '.99', '.')),
    parts: fc.uniqueArray(joint, { selector: (j) => j.name, minLength: 1, maxLength: 8 }),
    extraJoints: fc.uniqueArray(joint, { selector: (j) => j.name, maxLength: 4 }),
    skeletonNames: fc.uniqueArray(letters(1, 5), { minLength: 1, maxLength: 3 }),
    animations: fc.uniqueArray(
      fc.record({
        name: letters(1, 6),
        delay: fc.integer({ min: 0, max: 400 }).map((k) => (k % 3 === 0 ? String(k / 100) : (k / 100).toFixed(2))),
        row: fc.tuple(fc.integer({ min: 1, max: 12 }), fc.constantFrom('', '.', '.5')).map(([r, f]) => r + f),
        skeleton: fc.nat(),
        frames: fc.array(fc.array(fc.record({ joint: fc.nat(), dx: coord, dy: coord }), { maxLength: 5 }), { minLength: 1, maxLength: 5 }),
      }),
      { selector: (a) => a.name, minLength: 1, maxLength: 4 },
    ),
  })
  .chain((r) => {
    // Each skeleton takes some parts and some extra joints, in a shuffled order.
    const pool = [...r.parts, ...r.extraJoints.filter((j) => !r.parts.some((p) => p.name === j.name))];
    return fc.tuple(...r.skeletonNames.map(() => fc.shuffledSubarray(pool, { minLength: 1 }))).map((lists) => {
      const skeletons = r.skeletonNames.map((n, i) => ({
        name: 'SKELETON_' + n,
        joints: lists[i]!.map((j, k) => ({ name: j.name, x: j.x + k, y: j.y - k })),
      }));
      const animations = r.animations.map((a) => {
        const skeleton = a.skeleton % skeletons.length;
        const joints = skeletons[skeleton]!.joints;
        return {
          name: 'ANIM_' + a.name, delay: a.delay, row: a.row, skeleton,
          frames: a.frames.map((moves) => moves.map((m) => ({ joint: m.joint % (joints.length + 1) === joints.length ? 'ALL' : joints[m.joint % (joints.length + 1)]!.name, dx: m.dx, dy: m.dy }))),
        };
      });
      return {
        spritesheet: r.spritesheet, extension: r.extension, sizeW: r.sizeW, sizeH: r.sizeH,
        originX: r.origin[0] + r.origin[1], parts: r.parts, skeletons, animations,
      };
    });
  });

/** What `inspectModel` must report for a generated model, computed from the generator alone. */
export function expectedInspect(m: GenModel): InspectModel {
  const used = new Set(m.animations.map((a) => a.skeleton));
  return {
    frameWidth: m.sizeW + 32,
    frameHeight: m.sizeH + 16,
    originX: Math.trunc(Number(m.originX)),
    rows: Math.max(...m.animations.map((a) => Math.trunc(Number(a.row)))),
    cols: Math.max(...m.animations.map((a) => a.frames.length)),
    bodyparts: Object.fromEntries(m.parts.map((p) => [p.name, [p.x, p.y]])),
    files: Object.fromEntries(m.parts.map((p) => [p.name, m.spritesheet + p.name.toLowerCase() + m.extension])),
    skeletons: Object.fromEntries(m.skeletons.filter((_s, i) => used.has(i)).map((s) => [s.name, s.joints.map((j) => [j.name, j.x, j.y])])),
    animations: Object.fromEntries(m.animations.map((a) => [a.name, {
      delay: Number(a.delay), row: Math.trunc(Number(a.row)), frames: a.frames.length, skeleton: m.skeletons[a.skeleton]!.name,
    }])),
  };
}

/** Joint positions of frame n (1-based) in paint order, as §4 describes: reversed, moves cumulative. */
export function expectedPose(m: GenModel, anim: GenAnimation, n: number): [string, number, number][] {
  const joints = m.skeletons[anim.skeleton]!.joints.slice().reverse().map((j) => ({ ...j }));
  for (const mv of anim.frames[n - 1]!) {
    for (const j of mv.joint === 'ALL' ? joints : [joints.find((k) => k.name === mv.joint)!]) {
      j.x += mv.dx;
      j.y += mv.dy;
    }
  }
  return joints.map((j) => [j.name, j.x, j.y]);
}

/** Renders a model to ADL text; `seed` picks the formatting (all of it legal). */
export function renderAdl(m: GenModel, seed: number): string {
  const r = rng(seed);
  const pick = <T>(xs: readonly T[]): T => xs[Math.floor(r() * xs.length)]!;
  const nl = pick(['\n', '\r\n', '\r', 'mixed']);
  const newline = () => (nl === 'mixed' ? pick(['\n', '\r\n', '\r']) : nl);
  // Some texts are plain, as most real files are; others are dense with escapes and continuations.
  const escapeRate = pick([0, 0, 0.02, 0.08]);
  const continueRate = pick([0, 0.3, 0.6]);
  const anyCase = (s: string) => (r() < 0.5 ? s : [...s].map((c) => (r() < 0.5 ? c.toLowerCase() : c)).join(''));
  // Units of text: a raw character or an escape that decodes to it.
  const units = (s: string, escapes: boolean) => [...s].map((c) => {
    if (!escapes || r() >= escapeRate) return c;
    const hex = c.charCodeAt(0).toString(16).padStart(4, '0');
    return '\\u' + (r() < 0.5 ? hex : hex.toUpperCase());
  });
  // A continuation may go anywhere the next character is not a space (the reader skips it).
  const value = (s: string) => {
    const us = units(s, true);
    let out = '';
    us.forEach((u, i) => {
      if (i > 0 && u !== ' ' && r() < (s[i - 1] === ';' ? continueRate : continueRate / 15)) out += '\\' + newline() + pick(['', ' ', '    ', '\t', ' \t\f']);
      out += u;
    });
    return out;
  };
  const entry = (key: string, v: string) => {
    const lead = pick(['', '', ' ', '\t', '  ']);
    const sep = v === '' ? pick(['=', '', ' ', ':', ' = ']) : pick(['=', '=', ' = ', ':', ': ', ' ', '\t', ' :\t']);
    const trail = v !== '' && r() < 0.15 ? '  ' : '';
    return lead + units(key, true).join('') + sep + value(v) + trail;
  };
  const pieces = (ps: string[]) => ps.join(';');
  const vec = (name: string, x: number, y: number) => `${name}${pick([' ', ' ', '  '])}${x},${y}`;

  const entries: string[] = [
    entry('SPRITESHEET', m.spritesheet),
    entry('EXTENSION', m.extension),
    entry('CONFIG', pieces(r() < 0.5 ? [`SIZE ${m.sizeW},${m.sizeH}`, `ORIGINX ${m.originX}`] : [`ORIGINX ${m.originX}`, `SIZE ${m.sizeW},${m.sizeH}`])),
    entry('BODYPARTS', pieces(m.parts.map((p) => vec(p.name, p.x, p.y)))),
  ];
  for (const s of m.skeletons) entries.push(entry(anyCase(s.name), pieces(s.joints.map((j) => vec(anyCase(j.name), j.x, j.y)))));
  for (const a of m.animations) {
    const head = [`${anyCase('DELAY')} ${a.delay}`, `${anyCase('ROW')} ${a.row}`, `${anyCase('SKELETON')} ${anyCase(m.skeletons[a.skeleton]!.name)}`];
    head.sort(() => r() - 0.5);
    entries.push(entry(anyCase(a.name), pieces(head)));
    a.frames.forEach((moves, i) => {
      entries.push(entry(anyCase(`${a.name}_${i + 1}`), pieces(moves.map((mv) => vec(anyCase(mv.joint), mv.dx, mv.dy)))));
    });
  }
  // Shuffle, and put comments and blank lines between entries.
  for (let i = entries.length - 1; i > 0; i--) {
    const j = Math.floor(r() * (i + 1));
    [entries[i], entries[j]] = [entries[j]!, entries[i]!];
  }
  let text = '';
  for (const e of entries) {
    const gap = r();
    if (gap < 0.1) text += pick(['# ', '! ', '  #', '\t!']) + pick(['note', 'ANIM_X_9=1', 'a\\']) + newline();
    else if (gap < 0.18) text += pick(['', '   ', '\t']) + newline();
    text += e + newline();
  }
  return r() < 0.3 ? text.replace(/(\r\n|\r|\n)$/, '') : text;
}

/** A large, regular, valid file for benchmarks: animations × frames × joints. */
export function bigAdl(animations: number, frames: number, joints: number): string {
  const names = Array.from({ length: joints }, (_, i) => `JOINT_${String.fromCharCode(65 + (i % 26))}${String.fromCharCode(65 + Math.floor(i / 26) % 26)}`);
  const lines = [
    'SPRITESHEET=mods/basegame/sprites/big/big_',
    'EXTENSION=.tga',
    'CONFIG=SIZE 48,56;ORIGINX 29',
    'BODYPARTS=' + names.map((n, i) => `${n} ${i % 13},${i % 7}`).join(';\\\n          '),
    'SKELETON_STAND=' + names.map((n, i) => `${n} ${(i % 9) - 4},${i * 2}`).join(';\\\n               '),
  ];
  const letter = (i: number) => {
    let s = '';
    do {
      s += String.fromCharCode(65 + (i % 26));
      i = Math.floor(i / 26);
    } while (i > 0);
    return s;
  };
  for (let a = 0; a < animations; a++) {
    const name = `ANIM_${letter(a)}`;
    lines.push(`# animation ${a}`, `${name}=DELAY 0.15;ROW ${a + 1};SKELETON SKELETON_STAND`);
    for (let f = 1; f <= frames; f++) {
      lines.push(`${name}_${f}=ALL 0,${f % 2};` + names.map((n, i) => `${n} ${(i + f) % 3 - 1},${(i * f) % 5 - 2}`).join(';'));
    }
  }
  return lines.join('\n') + '\n';
}
