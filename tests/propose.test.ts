// "New character from images": the proposal built from file names and image sizes alone.
import { describe, expect, it } from 'vitest';
// From the core's public entry, as the app and the library use it.
import { composeFrame, loadAdl, partNameOf, proposeCharacter, type ImageFile, type RgbaImage } from '../src/adl/index.ts';

const BOB: ImageFile[] = [
  { path: 'bob_head.png', width: 8, height: 8 },
  { path: 'bob_torso.png', width: 10, height: 12 },
  { path: 'bob_arm_left.png', width: 3, height: 10 },
  { path: 'bob_arm_right.png', width: 3, height: 10 },
  { path: 'bob_leg_left.png', width: 4, height: 8 },
  { path: 'bob_leg_right.png', width: 5, height: 9 },
];

/** A solid image whose every pixel says which part it is (red channel = index + 1). */
function solid(w: number, h: number, id: number): RgbaImage {
  const data = new Uint8Array(w * h * 4);
  for (let i = 0; i < w * h; i++) data.set([id, 0, 0, 255], i * 4);
  return { width: w, height: h, data };
}

/** Composes the proposal's rest pose and counts each part's visible pixels. */
function visible(files: ImageFile[], text: string, names: string[]): Map<string, number> {
  const doc = loadAdl(text);
  const images = new Map(names.map((n, i) => [n, solid(files[i]!.width, files[i]!.height, i + 1)]));
  const frame = composeFrame(doc.model, { kind: 'animation', animation: 'ANIM_IDLE', frame: 1 }, images)!;
  const count = new Map<string, number>();
  for (let i = 0; i < frame.data.length; i += 4) {
    if (frame.data[i + 3] === 0) continue;
    const n = names[frame.data[i]! - 1]!;
    count.set(n, (count.get(n) ?? 0) + 1);
  }
  return count;
}

describe('the proposal from part images', () => {
  const p = proposeCharacter(BOB);
  const byName = new Map(p.parts.map((x) => [x.name, x]));
  it('takes SPRITESHEET and EXTENSION from the names, one part per image, and loads with no error', () => {
    expect(p.spritesheet).toBe('bob_');
    expect(p.extension).toBe('.png');
    expect([...byName.keys()].sort()).toEqual(['ARM_LEFT', 'ARM_RIGHT', 'HEAD', 'LEG_LEFT', 'LEG_RIGHT', 'TORSO']);
    const doc = loadAdl(p.text);
    expect(doc.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
    expect(doc.model.animations.has('ANIM_RUN')).toBe(true);
    expect(doc.model.animations.has('ANIM_IDLE')).toBe(true);
    expect(doc.model.parts.map((x) => x.file).sort()).toEqual(BOB.map((f) => f.path).sort());
    expect(p.notes).toEqual([]);
    expect(p.text).toContain('BODYPARTS=HEAD 4,4;\\\n          ');
  });
  it('anchors at the bottom centre, a head at its centre', () => {
    expect(byName.get('TORSO')).toMatchObject({ anchorX: 5, anchorY: 11 });
    expect(byName.get('LEG_RIGHT')).toMatchObject({ anchorX: 2, anchorY: 8 });
    expect(byName.get('HEAD')).toMatchObject({ anchorX: 4, anchorY: 4 });
  });
  // Image rows and columns in ADL space (y up) from a part's joint and anchor.
  const box = (n: string) => {
    const q = byName.get(n)!;
    return { left: q.x - q.anchorX, right: q.x - q.anchorX + q.width - 1, top: q.y + q.anchorY, bottom: q.y + q.anchorY - q.height + 1 };
  };
  it('stands the legs on the ground, the torso on them, the head on the torso, the arms at its sides', () => {
    expect(box('LEG_LEFT').bottom).toBe(0);
    expect(box('LEG_RIGHT').bottom).toBe(0);
    expect(box('LEG_LEFT').right).toBeLessThan(box('LEG_RIGHT').left);
    expect(box('TORSO').bottom).toBe(Math.max(box('LEG_LEFT').top, box('LEG_RIGHT').top) + 1);
    expect(box('HEAD').bottom).toBe(box('TORSO').top + 1);
    expect(box('ARM_LEFT').right).toBe(box('TORSO').left - 1);
    expect(box('ARM_RIGHT').left).toBe(box('TORSO').right + 1);
    expect(box('ARM_LEFT').top).toBeLessThanOrEqual(box('TORSO').top);
    expect(box('ARM_LEFT').top).toBeGreaterThan(box('TORSO').bottom);
  });
  it('fits CONFIG so every pixel of every part is drawn, and paints the back arm first', () => {
    const names = BOB.map((f) => p.parts.find((x) => x.path === f.path)!.name);
    const seen = visible(BOB, p.text, names);
    BOB.forEach((f, i) => expect(seen.get(names[i]!)).toBe(f.width * f.height));
    const order = p.parts.map((x) => x.name);
    expect(order.indexOf('HEAD')).toBeLessThan(order.indexOf('TORSO'));
    expect(order.at(-1)).toBe('ARM_LEFT');
    expect(p.text).toContain(`CONFIG=SIZE ${p.size.width},${p.size.height};ORIGINX ${p.originX}`);
  });
  it('sets unknown names side by side beside the body, all in view', () => {
    const files = [...BOB, { path: 'bob_tail.png', width: 6, height: 3 }, { path: 'bob_wing.png', width: 7, height: 5 }];
    const q = proposeCharacter(files);
    const names = files.map((f) => q.parts.find((x) => x.path === f.path)!.name);
    const seen = visible(files, q.text, names);
    files.forEach((f, i) => expect(seen.get(names[i]!)).toBe(f.width * f.height));
    const tail = q.parts.find((x) => x.name === 'TAIL')!;
    expect(tail.y - (tail.height - 1 - tail.anchorY)).toBe(0);
  });
  it('takes the majority extension, names the others, keeps the folder and TGA alike', () => {
    const q = proposeCharacter([
      { path: 'chars/bob/bob_head.tga', width: 4, height: 4 },
      { path: 'chars/bob/bob_torso.tga', width: 4, height: 6 },
      { path: 'chars/bob/bob_leg.png', width: 2, height: 3 },
    ]);
    expect(q.spritesheet).toBe('chars/bob/bob_');
    expect(q.extension).toBe('.tga');
    expect(q.notes.join('\n')).toContain('1 image with .png');
    expect(q.otherExtension).toEqual(['chars/bob/bob_leg.png']);
    expect(p.otherExtension).toEqual([]);
    expect(q.notes.join('\n')).toContain('chars/bob/bob_leg.png: the game opens chars/bob/bob_leg.tga');
    expect(loadAdl(q.text).diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
  });
  it('uses the names given (the dialog), says the file must match, and never repeats a name', () => {
    const q = proposeCharacter(BOB, new Map([['bob_head.png', 'noggin'], ['bob_torso.png', 'HEAD']]));
    const names = q.parts.map((x) => x.name).sort();
    expect(names).toContain('NOGGIN');
    expect(names).toContain('HEAD');
    expect(new Set(names).size).toBe(6);
    expect(q.notes.some((n) => n.includes('bob_noggin.png'))).toBe(true);
    expect(partNameOf('arm left!')).toBe('ARM_LEFT');
    expect(proposeCharacter([{ path: 'head.png', width: 2, height: 2 }]).parts[0]!.name).toBe('HEAD');
  });
});
