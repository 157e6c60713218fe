// Animation edits in the UI: the timeline's Delay field (seconds, with the game's 1/16 s minimum
// said when it applies), Delete animation (asked first), and a pose copied and pasted on the
// stage (Ctrl+C / Ctrl+V): the shown frame's moves, or the selected part's move, as text edits.
import type { EditorView } from '@codemirror/view';
import type { View } from '../adl/index.ts';
import {
  deleteAnimation, frameMoves, frameOwnMove, MIN_DELAY, movesText, parseMoves, pasteMoves, secondsText, setDelay, type EditResult, type Move,
} from '../adl/index.ts';
import type { Studio } from '../editor/state.ts';
import type { Commands } from './commands.ts';
import type { Confirm } from './confirm-dialog.ts';
import { h, setProp } from './dom.ts';
import type { EditCommand } from './editing/commands.ts';
import type { Notice } from './notice.ts';
import type { Resolved } from './view-choice.ts';
import type { Ui } from './ui.ts';
import './anim-edit.css';

export interface AnimEditHost {
  ui: Ui;
  editor: EditorView;
  studio: () => Studio;
  resolved: () => Resolved;
  notice: Notice;
  confirm: Confirm;
  commands: Commands;
  /** The timeline (the Delay field joins its bar) and the stage (copy and paste while it has focus). */
  timeline: HTMLElement;
  stage: HTMLElement;
}

type FrameView = Extract<View, { kind: 'animation' }>;

export function installAnimEdits(host: AnimEditHost): { commands: EditCommand[]; update: () => void } {
  const { ui, notice } = host;
  const frameView = (): FrameView | null => {
    const v = host.resolved().view;
    return v?.kind === 'animation' ? v : null;
  };
  const write = (r: EditResult, userEvent: string): boolean => {
    if (!r.ok) {
      notice.alert(r.reason);
      return false;
    }
    if (r.changes.length > 0) {
      host.editor.dispatch({ changes: r.changes, userEvent, scrollIntoView: true, ...(r.selection !== undefined ? { selection: { anchor: r.selection } } : {}) });
    }
    return true;
  };

  // Delay, in seconds, for the animation on stage.
  const input = h('input', { id: 'delay-input', type: 'number', class: 'number-field', min: 0, step: 0.01, inputmode: 'decimal', title: 'Seconds each frame is shown (the DELAY of the animation)' });
  const unit = h('span', { class: 'field-label', 'aria-hidden': 'true', text: 's' });
  const note = h('span', { class: 'delay-note', id: 'delay-note' });
  input.setAttribute('aria-describedby', 'delay-note');
  const group = h('div', { class: 'group delay-group' },
    h('label', { class: 'field', for: 'delay-input' }, h('span', { class: 'field-label', text: 'Delay' })), input, unit, note);
  // Beside the animation it belongs to (a row of its own took the stage's room in small windows).
  const bar = host.timeline.querySelector('.timeline-bar') ?? host.timeline;
  const animSelect = bar.querySelector('select');
  if (animSelect) animSelect.after(group);
  else bar.append(group);
  // While the artist types, the field keeps what they typed; otherwise it shows the text's DELAY.
  let typing = false;
  let shownFor = '';
  input.addEventListener('input', () => {
    typing = true;
  });
  input.addEventListener('blur', () => {
    typing = false;
    update();
  });
  input.addEventListener('change', () => {
    typing = false;
    const v = frameView();
    if (!v || input.value.trim() === '') return update();
    if (!write(setDelay(host.studio().doc, v.animation, Number(input.value)), 'input.delay')) update();
  });
  input.addEventListener('keydown', (e) => {
    if (e.key === 'Escape') {
      typing = false;
      update();
      input.blur();
    }
  });

  function update() {
    const v = frameView();
    const anim = v ? host.studio().doc.model.animations.get(v.animation) : undefined;
    const delay = anim?.delay ?? null;
    setProp(input, 'disabled', !anim);
    const showing = v?.animation ?? '';
    if (showing !== shownFor) typing = false;
    shownFor = showing;
    if (!typing) {
      const text = delay === null ? '' : secondsText(delay);
      if (input.value !== text) input.value = text;
    }
    setProp(note, 'textContent', delay !== null && delay < MIN_DELAY ? `the game shows each frame ${MIN_DELAY} s (1/16 s, its minimum)` : '');
  }

  const commands: EditCommand[] = [{
    id: 'delete-animation', label: 'Delete animation…', group: 'animation',
    title: 'Delete this animation and all its frames',
    available: () => frameView() !== null && host.studio().doc.model.animations.size > 1,
    run() {
      const v = frameView();
      if (!v) return notice.alert('Show an animation first: it is the one deleted.');
      const anim = host.studio().doc.model.animations.get(v.animation);
      const n = anim?.frameCount ?? 0;
      host.confirm({
        title: `Delete ${v.animation}?`,
        message: `${v.animation} and its ${n} frame${n === 1 ? '' : 's'} are removed from the text (Undo brings them back).`,
        action: 'Delete',
        run: () => {
          const before = [...host.studio().doc.model.animations.keys()];
          if (!write(deleteAnimation(host.studio().doc, v.animation), 'delete.animation')) return;
          // Show the animation that was next to it.
          const left = [...host.studio().doc.model.animations.keys()];
          const next = left[Math.min(before.indexOf(v.animation), left.length - 1)];
          if (next) ui.set({ picked: { kind: 'animation', animation: next, frame: 1 }, playing: false, run: null });
        },
      });
    },
  }];

  // Copy and paste a pose while the stage has the focus.
  let copied: { text: string; mode: 'pose' | 'merge' } | null = null;
  const onStage = () => host.stage.contains(document.activeElement);
  document.addEventListener('copy', (e) => {
    if (!onStage()) return;
    const v = frameView();
    const frame = v ? host.studio().doc.model.animations.get(v.animation)?.frames.get(v.frame) : undefined;
    if (!v || !frame) return notice.alert('Show an animation frame first: its moves are what is copied.');
    const part = ui.get().selectedPart;
    let moves: Move[], mode: 'pose' | 'merge', what: string;
    if (part) {
      mode = 'merge';
      moves = [{ joint: part, ...frameOwnMove(frame, part) }];
      what = `${part}'s move in ${v.animation} frame ${v.frame}`;
    } else {
      mode = 'pose';
      moves = frameMoves(frame);
      what = `the pose of ${v.animation} frame ${v.frame}`;
    }
    const text = movesText(moves);
    e.clipboardData?.setData('text/plain', text);
    e.preventDefault();
    copied = { text, mode };
    notice.status(`Copied ${what}${text ? `: ${text}` : ' (no moves)'}. Ctrl+V on the stage pastes it into the frame shown.`);
  });
  document.addEventListener('paste', (e) => {
    if (!onStage()) return;
    e.preventDefault();
    const v = frameView();
    if (!v) return notice.alert('Show an animation frame first: the moves are pasted into it.');
    const text = e.clipboardData?.getData('text/plain') ?? copied?.text ?? '';
    const moves = parseMoves(text);
    if (!moves) return notice.alert('The clipboard holds no moves (such as HEAD 1,-1;ARM_FRONT 0,1): copy a frame on the stage with Ctrl+C first.');
    // A whole frame's pose replaces the frame's; one part's move sets that joint only.
    const mode = copied && copied.text === text ? copied.mode : moves.length === 1 ? 'merge' : 'pose';
    if (write(pasteMoves(host.studio().doc, v.animation, v.frame, moves, mode), 'input.paste')) {
      notice.status(`Pasted into ${v.animation} frame ${v.frame}.`);
    }
  });

  return { commands, update };
}
