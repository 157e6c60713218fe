// The checks of ADL-ENGINE.md §8 for one file, given what is known about it besides its text:
// its name (main file or layer), its images, the main file beside a layer.
import { countDiagnostics, type DiagnosticCounts } from '../model/diagnostic-list.ts';
import { sortDiagnostics, type Diagnostic } from '../model/diagnostics.ts';
import { layerDriftDiagnostics } from '../model/layers.ts';
import type { AdlDocument, AdlModel } from '../model/model.ts';
import { fileRole, playerDiagnostics } from '../model/player.ts';
import { portraitDiagnostics, type PortraitImages } from './portrait.ts';

export interface GameContext {
  /** The file's name or path; null for a new document (a main file). */
  fileName: string | null;
  /** The image lookup, when the images are known (else the portrait's crash is not checked). */
  images?: PortraitImages | null;
  /** For a layer file: the main file beside it, when known. */
  main?: AdlModel | null;
  /** The loader refuses the file: the game never builds its portrait (a broken piece is its own error). */
  refused?: boolean;
}

/** The §8 diagnostics of a model (positions in its own text), unsorted. */
export function gameDiagnostics(model: AdlModel, context: GameContext): Diagnostic[] {
  const role = fileRole(context.fileName);
  const out = playerDiagnostics(model, role);
  if (context.images && !context.refused) out.push(...portraitDiagnostics(model, context.images));
  if (role !== 'main' && context.main) out.push(...layerDriftDiagnostics(model, context.main, role));
  return out;
}

/** A document's diagnostics with the §8 ones added, sorted; the same list when there are none. */
export function withGameDiagnostics(doc: AdlDocument, context: GameContext): readonly Diagnostic[] {
  const extra = gameDiagnostics(doc.model, { ...context, refused: doc.refused });
  return extra.length ? sortDiagnostics([...doc.diagnostics, ...extra]) : doc.diagnostics;
}

export type GameVerdict =
  | { kind: 'refused' }
  | { kind: 'crashes'; when: string }
  | { kind: 'loads' };

/**
 * What the game does with a file: refuses it (a loader error), loads it but crashes later (a §8
 * error only), or loads it. `refused` is the loader's verdict (AdlDocument.refused).
 */
export function gameVerdict(refused: boolean, diagnostics: readonly Diagnostic[] | DiagnosticCounts): GameVerdict {
  if (refused) return { kind: 'refused' };
  // The counts carry the error codes: a list of 100,000 is not filtered on every keystroke.
  const codes = 'errorCodes' in diagnostics ? diagnostics.errorCodes : countDiagnostics(diagnostics).errorCodes;
  if (codes.has('player-run-missing')) return { kind: 'crashes', when: 'when the player walks' };
  if (codes.has('portrait-part-missing')) return { kind: 'crashes', when: 'when the player\'s sprite is created' };
  return { kind: 'loads' };
}
