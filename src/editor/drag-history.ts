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
import { Annotation, StateField, Transaction, type EditorState, type Text, type TransactionSpec } from '@codemirror/state';
import type { TextChange } from '../adl/index.ts';
import { docText } from './state.ts';

/** Marks a drag's transactions: its first step, a later step, or the release. */
export const dragStep = Annotation.define<'start' | 'move' | 'end'>();

/** history({ joinToEvent }): a later drag step joins the drag's event; everything else as by default. */
export function joinDragSteps(tr: Transaction, adjacent: boolean): boolean {
  return tr.annotation(dragStep) === 'move' || adjacent;
}

/**
 * Whether a drag is under way: set by its steps, cleared by the release or any other
 * transaction (a cancel ends with an undo). Autosave waits for it, so a drag never stalls on a write.
 */
export const dragActive = StateField.define<boolean>({
  create: () => false,
  update: (_, tr) => {
    const step = tr.annotation(dragStep);
    return step === 'start' || step === 'move';
  },
});

/** The user event of a drag's first step (later steps carry none, which the history requires to join them). */
export const DRAG_USER_EVENT = 'input.drag';

/** What a drag writes through: an EditorView, or a bare state holder in tests. */
export interface EditorHost {
  readonly state: EditorState;
  dispatch(tr: Transaction): void;
}

/**
 * The one change turning `snapshot + a` into `snapshot + b` (a and b: sorted changes of the
 * snapshot), or null when they give the same text. Only the stretch of the snapshot the changes
 * touch is looked at, so a step costs the same in a 5,000-line file as in a 50-line one.
 */
export function stepChange(snapshot: string, a: readonly TextChange[], b: readonly TextChange[]): TextChange | null {
  if (a.length === 0 && b.length === 0) return null;
  let from = Infinity, to = -Infinity;
  for (const c of [...a, ...b]) {
    from = Math.min(from, c.from);
    to = Math.max(to, c.to);
  }
  // Outside [from, to) both texts are the snapshot; inside, each is its own changes applied.
  const region = (cs: readonly TextChange[]) => {
    let out = '', at = from;
    for (const c of cs) {
      out += snapshot.slice(at, c.from) + c.insert;
      at = c.to;
    }
    return out + snapshot.slice(at, to);
  };
  const ra = region(a), rb = region(b);
  if (ra === rb) return null;
  let p = 0;
  while (p < ra.length && p < rb.length && ra.charCodeAt(p) === rb.charCodeAt(p)) p++;
  let q = 0;
  while (q < ra.length - p && q < rb.length - p && ra.charCodeAt(ra.length - 1 - q) === rb.charCodeAt(rb.length - 1 - q)) q++;
  return { from: from + p, to: from + ra.length - q, insert: rb.slice(p, rb.length - q) };
}

/** One drag's text session: the snapshot, the steps written so far, and how it ends. */
export class TextDrag {
  /** The text when the drag began. */
  readonly snapshot: string;
  /** What the text is now: the snapshot with these changes. */
  private current: readonly TextChange[] = [];
  private doc: Text;
  private readonly time = Date.now();
  private stepped = false;

  constructor(private readonly view: EditorHost) {
    this.doc = view.state.doc;
    this.snapshot = docText(view.state);
  }

  /** Someone else changed the text since the last step: the drag stops writing. */
  get interrupted(): boolean {
    return this.view.state.doc !== this.doc;
  }

  /**
   * Makes the text the snapshot with `changes` (offsets into the snapshot, as the edit layer
   * returns them), the cursor at `cursor` (an offset into the result). False when interrupted.
   */
  update(changes: readonly TextChange[], cursor?: number): boolean {
    if (this.interrupted) return false;
    const change = stepChange(this.snapshot, this.current, changes);
    this.current = changes;
    if (!change) return true;
    const first = !this.stepped;
    const head = this.view.state.selection.main.head;
    // The cursor (and the scroll) only moves when it has somewhere new to be.
    const moveCursor = cursor !== undefined && (first || cursor !== head);
    this.dispatch({
      changes: change,
      ...(moveCursor ? { selection: { anchor: cursor } } : {}),
      scrollIntoView: moveCursor,
      annotations: [dragStep.of(first ? 'start' : 'move'), Transaction.time.of(this.time), ...(first ? [isolateHistory.of('before')] : [])],
      ...(first ? { userEvent: DRAG_USER_EVENT } : {}),
    });
    this.stepped = true;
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
    this.update([]);
    undo({ state: this.view.state, dispatch: (tr) => this.view.dispatch(tr) });
    this.current = [];
    this.doc = this.view.state.doc;
    this.stepped = false;
  }

  private dispatch(spec: TransactionSpec): void {
    this.view.dispatch(this.view.state.update(spec));
  }
}
