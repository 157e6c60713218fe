// The stage's editing interaction as a small state machine (tldraw's Idle → Pointing → Dragging):
// pure data in, pure data out, so tests drive it with synthetic events and assert the path.
import type { DragTarget } from '../../adl/index.ts';
import type { DevicePoint, FramePixel } from '../coords.ts';

export type { DragTarget };

export type InteractionState =
  | { kind: 'idle' }
  /** The button is down; nothing moves until the pointer passes the threshold. */
  | { kind: 'pointing'; origin: DevicePoint; grabbed: FramePixel; target: DragTarget | null; threshold: number }
  /** Past the threshold: every move is the snapshot plus the pointer's total delta. */
  | { kind: 'dragging'; grabbed: FramePixel; target: DragTarget; dx: number; dy: number };

export interface Modifiers {
  shift: boolean;
  alt: boolean;
}

export type InteractionEvent =
  /**
   * The primary button went down at `at`, over frame pixel `pixel`; `hit` is the joint picked
   * there (a part's opaque pixel or a joint handle), `threshold` the drag distance in device pixels.
   */
  | ({ type: 'down'; at: DevicePoint; pixel: FramePixel; hit: string | null; threshold: number } & Modifiers)
  /** The pointer moved; `pixel` is the frame pixel under it now (flip already undone). */
  | { type: 'move'; at: DevicePoint; pixel: FramePixel }
  | { type: 'up' }
  /** Escape: a drag is cancelled and its text restored. */
  | { type: 'escape' }
  /** The pointer was taken away (pointercancel, lost capture, blur): same as Escape. */
  | { type: 'cancel' };

export interface InteractionStep {
  state: InteractionState;
  /** Select this joint (null: clear the selection); absent: leave the selection as it is. */
  select?: string | null;
  /** A drag began: take the snapshot now. */
  begin?: DragTarget;
  /** Set the dragged thing to snapshot + (dx, dy) ADL pixels (x right, y up). */
  drag?: { dx: number; dy: number };
  /** The drag ended with the button released: keep the text as it is. */
  commit?: boolean;
  /** The drag was cancelled: put the snapshot back. */
  cancel?: boolean;
  /** The event was used (the caller should not act on it further, e.g. Escape clearing the selection). */
  consumed?: boolean;
}

export const IDLE: InteractionState = { kind: 'idle' };
