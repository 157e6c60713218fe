// Pointing: the button is down but nothing has moved yet. Passing the threshold (in device
// pixels, measured from the press) starts a drag; releasing first was a click.
import { IDLE, type InteractionEvent, type InteractionState, type InteractionStep } from './types.ts';
import { draggingStep } from './dragging.ts';

type Pointing = Extract<InteractionState, { kind: 'pointing' }>;

export function pointingStep(state: Pointing, e: InteractionEvent): InteractionStep {
  switch (e.type) {
    case 'move': {
      const far = Math.hypot(e.at.x - state.origin.x, e.at.y - state.origin.y) >= state.threshold;
      if (!far || !state.target) return { state };
      // Enter Dragging (snapshot), then handle this very move in it.
      const dragging: InteractionState = { kind: 'dragging', grabbed: state.grabbed, target: state.target, dx: 0, dy: 0 };
      const moved = draggingStep(dragging, e);
      return { ...moved, begin: state.target };
    }
    case 'up':
      return { state: IDLE };
    case 'escape':
    case 'cancel':
      return { state: IDLE, consumed: true };
    default:
      return { state };
  }
}
