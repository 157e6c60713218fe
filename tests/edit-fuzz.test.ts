import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { loadAdl, type AdlDocument } from '../src/adl/index.ts';
import {
  addFrameAfter, applyChanges, deleteFrame, duplicateFrame, moveFrame, quickFixes, setFrameMove, setJointPosition,
  setPartAnchor, type EditResult, type TextChange,
} from '../src/adl/index.ts';
import type { DiagnosticCode, Piece } from '../src/adl/index.ts';

/** A small deterministic PRNG, so one fast-check seed gives one file and one list of edits. */
function rng(seed: number) {
  let s = seed >>> 0;
  const next = () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const int = (lo: number, hi: number) => lo + Math.floor(next() * (hi - lo + 1));
  const pick = <T,>(xs: readonly T[]): T => xs[int(0, xs.length - 1)]!;
  return { int, pick, chance: (p: number) => next() < p };
}
type Rng = ReturnType<typeof rng>;

const POOL = ['HEAD', 'TORSO', 'LEG', 'ARM_LEFT', 'TAIL_0', 'HAIR'];

interface Spec {
  parts: [string, number, number][];
  skeletons: { name: string; joints: [string, number, number][] }[];
  anims: { name: string; row: number; skeleton: number; frames: [string, number, number][][] }[];
}

function makeSpec(r: Rng): Spec {
  const parts = POOL.filter((_, i) => i === 0 || r.chance(0.6)).map((n): [string, number, number] => [n, r.int(-5, 30), r.int(-5, 30)]);
  const skeletons = ['SKELETON_A', 'SKELETON_B'].slice(0, r.int(1, 2)).map((name) => ({
    name,
    joints: Array.from({ length: r.int(1, 5) }, (): [string, number, number] => [r.pick(POOL), r.int(-40, 40), r.int(-40, 40)]),
  }));
  const anims = ['ANIM_RUN', 'ANIM_IDLE'].slice(0, r.int(1, 2)).map((name, i) => {
    const skeleton = r.int(0, skeletons.length - 1);
    const joints = [...skeletons[skeleton]!.joints.map((j) => j[0]), 'ALL'];
    const frames = Array.from({ length: r.int(1, 4) }, () =>
      Array.from({ length: r.int(0, 4) }, (): [string, number, number] => [r.pick(joints), r.int(-3, 3), r.int(-3, 3)]));
    return { name, row: i + 1, skeleton, frames };
  });
  return { parts, skeletons, anims };
}

/** Writes a spec with random formatting: line ending, separators, continuations, escapes, case, comments. */
function render(spec: Spec, r: Rng): string {
  const eol = r.pick(['\n', '\r\n', '\r']);
  const lines: string[] = [];
  const caseOf = (s: string) => r.pick([s, s.toLowerCase(), s[0] + s.slice(1).toLowerCase()]);
  const num = (n: number) => [...String(n)].map((c) => (r.chance(0.1) ? `\\u00${c.charCodeAt(0).toString(16)}` : c)).join('');
  const piece = (name: string, x: number, y: number) => `${name}${r.pick([' ', '  '])}${num(x)},${num(y)}`;
  const entry = (key: string, pieces: string[]) => {
    let value = '';
    pieces.forEach((p, i) => {
      if (i > 0) value += r.chance(0.3) ? `;\\${eol}${r.pick(['', '   ', '\t  ', '          '])}` : ';';
      value += p;
    });
    const sep = r.pick(['=', ' = ', ':', ' ', '  =\t']);
    const lead = pieces.length > 0 && r.chance(0.1) ? `\\${eol}    ` : '';
    const trail = pieces.length > 0 && r.chance(0.2) ? '  ' : '';
    lines.push(`${r.pick(['', '  '])}${key}${sep}${lead}${value}${trail}`);
    if (r.chance(0.2)) lines.push(r.pick(['# a comment \\', '! note', '', '   ']));
  };
  if (r.chance(0.5)) lines.push('# generated');
  entry('SPRITESHEET', ['mods/test/t_']);
  entry('EXTENSION', ['.tga']);
  entry('CONFIG', ['SIZE 40,40', 'ORIGINX 20']);
  entry('BODYPARTS', spec.parts.map(([n, x, y]) => piece(n, x, y)));
  for (const s of spec.skeletons) entry(caseOf(s.name), s.joints.map(([n, x, y]) => piece(caseOf(n), x, y)));
  for (const a of spec.anims) {
    entry(caseOf(a.name), [`DELAY 0.1`, `ROW ${a.row}`, `SKELETON ${caseOf(spec.skeletons[a.skeleton]!.name)}`]);
    const order = a.frames.map((_, i) => i);
    if (r.chance(0.2)) order.reverse();
    for (const i of order) entry(`${caseOf(a.name)}_${i + 1}`, a.frames[i]!.map(([n, x, y]) => piece(caseOf(n), x, y)));
  }
  return lines.join(eol) + (r.chance(0.8) ? eol : '');
}

/** Each frame's net move per joint (0,0 left out): all a layout depends on. */
function nets(doc: AdlDocument) {
  const out: Record<string, Record<string, [number, number]>[]> = {};
  for (const a of doc.model.animations.values()) {
    out[a.name] = [];
    for (let n = 1; n <= a.frameCount; n++) {
      const net: Record<string, [number, number]> = {};
      for (const m of a.frames.get(n)?.moves ?? []) {
        const [x, y] = net[m.joint] ?? [0, 0];
        net[m.joint] = [x + m.dx, y + m.dy];
      }
      for (const k of Object.keys(net)) if (net[k]![0] === 0 && net[k]![1] === 0) delete net[k];
      out[a.name]!.push(net);
    }
  }
  return out;
}

/** What the game sees, minus positions: parts, skeletons, animations, frame moves, diagnostic codes. */
function summary(doc: AdlDocument) {
  const m = doc.model;
  return {
    parts: m.parts.map((p) => [p.name, p.anchorX, p.anchorY]),
    skeletons: Object.fromEntries([...m.skeletons.values()].map((s) => [s.name, s.joints.map((j) => [j.name, j.x, j.y])])),
    anims: [...m.animations.values()].map((a) => [a.name, a.delay, a.row, a.skeleton, a.frameCount]),
    frames: nets(doc),
    codes: doc.diagnostics.map((d) => d.code).sort(),
  };
}

function checked(r: EditResult) {
  if (!r.ok) throw new Error(r.reason);
  return r.changes;
}

const seeds = fc.integer({ min: 0, max: 2 ** 31 - 1 });

describe('edits on random files (property)', () => {
  it('the generator writes healthy files', () => {
    fc.assert(fc.property(seeds, (seed) => {
      const r = rng(seed);
      const doc = loadAdl(render(makeSpec(r), r));
      expect(doc.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
    }), { numRuns: 200 });
  });

  it('drags change exactly the targeted value and only text inside the targeted entry', () => {
    fc.assert(fc.property(seeds, (seed) => {
      const r = rng(seed);
      let text = render(makeSpec(r), r);
      for (let step = 0; step < 4; step++) {
        const doc = loadAdl(text);
        const want = summary(doc);
        const op = r.int(0, 2);
        let result: EditResult;
        let entrySpan: { from: number; to: number };
        let numbersOnly = true;
        if (op === 0) {
          const skel = r.pick([...doc.model.skeletons.values()]);
          const joint = r.pick(skel.joints).name;
          const [x, y] = [r.int(-60, 60), r.int(-60, 60)];
          result = setJointPosition(doc, skel.name, joint, x, y);
          const joints = want.skeletons[skel.name]!;
          const last = joints.map((j) => j[0]).lastIndexOf(joint);
          joints[last] = [joint, x, y];
          entrySpan = skel.entry.span;
        } else if (op === 1) {
          const anim = r.pick([...doc.model.animations.values()]);
          const n = r.int(1, anim.frameCount);
          const joint = r.chance(0.2) ? 'ALL' : r.pick(doc.model.skeletons.get(anim.skeleton!)!.joints).name;
          const [dx, dy] = r.chance(0.3) ? [0, 0] : [r.int(-4, 4), r.int(-4, 4)];
          result = setFrameMove(doc, anim.name, n, r.chance(0.5) ? joint.toLowerCase() : joint, dx, dy);
          const net = want.frames[anim.name]![n - 1]!;
          if (dx === 0 && dy === 0) delete net[joint];
          else net[joint] = [dx, dy];
          entrySpan = anim.frames.get(n)!.entry.span;
          numbersOnly = false;
        } else {
          const part = r.pick(doc.model.parts);
          const [x, y] = [r.int(-9, 40), r.int(-9, 40)];
          result = setPartAnchor(doc, part.name, x, y);
          want.parts[doc.model.parts.indexOf(part)] = [part.name, x, y];
          entrySpan = doc.model.table.get('BODYPARTS')!.entry.span;
        }
        const changes = checked(result);
        for (const c of changes) {
          expect(c.from).toBeGreaterThanOrEqual(entrySpan.from);
          expect(c.to).toBeLessThanOrEqual(entrySpan.to);
          if (numbersOnly) {
            // Only the number's own text (digits, or the escapes that spell them) is replaced.
            expect(text.slice(c.from, c.to)).toMatch(/^(-|\\u002d)?([0-9]|\\u003[0-9])+$/);
            expect(c.insert).toMatch(/^-?[0-9]+$/);
          }
        }
        const next = applyChanges(text, changes);
        expect(summary(loadAdl(next))).toEqual(want);
        text = next;
      }
    }), { numRuns: 300 });
  });

  it('frame commands renumber frames as intended and keep every frame\'s moves', () => {
    fc.assert(fc.property(seeds, (seed) => {
      const r = rng(seed);
      const text = render(makeSpec(r), r);
      const doc = loadAdl(text);
      const anim = r.pick([...doc.model.animations.values()]);
      const before = summary(doc);
      const list = before.frames[anim.name]!;
      const n = r.int(1, anim.frameCount);
      const op = r.int(0, 3);
      let result: EditResult;
      if (op === 0) {
        result = addFrameAfter(doc, anim.name, n - 1);
        list.splice(n - 1, 0, {});
      } else if (op === 1) {
        result = duplicateFrame(doc, anim.name, n);
        list.splice(n, 0, { ...list[n - 1] });
      } else if (op === 2) {
        result = deleteFrame(doc, anim.name, n);
        if (anim.frameCount === 1) {
          expect(result.ok).toBe(false);
          return;
        }
        list.splice(n - 1, 1);
      } else {
        const dir = r.pick([-1, 1] as const);
        result = moveFrame(doc, anim.name, n, dir);
        if (n + dir < 1 || n + dir > anim.frameCount) {
          expect(result.ok).toBe(false);
          return;
        }
        [list[n - 1], list[n + dir - 1]] = [list[n + dir - 1]!, list[n - 1]!];
      }
      const after = summary(loadAdl(applyChanges(text, checked(result))));
      expect(after.frames).toEqual(before.frames);
      expect(after.anims.map((a) => a[4])).toEqual(before.anims.map((a) => (a[0] === anim.name ? list.length : a[4])));
      expect([after.parts, after.skeletons, after.codes]).toEqual([before.parts, before.skeletons, before.codes]);
    }), { numRuns: 300 });
  });

  it('quick fixes undo an injected slip and give back the same model', () => {
    fc.assert(fc.property(seeds, (seed) => {
      const r = rng(seed);
      const text = render(makeSpec(r), r);
      const doc = loadAdl(text);
      const want = summary(doc);
      const pieces: { p: Piece; first: boolean }[] = [];
      const add = (ps: Piece[]) => ps.forEach((p, i) => pieces.push({ p, first: i === 0 }));
      add(doc.model.parts.map((p) => p.piece));
      for (const s of doc.model.skeletons.values()) if (s.used) add(s.joints.map((j) => j.piece));
      for (const a of doc.model.animations.values()) for (const f of a.frames.values()) add(f.moves.map((m) => m.piece));
      const { p, first } = r.pick(pieces);
      const kinds: DiagnosticCode[] = ['space-in-vector', 'tab-in-piece', 'piece-extra-text', 'empty-piece', 'reserved-key-case', 'frame-missing'];
      if (!first) kinds.push('space-after-semicolon');
      const code = r.pick(kinds);
      let slip: TextChange;
      if (code === 'space-in-vector') slip = { from: p.ySpan!.from, to: p.ySpan!.from, insert: ' ' };
      else if (code === 'tab-in-piece') slip = { from: p.nameSpan.to, to: p.inputSpan!.from, insert: '\t' };
      else if (code === 'piece-extra-text') slip = { from: p.ySpan!.to, to: p.ySpan!.to, insert: ' junk' };
      else if (code === 'empty-piece') slip = { from: p.span.to, to: p.span.to, insert: ';' };
      // An escaped space: a plain one at the start of a continuation line would be skipped.
      else if (code === 'space-after-semicolon') slip = { from: p.span.from, to: p.span.from, insert: '\\ ' };
      else if (code === 'reserved-key-case') slip = { ...doc.props.map.get('CONFIG')!.keySpan, insert: 'Config' };
      else {
        const anim = [...doc.model.animations.values()].find((a) => a.frameCount > 1);
        if (!anim) return;
        const n = r.int(1, anim.frameCount - 1);
        const e = anim.frames.get(n)!.entry;
        slip = { from: e.span.from, to: e.span.to, insert: '' };
        want.frames[anim.name]![n - 1] = {};
      }
      const broken = applyChanges(text, [slip]);
      const bdoc = loadAdl(broken);
      const d = bdoc.diagnostics.find((x) => x.code === code);
      expect(d, `${code} in ${JSON.stringify(broken)}`).toBeDefined();
      const fix = quickFixes(bdoc, d!)[0];
      expect(fix).toBeDefined();
      expect(summary(loadAdl(applyChanges(broken, fix!.changes)))).toEqual(want);
    }), { numRuns: 400 });
  });
});
