// The PixiJS stage: one nearest-neighbour sprite showing the CPU-composited frame, and overlays
// drawn in device pixels. Rendering happens on demand, never on a free-running ticker.
import 'pixi.js/unsafe-eval';
import { autoDetectRenderer, BufferImageSource, Container, Graphics, Sprite, Texture, type Renderer } from 'pixi.js';
import type { RgbaImage } from '../adl/image.ts';
import type { FrameLayout } from '../adl/layout.ts';
import { displayColumn, framePixel, frameToDevice, type FrameGeometry, type ViewTransform } from './coords.ts';

export interface Overlays {
  frameBox: boolean;
  origin: boolean;
  joints: boolean;
  grid: boolean;
}

export interface StageScene {
  /** Opaque, frame-sized, already mirrored when the transform flips. */
  display: RgbaImage;
  transform: ViewTransform;
  geometry: FrameGeometry & { sizeW: number; sizeH: number };
  overlays: Overlays;
  layout: FrameLayout | null;
  selectedPart: string | null;
  /** The selected part's image box in frame pixels (unflipped). */
  selectionBox: { left: number; top: number; width: number; height: number } | null;
  /** The game would refuse the text: the frame border turns red. */
  refused: boolean;
}

export const STAGE_BACKGROUND = 0x111319;
const BORDER = 0x4a5366, BORDER_REFUSED = 0xe5534b, ACCENT = 0xffcf6e, JOINT = 0x9ece6a, JOINT_EMPTY = 0x8a93a8;

/** The smallest grid cell (device pixels) at which the pixel grid is drawn. */
export const GRID_MIN_ZOOM = 6;

export class StageRenderer {
  private readonly root = new Container();
  private readonly sprite = new Sprite();
  private readonly lines = new Graphics();
  private source: BufferImageSource | null = null;
  private dpr = 1;
  /** Counts draws; the test hook and benchmarks watch it. */
  draws = 0;

  private constructor(readonly renderer: Renderer) {
    this.root.addChild(this.sprite, this.lines);
  }

  static async create(width: number, height: number, dpr: number): Promise<StageRenderer> {
    const renderer = await autoDetectRenderer({
      preference: 'webgl',
      width, height, resolution: dpr, autoDensity: true,
      antialias: false, roundPixels: true, background: STAGE_BACKGROUND,
      // Keep the last frame readable (screenshots, toDataURL) between on-demand renders.
      preserveDrawingBuffer: true,
    });
    const stage = new StageRenderer(renderer);
    stage.dpr = dpr;
    stage.root.scale.set(1 / dpr);
    return stage;
  }

  get canvas(): HTMLCanvasElement {
    return this.renderer.canvas as HTMLCanvasElement;
  }

  /** CSS size chosen so that css × dpr is a whole number of device pixels. */
  resize(cssWidth: number, cssHeight: number, dpr: number): void {
    this.dpr = dpr;
    this.root.scale.set(1 / dpr);
    this.renderer.resize(cssWidth, cssHeight, dpr);
  }

  /** Draws nothing but the background (no frame can be built and none was built before). */
  clear(): void {
    this.sprite.visible = false;
    this.lines.clear();
    this.renderer.render(this.root);
    this.draws++;
  }

  draw(scene: StageScene): void {
    this.upload(scene.display);
    const t = scene.transform, g = scene.geometry;
    // The display image is already mirrored: its left edge is the displayed column of the
    // frame's rightmost pixel when flipped.
    const leftCol = t.flip ? displayColumn(g.frameWidth - 1, t) : 0;
    this.sprite.visible = true;
    this.sprite.position.set(t.offsetX + leftCol * t.zoom, t.offsetY);
    this.sprite.scale.set(t.zoom);
    this.drawOverlays(scene, leftCol);
    this.renderer.render(this.root);
    this.draws++;
  }

  private upload(img: RgbaImage) {
    const s = this.source;
    if (s && s.width === img.width && s.height === img.height) {
      s.resource = img.data;
      s.update();
      return;
    }
    s?.destroy();
    const source = new BufferImageSource({
      resource: img.data, width: img.width, height: img.height,
      format: 'rgba8unorm', scaleMode: 'nearest', resolution: 1, alphaMode: 'no-premultiply-alpha',
    });
    this.source = source;
    this.sprite.texture = new Texture({ source });
  }

  private drawOverlays(scene: StageScene, leftCol: number) {
    const { transform: t, geometry: g, overlays: o } = scene;
    const z = t.zoom, gl = this.lines;
    gl.clear();
    const x0 = t.offsetX + leftCol * z, y0 = t.offsetY, w = g.frameWidth * z, h = g.frameHeight * z;
    if (o.grid && z >= GRID_MIN_ZOOM) {
      for (let c = 1; c < g.frameWidth; c++) gl.rect(x0 + c * z, y0, 1, h);
      for (let r = 1; r < g.frameHeight; r++) gl.rect(x0, y0 + r * z, w, 1);
      gl.fill({ color: 0xffffff, alpha: 0.07 });
    }
    if (o.frameBox) {
      // A ring just outside the frame, so it never covers a frame pixel.
      ring(gl, x0 - 1, y0 - 1, w + 2, h + 2);
      gl.fill({ color: scene.refused ? BORDER_REFUSED : BORDER });
      // Ticks outside the frame where the headroom meets the SIZE area.
      const tick = Math.max(4, Math.min(10, z * 2));
      for (const col of [16, g.frameWidth - 16]) {
        const x = t.offsetX + (t.flip ? displayColumn(col, t) + 1 : col) * z;
        gl.rect(x, y0 - 1 - tick, 1, tick);
      }
      for (const side of [x0 - 1 - tick, x0 + w + 1]) gl.rect(side, y0 + 16 * z, tick, 1);
      gl.fill({ color: scene.refused ? BORDER_REFUSED : 0x7a86a0 });
    }
    if (o.origin) {
      const p = frameToDevice(framePixel(g.originX, g.frameHeight - 1), t);
      const cx = p.x + z / 2, by = y0 + h + 3, s = Math.max(4, Math.min(9, z));
      gl.poly([cx, by, cx - s, by + s, cx + s, by + s]).fill({ color: ACCENT });
      if (z >= 4) {
        ring(gl, p.x, p.y, z, z);
        gl.fill({ color: ACCENT, alpha: 0.9 });
      }
    }
    if (o.joints && scene.layout) {
      const r = Math.max(2, Math.min(5, Math.floor(z / 2)));
      for (const j of scene.layout.joints) {
        const p = frameToDevice(framePixel(j.col, j.row), t);
        const cx = Math.floor(p.x + z / 2), cy = Math.floor(p.y + z / 2);
        const selected = j.part !== null && j.part.name === scene.selectedPart;
        gl.rect(cx - r - 1, cy - r - 1, 2 * r + 3, 2 * r + 3).fill({ color: 0x0b0d12, alpha: 0.85 });
        gl.rect(cx - r, cy - r, 2 * r + 1, 2 * r + 1).fill({ color: selected ? ACCENT : j.part ? JOINT : JOINT_EMPTY });
      }
    }
    if (scene.selectionBox) {
      // The selected part's image box, in frame pixels; mirrored columns swap its edges.
      const b = scene.selectionBox;
      const a = frameToDevice(framePixel(b.left, b.top), t);
      const c = frameToDevice(framePixel(b.left + b.width - 1, b.top), t);
      ring(gl, Math.min(a.x, c.x) - 1, a.y - 1, b.width * z + 2, b.height * z + 2);
      gl.fill({ color: ACCENT, alpha: 0.9 });
    }
  }

  destroy(): void {
    this.renderer.destroy({ removeView: true });
  }
}

/** A one-device-pixel rectangle outline as four filled strips (crisp, unlike a stroke). */
function ring(gl: Graphics, x: number, y: number, w: number, h: number) {
  gl.rect(x, y, w, 1).rect(x, y + h - 1, w, 1).rect(x, y + 1, 1, h - 2).rect(x + w - 1, y + 1, 1, h - 2);
}
