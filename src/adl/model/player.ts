// What the game asks of a player character beyond loading it (ADL-ENGINE.md §8): the animations
// it plays by name. A main sprite file without ANIM_RUN loads but crashes the game when the
// player walks; glow and emissive layer files are only drawn, so there it is a vanished layer.
import { DIAGNOSTIC_CODES, type Diagnostic, type DiagnosticCode } from './diagnostics.ts';
import type { AdlModel } from './model.ts';

/** What a sprite file is to the game: the main file, or its glow or emissive layer. */
export type FileRole = 'main' | 'glow' | 'emsv';

const LAYER_NAME = /_(glow|emsv)\.(properties|adl|txt)$/i;

/**
 * The role a file's name gives it: `NAME_glow.properties` and `NAME_emsv.properties` (any case)
 * are layers, anything else (a new, unnamed document included) is a main file.
 */
export function fileRole(fileName: string | null | undefined): FileRole {
  const base = (fileName ?? '').slice(Math.max((fileName ?? '').lastIndexOf('/'), (fileName ?? '').lastIndexOf('\\')) + 1);
  const m = LAYER_NAME.exec(base);
  return m ? (m[1]!.toLowerCase() as FileRole) : 'main';
}

/** The game's own words for a layer, as the messages use them. */
export const LAYER_WORD: Record<Exclude<FileRole, 'main'>, string> = { glow: 'glow', emsv: 'emissive' };

export const PLAYER_ANIMATIONS = ['ANIM_RUN', 'ANIM_IDLE'] as const;

function diagnostic(code: DiagnosticCode, at: { from: number; to: number }, message: string, subject: string): Diagnostic {
  return { severity: DIAGNOSTIC_CODES[code], code, message, from: at.from, to: at.to, subject };
}

/**
 * ANIM_RUN and ANIM_IDLE as the game asks for them, at the first animation's key (the place an
 * artist looks for the animations). Nothing with no animation at all: that file is refused.
 */
export function playerDiagnostics(model: AdlModel, role: FileRole): Diagnostic[] {
  if (model.animations.size === 0) return [];
  const first = [...model.animations.values()].sort((a, b) => a.entry.index - b.entry.index)[0]!;
  const at = first.entry.keySpan;
  const out: Diagnostic[] = [];
  const has = (name: string) => model.animations.has(name);
  if (role === 'main') {
    if (!has('ANIM_RUN')) {
      out.push(diagnostic('player-run-missing', at,
        'There is no ANIM_RUN: the game loads this file, but crashes as soon as the player walks (it asks for ANIM_RUN\'s DELAY). Add ANIM_RUN.', 'ANIM_RUN'));
    }
    if (!has('ANIM_IDLE')) {
      out.push(diagnostic('player-idle-missing', at, 'There is no ANIM_IDLE: nothing is drawn while the player stands. Add ANIM_IDLE.', 'ANIM_IDLE'));
    }
    return out;
  }
  const layer = `this ${LAYER_WORD[role]} layer`;
  if (!has('ANIM_RUN')) {
    out.push(diagnostic('layer-run-missing', at, `There is no ANIM_RUN: ${layer} vanishes while the player walks.`, 'ANIM_RUN'));
  }
  if (!has('ANIM_IDLE')) {
    out.push(diagnostic('layer-idle-missing', at, `There is no ANIM_IDLE: ${layer} vanishes while the player stands.`, 'ANIM_IDLE'));
  }
  return out;
}

