// The page's side of the stage worker (stage-worker.ts): the canvas element stays in the page
// (input, layout), the worker draws into it. The same surface as StageRenderer, except that a
// draw finishes later: `drawn` is called when the picture is on the canvas.
import type { StageScene } from './renderer.ts';
import type { FromWorker, ToWorker } from './stage-worker.ts';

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

  private constructor(readonly canvas: HTMLCanvasElement, private readonly worker: Worker, events: WorkerEvents) {
    worker.addEventListener('message', (e: MessageEvent<FromWorker>) => {
      const m = e.data;
      if (m.type === 'failed') events.failed(m.message);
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
    worker.addEventListener('error', (e) => events.failed(e.message || 'the stage worker stopped'));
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
    const ready = new Promise<boolean>((resolve) => {
      worker.addEventListener('message', (e: MessageEvent<FromWorker>) => {
        if (e.data.type === 'ready') resolve(true);
        else if (e.data.type === 'failed') resolve(false);
      });
      worker.addEventListener('error', () => resolve(false));
    });
    send(worker, { type: 'init', canvas: offscreen, width, height, dpr }, [offscreen]);
    if (!(await ready)) {
      worker.terminate();
      return null;
    }
    return new WorkerStageRenderer(canvas, worker, events);
  }

  /** Scenes posted whose picture is not on the canvas yet. */
  get pending(): number {
    return this.seq - this.done;
  }

  resize(cssWidth: number, cssHeight: number, dpr: number): void {
    size(this.canvas, cssWidth, cssHeight);
    send(this.worker, { type: 'resize', width: cssWidth, height: cssHeight, dpr });
  }

  draw(scene: StageScene): void {
    send(this.worker, { type: 'draw', scene, seq: this.next() });
  }

  clear(): void {
    send(this.worker, { type: 'clear', seq: this.next() });
  }

  /** The number of the next scene posted, noting when it was posted. */
  private next(): number {
    this.posted.set(++this.seq, performance.now());
    return this.seq;
  }

  destroy(): void {
    this.worker.terminate();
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
