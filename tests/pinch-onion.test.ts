import { describe, expect, it } from 'vitest';
import { blankImage } from '../src/adl/index.ts';
import { devicePoint } from '../src/stage/coords.ts';
import { outlineGhost, silhouette } from '../src/stage/composite.ts';
import { pinchCamera } from '../src/stage/gestures.ts';

const vp = { width: 800, height: 600, dpr: 1 };
const p = (x: number, y: number) => devicePoint(x, y);

describe('pinch', () => {
  it('zooms by how far the fingers spread, keeping the point between them in place', () => {
    const start = { level: 4, panX: 0, panY: 0 };
    const c = pinchCamera(start, [p(380, 300), p(420, 300)], [p(360, 300), p(440, 300)], vp);
    expect(c.level).toBe(8);
    // The midpoint (400, 300) is the viewport centre, which stays put.
    expect([c.panX, c.panY]).toEqual([0, 0]);
  });
  it('pans by how far the midpoint moved, at the same zoom', () => {
    const start = { level: 3, panX: 10, panY: -4 };
    const c = pinchCamera(start, [p(100, 100), p(200, 100)], [p(130, 80), p(230, 80)], vp);
    expect(c).toEqual({ level: 3, panX: 40, panY: -24 });
  });
  it('stays within the zoom levels', () => {
    expect(pinchCamera({ level: 10, panX: 0, panY: 0 }, [p(390, 300), p(410, 300)], [p(200, 300), p(600, 300)], vp).level).toBe(12);
    expect(pinchCamera({ level: 2, panX: 0, panY: 0 }, [p(200, 300), p(600, 300)], [p(399, 300), p(401, 300)], vp).level).toBe(1);
  });
});

describe('onion ghosts', () => {
  /** A 3 × 3 opaque square in a 5 × 5 image. */
  function square() {
    const img = blankImage(5, 5);
    for (let r = 1; r <= 3; r++) for (let c = 1; c <= 3; c++) img.data.set([100, 100, 100, 255], (r * 5 + c) * 4);
    return img;
  }
  it('a filled ghost is the silhouette in the flat tint, faded', () => {
    const g = silhouette(square(), [255, 0, 0], 0.5);
    expect([...g.data.subarray((2 * 5 + 2) * 4, (2 * 5 + 2) * 4 + 4)]).toEqual([255, 0, 0, 128]);
    expect(g.data[3]).toBe(0);
  });
  it('an outline ghost marks only the edge pixels, at twice the opacity', () => {
    const g = outlineGhost(square(), [0, 0, 255], 0.4);
    const alpha = (c: number, r: number) => g.data[(r * 5 + c) * 4 + 3];
    expect(alpha(1, 1)).toBe(204);
    expect(alpha(2, 1)).toBe(204);
    expect(alpha(2, 2)).toBe(0);
    expect(alpha(0, 0)).toBe(0);
    expect([...g.data.subarray((1 * 5 + 2) * 4, (1 * 5 + 2) * 4 + 3)]).toEqual([0, 0, 255]);
  });
});
