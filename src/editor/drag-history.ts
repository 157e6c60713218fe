// A drag writes the text on every move and still is ONE undo step that leaves older history intact.
//
// Why not "moves with addToHistory: false, then revert and one final change": the history maps
// its older events through every change it does not record, and that mapping loses what the drag
// overwrote. After two drags of one joint, the second Ctrl+Z then writes `HEAD 20,17` instead of
// `HEAD 0,17` (tests/interaction-history.test.ts shows it). So every step IS recorded, and the
// steps are joined into one event: the first isolates itself from earlier typing, the later ones
// carry the first one's time and the dragStep annotation that joinDragSteps accepts, and the
// release isolates the event from what follows. Composing recorded changes is exact, so undo and
// redo give back exactly the snapshot and the final text.
import { isolateHistory, undo } from '@codemirror/commands';
import { Annotation, Transaction, type EditorState, type Text, type TransactionSpec } from '@codemirror/state';
import { diffTexts } from '../adl/edit/index.ts';

/** Marks a drag's transactions: its first step, a later step, or the release. */
export const dragStep = Annotation.define<'start' | 'move' | 'end'>();

/** history({ joinToEvent }): a later drag step joins the drag's event; everything else as by default. */
export function joinDragSteps(tr: Transaction, adjacent: boolean): boolean {
  return tr.annotation(dragStep) === 'move' || adjacent;
}

/** The user event of a drag's first step (later steps carry none, which the history requires to join them). */
export const DRAG_USER_EVENT = 'input.drag';

/** What a drag writes through: an EditorView, or a bare state holder in tests. */
export interface EditorHost {
  readonly state: EditorState;
  dispatch(tr: Transaction): void;
}

/** One drag's text session: the snapshot, the steps written so far, and how it ends. */
export class TextDrag {
  /** The text when the drag began. */
  readonly snapshot: string;
  private current: string;
  private doc: Text;
  private readonly time = Date.now();
  private stepped = false;

  constructor(private readonly view: EditorHost) {
    this.doc = view.state.doc;
    this.snapshot = this.doc.toString();
    this.current = this.snapshot;
  }

  /** Someone else changed the text since the last step: the drag stops writing. */
  get interrupted(): boolean {
    return this.view.state.doc !== this.doc;
  }

  /** The text the drag has written (the snapshot before any step). */
  get text(): string {
    return this.current;
  }

  /** Makes the text `text` (snapshot + this step's edit), cursor at `cursor`. False when interrupted. */
  update(text: string, cursor?: number): boolean {
    if (this.interrupted) return false;
    const changes = diffTexts(this.current, text);
    if (changes.length === 0) return true;
    const first = !this.stepped;
    this.dispatch({
      changes,
      ...(cursor !== undefined ? { selection: { anchor: Math.min(cursor, text.length) } } : {}),
      scrollIntoView: cursor !== undefined,
      annotations: [dragStep.of(first ? 'start' : 'move'), Transaction.time.of(this.time), ...(first ? [isolateHistory.of('before')] : [])],
      ...(first ? { userEvent: DRAG_USER_EVENT } : {}),
    });
    this.stepped = true;
    this.current = text;
    this.doc = this.view.state.doc;
    return true;
  }

  /** The button was released: the drag's event is closed, so the next typing starts a new one. */
  commit(): void {
    if (!this.stepped || this.interrupted) return;
    this.dispatch({ annotations: [dragStep.of('end'), isolateHistory.of('after')] });
  }

  /**
   * Escape: back to the snapshot, and the drag's event off the undo stack. The way back is one
   * more joined step (the event then changes nothing) and an undo of that event, which restores
   * the older history exactly; Redo afterwards changes nothing.
   */
  cancel(): void {
    if (!this.stepped || this.interrupted) return;
    if (this.current !== this.snapshot) this.update(this.snapshot);
    undo({ state: this.view.state, dispatch: (tr) => this.view.dispatch(tr) });
    this.current = this.snapshot;
    this.doc = this.view.state.doc;
    this.stepped = false;
  }

  private dispatch(spec: TransactionSpec): void {
    this.view.dispatch(this.view.state.update(spec));
  }
}
