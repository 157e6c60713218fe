// The app's state hub, made first: the editor (its state holds the text, the model, the images
// and the document's identity), the UI store (what is on stage and how), the command registry,
// and the one refresh scheduler every change ends in. The editor exists from the start, empty
// until the document is in (start), so nothing reaches it through a "not yet" thunk.
import { Compartment, EditorState, type Extension } from '@codemirror/state';
import { EditorView, type ViewUpdate } from '@codemirror/view';
import { dragActive, editorExtensions, editorShadowRoot, studioField, studioOf, type Studio } from '../editor/index.ts';
import { Commands } from './commands.ts';
import type { Shell } from './shell.ts';
import { createUi, type Ui, type UiState } from './ui.ts';
import { resolveView, type Resolved } from './view-choice.ts';

/** A view the scheduler redraws: the stage, a panel, the status bar. */
export type RefreshView = (studio: Studio, ui: UiState, resolved: Resolved) => void;

export interface Hub {
  readonly ui: Ui;
  readonly commands: Commands;
  readonly editor: EditorView;
  studio(): Studio;
  /** What the stage shows: the pick resolved against the current text. */
  resolved(): Resolved;
  /** Everything an editor state of this app is built with (fresh ones too: Open, a restore). */
  extensions(): Extension;
  /** Adds to the editor's extensions, for the current state and every later one. */
  extend(extension: Extension): void;
  /** Called for each editor update that changed the model or the images, before the refresh. */
  onStudioUpdate(listener: (update: ViewUpdate) => void): void;
  /** Redraws every view now, or once when the batch under way ends; nothing before start. */
  refresh(): void;
  /** Runs fn with refreshes held, then refreshes once. */
  batch(fn: () => void): void;
  /**
   * Views redrawn on every refresh, in order; `pointer` ones also when only the pointer moved,
   * `text` ones in the very frame of a keystroke (the others follow after it is painted).
   */
  onRefresh(view: RefreshView, options?: { pointer?: boolean; text?: boolean }): void;
  /** The document is in: the editor takes this state and the views draw from now on. */
  start(state: EditorState): void;
}

export function createHub(shell: Shell): Hub {
  const ui = createUi();
  const views: { view: RefreshView; pointer: boolean; text: boolean }[] = [];
  const studioUpdates: ((u: ViewUpdate) => void)[] = [];
  const added: Extension[] = [];
  const slot = new Compartment();
  let started = false, held = 0;

  // A drag on the stage is under way: the text has no focus and the pointer is the stage's (the
  // view being made asks too, before it is there).
  let made: EditorView | null = null;
  const shadow = editorShadowRoot(shell.editorHost, () => made?.state.field(dragActive, false) === true && !made.hasFocus);
  // The editor's block contains its size and layout, so a drag step lays out the edited line, not
  // the page (styles.css, containment). Its tooltips live next to it: a box with contained layout
  // holds its fixed-position content, and the host's overflow would clip them at the stage.
  const mount = document.createElement('div');
  mount.className = 'cm-mount';
  Object.assign(mount.style, { height: '100%', position: 'relative', contain: 'size layout' });
  const tooltipLayer = document.createElement('div');
  tooltipLayer.className = 'cm-tooltip-layer';
  shadow.append(mount, tooltipLayer);
  const base = editorExtensions({
    label: 'ADL text',
    tooltipParent: tooltipLayer,
    currentView: () => hub.resolved().view,
    onUpdate: (u) => {
      if (!started || u.state.field(studioField) === u.startState.field(studioField)) return;
      if (!typedInText(u)) {
        hub.batch(() => {
          for (const l of studioUpdates) l(u);
        });
        return;
      }
      // A keystroke in the text draws the text, its marks and the views that go with them (the
      // Problems list) first: the stage and the other panels follow once that frame is painted, at
      // a lower priority than input, so that fast typing redraws them once. What the edit means
      // for the UI state (followEdit) is worked out now.
      held++;
      try {
        for (const l of studioUpdates) l(u);
      } finally {
        held--;
      }
      redraw('text');
      if (!redrawDue) {
        redrawDue = true;
        afterPaint(() => {
          if (redrawDue) hub.refresh();
        });
      }
    },
  });
  const extensions = (): Extension => [base, slot.of([...added])];
  const editor = made = new EditorView({ parent: mount, root: shadow, state: EditorState.create({ doc: '', extensions: extensions() }) });

  /** A keystroke's redraw waits for its frame to be painted (onUpdate). */
  let redrawDue = false;

  function redraw(only?: 'pointer' | 'text') {
    if (!only) redrawDue = false;
    const studio = hub.studio(), s = ui.get(), res = hub.resolved();
    for (const v of views) if (!only || v[only]) v.view(studio, s, res);
  }

  ui.subscribe((s, prev) => {
    if (!started || held > 0) return;
    const onlyPointer = Object.keys(s).every((k) => k === 'pointer' || s[k as keyof UiState] === prev[k as keyof UiState]);
    redraw(onlyPointer ? 'pointer' : undefined);
  });

  const hub: Hub = {
    ui,
    commands: new Commands(),
    editor,
    studio: () => studioOf(editor.state),
    resolved: () => resolveView(studioOf(editor.state).doc.model, ui.get().picked),
    extensions,
    extend(extension) {
      added.push(extension);
      editor.dispatch({ effects: slot.reconfigure([...added]) });
    },
    onStudioUpdate: (l) => void studioUpdates.push(l),
    refresh() {
      if (started && held === 0) redraw();
    },
    batch(fn) {
      held++;
      try {
        fn();
      } finally {
        held--;
      }
      hub.refresh();
    },
    onRefresh: (view, options) => void views.push({ view, pointer: options?.pointer ?? false, text: options?.text ?? false }),
    start(state) {
      editor.setState(state);
      started = true;
    },
  };
  return hub;
}

/** Typing or deleting in the focused text (not a drag, a fix, a paste or a command). */
function typedInText(u: ViewUpdate): boolean {
  return u.view.hasFocus && u.transactions.length > 0
    && u.transactions.every((t) => t.isUserEvent('input.type') || t.isUserEvent('delete'));
}

/** Runs fn once the next frame is painted, as a background task where the browser has them. */
function afterPaint(fn: () => void): void {
  requestAnimationFrame(() => {
    const scheduler = (globalThis as { scheduler?: { postTask?: (f: () => void, o: { priority: string }) => unknown } }).scheduler;
    if (scheduler?.postTask) void scheduler.postTask(fn, { priority: 'background' });
    else setTimeout(fn, 0);
  });
}
