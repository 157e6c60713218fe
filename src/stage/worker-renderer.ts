// The page's side of the stage worker (stage-worker.ts): the canvas element stays in the page
// (input, layout), the worker draws into it. The same surface as StageRenderer, except that a
// draw finishes later: `drawn` is called when the picture is on the canvas.
import { Backlog } from './backlog.ts';
import type { StageScene } from './renderer.ts';
import type { FromWorker, ToWorker } from './stage-worker.ts';

/** A worker that has not started in this long, or has not rendered a scene in this long, has stalled. */
export const WORKER_START_MS = 10000;
export const WORKER_ANSWER_MS = 10000;

type Scene = { type: 'draw'; scene: StageScene } | { type: 'clear' };

export interface WorkerEvents {
  /** A posted scene is on the canvas (when it went there, on the page's performance.now() clock). */
  drawn(at: number): void;
  /** The worker stopped (it threw, or its GL could not start again): draw elsewhere. */
  failed(reason: string): void;
}

export class WorkerStageRenderer {
  /** Draws and renders the worker has finished. */
  draws = 0;
  renders = 0;
  /** From a scene posted to its picture on the canvas, in ms: the last 256. */
  readonly lags: number[] = [];
  private seq = 0;
  private done = 0;
  private readonly posted = new Map<number, number>();
  /** When a scene was asked for, kept with it while the backlog holds it. */
  private readonly backlog = new Backlog<{ m: Scene; at: number }>();
  private watchdog: ReturnType<typeof setTimeout> | undefined;

  private constructor(readonly canvas: HTMLCanvasElement, private readonly worker: Worker, private readonly events: WorkerEvents) {
    worker.addEventListener('message', (e: MessageEvent<FromWorker>) => {
      const m = e.data;
      if (m.type === 'failed') events.failed(m.message);
      if (m.type === 'took') this.took();
      if (m.type !== 'done') return;
      // When the worker put it on the canvas, not when the page (busy with its own frame) heard it.
      const now = m.at - performance.timeOrigin;
      this.draws = m.draws;
      this.renders = m.renders;
      this.done = m.seq;
      const at = this.posted.get(m.seq);
      this.posted.delete(m.seq);
      if (at !== undefined) {
        this.lags.push(now - at);
        if (this.lags.length > 256) this.lags.shift();
      }
      events.drawn(now);
    });
    worker.addEventListener('error', (e) => {
      // Handled here (the page takes over and says so): not also an uncaught error on the page.
      e.preventDefault();
      events.failed(e.message || 'the stage worker stopped');
    });
  }

  /** Null where a worker cannot draw on a page canvas (no OffscreenCanvas, no module workers, no WebGL there). */
  static async create(width: number, height: number, dpr: number, events: WorkerEvents): Promise<WorkerStageRenderer | null> {
    if (typeof HTMLCanvasElement.prototype.transferControlToOffscreen !== 'function' || typeof Worker !== 'function') return null;
    const canvas = document.createElement('canvas');
    size(canvas, width, height);
    let worker: Worker;
    try {
      worker = new Worker(new URL('./stage-worker.ts', import.meta.url), { type: 'module', name: 'stage' });
    } catch {
      return null;
    }
    const offscreen = canvas.transferControlToOffscreen();
    let timer: ReturnType<typeof setTimeout> | undefined;
    const ready = new Promise<boolean>((resolve) => {
      worker.addEventListener('message', (e: MessageEvent<FromWorker>) => {
        if (e.data.type === 'ready') resolve(true);
        else if (e.data.type === 'failed') resolve(false);
      });
      worker.addEventListener('error', () => resolve(false));
      timer = setTimeout(() => {
        console.warn(`The stage's worker did not start within ${WORKER_START_MS / 1000} s; the stage draws on the page.`);
        resolve(false);
      }, WORKER_START_MS);
    });
    send(worker, { type: 'init', canvas: offscreen, width, height, dpr }, [offscreen]);
    const started = await ready;
    clearTimeout(timer);
    if (!started) {
      worker.terminate();
      return null;
    }
    return new WorkerStageRenderer(canvas, worker, events);
  }

  /** Scenes asked for whose picture is not on the canvas yet. */
  get pending(): number {
    return this.seq - this.done + (this.backlog.held ? 1 : 0);
  }

  /** Scenes sent to the worker that it has not rendered yet (at most two: see Backlog). */
  get queued(): number {
    return this.backlog.inWorker;
  }

  resize(cssWidth: number, cssHeight: number, dpr: number): void {
    size(this.canvas, cssWidth, cssHeight);
    send(this.worker, { type: 'resize', width: cssWidth, height: cssHeight, dpr });
  }

  draw(scene: StageScene): void {
    // The layout's parts carry their text pieces: copied to the worker on every frame, they cost
    // the page more than the picture. The handles need each joint's place and whether it has a part.
    const layout = scene.layout && { joints: scene.layout.joints.map((j) => ({ joint: j.joint, col: j.col, row: j.row, part: j.part && { name: j.part.name } })) };
    this.offer({ type: 'draw', scene: { ...scene, layout } });
  }

  clear(): void {
    this.offer({ type: 'clear' });
  }

  destroy(): void {
    clearTimeout(this.watchdog);
    this.worker.terminate();
  }

  private offer(m: Scene) {
    const item = this.backlog.offer({ m, at: performance.now() });
    if (item) this.post(item);
  }

  /** The worker rendered a scene: send the one held back, and watch the rest. */
  private took() {
    const next = this.backlog.rendered();
    if (next) this.post(next);
    clearTimeout(this.watchdog);
    this.watchdog = undefined;
    this.watch();
  }

  private post({ m, at }: { m: Scene; at: number }) {
    this.posted.set(++this.seq, at);
    send(this.worker, { ...m, seq: this.seq });
    this.watch();
  }

  /** A scene the worker has had for WORKER_ANSWER_MS without rendering it means it hangs. */
  private watch() {
    if (this.watchdog !== undefined || this.backlog.inWorker === 0) return;
    this.watchdog = setTimeout(() => {
      this.watchdog = undefined;
      this.events.failed(`it rendered nothing for ${WORKER_ANSWER_MS / 1000} s`);
    }, WORKER_ANSWER_MS);
  }
}

/** The page canvas's CSS size; its backing size (device pixels) is the worker's to set. */
function size(canvas: HTMLCanvasElement, width: number, height: number) {
  canvas.style.width = `${width}px`;
  canvas.style.height = `${height}px`;
}

function send(worker: Worker, m: ToWorker, transfer: Transferable[] = []) {
  worker.postMessage(m, transfer);
}
