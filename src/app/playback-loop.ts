// Playback runs on animation frames, only while playing; the frame is a pure function of time.
import { frameAt } from '../stage/playback.ts';
import type { Ui } from './ui.ts';
import { withFrame, type Resolved } from './view-choice.ts';

export function runPlayback(ui: Ui, resolved: () => Resolved): void {
  let raf = 0;
  let lastDelay: number | null | undefined;
  function tick() {
    raf = 0;
    const s = ui.get();
    if (!s.playing || !s.picked) return;
    const res = resolved();
    if (!res.view || res.view.kind !== 'animation' || res.count < 2) {
      ui.set({ playing: false, run: null });
      return;
    }
    const now = performance.now();
    let run = s.run ?? { startedAt: now, startFrame: res.view.frame };
    // A changed DELAY restarts the run from the frame shown, so the frame does not jump.
    if (lastDelay !== undefined && lastDelay !== res.delay) run = { startedAt: now, startFrame: res.view.frame };
    lastDelay = res.delay;
    const step = frameAt(run, now, res.delay, s.speed, res.count, s.loop);
    ui.set({ run, picked: step.frame !== res.view.frame ? withFrame(s.picked, step.frame) : s.picked, ...(step.ended ? { playing: false, run: null } : {}) });
    if (ui.get().playing) raf = requestAnimationFrame(tick);
  }
  ui.subscribe((s) => {
    if (!s.playing) lastDelay = undefined;
    if (s.playing && !raf) raf = requestAnimationFrame(tick);
  });
}
