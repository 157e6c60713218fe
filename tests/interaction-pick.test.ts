// Picking on stage: by pixels (the topmost non-transparent part, in the layout the frame is
// composed from), through the view transform (flipped too), with joint handles on top.
import { describe, expect, it } from 'vitest';
import { blankImage, composeFrame, layoutFrame, loadAdl, type RgbaImage } from '../src/adl/index.ts';
import { devicePoint, deviceToFrame, framePixel, frameToDevice, type ViewTransform } from '../src/stage/coords.ts';
import { jointHandle, onHandle, partPixelAt, pickJoint } from '../src/stage/interaction/index.ts';

// Two 4×4 parts: BACK is solid; FRONT (painted on top: it is listed first) is a ring, hollow inside.
const TEXT = [
  'SPRITESHEET=t_', 'EXTENSION=.tga', 'CONFIG=SIZE 8,8;ORIGINX 20', 'BODYPARTS=FRONT 0,0;BACK 0,0',
  'SKELETON_S=FRONT 0,7;BACK 1,6', 'ANIM_A=DELAY 1;ROW 1;SKELETON SKELETON_S', 'ANIM_A_1=',
].join('\n');

function solid(w: number, h: number, hollow = false): RgbaImage {
  const img = blankImage(w, h);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      if (hollow && x > 0 && y > 0 && x < w - 1 && y < h - 1) continue;
      img.data.set([200, 100, 50, 255], (y * w + x) * 4);
    }
  }
  return img;
}

const images = new Map([['FRONT', solid(4, 4, true)], ['BACK', solid(4, 4)]]);
const model = loadAdl(TEXT).model;
const view = { kind: 'animation', animation: 'ANIM_A', frame: 1 } as const;
const layout = layoutFrame(model, view)!;
const T: ViewTransform = { zoom: 5, offsetX: 50, offsetY: 30, flip: false, originX: 20 };

describe('picking', () => {
  it('finds the topmost part with a non-transparent pixel, not the topmost box', () => {
    const front = layout.joints.find((j) => j.joint === 'FRONT')!;
    // FRONT's ring pixel, then inside the ring (FRONT is transparent there): BACK shows through.
    expect(partPixelAt(layout, images, framePixel(front.left, front.top))?.joint).toBe('FRONT');
    expect(partPixelAt(layout, images, framePixel(front.left + 1, front.top + 1))?.joint).toBe('BACK');
    // Every pixel agrees with the composed frame: something picked exactly where it is not transparent.
    const frame = composeFrame(model, view, images)!;
    for (let row = 0; row < frame.height; row++) {
      for (let col = 0; col < frame.width; col++) {
        const opaque = frame.data[(row * frame.width + col) * 4 + 3]! > 0;
        expect(partPixelAt(layout, images, framePixel(col, row)) !== null).toBe(opaque);
      }
    }
    expect(partPixelAt(layout, images, framePixel(-1, 0))).toBeNull();
  });

  it('maps the pointer through the view transform, flipped too', () => {
    const front = layout.joints.find((j) => j.joint === 'FRONT')!;
    for (const flip of [false, true]) {
      const t = { ...T, flip };
      const d = frameToDevice(framePixel(front.left, front.top), t);
      const at = devicePoint(d.x + 2, d.y + 2);
      expect(pickJoint(layout, images, t, at, deviceToFrame(at, t), { selected: null, handles: false })).toBe('FRONT');
    }
  });

  it('grabs a joint by its handle when it is drawn: the selected one, or all with the Joints overlay', () => {
    const back = layout.joints.find((j) => j.joint === 'BACK')!;
    const h = jointHandle(back.col, back.row, T);
    const at = devicePoint(h.cx + h.k, h.cy - h.k);
    expect(onHandle(h, at)).toBe(true);
    expect(onHandle(h, devicePoint(h.cx + h.k + 2, h.cy))).toBe(false);
    // The handle lies over FRONT's ring; without a handle drawn, the pixel decides.
    const p = deviceToFrame(at, T);
    expect(pickJoint(layout, images, T, at, p, { selected: 'BACK', handles: false })).toBe('BACK');
    expect(pickJoint(layout, images, T, at, p, { selected: null, handles: true })).toBe('BACK');
    expect(pickJoint(layout, images, T, at, p, { selected: null, handles: false })).toBe(partPixelAt(layout, images, p)?.joint ?? null);
  });
});
