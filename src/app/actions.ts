// The app's commands: playback, stepping, zoom, overlay toggles, New and the demo.
import { clampLevel } from '../stage/camera.ts';
import { SPEEDS, stepFrame } from '../stage/playback.ts';
import type { Commands } from './commands.ts';
import { withFrame, type Resolved } from './view-choice.ts';
import { TOGGLES } from './toolbar.ts';
import type { Ui } from './ui.ts';

export interface ActionHost {
  ui: Ui;
  resolved: () => Resolved;
  zoomTo: (level: number) => void;
  fit: () => void;
  newFile: () => void;
  openDemo: () => void;
  now: () => number;
}

export function registerActions(commands: Commands, host: ActionHost): void {
  const { ui } = host;
  const step = (dir: number) => {
    const res = host.resolved();
    const s = ui.get();
    if (!res.view || res.view.kind !== 'animation' || !s.picked) return;
    ui.set({ picked: withFrame(s.picked, stepFrame(res.view.frame, dir, res.count)), playing: false, run: null });
  };
  commands.register(
    {
      id: 'play-pause', label: 'Play / Pause', keys: [' '], scope: 'stage',
      run() {
        const s = ui.get();
        if (s.playing) return ui.set({ playing: false, run: null });
        const res = host.resolved();
        if (!res.view || res.view.kind !== 'animation' || res.count < 2 || !s.picked) return;
        // Without loop, playing from the last frame starts over.
        const from = !s.loop && res.view.frame >= res.count ? 1 : res.view.frame;
        ui.set({ playing: true, picked: withFrame(s.picked, from), run: { startedAt: host.now(), startFrame: from } });
      },
    },
    { id: 'prev-frame', label: 'Previous frame', keys: [','], run: () => step(-1) },
    { id: 'next-frame', label: 'Next frame', keys: ['.'], run: () => step(1) },
    { id: 'zoom-in', label: 'Zoom in', keys: ['+', '='], run: () => host.zoomTo(clampLevel(ui.get().camera.level + 1)) },
    { id: 'zoom-out', label: 'Zoom out', keys: ['-', '_'], run: () => host.zoomTo(clampLevel(ui.get().camera.level - 1)) },
    { id: 'zoom-fit', label: 'Fit', keys: ['0'], run: () => host.fit() },
    { id: 'toggle-loop', label: 'Loop', run: () => ui.set({ loop: !ui.get().loop }) },
    { id: 'new-file', label: 'New', run: () => host.newFile() },
    { id: 'open-demo', label: 'Demo', run: () => host.openDemo() },
  );
  for (const t of TOGGLES) {
    commands.register({ id: t.id, label: t.label, run: () => ui.set({ [t.key]: !ui.get()[t.key] }) });
  }
  for (const speed of SPEEDS) {
    commands.register({
      id: `speed-${speed}`, label: `Speed ${speed}×`,
      run() {
        const s = ui.get();
        // Restart the run from the frame shown so the change of pace does not jump frames.
        const res = host.resolved();
        const run = s.playing && res.view?.kind === 'animation' ? { startedAt: host.now(), startFrame: res.view.frame } : s.run;
        ui.set({ speed, run });
      },
    });
  }
}
