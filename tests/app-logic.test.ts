// App logic that needs no browser: view selection, the command registry, the UI store, what the
// stage composes for display, and which asset paths the demo loader will fetch.
import { readFileSync } from 'node:fs';
import { describe, expect, it, vi } from 'vitest';
import { composeFrame, decodeImage, loadAdl, type RgbaImage } from '../src/adl/index.ts';
import { registerActions } from '../src/app/actions.ts';
import { Commands } from '../src/app/commands.ts';
import { composeForDisplay, geometryOf } from '../src/app/frames.ts';
import { defaultView, resolveView, sameViews, viewOptions } from '../src/app/view-choice.ts';
import { createStore } from '../src/app/store.ts';
import { createUi } from '../src/app/ui.ts';
import { isSafeAssetPath } from '../src/io/demo.ts';
import { NEW_TEMPLATE } from '../src/io/templates.ts';

const PUBLIC = new URL('../public/', import.meta.url);
const DEMO = readFileSync(new URL('demo/kit.properties', PUBLIC), 'utf8');
const doc = loadAdl(DEMO);
const images = new Map<string, RgbaImage>();
for (const p of doc.model.parts) {
  const r = decodeImage(new Uint8Array(readFileSync(new URL(p.file, PUBLIC))), p.file);
  if (r.ok) images.set(p.name, r.image);
}

describe('the demo and the template', () => {
  it('the demo loads with no error, every part has its image, and it has idle, walk and run', () => {
    expect(doc.diagnostics.filter((d) => d.severity !== 'info')).toEqual([]);
    expect(images.size).toBe(doc.model.parts.length);
    expect([...doc.model.animations.keys()]).toEqual(['ANIM_IDLE', 'ANIM_WALK', 'ANIM_RUN']);
    // Some translucent pixels, to exercise the game's blending.
    const alphas = new Set([...images.values()].flatMap((img) => Array.from(img.data.filter((_, i) => i % 4 === 3))));
    expect([...alphas].some((a) => a > 0 && a < 255)).toBe(true);
  });
  it('the New template loads with no error', () => {
    expect(loadAdl(NEW_TEMPLATE).refused).toBe(false);
  });
});

describe('view selection', () => {
  it('lists each animation, then each skeleton\'s rest pose', () => {
    expect(viewOptions(doc.model).map((o) => o.label)).toEqual(['ANIM_IDLE', 'ANIM_WALK', 'ANIM_RUN', 'Rest pose: SKELETON_STAND']);
  });
  it('tells when a text keeps the same list of views, without building it', () => {
    const opts = viewOptions(doc.model);
    expect(sameViews(loadAdl(DEMO.replace('HEAD 0,17', 'HEAD 1,17')).model, opts)).toBe(true);
    expect(sameViews(loadAdl(DEMO.replace(/ANIM_RUN/g, 'ANIM_DASH')).model, opts)).toBe(false);
    expect(sameViews(loadAdl(DEMO.replace(/SKELETON_STAND/g, 'SKELETON_REST')).model, opts)).toBe(false);
    expect(sameViews(loadAdl(DEMO + '\nSKELETON_B=HEAD 0,1\n').model, opts)).toBe(false);
    expect(sameViews(loadAdl(DEMO + '\nANIM_X=DELAY 1;ROW 9;SKELETON SKELETON_STAND\nANIM_X_1=\n').model, opts)).toBe(false);
    expect(sameViews(doc.model, [])).toBe(false);
    expect(sameViews(loadAdl('').model, [])).toBe(true);
  });
  it('opens on the running character', () => {
    expect(defaultView(doc.model)).toEqual({ kind: 'animation', animation: 'ANIM_RUN', frame: 1 });
  });
  it('keeps a pick by name, clamps its frame, and resolves to nothing while the text lacks it', () => {
    expect(resolveView(doc.model, { kind: 'animation', animation: 'ANIM_RUN', frame: 9 }).view).toEqual({ kind: 'animation', animation: 'ANIM_RUN', frame: 4 });
    const gone = resolveView(loadAdl(DEMO.replace(/ANIM_RUN/g, 'ANIM_DASH')).model, { kind: 'animation', animation: 'ANIM_RUN', frame: 2 });
    expect(gone).toMatchObject({ view: null, count: 0, title: 'ANIM_RUN' });
    expect(resolveView(doc.model, { kind: 'skeleton', skeleton: 'SKELETON_STAND' })).toMatchObject({ count: 1 });
  });
});

describe('commands', () => {
  it('find a key only in its scope', () => {
    const c = new Commands();
    const run = vi.fn();
    c.register({ id: 'a', label: 'A', keys: [' '], scope: 'stage', run }, { id: 'b', label: 'B', keys: ['.'], run });
    const press = (key: string) => ({ key, code: '', ctrlKey: false, metaKey: false, altKey: false, shiftKey: false, repeat: false, defaultPrevented: false });
    const place = (inStage: boolean) => ({ inStage, onStage: inStage, inText: false, inField: false, inDialog: false });
    expect(c.forKey(press(' '), place(false))).toBeNull();
    expect(c.forKey(press(' '), place(true))?.id).toBe('a');
    expect(c.forKey(press('.'), place(false))?.id).toBe('b');
    expect(c.run('b')).toBe(true);
    expect(() => c.run('nope')).toThrow();
  });
  it('play, step and speed act on the UI state', () => {
    const ui = createUi();
    ui.set({ picked: { kind: 'animation', animation: 'ANIM_WALK', frame: 8 }, playing: false });
    let now = 1000;
    const commands = new Commands();
    registerActions(commands, {
      ui, resolved: () => resolveView(doc.model, ui.get().picked), zoomTo: () => {}, fit: () => {}, newFile: () => {}, openDemo: () => {}, now: () => now,
    });
    commands.run('next-frame');
    expect(ui.get().picked).toEqual({ kind: 'animation', animation: 'ANIM_WALK', frame: 1 });
    commands.run('prev-frame');
    expect(ui.get().picked).toMatchObject({ frame: 8 });
    commands.run('play-pause');
    expect(ui.get()).toMatchObject({ playing: true, run: { startedAt: 1000, startFrame: 8 } });
    now = 1500;
    commands.run('speed-2');
    expect(ui.get()).toMatchObject({ speed: 2, run: { startedAt: 1500 } });
    commands.run('play-pause');
    expect(ui.get().playing).toBe(false);
    commands.run('toggle-onion');
    expect(ui.get().onion).toBe(true);
  });
});

describe('the UI store', () => {
  it('notifies only on real changes', () => {
    const s = createStore({ a: 1, b: 'x' });
    const seen: number[] = [];
    s.subscribe((now, before) => seen.push(now.a - before.a));
    s.set({ a: 1 });
    s.set({ a: 3 });
    s.set((v) => ({ a: v.a + 1 }));
    expect(seen).toEqual([2, 1]);
  });
});

describe('what the stage composes', () => {
  const run2 = { kind: 'animation' as const, animation: 'ANIM_RUN', frame: 2 };
  const plain = { checker: false, headroom: false, cell: 1 };
  it('keeps the game\'s frame as composed, and an opaque display image', () => {
    const c = composeForDisplay(doc.model, run2, images, plain, { flip: false, onion: null, count: 4 })!;
    expect(c.frame).toEqual(composeFrame(doc.model, run2, images));
    for (let i = 3; i < c.display.data.length; i += 4) expect(c.display.data[i]).toBe(255);
    expect(geometryOf(doc.model)).toEqual({ frameWidth: 56, frameHeight: 56, originX: 28, sizeW: 24, sizeH: 40 });
  });
  it('mirrors the display for flip, leaving the frame alone', () => {
    const a = composeForDisplay(doc.model, run2, images, plain, { flip: false, onion: null, count: 4 })!;
    const b = composeForDisplay(doc.model, run2, images, plain, { flip: true, onion: null, count: 4 })!;
    expect(b.frame).toEqual(a.frame);
    const w = a.display.width;
    for (const [col, row] of [[0, 0], [30, 40], [55, 50]]) {
      const i = (row! * w + col!) * 4, j = (row! * w + (w - 1 - col!)) * 4;
      expect(Array.from(b.display.data.slice(j, j + 4))).toEqual(Array.from(a.display.data.slice(i, i + 4)));
    }
  });
  it('ghosts neighbouring frames under the frame only with onion skin on, wrapping with loop', () => {
    const base = composeForDisplay(doc.model, run2, images, plain, { flip: false, onion: null, count: 4 })!;
    const onion = composeForDisplay(doc.model, run2, images, plain, { flip: false, onion: { range: 1, opacity: 0.5, loop: true }, count: 4 })!;
    expect(onion.display).not.toEqual(base.display);
    const first = { ...run2, frame: 1 };
    const noLoop = composeForDisplay(doc.model, first, images, plain, { flip: false, onion: { range: 1, opacity: 0.5, loop: false }, count: 4 })!;
    const loop = composeForDisplay(doc.model, first, images, plain, { flip: false, onion: { range: 1, opacity: 0.5, loop: true }, count: 4 })!;
    expect(loop.display).not.toEqual(noLoop.display);
  });
});

describe('asset paths', () => {
  it('fetches only plain relative paths', () => {
    expect(isSafeAssetPath('demo/kit/kit_head.tga')).toBe(true);
    for (const bad of ['', '/etc/passwd', '../x.tga', 'https://evil/x.tga', '//evil/x', 'a\\b', 'a?b', 'a#b']) expect(isSafeAssetPath(bad), bad).toBe(false);
  });
});
