// The PixiJS stage: one nearest-neighbour sprite showing the CPU-composited frame, and overlays
// drawn in device pixels. Rendering happens on demand, never on a free-running ticker.
import 'pixi.js/unsafe-eval';
import {
  autoDetectRenderer, BufferImageSource, Container, isWebGLSupported, RendererType, Sprite, Texture, WebGLRenderer, type AutoDetectOptions, type Renderer,
} from 'pixi.js';
import type { RgbaImage } from '../adl/index.ts';
import { displayColumn, framePixel, frameToDevice, type FrameGeometry, type ViewTransform } from './coords.ts';
import { jointHandle } from './interaction/handle.ts';

export interface Overlays {
  frameBox: boolean;
  origin: boolean;
  joints: boolean;
  grid: boolean;
}

/** What the overlays read of a frame's layout. */
export interface SceneLayout {
  joints: readonly { joint: string; col: number; row: number; part: { readonly name: string } | null }[];
}

export interface StageScene {
  /** Opaque, frame-sized, already mirrored when the transform flips. */
  display: RgbaImage;
  transform: ViewTransform;
  geometry: FrameGeometry & { sizeW: number; sizeH: number };
  overlays: Overlays;
  /** The joints' places, for the handles (a FrameLayout will do; the worker is sent only these fields). */
  layout: SceneLayout | null;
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

/**
 * A WebGL renderer where WebGL works, else PixiJS's 2D canvas (not WebGPU: asking for an adapter
 * where there is none logs a warning, and a browser without WebGL rarely has one). WebGL is
 * imported with this module, not on demand as autoDetectRenderer would: the stage's first frame
 * waited for that chunk, and in the worker for the chunks it loads in turn.
 */
async function webglFirst(options: Partial<AutoDetectOptions>): Promise<Renderer> {
  if (!isWebGLSupported(options.failIfMajorPerformanceCaveat)) return autoDetectRenderer({ ...options, preference: ['webgl', 'canvas'] });
  const renderer = new WebGLRenderer();
  await renderer.init(options);
  return renderer;
}

/**
 * WebGL on a worker's canvas, or an error at once. A canvas handed over by the page takes one
 * getContext call: PixiJS would ask it for 'webgl' after a refused 'webgl2' (Firefox then throws
 * "Cannot update created context to different thread"), and without WebGL it would fall back to a
 * 2D canvas. So the version is found on a canvas of our own, and the one context PixiJS gets is ours.
 */
export async function workerWebgl(canvas: OffscreenCanvas, options: Partial<AutoDetectOptions>): Promise<Renderer> {
  const attributes: WebGLContextAttributes = {
    alpha: false, premultipliedAlpha: true, antialias: false, stencil: true,
    preserveDrawingBuffer: options.preserveDrawingBuffer ?? false, powerPreference: 'default',
  };
  const version = webglVersion(attributes);
  if (!version) throw new Error('no WebGL in the stage worker');
  const context = canvas.getContext(version, attributes) as WebGL2RenderingContext | WebGLRenderingContext | null;
  if (!context) throw new Error(`the stage worker's canvas has no ${version} context`);
  const renderer = new WebGLRenderer();
  await renderer.init({ ...options, canvas, context: context as WebGL2RenderingContext });
  return renderer;
}

/** Which WebGL a worker has, asked of a throwaway canvas (never the page's). */
function webglVersion(attributes: WebGLContextAttributes): 'webgl2' | 'webgl' | null {
  if (typeof OffscreenCanvas !== 'function') return null;
  for (const version of ['webgl2', 'webgl'] as const) {
    try {
      const gl = new OffscreenCanvas(1, 1).getContext(version, attributes) as WebGLRenderingContext | null;
      if (!gl) continue;
      gl.getExtension('WEBGL_lose_context')?.loseContext();
      return version;
    } catch {
      // A browser that throws instead of returning null: try the next one.
    }
  }
  return null;
}

export class StageRenderer {
  private readonly root = new Container();
  private readonly sprite = new Sprite();
  private readonly lines = new RectLayer();
  private source: BufferImageSource | null = null;
  private dpr = 1;
  /** Counts draws (the stage brought up to date); the test hook and benchmarks watch it. */
  draws = 0;
  /** Counts the draws that rendered: a draw whose picture would not change renders nothing. */
  renders = 0;
  /** What the canvas shows now: the scene's image and a key of everything else drawn. */
  private shown: { display: RgbaImage; key: string } | null = null;

  private constructor(readonly renderer: Renderer) {
    this.root.addChild(this.sprite, this.lines.container);
  }

  /** With `canvas` (a worker's OffscreenCanvas), draws there; its page canvas is sized by the page. */
  static async create(width: number, height: number, dpr: number, canvas?: OffscreenCanvas): Promise<StageRenderer> {
    const options: Partial<AutoDetectOptions> = {
      width, height, resolution: dpr, autoDensity: !canvas,
      antialias: false, roundPixels: true, background: STAGE_BACKGROUND,
      // No preserved buffer: the compositor swaps instead of copying the canvas every frame.
      preserveDrawingBuffer: false,
      // The stage handles pointer input itself; PixiJS's own hit testing of the overlay sprites
      // on every pointer move cost several milliseconds per move while dragging.
      eventFeatures: { move: false, globalMove: false, click: false, wheel: false },
    };
    const renderer = canvas ? await workerWebgl(canvas, options) : await webglFirst(options);
    fewBatchTextures(renderer);
    const stage = new StageRenderer(renderer);
    // A restored context starts blank: the next draw must render.
    onContextChange(renderer, () => { stage.shown = null; });
    stage.dpr = dpr;
    stage.root.scale.set(1 / dpr);
    return stage;
  }

  get canvas(): HTMLCanvasElement {
    return this.renderer.canvas as HTMLCanvasElement;
  }

  /** CSS size chosen so that css × dpr is a whole number of device pixels. */
  resize(cssWidth: number, cssHeight: number, dpr: number): void {
    this.shown = null;
    this.dpr = dpr;
    this.root.scale.set(1 / dpr);
    this.renderer.resize(cssWidth, cssHeight, dpr);
  }

  /** Draws nothing but the background (no frame can be built and none was built before). */
  clear(): void {
    this.shown = null;
    this.sprite.visible = false;
    this.lines.clear();
    this.renderer.render(this.root);
    this.draws++;
    this.renders++;
  }

  draw(scene: StageScene): void {
    // Typing elsewhere in a big file rarely changes the frame on stage: then the canvas already
    // shows it, and a software GL is spared the render and the compositor its read-back.
    const key = sceneKey(scene, this.renderer.width, this.renderer.height, this.dpr);
    const shown = this.shown;
    this.draws++;
    if (shown && shown.key === key && sameImage(shown.display, scene.display)) return;
    this.shown = { display: scene.display, key };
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
    this.renders++;
  }

  private upload(img: RgbaImage) {
    const s = this.source;
    // PixiJS's 2D canvas (the page's fallback without WebGL) keeps its copy of a source's pixels
    // until the source is replaced: updated in place, the stage kept its first picture.
    if (s && s.width === img.width && s.height === img.height && this.renderer.type !== RendererType.CANVAS) {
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
    const z = t.zoom, r = this.lines;
    r.begin();
    const x0 = t.offsetX + leftCol * z, y0 = t.offsetY, w = g.frameWidth * z, h = g.frameHeight * z;
    if (o.grid && z >= GRID_MIN_ZOOM) {
      for (let c = 1; c < g.frameWidth; c++) r.rect(x0 + c * z, y0, 1, h, 0xffffff, 0.07);
      for (let k = 1; k < g.frameHeight; k++) r.rect(x0, y0 + k * z, w, 1, 0xffffff, 0.07);
    }
    if (o.frameBox) {
      const colour = scene.refused ? BORDER_REFUSED : BORDER;
      // A ring just outside the frame, so it never covers a frame pixel.
      r.ring(x0 - 1, y0 - 1, w + 2, h + 2, colour, 1);
      // Ticks outside the frame where the headroom meets the SIZE area.
      const tick = Math.max(4, Math.min(10, z * 2)), tickColour = scene.refused ? BORDER_REFUSED : 0x7a86a0;
      for (const col of [16, g.frameWidth - 16]) {
        const x = t.offsetX + (t.flip ? displayColumn(col, t) + 1 : col) * z;
        r.rect(x, y0 - 1 - tick, 1, tick, tickColour, 1);
      }
      for (const side of [x0 - 1 - tick, x0 + w + 1]) r.rect(side, y0 + 16 * z, tick, 1, tickColour, 1);
    }
    if (o.origin) {
      const p = frameToDevice(framePixel(g.originX, g.frameHeight - 1), t);
      // A small stepped arrow under the origin column, pointing up at it.
      const cx = p.x + Math.floor(z / 2), by = y0 + h + 3, s = Math.max(3, Math.min(8, z));
      for (let i = 0; i < s; i++) r.rect(cx - i, by + i, 2 * i + 1, 1, ACCENT, 1);
      if (z >= 4) r.ring(p.x, p.y, z, z, ACCENT, 0.9);
    }
    if (scene.layout && (o.joints || scene.selectedPart)) {
      for (const j of scene.layout.joints) {
        // Without the Joints overlay, only the selected joint is marked: its handle.
        if (!o.joints && j.joint !== scene.selectedPart) continue;
        // The same box a press grabs (interaction/handle.ts).
        const { cx, cy, k } = jointHandle(j.col, j.row, t);
        const selected = j.joint === scene.selectedPart;
        r.rect(cx - k - 1, cy - k - 1, 2 * k + 3, 2 * k + 3, 0x0b0d12, 0.85);
        r.rect(cx - k, cy - k, 2 * k + 1, 2 * k + 1, selected ? ACCENT : j.part ? JOINT : JOINT_EMPTY, 1);
      }
    }
    if (scene.selectionBox) {
      // The selected part's image box, in frame pixels; mirrored columns swap its edges.
      const b = scene.selectionBox;
      const a = frameToDevice(framePixel(b.left, b.top), t);
      const c = frameToDevice(framePixel(b.left + b.width - 1, b.top), t);
      r.ring(Math.min(a.x, c.x) - 1, a.y - 1, b.width * z + 2, b.height * z + 2, ACCENT, 0.9);
    }
    r.end();
  }

  destroy(): void {
    this.renderer.destroy({ removeView: true });
  }
}

/** Everything a draw puts on the canvas besides the frame image, as a string. */
function sceneKey(scene: StageScene, width: number, height: number, dpr: number): string {
  const t = scene.transform, g = scene.geometry, o = scene.overlays;
  const joints = scene.layout && (o.joints || scene.selectedPart) ? scene.layout.joints.map((j) => `${j.joint}:${j.col},${j.row}:${j.part ? 1 : 0}`).join(';') : '';
  const b = scene.selectionBox;
  return [
    width, height, dpr, t.offsetX, t.offsetY, t.zoom, t.flip, t.originX, g.frameWidth, g.frameHeight, g.originX,
    o.frameBox, o.origin, o.joints, o.grid, scene.refused, scene.selectedPart ?? '',
    b ? `${b.left},${b.top},${b.width},${b.height}` : '', joints,
  ].join('|');
}

/** Whether two images have the same size and bytes. */
function sameImage(a: RgbaImage, b: RgbaImage): boolean {
  if (a === b) return true;
  if (a.width !== b.width || a.height !== b.height || a.data.length !== b.data.length) return false;
  // Compared four bytes at a time where the buffers allow it.
  if (a.data.byteOffset % 4 === 0 && b.data.byteOffset % 4 === 0 && a.data.length % 4 === 0) {
    const x = new Uint32Array(a.data.buffer, a.data.byteOffset, a.data.length / 4);
    const y = new Uint32Array(b.data.buffer, b.data.byteOffset, b.data.length / 4);
    for (let i = 0; i < x.length; i++) if (x[i] !== y[i]) return false;
    return true;
  }
  for (let i = 0; i < a.data.length; i++) if (a.data[i] !== b.data[i]) return false;
  return true;
}

/**
 * The stage draws two textures (the frame and the overlays' white). PixiJS's batch shader
 * otherwise chooses among 16 per pixel, which a software GL (SwiftShader, no GPU) pays for on
 * every pixel: at 2 the stage's GPU time per draw fell by three quarters (e2e/bench/drag.bench.ts).
 * Set before the first render, which builds the batcher; again after a lost context is restored.
 */
function fewBatchTextures(renderer: Renderer): void {
  const r = renderer as unknown as { limits?: { maxBatchableTextures?: number } };
  const apply = () => {
    if (r.limits && typeof r.limits.maxBatchableTextures === 'number') r.limits.maxBatchableTextures = Math.min(2, r.limits.maxBatchableTextures);
  };
  apply();
  onContextChange(renderer, apply);
}

/** Calls `fn` after each (re)created GL context, once the renderer's own systems have seen it. */
function onContextChange(renderer: Renderer, fn: () => void): void {
  (renderer as unknown as { runners?: { contextChange?: { add(item: object): void } } }).runners?.contextChange?.add({ contextChange: fn });
}

/**
 * Overlays are axis-aligned rectangles in device pixels, drawn as tinted white sprites: crisp,
 * batched, and without PixiJS's Graphics (and its tessellator) in the start-up bundle.
 */
class RectLayer {
  readonly container = new Container();
  private used = 0;

  begin(): void {
    this.used = 0;
  }

  rect(x: number, y: number, w: number, h: number, tint: number, alpha: number): void {
    if (w <= 0 || h <= 0) return;
    let s = this.container.children[this.used] as Sprite | undefined;
    if (!s) {
      s = new Sprite(Texture.WHITE);
      this.container.addChild(s);
    }
    this.used++;
    s.visible = true;
    s.position.set(x, y);
    s.setSize(w, h);
    s.tint = tint;
    s.alpha = alpha;
  }

  /** A one-device-pixel outline as four strips (crisp, unlike a stroke). */
  ring(x: number, y: number, w: number, h: number, tint: number, alpha: number): void {
    this.rect(x, y, w, 1, tint, alpha);
    this.rect(x, y + h - 1, w, 1, tint, alpha);
    this.rect(x, y + 1, 1, h - 2, tint, alpha);
    this.rect(x + w - 1, y + 1, 1, h - 2, tint, alpha);
  }

  /** Hides the sprites this frame did not use. */
  end(): void {
    const kids = this.container.children;
    for (let i = this.used; i < kids.length; i++) kids[i]!.visible = false;
  }

  clear(): void {
    this.begin();
    this.end();
  }
}
