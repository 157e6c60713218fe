// The stage's renderer in a worker. The page hands over its canvas (an OffscreenCanvas) and posts
// every scene; the worker renders and says when the picture is on the canvas. Without a GPU the
// browser reads each rendered picture back into memory on the thread that rendered it: here, not
// the page's, where it took a fifth of every frame of a drag.
// PixiJS's worker extensions, bundled here: loaded on demand they held up the first frame.
import 'pixi.js/webworker';
import { DOMAdapter, WebWorkerAdapter } from 'pixi.js';
import { StageRenderer, type StageScene } from './renderer.ts';

export type ToWorker =
  | { type: 'init'; canvas: OffscreenCanvas; width: number; height: number; dpr: number }
  | { type: 'resize'; width: number; height: number; dpr: number }
  | { type: 'draw'; scene: StageScene; seq: number }
  | { type: 'clear'; seq: number };

export type FromWorker =
  | { type: 'ready' }
  /** A scene is rendered (the page sends the next one it holds back). */
  | { type: 'took'; seq: number }
  /** `at`: when the picture went to the canvas, in ms since the epoch (the page's clock is not the worker's). */
  | { type: 'done'; seq: number; draws: number; renders: number; at: number }
  | { type: 'failed'; message: string };

DOMAdapter.set(WebWorkerAdapter);

const scope = self as unknown as {
  postMessage(m: FromWorker): void;
  onmessage: ((e: MessageEvent<ToWorker>) => void) | null;
  requestAnimationFrame?: (fn: () => void) => number;
};
let renderer: StageRenderer | null = null;
const waiting: ToWorker[] = [];

function run(m: ToWorker, r: StageRenderer) {
  if (m.type === 'resize') {
    r.resize(m.width, m.height, m.dpr);
    return;
  }
  if (m.type === 'draw') r.draw(m.scene);
  else if (m.type === 'clear') r.clear();
  else return;
  const { draws, renders } = r;
  scope.postMessage({ type: 'took', seq: m.seq });
  // The canvas takes the picture as this task ends: `at` is then. "done" is said two frames later,
  // when the picture is on screen (the browser may hold a frame back while the one before is shown).
  // A loaded machine can hold a worker's animation frames back for seconds: then a timer says it.
  const at = performance.timeOrigin + performance.now();
  let said = false;
  const say = () => {
    if (said) return;
    said = true;
    scope.postMessage({ type: 'done', seq: m.seq, draws, renders, at });
  };
  const raf = scope.requestAnimationFrame;
  if (typeof raf === 'function') raf(() => raf(say));
  setTimeout(say, typeof raf === 'function' ? 250 : 34);
}

scope.onmessage = (e) => {
  const m = e.data;
  if (m.type !== 'init') {
    if (renderer) run(m, renderer);
    else waiting.push(m);
    return;
  }
  StageRenderer.create(m.width, m.height, m.dpr, m.canvas).then((r) => {
    renderer = r;
    scope.postMessage({ type: 'ready' });
    for (const w of waiting.splice(0)) run(w, r);
  }, (err: unknown) => scope.postMessage({ type: 'failed', message: err instanceof Error ? err.message : String(err) }));
};
