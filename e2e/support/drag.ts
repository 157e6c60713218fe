// Steps for the editing tests: replace the text as a user would (paste), find frame pixels where
// a given part is on top (computed in Node from the core's layout and the part images, not with
// the app's own picking code), drag with the real mouse, and compare the text and the stage with
// what the core makes of the expected text.
import { expect, type Page } from '@playwright/test';
import { layoutFrame, loadAdl, type View } from '../../src/adl/index.ts';
import { expectedFrame, partImages } from './core.ts';
import { framePixelOnPage, hook, openStudio, pasteText, pause, pickAnimation, setZoom, stage, swReady } from './studio.ts';

export type Pixel = readonly [col: number, row: number];

export { pasteText };

interface Scene {
  layout: NonNullable<ReturnType<typeof layoutFrame>>;
  images: ReturnType<typeof partImages>;
}

let cached: { text: string; view: string; scene: Scene } | null = null;

function sceneOf(text: string, view: View): Scene {
  const key = JSON.stringify(view);
  if (cached && cached.text === text && cached.view === key) return cached.scene;
  const layout = layoutFrame(loadAdl(text).model, view);
  if (!layout) throw new Error('the core cannot lay out this view');
  cached = { text, view: key, scene: { layout, images: partImages(text) } };
  return cached.scene;
}

/** The part drawn on top at a frame pixel (a non-transparent pixel of the last-painted part there), or null. */
export function topPartAt(text: string, view: View, [col, row]: Pixel): string | null {
  const { layout, images } = sceneOf(text, view);
  let top: string | null = null;
  for (const j of layout.joints) {
    const img = j.part ? images.get(j.part.name) : undefined;
    if (!img) continue;
    const x = col - j.left, y = row - j.top;
    if (x >= 0 && y >= 0 && x < img.width && y < img.height && img.data[(y * img.width + x) * 4 + 3]! > 0) top = j.joint;
  }
  return top;
}

/** The frame pixel a joint sits on (after the frame's moves). */
export function jointPixel(text: string, view: View, joint: string): Pixel {
  const j = sceneOf(text, view).layout.joints.find((k) => k.joint === joint);
  if (!j) throw new Error(`${joint} is not in the view`);
  return [j.col, j.row];
}

/** The box of a joint's part image in frame pixels. */
export function partBox(text: string, view: View, joint: string): { left: number; top: number; width: number; height: number } {
  const { layout, images } = sceneOf(text, view);
  const j = layout.joints.find((k) => k.joint === joint);
  const img = j?.part ? images.get(j.part.name) : undefined;
  if (!j || !img) throw new Error(`${joint} is not drawn`);
  return { left: j.left, top: j.top, width: img.width, height: img.height };
}

/** Frame pixels inside `joint`'s image box for which `test(top part there)` holds, nearest the box centre first. */
export function pixelsIn(text: string, view: View, joint: string, test: (top: string | null) => boolean): Pixel[] {
  const b = partBox(text, view, joint);
  const cx = b.left + b.width / 2, cy = b.top + b.height / 2;
  const out: Pixel[] = [];
  for (let row = b.top; row < b.top + b.height; row++) {
    for (let col = b.left; col < b.left + b.width; col++) if (test(topPartAt(text, view, [col, row]))) out.push([col, row]);
  }
  return out.sort((p, q) => Math.hypot(p[0] - cx, p[1] - cy) - Math.hypot(q[0] - cx, q[1] - cy));
}

/** A frame pixel where `joint`'s part is on top, as near its image's centre as possible. */
export function pixelOf(text: string, view: View, joint: string): Pixel {
  const best = pixelsIn(text, view, joint, (top) => top === joint)[0];
  if (!best) throw new Error(`${joint} is covered everywhere`);
  return best;
}

export interface DragOptions {
  shift?: boolean;
  alt?: boolean;
  /** Mouse moves on the way (default 6). */
  steps?: number;
  /** Release the button at the end (default true). */
  release?: boolean;
}

/** Drags with the real mouse from one frame pixel to another (modifier keys held throughout). */
export async function dragPixels(page: Page, from: Pixel, to: Pixel, o: DragOptions = {}): Promise<void> {
  const a = await framePixelOnPage(page, from[0], from[1]);
  const b = await framePixelOnPage(page, to[0], to[1]);
  const mods = [o.shift && 'Shift', o.alt && 'Alt'].filter((m): m is string => !!m);
  await page.mouse.move(a.x, a.y);
  for (const m of mods) await page.keyboard.down(m);
  await page.mouse.down();
  await page.mouse.move(b.x, b.y, { steps: o.steps ?? 6 });
  if (o.release !== false) await page.mouse.up();
  for (const m of mods) await page.keyboard.up(m);
}

/**
 * The benches' drag path from a frame pixel: right, up, left and down again, a quarter of the
 * moves each, every move a new pixel (so every move rewrites the text).
 */
export function squarePath(from: Pixel, moves: number): [number, number][] {
  const out: [number, number][] = [];
  let [c, r] = from;
  const leg = moves / 4;
  for (const [dc, dr] of [[1, 0], [0, -1], [-1, 0], [0, 1]] as const) {
    for (let i = 0; i < leg; i++) out.push([(c += dc), (r += dr)]);
  }
  return out;
}

/** The benches' views: the rest pose (the SKELETON entry) and a frame (its own piece). */
export const DRAG_REST: View = { kind: 'skeleton', skeleton: 'SKELETON_STAND' };
export const DRAG_FRAME: View = { kind: 'animation', animation: 'ANIM_RUN', frame: 2 };

/** A fresh page for a bench's drags: paused, `text` pasted (the demo when null), zoom 4, on `view`. */
export async function openForDrag(page: Page, text: string | null, view: View): Promise<void> {
  await openStudio(page);
  await swReady(page);
  await pause(page);
  if (text) await pasteText(page, text);
  await setZoom(page, 4);
  if (view.kind === 'skeleton') await pickAnimation(page, `Rest pose: ${view.skeleton}`);
  else await showFrame(page, view.animation, view.frame);
}

/** A drag along page points, cancelled with Escape: its text edits and undo entry are discarded. */
export async function cancelledDrag(page: Page, points: { x: number; y: number }[]): Promise<void> {
  await page.mouse.move(points[0]!.x, points[0]!.y);
  await heldDrag(page, points.slice(1));
}

/** Presses where the pointer is, moves along `points` and cancels with Escape: only the drag's own moves. */
export async function heldDrag(page: Page, points: { x: number; y: number }[]): Promise<void> {
  await page.mouse.down();
  for (const p of points) await page.mouse.move(p.x, p.y);
  await page.keyboard.press('Escape');
  await page.mouse.up();
}

/** Clicks a frame pixel. */
export async function clickPixel(page: Page, [col, row]: Pixel): Promise<void> {
  const p = await framePixelOnPage(page, col, row);
  await page.mouse.click(p.x, p.y);
}

/** The text becomes exactly `text`. */
export async function expectText(page: Page, text: string): Promise<void> {
  await expect.poll(() => hook(page, 'text')).toBe(text);
}

/** The stage shows the frame the core composes from `text` for `view`, byte for byte. */
export async function expectStageShows(page: Page, text: string, view: View): Promise<void> {
  const want = Array.from(expectedFrame(text, view).data);
  await expect.poll(async () => {
    const f = await hook(page, 'frame');
    return f !== null && f.data.length === want.length && f.data.every((v, i) => v === want[i]);
  }).toBe(true);
}

/** `text` with `a` (which must occur exactly once) replaced by `b`. */
export function swap(text: string, a: string, b: string): string {
  expect(text.split(a), `"${a}" occurs once`).toHaveLength(2);
  return text.replace(a, b);
}

/** `text` with the line starting with `start` replaced by `line`. */
export function swapLine(text: string, start: string, line: string): string {
  const lines = text.split('\n');
  const i = lines.findIndex((l) => l.startsWith(start));
  expect(i, `a line starts with "${start}"`).toBeGreaterThanOrEqual(0);
  lines[i] = line;
  return lines.join('\n');
}

export const selectedPart = (page: Page) => page.getByLabel('Selected part');

/** Focuses the stage without clicking it (a click would select). */
export async function focusStage(page: Page): Promise<void> {
  await stage(page).focus();
}

/** Shows frame n of an animation (picked in the Animation list, then its thumbnail). */
export async function showFrame(page: Page, animation: string, n: number): Promise<void> {
  await page.getByLabel('Animation', { exact: true }).selectOption({ label: animation });
  await page.getByRole('group', { name: 'Thumbnails' }).getByRole('button', { name: String(n), exact: true }).click();
  await expect(page.getByLabel('Frame', { exact: true })).toHaveText(new RegExp(`^${n} / `));
}

/** Undo and redo steps in the editor's history. */
export const undoSteps = async (page: Page) => (await hook(page, 'history')).undo;
