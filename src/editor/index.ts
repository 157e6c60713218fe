// The ADL source editor: CodeMirror with the model field, core-driven colouring, live lint
// marks, completion and joint hover. Everything here edits only through transactions.
import { autocompletion, completionKeymap } from '@codemirror/autocomplete';
import { defaultKeymap, history, historyKeymap } from '@codemirror/commands';
import { lintGutter, lintKeymap } from '@codemirror/lint';
import { Compartment, EditorState, type Extension } from '@codemirror/state';
import {
  drawSelection, EditorView, highlightActiveLine, highlightActiveLineGutter, highlightSpecialChars, keymap, lineNumbers, tooltips,
  type ViewUpdate,
} from '@codemirror/view';
import type { View } from '../adl/index.ts';
import { adlCompletions } from './complete.ts';
import { dragActive, joinDragSteps } from './drag-history.ts';
import { adlHighlight } from './highlight.ts';
import { jointHover } from './hover.ts';
import { adlLint } from './lint.ts';
import { studioState } from './state.ts';
import { adlTheme } from './theme.ts';
import { typeOverSelection } from './typeover.ts';

export { dragActive } from './drag-history.ts';
export { editorShadowRoot } from './root.ts';
export { adlField, assetsField, setAssets, studioField, studioOf, EMPTY_ASSETS, type AssetSet, type Studio } from './state.ts';

export interface EditorOptions {
  /** What the stage shows, for joint hover. */
  currentView: () => View | null;
  /** Called after every update (the app looks at what changed). */
  onUpdate?: (update: ViewUpdate) => void;
  /** Accessible label of the text area. */
  label?: string;
  /** Where tooltips go, when not in the editor's own element. */
  tooltipParent?: HTMLElement;
}

/** The ADL language support without the view-independent state (usable in tests with a state). */
export function adlLanguage(options: EditorOptions): Extension {
  return [
    studioState,
    adlHighlight,
    adlLint,
    lintGutter(),
    jointHover(options.currentView),
    autocompletion({ override: [adlCompletions], activateOnTyping: true, icons: false }),
  ];
}

/** Search is only needed once asked for: it loads on the first Ctrl+F (or Cmd+F). */
const searchSlot = new Compartment();

function openSearchLazily(view: EditorView): boolean {
  void import('@codemirror/search').then((m) => {
    view.dispatch({ effects: searchSlot.reconfigure([m.search({ top: true }), keymap.of(m.searchKeymap), m.highlightSelectionMatches()]) });
    m.openSearchPanel(view);
  });
  return true;
}

export function editorExtensions(options: EditorOptions): Extension {
  return [
    lineNumbers(),
    highlightActiveLineGutter(),
    highlightSpecialChars(),
    // Drag steps join into one undo step (see drag-history.ts).
    history({ joinToEvent: joinDragSteps }),
    dragActive,
    drawSelection(),
    highlightActiveLine(),
    searchSlot.of(keymap.of([{ key: 'Mod-f', run: openSearchLazily, preventDefault: true }])),
    EditorState.tabSize.of(4),
    keymap.of([...completionKeymap, ...defaultKeymap, ...historyKeymap, ...lintKeymap]),
    adlLanguage(options),
    adlTheme,
    EditorView.contentAttributes.of({ 'aria-label': options.label ?? 'ADL text', spellcheck: 'false', autocapitalize: 'off', autocorrect: 'off', tabindex: '0' }),
    typeOverSelection,
    EditorView.updateListener.of((u) => options.onUpdate?.(u)),
    options.tooltipParent ? tooltips({ parent: options.tooltipParent }) : [],
  ];
}

