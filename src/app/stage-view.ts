// The stage panel: turns the model and UI state into a scene for the PixiJS renderer, and turns
// pointer, wheel and Space input into camera moves and the cursor position; presses and drags go,
// in frame space, to the interaction it is given (selection, drags). Its keys (Space held to pan,
// Escape) are commands of the one keymap (keyCommands); the views beside it read what it shows
// through StageShown, the test probe its figures through StageFigures.
import type { RgbaImage } from '../adl/index.ts';
import type { FrameLayout } from '../adl/index.ts';
import type { Studio } from '../editor/state.ts';
import { deviceBox, devicePixelStart, fitCamera, panBy, viewTransform, zoomAt, type Viewport } from '../stage/camera.ts';
import { cssPoint, cssToDevice, devicePoint, deviceToFrame, type DevicePoint, type FramePixel, type ViewTransform } from '../stage/coords.ts';
import { IDLE, panStep, pinchCamera, type PanEvent, type PanState } from '../stage/gestures.ts';
import type { StageRenderer, StageScene } from '../stage/renderer.ts';
import type { Command } from './commands.ts';
import { WorkerStageRenderer } from '../stage/worker-renderer.ts';
import { composeForDisplay, geometryOf, type FrameGeometryFull } from './frames.ts';
import { visibleImages } from './part-visibility.ts';
import { resolveView } from './view-choice.ts';
import type { Ui, UiState } from './ui.ts';

/** What was last drawn, for the test hook and for redrawing while the text cannot be built. */
export interface Drawn {
  readonly frame: RgbaImage;
  readonly display: RgbaImage;
  readonly layout: FrameLayout | null;
  readonly geometry: FrameGeometryFull;
  readonly transform: ViewTransform;
  /** The view is not what the text currently defines (shown from before the breaking edit). */
  readonly stale: boolean;
  readonly viewport: Viewport;
  readonly textVersion: number;
}

/** What the stage shows, for the views beside it (joint labels, the stage banner). */
export interface StageShown {
  /** The last frame drawn; null while nothing could be. */
  readonly drawn: Drawn | null;
  /** The text defines a frame too large to recompose on every keystroke. */
  readonly tooLarge: boolean;
}

/** How the stage draws, for the test probe and benchmarks. */
export interface StageFigures {
  /** Where it is drawn: by a worker, or on the page's thread (where a worker cannot); null before start. */
  readonly drawnBy: 'worker' | 'page' | null;
  /** Scenes posted to the worker whose picture is not on the canvas yet (0 on the page). */
  readonly pending: number;
  /** Scenes in the worker not rendered yet (0 on the page). */
  readonly queued: number;
  /** From a scene posted to the worker to its picture on the canvas, in ms (the last 256). */
  readonly lags: readonly number[];
  readonly draws: number;
  /** Draws that rendered (a draw whose picture is unchanged renders nothing). */
  readonly renders: number;
  /** performance.now() of the first and the last draw (its picture on the canvas). */
  readonly firstDrawAt: number;
  readonly lastDrawAt: number;
}

/** A pointer on the stage, in the spaces an interaction works in. */
export interface StagePointer {
  /** Device pixels from the canvas's top-left corner (handles are hit in device pixels). */
  at: DevicePoint;
  /** What is drawn under it, null while nothing is: the frame pixel, and the layout and placement of the frame. */
  frame: { pixel: FramePixel; layout: FrameLayout | null; transform: ViewTransform } | null;
  button: number;
  keys: { ctrl: boolean; meta: boolean; alt: boolean; shift: boolean };
}

/** Editing on the stage (editing/direct-manipulation.ts): it sees primary-button input the pan gesture leaves alone. */
export interface StageInteraction {
  /** A press; true when it is taken (the pointer is then captured until release). */
  down(p: StagePointer): boolean;
  move(p: StagePointer): void;
  up(p: StagePointer): void;
  /** The pointer or the focus was taken away. */
  cancel(): void;
}

/** The renderer on the page's own thread, loaded only where the worker cannot draw. */
async function pageRenderer(vp: Viewport): Promise<StageRenderer> {
  const { StageRenderer } = await import('../stage/renderer.ts');
  return StageRenderer.create(vp.width / vp.dpr, vp.height / vp.dpr, vp.dpr);
}

/** Frames above this many pixels (2048 × 2048) are not recomposed live. */
export const MAX_LIVE_PIXELS = 2048 * 2048;

export class StageView {
  private renderer: StageRenderer | WorkerStageRenderer | null = null;
  /** Draws and renders of a renderer given up (the worker, when it stopped). */
  private counted = { draws: 0, renders: 0 };
  private viewport: Viewport = { width: 1, height: 1, dpr: 1 };
  private pan: PanState = IDLE;
  private panStart: UiState['camera'] | null = null;
  /** Touch points on the stage by pointer id, and the pinch two of them make. */
  private touches = new Map<number, DevicePoint>();
  private pinch: { ids: [number, number]; from: [DevicePoint, DevicePoint]; camera: UiState['camera'] } | null = null;
  private drawn: Drawn | null = null;
  private tooLarge = false;
  /** Ms timestamps (performance.now) of the first and the last draw, for benchmarks. */
  private firstDrawAt = 0;
  private lastDrawAt = 0;

  constructor(
    private readonly host: HTMLElement,
    private readonly canvasHost: HTMLElement,
    private readonly ui: Ui,
    private readonly studio: () => Studio,
    private readonly interaction: StageInteraction,
    private readonly onTap: () => void,
  ) {}

  async start(): Promise<void> {
    this.measure();
    const vp = this.viewport;
    this.renderer = (await WorkerStageRenderer.create(vp.width / vp.dpr, vp.height / vp.dpr, vp.dpr, {
      drawn: (at) => this.drawnAt(at),
      failed: (reason) => void this.workerFailed(reason),
    })) ?? await pageRenderer(vp);
    this.mount(this.renderer.canvas);
    this.measure();
    new ResizeObserver(() => this.onResize()).observe(this.canvasHost);
    addEventListener('resize', () => this.onResize());
    this.listenHost();
  }

  /** What it shows now. */
  shown(): StageShown {
    return { drawn: this.drawn, tooLarge: this.tooLarge };
  }

  /** How it draws now. */
  figures(): StageFigures {
    const r = this.renderer;
    const worker = r instanceof WorkerStageRenderer ? r : null;
    return {
      drawnBy: r ? (worker ? 'worker' : 'page') : null,
      pending: worker?.pending ?? 0, queued: worker?.queued ?? 0, lags: worker?.lags ?? [],
      draws: this.counted.draws + (r?.draws ?? 0), renders: this.counted.renders + (r?.renders ?? 0),
      firstDrawAt: this.firstDrawAt, lastDrawAt: this.lastDrawAt,
    };
  }

  /**
   * The stage's keys, for the keymap: Space held on the stage pans with the pointer (a tap plays
   * or pauses), Escape ends a pan and clears the selection (a drag under way takes it first).
   */
  keyCommands(): Command[] {
    return [
      {
        // Listed with the gestures (Space+drag) and as Play / Pause, what its tap does.
        id: 'stage-space', label: 'Pan while held', keys: [' '], scope: 'stage', keyText: [],
        when: (place) => place.onStage,
        run: () => void this.step({ type: 'spaceDown' }),
        release: () => void this.step({ type: 'spaceUp' }),
      },
      {
        id: 'stage-escape', label: 'Cancel a drag, or clear the selection', keys: ['Escape'], scope: 'stage',
        run: () => {
          this.step({ type: 'escape' });
          if (this.ui.get().selectedPart) this.ui.set({ selectedPart: null });
        },
      },
    ];
  }

  private mount(canvas: HTMLCanvasElement) {
    canvas.setAttribute('aria-hidden', 'true');
    this.canvasHost.append(canvas);
    this.listenCanvas(canvas);
  }

  private drawnAt(at: number) {
    this.lastDrawAt = at;
    if (!this.firstDrawAt) this.firstDrawAt = at;
  }

  /** The worker stopped: the stage goes on drawing on the page, on a new canvas. */
  private async workerFailed(reason: string) {
    const old = this.renderer;
    if (!(old instanceof WorkerStageRenderer)) return;
    this.renderer = null;
    this.counted = { draws: this.counted.draws + old.draws, renders: this.counted.renders + old.renders };
    old.destroy();
    console.warn(`The stage's worker stopped (${reason}); the stage now draws on the page.`);
    this.measure();
    const next = await pageRenderer(this.viewport);
    old.canvas.remove();
    this.renderer = next;
    this.mount(next.canvas);
    this.measure();
    this.render();
  }

  private measure(): boolean {
    const dpr = window.devicePixelRatio || 1;
    const r = this.canvasHost.getBoundingClientRect();
    // Put the canvas on a whole device pixel at a position layout holds exactly; otherwise the
    // compositor shifts it by a fraction of a pixel and blurs every edge.
    const x = devicePixelStart(r.left, dpr), y = devicePixelStart(r.top, dpr);
    const canvas = this.renderer?.canvas;
    if (canvas) {
      canvas.style.left = `${x - r.left}px`;
      canvas.style.top = `${y - r.top}px`;
    }
    const box = deviceBox(r.right - x, r.bottom - y, dpr);
    const changed = box.width !== this.viewport.width || box.height !== this.viewport.height || dpr !== this.viewport.dpr;
    this.viewport = { width: box.width, height: box.height, dpr };
    return changed;
  }

  private onResize() {
    if (!this.renderer || !this.measure()) return;
    const vp = this.viewport;
    this.renderer.resize(vp.width / vp.dpr, vp.height / vp.dpr, vp.dpr);
    this.refit();
    this.render();
  }

  /** Fit the frame if the user has not zoomed or panned yet. */
  refit(force = false): void {
    const s = this.ui.get();
    const g = geometryOf(this.studio().doc.model);
    if (!g || (!s.autoFit && !force)) return;
    this.ui.set({ camera: fitCamera(this.viewport, g), autoFit: true });
  }

  fit(): void {
    this.refit(true);
  }

  /** Zoom to a level about the stage centre (buttons, keys, the Zoom control). */
  zoomTo(level: number, at?: { x: number; y: number }): void {
    const p = at ?? devicePoint(this.viewport.width / 2, this.viewport.height / 2);
    const camera = zoomAt(this.ui.get().camera, level, devicePoint(p.x, p.y), this.viewport);
    this.ui.set({ camera, autoFit: false });
  }

  /** Draws the current state; called synchronously after every change that affects the stage. */
  render(): void {
    const r = this.renderer;
    if (!r) return;
    const studio = this.studio();
    const s = this.ui.get();
    const model = studio.doc.model;
    const res = resolveView(model, s.picked);
    const geometry = geometryOf(model);
    let composed = null;
    this.tooLarge = geometry !== null && geometry.frameWidth * geometry.frameHeight > MAX_LIVE_PIXELS;
    if (res.view && geometry && !this.tooLarge) {
      composed = composeForDisplay(model, res.view, visibleImages(studio.partImages, s),
        { checker: s.checker, headroom: s.frameBox, cell: Math.max(1, Math.round(12 / s.camera.level)) },
        { flip: s.flip, count: res.count, onion: s.onion ? { range: s.onionRange, opacity: s.onionOpacity, loop: s.loop } : null, extras: studio.assets.preview });
    }
    if (composed && geometry) {
      const transform = viewTransform(s.camera, this.viewport, geometry, s.flip);
      this.drawn = { ...composed, geometry, transform, stale: false, viewport: this.viewport, textVersion: studio.version };
    } else if (this.drawn) {
      // Keep showing the last frame that could be built, placed by the current camera.
      const g = this.drawn.geometry;
      this.drawn = { ...this.drawn, transform: viewTransform(s.camera, this.viewport, g, this.drawn.transform.flip), stale: true, textVersion: studio.version };
    } else {
      r.clear();
      if (!(r instanceof WorkerStageRenderer)) this.lastDrawAt = performance.now();
      return;
    }
    const d = this.drawn;
    r.draw(this.sceneOf(d, s, studio.refused));
    // A worker's picture is on the canvas later: it reports it (drawnAt).
    if (!(r instanceof WorkerStageRenderer)) this.drawnAt(performance.now());
  }

  private sceneOf(d: Drawn, s: UiState, refused: boolean): StageScene {
    let selectionBox: StageScene['selectionBox'] = null;
    const j = s.selectedPart ? d.layout?.joints.find((k) => k.part?.name === s.selectedPart) : undefined;
    const img = j?.part ? this.studio().partImages.get(j.part.name) : undefined;
    if (j && img) selectionBox = { left: j.left, top: j.top, width: img.width, height: img.height };
    return {
      display: d.display, transform: d.transform, geometry: d.geometry, layout: d.layout,
      overlays: { frameBox: s.frameBox, origin: s.origin, joints: s.joints, grid: s.grid },
      selectedPart: s.selectedPart, selectionBox, refused,
    };
  }

  private devicePos(e: PointerEvent | WheelEvent, canvas: HTMLCanvasElement) {
    const r = canvas.getBoundingClientRect();
    return cssToDevice(cssPoint(e.clientX - r.left, e.clientY - r.top), this.viewport.dpr);
  }

  /** The pointer event as the interaction sees it. */
  private pointer(e: PointerEvent, at: DevicePoint): StagePointer {
    const d = this.drawn;
    return {
      at, button: e.button, keys: { ctrl: e.ctrlKey, meta: e.metaKey, alt: e.altKey, shift: e.shiftKey },
      frame: d ? { pixel: deviceToFrame(at, d.transform), layout: d.layout, transform: d.transform } : null,
    };
  }

  private step(e: PanEvent) {
    const out = panStep(this.pan, e);
    this.pan = out.state;
    this.host.classList.toggle('panning', out.state.kind === 'panning');
    this.host.classList.toggle('pan-ready', out.state.kind === 'spaceHeld');
    if (out.began) this.panStart = this.ui.get().camera;
    if (out.pan && this.panStart) this.ui.set({ camera: panBy(this.panStart, out.pan.dx, out.pan.dy), autoFit: false });
    if (out.restore && this.panStart) this.ui.set({ camera: this.panStart });
    if (out.tap) this.onTap();
    return out;
  }

  private listenCanvas(canvas: HTMLCanvasElement) {
    canvas.addEventListener('pointerdown', (e) => {
      this.host.focus({ preventScroll: true });
      const at = this.devicePos(e, canvas);
      if (e.pointerType === 'touch' && this.touchDown(e, at, canvas)) return;
      const out = this.step({ type: 'down', button: e.button, at });
      if (out.began) {
        canvas.setPointerCapture(e.pointerId);
        e.preventDefault();
      } else if (this.pan.kind !== 'panning' && this.interaction.down(this.pointer(e, at))) {
        canvas.setPointerCapture(e.pointerId);
        e.preventDefault();
      }
    });
    canvas.addEventListener('pointermove', (e) => {
      const at = this.devicePos(e, canvas);
      if (this.touches.has(e.pointerId)) this.touches.set(e.pointerId, at);
      if (this.pinch?.ids.includes(e.pointerId)) {
        this.pinchMove();
        return;
      }
      this.step({ type: 'move', at });
      if (this.pan.kind !== 'panning') this.interaction.move(this.pointer(e, at));
      if (this.drawn) this.ui.set({ pointer: deviceToFrame(at, this.drawn.transform) });
    });
    canvas.addEventListener('pointerup', (e) => {
      if (this.touchUp(e)) return;
      this.step({ type: 'up' });
      this.interaction.up(this.pointer(e, this.devicePos(e, canvas)));
    });
    canvas.addEventListener('pointercancel', (e) => {
      this.touchUp(e);
      this.interaction.cancel();
    });
    // A long press (touch, pen) or a right click opens no menu over the stage.
    canvas.addEventListener('contextmenu', (e) => e.preventDefault());
    canvas.addEventListener('lostpointercapture', () => this.interaction.cancel());
    canvas.addEventListener('pointerleave', () => {
      if (this.pan.kind !== 'panning') this.ui.set({ pointer: null });
    });
    canvas.addEventListener('auxclick', (e) => e.preventDefault());
    canvas.addEventListener('wheel', (e) => {
      e.preventDefault();
      if (!this.drawn) return;
      const steps = Math.sign(e.deltaY);
      if (steps !== 0) this.zoomTo(this.ui.get().camera.level - steps, this.devicePos(e, canvas));
    }, { passive: false });
  }

  /** A finger down: a second one starts a pinch (zoom and pan), ending any edit the first began. */
  private touchDown(e: PointerEvent, at: DevicePoint, canvas: HTMLCanvasElement): boolean {
    this.touches.set(e.pointerId, at);
    if (this.touches.size !== 2 || this.pinch) return this.pinch !== null;
    this.interaction.cancel();
    const [a, b] = [...this.touches.entries()] as [[number, DevicePoint], [number, DevicePoint]];
    this.pinch = { ids: [a[0], b[0]], from: [a[1], b[1]], camera: this.ui.get().camera };
    canvas.setPointerCapture(e.pointerId);
    e.preventDefault();
    return true;
  }

  private pinchMove() {
    const p = this.pinch!;
    const a = this.touches.get(p.ids[0]), b = this.touches.get(p.ids[1]);
    if (!a || !b) return;
    this.ui.set({ camera: pinchCamera(p.camera, p.from, [a, b], this.viewport), autoFit: false });
  }

  /** A finger up: true when it was part of a pinch (its release edits nothing). */
  private touchUp(e: PointerEvent): boolean {
    if (!this.touches.delete(e.pointerId)) return false;
    const inPinch = this.pinch?.ids.includes(e.pointerId) ?? false;
    if (inPinch && this.touches.size < 2) this.pinch = null;
    return inPinch || this.touches.size > 0 && this.pinch !== null;
  }

  private listenHost() {
    this.host.addEventListener('blur', () => {
      this.interaction.cancel();
      if (this.pan.kind === 'spaceHeld') this.pan = IDLE;
    });
  }
}
