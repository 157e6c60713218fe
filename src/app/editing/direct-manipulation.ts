// Editing on the stage: the interaction machine fed with real pointer events and its keys (commands
// of the one keymap), its steps turned into text edits through the pure edit layer, each drag one
// undo step (TextDrag), arrow keys as nudges, and the stage selection kept in step with the editor's cursor.
import type { EditorView } from '@codemirror/view';
import type { AdlDocument, View } from '../../adl/index.ts';
import { dragEdit, nudgeStep, type DragTarget, type EditResult } from '../../adl/index.ts';
import { TextDrag } from '../../editor/drag-history.ts';
import { definingPiece, fromStage } from '../../editor/selection-sync.ts';
import type { Studio } from '../../editor/state.ts';
import { IDLE, interact, pickJoint, type InteractionState, type InteractionStep } from '../../stage/interaction/index.ts';
import type { Chord, Command, KeyPlace, KeyPress } from '../commands.ts';
import { toolFor } from '../drag-hint.ts';
import type { Notice } from '../notice.ts';
import { revealPiece } from '../text-follow.ts';
import type { StageInteraction, StagePointer } from '../stage-view.ts';
import type { Resolved } from '../view-choice.ts';
import { visibleImages } from '../part-visibility.ts';
import type { Ui, UiState } from '../ui.ts';

/** CSS pixels the pointer must travel before a press becomes a drag. */
export const DRAG_THRESHOLD_CSS = 4;

export interface DirectManipulationHost {
  ui: Ui;
  /** What the stage shows. */
  resolved: () => Resolved;
  /** The stage's element (focus, cursor classes). */
  stageElement: HTMLElement;
  editor: EditorView;
  studio: () => Studio;
  notice: Notice;
  /** The part under the pointer changed (null: none), for the hint line. */
  hovered?: (part: string | null) => void;
}

interface Session {
  text: TextDrag;
  doc: AdlDocument;
  view: View;
  target: DragTarget;
  refused: boolean;
}

const ARROWS: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };

export class DirectManipulation implements StageInteraction {
  private state: InteractionState = IDLE;
  private session: Session | null = null;

  constructor(private readonly host: DirectManipulationHost) {}

  /** The machine's state, for tests and the cursor. */
  get kind(): InteractionState['kind'] {
    return this.state.kind;
  }

  down(p: StagePointer): boolean {
    if (p.button !== 0 || p.keys.ctrl || p.keys.meta) return false;
    const f = p.frame;
    if (!f?.layout) return false;
    const s = this.host.ui.get();
    const { at } = p, { pixel } = f;
    const hit = pickJoint(f.layout, this.drawnImages(s), f.transform, at, pixel, { selected: s.selectedPart, handles: s.joints });
    const threshold = DRAG_THRESHOLD_CSS * (window.devicePixelRatio || 1);
    // The "Drag moves" choice, unless Alt or Shift held at the press switches it.
    const tool = toolFor(s.tool, { alt: p.keys.alt, shift: p.keys.shift });
    const step = interact(this.state, { type: 'down', at, pixel, hit, threshold, shift: tool === 'all', alt: tool === 'anchor' });
    // What is being edited must hold still: a press that may drag stops playback on this frame.
    if (step.state.kind === 'pointing' && step.state.target && s.playing) this.host.ui.set({ playing: false, run: null });
    this.apply(step);
    return this.state.kind !== 'idle';
  }

  move(p: StagePointer): void {
    if (!p.frame) return;
    if (this.state.kind === 'idle') {
      this.hover(p);
      return;
    }
    this.apply(interact(this.state, { type: 'move', at: p.at, pixel: p.frame.pixel }));
  }

  up(): void {
    if (this.state.kind !== 'idle') this.apply(interact(this.state, { type: 'up' }));
  }

  cancel(): void {
    if (this.state.kind !== 'idle') this.apply(interact(this.state, { type: 'cancel' }));
  }

  /**
   * Its keys on the focused stage, for the keymap: while a drag is under way Escape cancels it, and
   * so does an undo pressed mid-drag rather than undoing something older; with a joint selected
   * and no drag, arrows nudge it (Alt: its part's anchor).
   */
  keyCommands(): Command[] {
    const dragging = (place: KeyPlace) => place.inStage && this.kind !== 'idle';
    const nudging = (place: KeyPlace) => place.inStage && this.kind === 'idle' && this.host.ui.get().selectedPart !== null;
    const undoKeys = ['z', 'y'].flatMap((key) => [false, true].map((shift): Chord => ({ key, shift, mod: 'ctrl-or-cmd', where: 'outside-text' })));
    const nudge = (alt: boolean) => (press?: KeyPress) => {
      const dir = press && ARROWS[press.key];
      if (dir) this.nudge(dir, press.shiftKey, alt);
    };
    return [
      {
        // Listed as the stage's Escape (stage-view.ts), which it comes before.
        id: 'drag-cancel', label: 'Cancel the drag', keys: ['Escape'], chords: undoKeys, scope: 'stage', keyText: [],
        when: dragging, run: () => this.apply(interact(this.state, { type: 'escape' })),
      },
      {
        id: 'nudge', label: 'Nudge the selected joint by 1 pixel (Shift: 10)', keys: Object.keys(ARROWS), keyText: ['Arrow keys'],
        scope: 'stage', when: nudging, run: nudge(false),
      },
      {
        id: 'nudge-anchor', label: "Nudge the selected part's anchor", keys: Object.keys(ARROWS), keyText: ['Alt+arrow keys'], alt: true,
        scope: 'stage', when: nudging, run: nudge(true),
      },
    ];
  }

  private apply(step: InteractionStep) {
    this.state = step.state;
    if (step.select !== undefined) this.select(step.select);
    if (step.begin) this.begin(step.begin);
    if (step.drag) this.dragTo(step.drag.dx, step.drag.dy);
    if (step.commit) this.end(true);
    if (step.cancel) this.end(false);
    this.host.stageElement.classList.toggle('dragging-part', this.state.kind === 'dragging');
  }

  /** The images the stage draws: a hidden part cannot be picked where it is not drawn. */
  private drawnImages(s: UiState) {
    return visibleImages(this.host.studio().partImages, s);
  }

  private hover(p: StagePointer) {
    const f = p.frame;
    const s = this.host.ui.get();
    const hit = f?.layout ? pickJoint(f.layout, this.drawnImages(s), f.transform, p.at, f.pixel, { selected: s.selectedPart, handles: s.joints }) : null;
    this.host.stageElement.classList.toggle('over-part', hit !== null);
    this.host.hovered?.(hit);
  }

  /** Selects a joint on stage and puts the editor's cursor on the piece that defines it here. */
  private select(joint: string | null) {
    this.host.ui.set({ selectedPart: joint });
    if (!joint) return;
    const view = this.host.resolved().view;
    const piece = view ? definingPiece(this.host.studio().doc, view, joint) : null;
    const editor = this.host.editor;
    if (!piece || piece.span.from > editor.state.doc.length) return;
    editor.dispatch({
      selection: { anchor: piece.span.from }, effects: revealPiece(editor.state.doc, piece.span.from, piece.span.to),
      userEvent: 'select.stage', annotations: fromStage.of(true),
    });
  }

  private begin(target: DragTarget) {
    const view = this.host.resolved().view;
    if (!view) {
      this.host.notice.alert('Nothing the text defines is on stage, so there is nothing to move.');
      this.session = null;
      return;
    }
    this.session = { text: new TextDrag(this.host.editor), doc: this.host.studio().doc, view, target, refused: false };
  }

  private dragTo(dx: number, dy: number) {
    const s = this.session;
    if (!s) return;
    const r = dragEdit(s.doc, s.view, s.target, dx, dy);
    if (!r.ok) {
      // Said once per drag; the text keeps the last position that could be written.
      if (!s.refused) this.host.notice.alert(r.reason);
      s.refused = true;
      return;
    }
    if (!s.text.update(r.changes, r.selection)) {
      this.host.notice.alert('The text changed while dragging, so the drag stopped writing.');
      this.session = null;
    }
  }

  private end(commit: boolean) {
    const s = this.session;
    this.session = null;
    if (!s) return;
    if (commit) s.text.commit();
    else s.text.cancel();
  }

  /** Arrow keys: the selected joint (Alt: its part's anchor) by 1 pixel, 10 with Shift, as a drag would. */
  private nudge(dir: [number, number], shift: boolean, alt: boolean): void {
    const ui = this.host.ui;
    const joint = ui.get().selectedPart;
    if (!joint) return;
    if (ui.get().playing) ui.set({ playing: false, run: null });
    const view = this.host.resolved().view;
    if (!view) {
      this.host.notice.alert('Nothing the text defines is on stage, so there is nothing to move.');
      return;
    }
    const n = nudgeStep(shift);
    // On a flipped stage, right on screen is left in the frame.
    const dx = dir[0] * n * (ui.get().flip ? -1 : 1), dy = dir[1] * n;
    const target: DragTarget = alt || ui.get().tool === 'anchor' ? { kind: 'anchor', part: joint } : { kind: 'joint', joint };
    this.write(dragEdit(this.host.studio().doc, view, target, dx, dy), 'input.nudge');
  }

  private write(r: EditResult, userEvent: string) {
    if (!r.ok) {
      this.host.notice.alert(r.reason);
      return;
    }
    if (r.changes.length === 0) return;
    const editor = this.host.editor;
    editor.dispatch({ changes: r.changes, userEvent, ...(r.selection !== undefined ? { selection: { anchor: r.selection } } : {}) });
    // The nudged piece in view, and the start of its line with it where both fit.
    const head = editor.state.selection.main.head, line = editor.state.doc.lineAt(head);
    const end = line.text.slice(head - line.from).search(/;|$/) + head;
    editor.dispatch({ effects: revealPiece(editor.state.doc, head, end) });
  }
}
