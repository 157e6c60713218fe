// The stage's tool choice ("Drag moves": Joint / Anchor / Whole body, Alt and Shift switching it
// while held), the hint line naming the edit a drag would make, joint labels over the stage and
// the Undo / Redo buttons. View state only: nothing here is written to the file.
import { redoDepth, undoDepth } from '@codemirror/commands';
import type { EditorView } from '@codemirror/view';
import { framePixel, frameToDevice } from '../stage/coords.ts';
import type { Commands } from './commands.ts';
import type { KeyRouter } from './keys.ts';
import { isTextTarget } from './commands.ts';
import { h, setAttr, setProp } from './dom.ts';
import { dragHint } from './drag-hint.ts';
import type { Resolved } from './view-choice.ts';
import type { Drawn } from './stage-view.ts';
import type { DragTool, Ui, UiState } from './ui.ts';
import './tools.css';

export const TOOLS: { tool: DragTool; label: string; title: string }[] = [
  { tool: 'joint', label: 'Joint', title: "Drag moves the part's joint in this frame or rest pose" },
  { tool: 'anchor', label: 'Anchor', title: "Drag moves the part's image against its joint: its BODYPARTS anchor (hold Alt)" },
  { tool: 'all', label: 'Whole body', title: 'Drag moves the whole body: the frame\'s ALL move, or every joint of a rest pose (hold Shift)' },
];

export interface ToolsHost {
  toolbar: HTMLElement;
  /** The stage column: the hint line goes between the toolbar and the stage. */
  stage: HTMLElement;
  ui: Ui;
  commands: Commands;
  /** The key listener: Alt and Shift held switch the tool. */
  keys: KeyRouter;
  editor: EditorView;
  /** What the stage last drew (the joint labels follow it). */
  drawn: () => Drawn | null;
  resolved: () => Resolved;
}

export interface Tools {
  /** After every refresh: labels follow the frame, the hint the view. */
  update(s: UiState): void;
  /** The part under the pointer (null: none), for the hint. */
  hovered(part: string | null): void;
  /** The row of the hint line (the first-visit tip sits at its end). */
  readonly hintRow: HTMLElement;
}

/** The tool a drag uses now: the held one (Alt/Shift) or the chosen one. */
export const toolInEffect = (s: UiState): DragTool => s.heldTool ?? s.tool;

export function mountTools(host: ToolsHost): Tools {
  const { ui, commands } = host;
  const radios = TOOLS.map((t) => {
    const b = h('button', { type: 'button', role: 'radio', class: 'toggle', 'aria-checked': 'false', title: t.title, text: t.label });
    b.addEventListener('click', () => ui.set({ tool: t.tool }));
    return { t, b };
  });
  const group = h('div', { class: 'group', role: 'radiogroup', 'aria-label': 'Drag moves' },
    h('span', { class: 'group-label', 'aria-hidden': 'true', text: 'Drag moves' }), ...radios.map((r) => r.b));
  // Arrow keys move the choice within the group, as in any radio group (one Tab stop).
  group.addEventListener('keydown', (e) => {
    const step = e.key === 'ArrowRight' || e.key === 'ArrowDown' ? 1 : e.key === 'ArrowLeft' || e.key === 'ArrowUp' ? -1 : 0;
    if (!step) return;
    e.preventDefault();
    const i = TOOLS.findIndex((t) => t.tool === toolInEffect(ui.get()));
    const next = radios[(i + step + radios.length) % radios.length]!;
    ui.set({ tool: next.t.tool });
    next.b.focus();
  });
  const undoButton = h('button', { type: 'button', class: 'tool', title: 'Undo the last edit (Ctrl+Z)', 'aria-keyshortcuts': 'Control+Z', text: 'Undo' });
  const redoButton = h('button', { type: 'button', class: 'tool', title: 'Redo (Ctrl+Shift+Z or Ctrl+Y)', 'aria-keyshortcuts': 'Control+Shift+Z', text: 'Redo' });
  undoButton.addEventListener('click', () => commands.run('undo'));
  redoButton.addEventListener('click', () => commands.run('redo'));
  host.toolbar.prepend(group, h('div', { class: 'group' }, undoButton, redoButton));

  const hint = h('span', { class: 'drag-hint', id: 'drag-hint' });
  const hintRow = h('div', { class: 'hint-row' }, hint);
  host.stage.before(hintRow);
  host.stage.setAttribute('aria-describedby', 'drag-hint');
  const labels = h('div', { class: 'joint-labels', 'aria-hidden': 'true' });
  host.stage.append(labels);

  // Alt and Shift switch the tool while held (outside text fields, where they type).
  const held = (e: KeyboardEvent) => {
    if (e.type === 'keydown' && isTextTarget(e.target)) return;
    const tool: DragTool | null = e.altKey ? 'anchor' : e.shiftKey ? 'all' : null;
    ui.set({ heldTool: tool });
    // Alt alone would open the browser's menu bar in some browsers; on the stage it is a tool key.
    if (e.key === 'Alt' && host.stage.contains(document.activeElement)) e.preventDefault();
  };
  host.keys.watch(held);
  addEventListener('blur', () => ui.set({ heldTool: null }));

  let hoveredPart: string | null = null;
  host.stage.addEventListener('pointerleave', () => tools.hovered(null));
  const updateHint = (s: UiState) => {
    const view = host.resolved().view;
    setProp(hint, 'textContent', dragHint(view, toolInEffect(s), hoveredPart ?? s.selectedPart));
  };
  const editor = host.editor;
  const updateHistory = () => {
    setProp(undoButton, 'disabled', undoDepth(editor.state) === 0);
    setProp(redoButton, 'disabled', redoDepth(editor.state) === 0);
  };
  let shownLabels = '';
  const updateLabels = (s: UiState) => {
    const d = host.drawn();
    const canvas = host.stage.querySelector('canvas');
    if (!s.labels || !d?.layout || !canvas) {
      if (shownLabels !== '') labels.replaceChildren();
      shownLabels = '';
      return;
    }
    const c = canvas.getBoundingClientRect(), st = host.stage.getBoundingClientRect();
    const dpr = d.viewport.dpr;
    const seen = new Set<string>();
    const items: { name: string; x: number; y: number }[] = [];
    for (const j of d.layout.joints) {
      if (seen.has(j.joint)) continue;
      seen.add(j.joint);
      const at = frameToDevice(framePixel(j.col, j.row), d.transform);
      items.push({ name: j.joint, x: c.left - st.left + (at.x + d.transform.zoom / 2) / dpr, y: c.top - st.top + (at.y + d.transform.zoom / 2) / dpr });
    }
    const key = items.map((i) => `${i.name}@${i.x},${i.y}`).join(';');
    if (key === shownLabels) return;
    shownLabels = key;
    labels.replaceChildren(...items.map((i) => {
      const el = h('span', { class: 'joint-label', text: i.name });
      el.style.left = `${i.x}px`;
      el.style.top = `${i.y}px`;
      return el;
    }));
  };
  commands.describe(
    { group: 'Stage', input: 'Hold Alt', does: 'Drag moves the anchor while held (the Anchor tool)' },
    { group: 'Stage', input: 'Hold Shift', does: 'Drag moves the whole body while held (the Whole body tool)' },
  );

  const tools: Tools = {
    hintRow,
    update(s) {
      const inEffect = toolInEffect(s);
      for (const { t, b } of radios) {
        // While Alt or Shift is held the choice shows the tool it switched to (marked as held).
        setAttr(b, 'aria-checked', String(t.tool === inEffect));
        b.classList.toggle('held', s.heldTool !== null && t.tool === inEffect);
        setProp(b, 'tabIndex', t.tool === inEffect ? 0 : -1);
      }
      updateHint(s);
      updateLabels(s);
      updateHistory();
    },
    hovered(part) {
      if (part === hoveredPart) return;
      hoveredPart = part;
      updateHint(ui.get());
    },
  };
  return tools;
}
