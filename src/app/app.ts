// Wiring: the state hub first (editor, UI store, commands, the refresh scheduler), then the
// panels, the file features, the editing features and the stage view, each given what it uses;
// then the document. Every change ends in the hub's refresh, which redraws the registered views.
import { loadDemo, type Demo } from '../io/demo.ts';
import { NEW_TEMPLATE } from '../io/templates.ts';
import { registerActions } from './actions.ts';
import { h, icon, ICONS, setProp } from './dom.ts';
import { installEditing } from './editing/index.ts';
import { mountFiles } from './files/index.ts';
import { followEdit } from './follow-edit.ts';
import { mountHelp } from './help.ts';
import { createHub } from './hub.ts';
import { routeKeys } from './keys.ts';
import { mountLayerProblems } from './layer-problems.ts';
import { runPlayback } from './playback-loop.ts';
import { mountProblems } from './problems.ts';
import { buildShell } from './shell.ts';
import { mountSplit } from './split.ts';
import { mountStageNotes } from './stage-notes.ts';
import { StageView } from './stage-view.ts';
import { mountStatusBar } from './statusbar.ts';
import { installTestProbe } from './test-probe.ts';
import { showLineOf } from './text-follow.ts';
import { mountTimeline } from './timeline.ts';
import { mountToolbar } from './toolbar.ts';
import { mountTools } from './tools.ts';
import { defaultView, viewOptions } from './view-choice.ts';
import { mountWrapToggle } from './wrap-toggle.ts';

export async function startApp(parent: HTMLElement): Promise<void> {
  const demoPromise = loadDemo().catch((e: unknown) => e instanceof Error ? e : new Error(String(e)));
  const shell = buildShell(parent);
  const hub = createHub(shell);
  const { ui, commands, editor } = hub;
  let demo: Demo | null = null;
  registerActions(commands, {
    ui, resolved: hub.resolved, zoomTo: (level) => stage.zoomTo(level), fit: () => stage.fit(), now: () => performance.now(),
    newFile: () => replaceText(NEW_TEMPLATE, 'untitled.properties'),
    openDemo: () => demo && replaceText(demo.text, demo.path.split('/').pop()!),
  });
  const keys = routeKeys(commands, shell.stage);
  const updateToolbar = mountToolbar(shell.toolbar, commands, (level) => stage.zoomTo(level));
  const tools = mountTools({ toolbar: shell.toolbar, stage: shell.stage, ui, commands, keys, editor, drawn: () => stage.shown().drawn, resolved: hub.resolved });
  const updateTimeline = mountTimeline(shell.timeline, ui, commands, (value) => pickView(value), (view) => showLineOf(editor, view));
  const updateProblems = mountProblems(shell.problems, editor);
  const updateLayerProblems = mountLayerProblems(shell.problems);
  const updateStatus = mountStatusBar(shell.status);
  mountSplit(shell.workspace, shell.splitter, () => undefined);
  const demoButton = mountHeaderButtons(shell.headerActions, (id) => commands.run(id));
  // Help (the "Keyboard and mouse" sheet): the pan and zoom gestures are the stage view's own.
  const help = mountHelp(shell.root, shell.headerActions, commands);
  commands.describe(
    { group: 'Stage', input: 'Mouse wheel', does: 'Zoom at the pointer' },
    { group: 'Stage', input: 'Middle-drag or Space+drag', does: 'Pan the stage' },
    { group: 'Text', input: 'Ctrl+Space', does: 'Complete a key, a joint or a skeleton name' },
    { group: 'Text', input: 'Ctrl+F', does: 'Search the text' },
    { group: 'Text', input: 'Ctrl+Shift+M', does: 'Quick fixes for the problem at the cursor' },
  );
  // Drops, Open/Save, the Parts panel, exports and the autosaved session (src/app/files/).
  const files = mountFiles({
    shell, ui, commands, editor, extensions: hub.extensions, extend: hub.extend, refresh: hub.refresh, fit: () => stage.fit(), resolved: hub.resolved,
  });
  const sessionRead = files.prepare();
  // Direct manipulation on stage and the editing commands (src/app/editing/), given to the stage view.
  const editing = installEditing(hub, shell, (part) => tools.hovered(part));
  const stage = new StageView(shell.stage, shell.stageCanvasHost, ui, hub.studio, editing.interaction, () => commands.run('play-pause'));
  commands.register(...stage.keyCommands());
  const notes = mountStageNotes(shell, () => stage.shown());
  runPlayback(ui, hub.resolved);
  hub.onStudioUpdate((u) => followEdit(u, ui));
  hub.onRefresh(() => stage.render());
  hub.onRefresh((_st, s) => updateToolbar(s));
  hub.onRefresh((_st, s) => tools.update(s));
  hub.onRefresh((st, s, res) => updateTimeline(st, s, res));
  hub.onRefresh((st) => updateProblems(st, (pos) => editor.state.doc.lineAt(Math.min(pos, editor.state.doc.length)).number), { text: true });
  hub.onRefresh((st) => updateLayerProblems(st.siblingProblems));
  hub.onRefresh((st, s) => updateStatus(st, s), { pointer: true });
  hub.onRefresh((st, _s, res) => notes.update(st, res));

  function pickView(value: string) {
    const opt = viewOptions(hub.studio().doc.model).find((o) => o.value === value);
    if (!opt) return;
    ui.set({ picked: opt.view, selectedPart: null, run: ui.get().playing ? { startedAt: performance.now(), startFrame: 1 } : null });
  }

  function replaceText(text: string, name: string) {
    notes.startupNote = '';
    editor.dispatch({ changes: { from: 0, to: editor.state.doc.length, insert: text }, userEvent: 'input.replace', scrollIntoView: true });
    setProp(shell.fileName, 'textContent', name);
    files.replaced(name);
    ui.set({ picked: defaultView(hub.studio().doc.model), selectedPart: null, run: ui.get().playing ? { startedAt: performance.now(), startFrame: 1 } : null });
    stage.fit();
  }

  const [loaded] = await Promise.all([demoPromise, stage.start(), sessionRead]);
  const library = loaded instanceof Error ? { images: new Map(), unreadable: new Map() } : { images: loaded.images, unreadable: loaded.unreadable };
  if (loaded instanceof Error) {
    notes.startupNote = `The demo could not be loaded (${loaded.message}); this is the New template.`;
    setProp(demoButton, 'disabled', true);
  } else {
    demo = loaded;
    help.showTip(tools.hintRow);
  }
  setProp(shell.fileName, 'textContent', demo ? demo.path.split('/').pop()! : 'untitled.properties');
  hub.start(files.initialState(demo?.text ?? NEW_TEMPLATE));
  files.hold(library);
  ui.set({ picked: defaultView(hub.studio().doc.model) });
  stage.refit(true);
  hub.refresh();
  editing.update();
  // Tests and benchmarks read the app through this probe; a production build leaves it out.
  if (import.meta.env.MODE === 'e2e') installTestProbe({ editor, ui, stage, commands });
  mountWrapToggle(shell.source.querySelector('.pane-head')!, editor);
  files.start(library, shell.fileName.textContent ?? 'untitled.properties');
}

/** New, From images and Demo in the header; returns the Demo button (disabled when the demo cannot load). */
function mountHeaderButtons(parent: HTMLElement, run: (id: string) => void): HTMLButtonElement {
  const newButton = h('button', { type: 'button', class: 'tool', title: 'Start from a minimal template (undo brings the text back)' }, icon(ICONS.file), h('span', { text: 'New' }));
  newButton.addEventListener('click', () => run('new-file'));
  const fromImagesButton = h('button', { type: 'button', class: 'tool from-images-button', 'aria-label': 'New from images', title: 'New character from part images (PNG or TGA): a proposed character to check, then create' }, icon(ICONS.images), h('span', { text: 'From images' }));
  fromImagesButton.addEventListener('click', () => run('new-from-images'));
  const demoButton = h('button', { type: 'button', class: 'tool', title: 'Open the demo character again' }, icon(ICONS.demo), h('span', { text: 'Demo' }));
  demoButton.addEventListener('click', () => run('open-demo'));
  parent.append(newButton, fromImagesButton, demoButton);
  return demoButton;
}
