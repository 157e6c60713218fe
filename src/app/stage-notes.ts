// What the header and the stage say about the text: the game's verdict, and the banner over the
// stage (refused, too large, stale, or a startup note), or why nothing is drawn.
import type { Studio } from '../editor/index.ts';
import { setProp } from './dom.ts';
import type { Shell } from './shell.ts';
import type { StageShown } from './stage-view.ts';
import type { Resolved } from './view-choice.ts';

export interface StageNotes {
  /** Said on the stage until the text is replaced (e.g. the demo failed to load); '' for none. */
  startupNote: string;
  update(studio: Studio, res: Resolved): void;
}

/** `shown`: what the stage shows now. */
export function mountStageNotes(shell: Shell, shown: () => StageShown): StageNotes {
  const notes: StageNotes = {
    startupNote: '',
    update(st, res) {
      const errors = st.counts.errors;
      // Refused by the loader, or loaded and crashing later (ADL-ENGINE.md §8): told apart.
      const verdict = st.verdict;
      setProp(shell.loadState, 'className', `load-state ${verdict.kind === 'refused' ? 'refused' : verdict.kind === 'crashes' ? 'crashes' : 'ok'}`);
      setProp(shell.loadState, 'textContent', verdict.kind === 'refused' ? `Game would refuse · ${errors} error${errors === 1 ? '' : 's'}`
        : verdict.kind === 'crashes' ? `Game loads this file, but crashes ${verdict.when}` : 'Game loads this file');
      const { drawn, tooLarge } = shown();
      const stale = drawn?.stale ?? false;
      const lines: string[] = notes.startupNote ? [notes.startupNote] : [];
      if (st.refused) lines.push(`The game would refuse this file (${errors} error${errors === 1 ? '' : 's'}, see Problems). The stage shows what the text still defines.`);
      if (tooLarge) lines.push('This frame is too large to preview live (over 2048 × 2048 pixels).');
      else if (stale) lines.push(`${res.title} cannot be built from the text right now; showing the last frame that could.`);
      setProp(shell.stageBanner, 'hidden', lines.length === 0);
      setProp(shell.stageBanner, 'textContent', lines.join(' '));
      shell.stageBanner.classList.toggle('error', st.refused);
      setProp(shell.stageEmpty, 'hidden', drawn !== null);
      setProp(shell.stageEmpty, 'textContent', drawn ? '' : 'Nothing to draw yet: the text needs CONFIG (SIZE and ORIGINX) and an animation or skeleton.');
    },
  };
  return notes;
}
