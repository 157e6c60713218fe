// The UI state that is not in the text: what is on stage, how it is shown, playback.
import type { View } from '../adl/index.ts';
import type { Camera } from '../stage/camera.ts';
import type { FramePixel } from '../stage/coords.ts';
import type { PlaybackRun } from '../stage/playback.ts';
import { createStore, type Store } from './store.ts';

export interface UiState {
  /** The user's pick, kept by name even while the text does not define it. */
  picked: View | null;
  playing: boolean;
  /** Set while playing: when and from which frame this run started. */
  run: PlaybackRun | null;
  speed: number;
  loop: boolean;
  camera: Camera;
  /** Refit on resize until the user zooms or pans. */
  autoFit: boolean;
  checker: boolean;
  frameBox: boolean;
  origin: boolean;
  joints: boolean;
  grid: boolean;
  flip: boolean;
  onion: boolean;
  /** Frames before and after the current one to ghost. */
  onionRange: number;
  /** Ghost opacity, 0–1. */
  onionOpacity: number;
  /** BODYPARTS name of the part clicked on stage. */
  selectedPart: string | null;
  /** The frame pixel under the pointer. */
  pointer: FramePixel | null;
  /** What a drag on stage moves (the "Drag moves" choice). */
  tool: DragTool;
  /** Set while Alt or Shift is held: the tool it switches to until released. */
  heldTool: DragTool | null;
  /** Joint names drawn on the stage. */
  labels: boolean;
  /** Parts left off the stage (view only: never the file, an export or the thumbnails). */
  hiddenParts: readonly string[];
  /** The one part shown alone on the stage, if any. */
  soloPart: string | null;
}

/** Joint: the part's joint; anchor: its BODYPARTS anchor; all: the whole body (ALL / every joint). */
export type DragTool = 'joint' | 'anchor' | 'all';

export type Ui = Store<UiState>;

export function createUi(): Ui {
  const reduced = typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
  return createStore<UiState>({
    picked: null,
    playing: !reduced,
    run: null,
    speed: 1,
    loop: true,
    camera: { level: 6, panX: 0, panY: 0 },
    autoFit: true,
    checker: true,
    frameBox: true,
    origin: true,
    joints: false,
    grid: true,
    flip: false,
    onion: false,
    onionRange: 1,
    // Strong enough to read at a glance over the checkerboard.
    onionOpacity: 0.6,
    selectedPart: null,
    pointer: null,
    tool: 'joint',
    heldTool: null,
    labels: false,
    hiddenParts: [],
    soloPart: null,
  });
}
