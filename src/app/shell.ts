// The page's skeleton: header, the source column (editor + problems), the splitter, the stage
// column (toolbar, stage, timeline) and the status bar. Panels fill in their parts.
import { h } from './dom.ts';

export interface Shell {
  root: HTMLElement;
  fileName: HTMLElement;
  headerActions: HTMLElement;
  loadState: HTMLElement;
  workspace: HTMLElement;
  source: HTMLElement;
  editorHost: HTMLElement;
  problems: HTMLElement;
  splitter: HTMLElement;
  stageColumn: HTMLElement;
  toolbar: HTMLElement;
  stage: HTMLElement;
  stageCanvasHost: HTMLElement;
  stageBanner: HTMLElement;
  stageEmpty: HTMLElement;
  timeline: HTMLElement;
  status: HTMLElement;
}

export function buildShell(parent: HTMLElement): Shell {
  const fileName = h('span', { class: 'file-name', text: 'Loading…' });
  const headerActions = h('div', { class: 'header-actions' });
  const loadState = h('div', { class: 'load-state', role: 'status' });
  const header = h('header', { class: 'topbar' },
    h('div', { class: 'brand' }, h('span', { class: 'brand-mark', 'aria-hidden': 'true' }), h('span', { class: 'brand-name', text: 'ADL Studio' })),
    h('div', { class: 'file' }, h('span', { class: 'file-label', text: 'File' }), fileName),
    headerActions,
    loadState,
  );

  const editorHost = h('div', { class: 'editor-host', 'data-text-input': 'true' });
  const source = h('section', { class: 'pane source-pane', 'aria-label': 'ADL source' },
    h('div', { class: 'pane-head' }, h('h2', { text: 'Source' }), h('span', { class: 'pane-hint', text: 'Ctrl+Space completes · hover a joint to locate it' })),
    editorHost,
  );
  const problems = h('section', { class: 'problems', 'aria-label': 'Problems' });
  const sourceColumn = h('div', { class: 'column source-column' }, source, problems);

  const splitter = h('div', {
    class: 'splitter', role: 'separator', tabindex: 0, 'aria-label': 'Resize source and stage',
    'aria-orientation': 'vertical', 'aria-valuemin': 20, 'aria-valuemax': 80, 'aria-valuenow': 37,
  });

  const toolbar = h('div', { class: 'toolbar', role: 'toolbar', 'aria-label': 'Stage tools' });
  const stageCanvasHost = h('div', { class: 'stage-canvas' });
  const stageBanner = h('div', { class: 'stage-banner', role: 'status', hidden: true });
  const stageEmpty = h('div', { class: 'stage-empty', hidden: true });
  const stage = h('section', { class: 'stage', 'aria-label': 'Character stage', tabindex: 0, 'aria-roledescription': 'stage' },
    stageCanvasHost, stageBanner, stageEmpty);
  const timeline = h('section', { class: 'timeline', 'aria-label': 'Timeline' });
  const stageColumn = h('div', { class: 'column stage-column' }, toolbar, stage, timeline);

  const workspace = h('main', { class: 'workspace' }, sourceColumn, splitter, stageColumn);
  // The values sit in a row of their own, laid out apart from the page (styles.css, containment).
  const status = h('div', { class: 'status-row' });
  const root = h('div', { class: 'app' }, header, workspace, h('footer', { class: 'statusbar', 'aria-label': 'Status' }, status));
  parent.classList.remove('boot');
  parent.replaceChildren(root);
  return {
    root, fileName, headerActions, loadState, workspace, source, editorHost, problems, splitter, stageColumn,
    toolbar, stage, stageCanvasHost, stageBanner, stageEmpty, timeline, status,
  };
}
