// Wiring: the editor (text → model), the stage, the panels and the commands. Text changes and UI
// changes both end in refresh(), which redraws the stage synchronously and updates the panels.
import { EditorView, type ViewUpdate } from '@codemirror/view';
import { dragActive, editorExtensions, editorShadowRoot, setAssets, studioField, studioOf, type AssetSet } from '../editor/index.ts';
import { entryAt, entryKind, frameAnimation } from '../editor/context.ts';
import { loadDemo, type Demo } from '../io/demo.ts';
import { NEW_TEMPLATE } from '../io/templates.ts';
import { frameAt } from '../stage/playback.ts';
import { registerActions } from './actions.ts';
import { isTextTarget } from './commands.ts';
import { h, icon, ICONS, setProp } from './dom.ts';
import { installEditing } from './editing.ts';
import { installHook } from './hook.ts';
import { mountFiles } from './files/index.ts';
import { mountHelp } from './help.ts';
import { mountProblems } from './problems.ts';
import { mountLayerProblems } from './layer-problems.ts';
import { defaultView, viewOptions, withFrame } from './selection.ts';
import { showLineOf } from './text-follow.ts';
import { mountWrapToggle } from './wrap-toggle.ts';
import { buildShell } from './shell.ts';
import { mountSplit } from './split.ts';
import { StageView } from './stage-view.ts';
import { mountStatusBar } from './statusbar.ts';
import { mountTimeline } from './timeline.ts';
import { mountToolbar } from './toolbar.ts';
import { mountTools } from './tools.ts';
import { createUi, type UiState } from './ui.ts';

export async function startApp(parent: HTMLElement): Promise<void> {
  const demoPromise = loadDemo().catch((e: unknown) => e instanceof Error ? e : new Error(String(e)));
  const shell = buildShell(parent);
  const ui = createUi();
  let editor: EditorView | null = null;
  /** Said on the stage until the text is replaced (e.g. the demo failed to load). */
  let startupNote = '';
  let demo: Demo | null = null;
  const studio = () => studioOf(editor!.state);

  const stage = new StageView(shell.stage, shell.stageCanvasHost, ui, studio, () => commands.run('play-pause'));
  const commands = registerActions({
    ui,
    resolved: () => stage.resolved(),
    zoomTo: (level) => stage.zoomTo(level),
    fit: () => stage.fit(),
    newFile: () => replaceText(NEW_TEMPLATE, 'untitled.properties'),
    openDemo: () => demo && replaceText(demo.text, demo.path.split('/').pop()!),
    now: () => performance.now(),
  });

  const updateToolbar = mountToolbar(shell.toolbar, commands, (level) => stage.zoomTo(level));
  const tools = mountTools({ toolbar: shell.toolbar, stage: shell.stage, ui, commands, view: stage, resolved: () => stage.resolved() });
  const updateTimeline = mountTimeline(shell.timeline, ui, commands, (value) => {
    const opt = viewOptions(studio().doc.model).find((o) => o.value === value);
    if (!opt) return;
    const s = ui.get();
    ui.set({ picked: opt.view, selectedPart: null, run: s.playing ? { startedAt: performance.now(), startFrame: 1 } : null });
  }, (view) => showLineOf(editor!, view));
  const updateProblems = mountProblems(shell.problems, () => editor!);
  const updateLayerProblems = mountLayerProblems(shell.problems);
  const updateStatus = mountStatusBar(shell.status);
  mountSplit(shell.workspace, shell.splitter, () => undefined);

  const newButton = h('button', { type: 'button', class: 'tool', title: 'Start from a minimal template (undo brings the text back)' }, icon(ICONS.file), h('span', { text: 'New' }));
  newButton.addEventListener('click', () => commands.run('new-file'));
  const fromImagesButton = h('button', { type: 'button', class: 'tool from-images-button', 'aria-label': 'New from images', title: 'New character from part images (PNG or TGA): a proposed character to check, then create' }, icon(ICONS.images), h('span', { text: 'From images' }));
  fromImagesButton.addEventListener('click', () => commands.run('new-from-images'));
  const demoButton = h('button', { type: 'button', class: 'tool', title: 'Open the demo character again' }, icon(ICONS.demo), h('span', { text: 'Demo' }));
  demoButton.addEventListener('click', () => commands.run('open-demo'));
  shell.headerActions.append(newButton, fromImagesButton, demoButton);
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
  const files = mountFiles({ shell, ui, commands, editor: () => editor, refresh: () => refresh(), fit: () => stage.fit(), resolved: () => stage.resolved() });
  const sessionRead = files.prepare();

  function replaceText(text: string, name: string) {
    const view = editor!;
    startupNote = '';
    view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text }, userEvent: 'input.replace', scrollIntoView: true });
    setProp(shell.fileName, 'textContent', name);
    files.replaced(name);
    ui.set({ picked: defaultView(studio().doc.model), selectedPart: null, run: ui.get().playing ? { startedAt: performance.now(), startFrame: 1 } : null });
    stage.fit();
  }

  function refresh() {
    if (!editor) return;
    const st = studio();
    const s = ui.get();
    const res = stage.resolved();
    stage.render();
    updateToolbar(s);
    tools.update(s);
    updateTimeline(st, s, res);
    updateProblems(st, (pos) => editor!.state.doc.lineAt(Math.min(pos, editor!.state.doc.length)).number);
    updateLayerProblems(st.siblingProblems);
    updateStatus(st, s);
    const errors = st.counts.errors;
    // Refused by the loader, or loaded and crashing later (ADL-ENGINE.md §8): told apart.
    const verdict = st.verdict;
    setProp(shell.loadState, 'className', `load-state ${verdict.kind === 'refused' ? 'refused' : verdict.kind === 'crashes' ? 'crashes' : 'ok'}`);
    setProp(shell.loadState, 'textContent', verdict.kind === 'refused' ? `Game would refuse · ${errors} error${errors === 1 ? '' : 's'}`
      : verdict.kind === 'crashes' ? `Game loads this file, but crashes ${verdict.when}` : 'Game loads this file');
    const stale = stage.drawn?.stale ?? false;
    const notes: string[] = startupNote ? [startupNote] : [];
    if (st.refused) notes.push(`The game would refuse this file (${errors} error${errors === 1 ? '' : 's'}, see Problems). The stage shows what the text still defines.`);
    if (stage.tooLarge) notes.push('This frame is too large to preview live (over 2048 × 2048 pixels).');
    else if (stale) notes.push(`${res.title} cannot be built from the text right now; showing the last frame that could.`);
    setProp(shell.stageBanner, 'hidden', notes.length === 0);
    setProp(shell.stageBanner, 'textContent', notes.join(' '));
    shell.stageBanner.classList.toggle('error', st.refused);
    setProp(shell.stageEmpty, 'hidden', stage.drawn !== null);
    setProp(shell.stageEmpty, 'textContent', stage.drawn ? '' : 'Nothing to draw yet: the text needs CONFIG (SIZE and ORIGINX) and an animation or skeleton.');
  }

  // Playback runs on animation frames, only while playing; the frame is a pure function of time.
  let raf = 0;
  let lastDelay: number | null | undefined;
  function tick() {
    raf = 0;
    const s = ui.get();
    if (!s.playing || !s.picked) return;
    const res = stage.resolved();
    if (!res.view || res.view.kind !== 'animation' || res.count < 2) {
      ui.set({ playing: false, run: null });
      return;
    }
    const now = performance.now();
    let run = s.run ?? { startedAt: now, startFrame: res.view.frame };
    if (lastDelay !== undefined && lastDelay !== res.delay) run = { startedAt: now, startFrame: res.view.frame };
    lastDelay = res.delay;
    const step = frameAt(run, now, res.delay, s.speed, res.count, s.loop);
    ui.set({ run, picked: step.frame !== res.view.frame ? withFrame(s.picked, step.frame) : s.picked, ...(step.ended ? { playing: false, run: null } : {}) });
    if (ui.get().playing) raf = requestAnimationFrame(tick);
  }

  // While an editor update is handled, UI changes wait for the one refresh that follows it.
  let batching = false;
  ui.subscribe((s: UiState, prev: UiState) => {
    if (!s.playing) lastDelay = undefined;
    if (s.playing && !raf) raf = requestAnimationFrame(tick);
    if (batching) return;
    const onlyPointer = Object.keys(s).every((k) => k === 'pointer' || s[k as keyof UiState] === prev[k as keyof UiState]);
    if (onlyPointer && editor) updateStatus(studio(), s);
    else refresh();
  });

  // An edit inside an animation's frame brings that animation (and, paused, that frame) on stage.
  function followEdit(u: ViewUpdate) {
    if (!u.docChanged || !u.transactions.some((t) => t.isUserEvent('input') || t.isUserEvent('delete'))) return;
    if (u.transactions.some((t) => t.isUserEvent('input.replace'))) return;
    const doc = studioOf(u.state).doc;
    const entry = entryAt(doc, u.state.selection.main.head);
    if (!entry) return;
    const s = ui.get();
    const kind = entryKind(doc, entry);
    const animName = kind === 'frame' ? frameAnimation(entry.key) : kind === 'animation' ? entry.key.toUpperCase() : null;
    const anim = animName ? doc.model.animations.get(animName) : undefined;
    if (!anim || anim.frameCount < 1) return;
    const frameNo = kind === 'frame' ? Number(entry.key.slice(entry.key.lastIndexOf('_') + 1)) : 1;
    const same = s.picked?.kind === 'animation' && s.picked.animation === anim.name;
    if (same && (s.playing || kind === 'animation')) return;
    const frame = s.playing ? 1 : Math.min(Math.max(1, frameNo), anim.frameCount);
    ui.set({ picked: { kind: 'animation', animation: anim.name, frame }, run: s.playing ? { startedAt: performance.now(), startFrame: frame } : null });
  }

  document.addEventListener('keydown', (e) => {
    if (e.defaultPrevented || e.ctrlKey || e.metaKey || e.altKey || isTextTarget(e.target)) return;
    const inStage = shell.stage.contains(document.activeElement);
    const c = commands.forKey(e.key, inStage);
    if (!c || (e.key === ' ' && !inStage)) return;
    e.preventDefault();
    commands.run(c.id);
  });

  const [loaded] = await Promise.all([demoPromise, stage.start(), sessionRead]);
  let text = NEW_TEMPLATE;
  let assets: AssetSet = { images: new Map(), unreadable: new Map(), ready: false };
  if (loaded instanceof Error) {
    setProp(shell.fileName, 'textContent', 'untitled.properties');
    startupNote = `The demo could not be loaded (${loaded.message}); this is the New template.`;
    setProp(demoButton, 'disabled', true);
  } else {
    demo = loaded;
    text = loaded.text;
    assets = { images: loaded.images, unreadable: loaded.unreadable, ready: true };
    setProp(shell.fileName, 'textContent', loaded.path.split('/').pop()!);
    help.showTip(tools.hintRow);
  }
  // A drag on the stage is under way: the text has no focus and the pointer is the stage's.
  const shadow = editorShadowRoot(shell.editorHost, () => editor?.state.field(dragActive, false) === true && !editor.hasFocus);
  // The editor's block contains its size and layout, so a drag step lays out the edited line, not
  // the page (styles.css, containment). Its tooltips live next to it: a box with contained layout
  // holds its fixed-position content, and the host's overflow would clip them at the stage.
  const mount = document.createElement('div');
  mount.className = 'cm-mount';
  Object.assign(mount.style, { height: '100%', position: 'relative', contain: 'size layout' });
  const tooltipLayer = document.createElement('div');
  tooltipLayer.className = 'cm-tooltip-layer';
  shadow.append(mount, tooltipLayer);
  editor = new EditorView({
    parent: mount,
    root: shadow,
    state: files.initialState(text, editorExtensions({
        label: 'ADL text',
        tooltipParent: tooltipLayer,
        currentView: () => stage.resolved().view,
        onUpdate: (u) => {
          if (u.state.field(studioField) === u.startState.field(studioField)) return;
          batching = true;
          try {
            followEdit(u);
          } finally {
            batching = false;
          }
          refresh();
        },
      })),
  });
  editor.dispatch({ effects: setAssets.of({ ...assets, ready: true }) });
  ui.set({ picked: defaultView(studio().doc.model) });
  stage.refit(true);
  refresh();
  // Direct manipulation on stage and the editing commands (src/app/editing.ts).
  installEditing({ shell, ui, stage, commands, editor, hovered: (part) => tools.hovered(part) });
  tools.attach(editor);
  installHook({ editor, ui, stage, commands });
  mountWrapToggle(shell.source.querySelector('.pane-head')!, editor);
  files.start(assets, shell.fileName.textContent ?? 'untitled.properties');
}
