// One step of the interaction: hands the event to the current state's handler.
import { draggingStep } from './dragging.ts';
import { idleStep } from './idle.ts';
import { pointingStep } from './pointing.ts';
import type { InteractionEvent, InteractionState, InteractionStep } from './types.ts';

export function interact(state: InteractionState, e: InteractionEvent): InteractionStep {
  switch (state.kind) {
    case 'idle':
      return idleStep(state, e);
    case 'pointing':
      return pointingStep(state, e);
    case 'dragging':
      return draggingStep(state, e);
  }
}
