import { describe, expect, it } from 'vitest';
import { blendOnto } from '../src/adl/index.ts';
import { blankImage } from '../src/adl/index.ts';
import {
  cssPoint, cssToDevice, devicePoint, deviceToFrame, framePixel, frameToAdl, frameToDevice,
  insideFrame, type ViewTransform,
} from '../src/stage/coords.ts';
import { deviceBox, devicePixelStart, deviceZoom, fitLevel, panBy, viewTransform, zoomAt } from '../src/stage/camera.ts';
import { frameAt, stepFrame } from '../src/stage/playback.ts';
import { BACKDROP, displayImage, ghost, isHeadroom, makeBackdrop, mirror } from '../src/stage/composite.ts';
import { IDLE, panStep } from '../src/stage/gestures.ts';

const g = { frameWidth: 56, frameHeight: 56, originX: 28 };

describe('coordinate spaces', () => {
  it('ADL offsets are origin-relative with y up; frame pixels are y down', () => {
    expect(frameToAdl(framePixel(28, 55), g)).toEqual({ x: 0, y: 0 });
    expect(frameToAdl(framePixel(27, 64), { frameWidth: 80, frameHeight: 72, originX: 29 })).toEqual({ x: -2, y: 7 });
    expect(frameToAdl(framePixel(30, 0), g)).toEqual({ x: 2, y: 55 });
  });
  it('maps CSS to device pixels by the device pixel ratio', () => {
    expect(cssToDevice(cssPoint(10, 4), 1.5)).toEqual({ x: 15, y: 6 });
  });
  it('maps device pixels to frame pixels and back, with and without flip', () => {
    const t: ViewTransform = { zoom: 3, offsetX: 100, offsetY: 50, flip: false, originX: 28 };
    expect(frameToDevice(framePixel(0, 0), t)).toEqual({ x: 100, y: 50 });
    expect(deviceToFrame(devicePoint(100 + 3 * 5 + 2, 50 + 3 * 7), t)).toEqual({ col: 5, row: 7 });
    const f = { ...t, flip: true };
    // The origin column stays in place; its neighbours swap sides.
    expect(frameToDevice(framePixel(28, 0), f)).toEqual(frameToDevice(framePixel(28, 0), t));
    expect(frameToDevice(framePixel(29, 0), f)).toEqual(frameToDevice(framePixel(27, 0), t));
    for (const col of [0, 13, 28, 55]) {
      const d = frameToDevice(framePixel(col, 9), f);
      expect(deviceToFrame(devicePoint(d.x + 1, d.y + 1), f)).toEqual({ col, row: 9 });
    }
  });
  it('knows the inside of a frame', () => {
    expect(insideFrame(framePixel(55, 55), g)).toBe(true);
    expect(insideFrame(framePixel(56, 0), g)).toBe(false);
    expect(insideFrame(framePixel(0, -1), g)).toBe(false);
  });
});

describe('camera', () => {
  it('zooms in whole device pixels at any device pixel ratio', () => {
    for (const dpr of [1, 1.25, 1.5, 2]) {
      for (let level = 1; level <= 12; level++) {
        const z = deviceZoom(level, dpr);
        expect(Number.isInteger(z)).toBe(true);
        expect(z).toBeGreaterThanOrEqual(1);
        expect(Math.abs(z - level * dpr)).toBeLessThanOrEqual(0.5);
      }
    }
    expect(deviceZoom(3, 1.25)).toBe(4);
    expect(deviceZoom(99, 1)).toBe(12);
  });
  it('places the frame on whole device pixels, centred', () => {
    const vp = { width: 801, height: 600, dpr: 1.25 };
    for (let level = 1; level <= 12; level++) {
      const t = viewTransform({ level, panX: 0, panY: 0 }, vp, g, false);
      expect(Number.isInteger(t.offsetX) && Number.isInteger(t.offsetY)).toBe(true);
      expect(Math.abs(t.offsetX + (g.frameWidth * t.zoom) / 2 - vp.width / 2)).toBeLessThanOrEqual(1);
    }
  });
  it('fits the largest level that leaves a margin', () => {
    expect(fitLevel({ width: 600, height: 500, dpr: 1 }, g)).toBe(8);
    expect(fitLevel({ width: 30, height: 30, dpr: 1 }, g)).toBe(1);
    expect(fitLevel({ width: 900, height: 750, dpr: 1.5 }, g)).toBe(8);
  });
  it('zooms about the pointer: the frame pixel under it stays under it', () => {
    const vp = { width: 800, height: 600, dpr: 1 };
    const cam = { level: 4, panX: 13, panY: -7 };
    const at = devicePoint(500, 220);
    const before = deviceToFrame(at, viewTransform(cam, vp, g, false));
    const next = zoomAt(cam, 9, at, vp);
    expect(next.level).toBe(9);
    expect(deviceToFrame(at, viewTransform(next, vp, g, false))).toEqual(before);
  });
  it('pans by whole device pixels', () => {
    expect(panBy({ level: 2, panX: 0, panY: 0 }, 3.4, -2.6)).toEqual({ level: 2, panX: 3, panY: -3 });
  });
  it('sizes the canvas so its CSS size maps to exactly its device size, in lengths layout can hold', () => {
    for (const dpr of [1, 1.25, 1.5, 1.75, 2, 1.1]) {
      for (const css of [640.7, 480.2, 533, 101.9]) {
        const b = deviceBox(css, css, dpr);
        expect(Number.isInteger(b.width)).toBe(true);
        expect(b.width).toBeLessThanOrEqual(css * dpr + 1e-9);
        expect(b.width).toBeGreaterThan(css * dpr - 260);
        expect(b.cssWidth * dpr).toBeCloseTo(b.width, 9);
        // A multiple of 1/64 CSS px.
        expect(Math.abs(b.cssWidth * 64 - Math.round(b.cssWidth * 64))).toBeLessThan(1e-6);
      }
    }
    expect(deviceBox(640.7, 480.2, 1).width).toBe(640);
    expect(devicePixelStart(479.59375, 1)).toBe(480);
    expect(devicePixelStart(479.59375, 1.25)).toBe(480);
    expect(devicePixelStart(93, 1.25)).toBe(96);
    expect(devicePixelStart(93, 1.5)).toBe(94);
    for (const dpr of [1, 1.25, 1.5, 1.75, 2, 1.1]) {
      for (const at of [0, 93, 479.59375, 17.3]) {
        const c = devicePixelStart(at, dpr);
        expect(c).toBeGreaterThanOrEqual(at - 1e-9);
        expect(Math.abs(c * dpr - Math.round(c * dpr))).toBeLessThan(1e-6);
        expect(Number.isInteger(c * 64)).toBe(true);
      }
    }
    expect(deviceBox(640.7, 480.2, 1.25).width).toBe(800);
    expect(deviceBox(640.7, 480.2, 1.5).width).toBe(960);
  });
});

describe('playback', () => {
  const run = { startedAt: 1000, startFrame: 1 };
  it('holds each frame for DELAY seconds and cycles 1..count', () => {
    expect(frameAt(run, 1000, 0.1, 1, 4, true).frame).toBe(1);
    expect(frameAt(run, 1099, 0.1, 1, 4, true).frame).toBe(1);
    expect(frameAt(run, 1100, 0.1, 1, 4, true).frame).toBe(2);
    expect(frameAt(run, 1400, 0.1, 1, 4, true).frame).toBe(1);
    expect(frameAt(run, 2000, 0.1, 1, 4, true).frame).toBe(3);
  });
  it('holds a frame at least 1/16 s, as the game clamps DELAY', () => {
    expect(frameAt(run, 1062, 0.01, 1, 8, true).frame).toBe(1);
    expect(frameAt(run, 1063, 0.01, 1, 8, true).frame).toBe(2);
    expect(frameAt(run, 1063, -1, 1, 8, true).frame).toBe(2);
    expect(frameAt(run, 1063, null, 1, 8, true).frame).toBe(2);
  });
  it('scales time by the speed factor', () => {
    expect(frameAt(run, 1100, 0.1, 2, 4, true).frame).toBe(3);
    expect(frameAt(run, 1199, 0.1, 0.5, 4, true).frame).toBe(1);
    expect(frameAt(run, 1200, 0.1, 0.5, 4, true).frame).toBe(2);
  });
  it('starts from the frame shown and stops on the last one without loop', () => {
    expect(frameAt({ startedAt: 0, startFrame: 3 }, 100, 0.1, 1, 4, true).frame).toBe(4);
    expect(frameAt({ startedAt: 0, startFrame: 3 }, 200, 0.1, 1, 4, true).frame).toBe(1);
    expect(frameAt({ startedAt: 0, startFrame: 3 }, 200, 0.1, 1, 4, false)).toEqual({ frame: 4, ended: true });
    expect(frameAt({ startedAt: 0, startFrame: 3 }, 150, 0.1, 1, 4, false)).toEqual({ frame: 4, ended: false });
  });
  it('steps frames with wrap-around', () => {
    expect(stepFrame(1, -1, 4)).toBe(4);
    expect(stepFrame(4, 1, 4)).toBe(1);
    expect(stepFrame(2, 1, 4)).toBe(3);
  });
});

describe('compositing for display', () => {
  it('tells the headroom from the SIZE area', () => {
    expect(isHeadroom(20, 15, 56)).toBe(true);
    expect(isHeadroom(20, 16, 56)).toBe(false);
    expect(isHeadroom(15, 40, 56)).toBe(true);
    // SIZE 24,40 in a 56-pixel-wide frame: columns 16..39 are the SIZE area.
    expect(isHeadroom(16, 40, 56)).toBe(false);
    expect(isHeadroom(39, 40, 56)).toBe(false);
    expect(isHeadroom(40, 40, 56)).toBe(true);
  });
  it('makes an opaque backdrop', () => {
    const b = makeBackdrop(56, 56, { checker: true, headroom: true, cell: 4 });
    for (let i = 3; i < b.data.length; i += 4) expect(b.data[i]).toBe(255);
    const plain = makeBackdrop(4, 4, { checker: false, headroom: false, cell: 4 });
    expect([...plain.data.subarray(0, 3)]).toEqual([...BACKDROP.plain]);
  });
  it('blends the frame onto the backdrop with the game\'s SourceOver, so the result is opaque', () => {
    const frame = blankImage(2, 1);
    frame.data.set([200, 100, 50, 255, 255, 255, 255, 96]);
    const backdrop = makeBackdrop(2, 1, { checker: false, headroom: false, cell: 4 });
    const out = displayImage(frame, backdrop);
    expect([...out.data.subarray(0, 4)]).toEqual([200, 100, 50, 255]);
    const expected = { width: 2, height: 1, data: backdrop.data.slice() };
    blendOnto(expected, frame, 0, 0);
    expect(out.data).toEqual(expected.data);
    expect(out.data[7]).toBe(255);
  });
  it('draws ghosts under the frame, tinted and faded', () => {
    const frame = blankImage(1, 1);
    frame.data.set([100, 100, 100, 200]);
    const gh = ghost(frame, [255, 0, 0], 0.5);
    expect([...gh.data]).toEqual([177, 50, 50, 100]);
    expect([...ghost(blankImage(1, 1), [255, 0, 0], 1).data]).toEqual([0, 0, 0, 0]);
  });
  it('mirrors left to right', () => {
    const img = blankImage(3, 1);
    img.data.set([1, 0, 0, 255, 2, 0, 0, 255, 3, 0, 0, 255]);
    expect([...mirror(img).data].filter((_, i) => i % 4 === 0)).toEqual([3, 2, 1]);
  });
});

describe('pan gesture', () => {
  const at = (x: number, y: number) => devicePoint(x, y);
  it('pans by middle drag, measured from where the drag began', () => {
    let s = panStep(IDLE, { type: 'down', button: 1, at: at(10, 10) });
    expect(s.began).toBe(true);
    s = panStep(s.state, { type: 'move', at: at(14.5, 7.5) });
    expect(s.pan).toEqual({ dx: 4.5, dy: -2.5 });
    s = panStep(s.state, { type: 'move', at: at(20, 30) });
    expect(s.pan).toEqual({ dx: 10, dy: 20 });
    expect(panStep(s.state, { type: 'up' }).state).toEqual(IDLE);
  });
  it('pans by left drag only while Space is held; a Space press without a drag is a tap', () => {
    expect(panStep(IDLE, { type: 'down', button: 0, at: at(0, 0) }).began).toBeUndefined();
    let s = panStep(IDLE, { type: 'spaceDown' });
    s = panStep(s.state, { type: 'down', button: 0, at: at(0, 0) });
    expect(s.began).toBe(true);
    s = panStep(s.state, { type: 'move', at: at(5, 0) });
    s = panStep(s.state, { type: 'up' });
    expect(s.state.kind).toBe('spaceHeld');
    expect(panStep(s.state, { type: 'spaceUp' }).tap).toBe(false);
    const tap = panStep(panStep(IDLE, { type: 'spaceDown' }).state, { type: 'spaceUp' });
    expect(tap).toEqual({ state: IDLE, tap: true });
  });
  it('Escape during a drag asks to restore the camera', () => {
    const s = panStep(panStep(IDLE, { type: 'down', button: 1, at: at(0, 0) }).state, { type: 'escape' });
    expect(s).toEqual({ state: IDLE, restore: true });
  });
});
