// The editor's dark theme and the ADL token colours (CodeMirror themes scope themselves, so they
// win over its base theme without !important).
import { EditorView } from '@codemirror/view';

export const adlTheme = EditorView.theme(
  {
    '&': { color: '#c9d1e0', backgroundColor: '#161922', height: '100%', fontSize: '13px' },
    // Each line its own stacking context: a drag step repaints the line it rewrote, and Chromium
    // reuses the painting of the others (see the containment notes in styles.css).
    '.cm-line': { isolation: 'isolate' },
    '.cm-scroller': { fontFamily: 'ui-monospace, "JetBrains Mono", "Cascadia Mono", Menlo, Consolas, monospace', lineHeight: '1.55' },
    '.cm-content': { caretColor: '#ffcf6e', padding: '6px 0' },
    '&.cm-focused .cm-cursor': { borderLeftColor: '#ffcf6e', borderLeftWidth: '2px' },
    // The focus ring is drawn over the scroller (its own stacking context, z-index 0): as an
    // outline of the editor, Firefox painted it under the gutter and the scrollbars, and Tab into
    // the text showed no focus there.
    '&.cm-focused': { outline: 'none' },
    '&.cm-focused::after': { content: '""', position: 'absolute', inset: '0', border: '1px solid #6f9bff80', pointerEvents: 'none', zIndex: '1' },
    '.cm-gutters': { backgroundColor: '#12151c', color: '#7f889c', border: 'none', borderRight: '1px solid #232835' },
    '.cm-activeLineGutter': { backgroundColor: '#1b2030', color: '#aeb7c8' },
    '.cm-activeLine': { backgroundColor: '#1b20304d' },
    '&.cm-focused > .cm-scroller > .cm-selectionLayer .cm-selectionBackground, .cm-selectionBackground, ::selection': {
      backgroundColor: '#2f4a6e !important',
    },
    '.cm-tooltip': { backgroundColor: '#222837', color: '#dbe2ef', border: '1px solid #39415a', borderRadius: '6px' },
    '.cm-tooltip-autocomplete > ul > li[aria-selected]': { backgroundColor: '#2f4a6e', color: '#fff' },
    '.cm-completionDetail': { color: '#9aa3b6', fontStyle: 'normal', marginLeft: '1em' },
    '.cm-tooltip-lint': { padding: '0' },
    '.cm-diagnostic': { padding: '6px 10px', maxWidth: '46em' },
    '.cm-diagnosticAction': { backgroundColor: '#3c6df0', borderRadius: '4px' },
    '.cm-diagnosticSource': { color: '#9aa3b6' },
    '.cm-panels': { backgroundColor: '#1b1f2b', color: '#dbe2ef' },
    '.cm-searchMatch': { backgroundColor: '#6c5a1d88' },
    '.cm-adl-comment': { color: '#8a94a9', fontStyle: 'italic' },
    '.cm-adl-reserved': { color: '#ff9e64', fontWeight: '600' },
    '.cm-adl-skeleton': { color: '#bb9af7', fontWeight: '600' },
    '.cm-adl-anim': { color: '#7aa2f7', fontWeight: '600' },
    '.cm-adl-frame': { color: '#7dcfff' },
    '.cm-adl-key': { color: '#c0caf5' },
    '.cm-adl-word': { color: '#f7768e' },
    '.cm-adl-joint': { color: '#9ece6a' },
    '.cm-adl-number': { color: '#e0af68' },
    '.cm-adl-ref': { color: '#bb9af7' },
    '.cm-adl-path': { color: '#73daca' },
    '.cm-adl-hover': { padding: '6px 10px', fontSize: '12px', lineHeight: '1.5' },
    '.cm-adl-hover-title': { fontWeight: '600', color: '#9ece6a' },
  },
  { dark: true },
);
