// Dragging: each move is the snapshot plus the total delta, in whole frame pixels: the pixel that
// was grabbed stays under the pointer at any zoom (and mirrored when the stage is flipped, since
// the pixel is read through the flipped transform). Escape restores the snapshot.
import { IDLE, type InteractionEvent, type InteractionState, type InteractionStep } from './types.ts';

type Dragging = Extract<InteractionState, { kind: 'dragging' }>;

export function draggingStep(state: Dragging, e: InteractionEvent): InteractionStep {
  switch (e.type) {
    case 'move': {
      // Frame rows run down, ADL y runs up.
      const dx = e.pixel.col - state.grabbed.col, dy = state.grabbed.row - e.pixel.row;
      if (dx === state.dx && dy === state.dy) return { state };
      return { state: { ...state, dx, dy }, drag: { dx, dy } };
    }
    case 'up':
      return { state: IDLE, commit: true };
    case 'escape':
    case 'cancel':
      return { state: IDLE, cancel: true, consumed: true };
    default:
      return { state };
  }
}
