// The model a loaded ADL text gives, as the engine keeps it. Its public face is read-only: a
// loaded document is shared by every view of it, and an edit makes a new one (loadAdl). The
// loader fills a ModelDraft (draft.ts), the one writable form, which the core does not export.
import type { Diagnostic } from './diagnostics.ts';
import type { Entry } from '../text/entry.ts';
import type { Piece } from '../text/pieces.ts';
import type { PropEntry, PropertiesResult } from '../text/properties.ts';

/** A BODYPARTS piece: an image and the anchor pixel inside it (from its top-left, y down). */
export interface Part {
  /** As written; it only meets a joint when written in upper case. */
  readonly name: string;
  readonly anchorX: number;
  readonly anchorY: number;
  /** SPRITESHEET + lower-case name + EXTENSION, relative to the game's assets folder. */
  readonly file: string;
  readonly piece: Piece;
}

/** A skeleton joint in ADL space: origin-relative, y up. */
export interface Joint {
  /** Upper-cased, as the engine keeps it. */
  readonly name: string;
  readonly x: number;
  readonly y: number;
  readonly piece: Piece;
}

export interface Skeleton {
  /** The key, upper-cased. */
  readonly name: string;
  readonly entry: PropEntry;
  readonly joints: readonly Joint[];
  /** Named by some animation's SKELETON (only those are loaded by the engine). */
  readonly used: boolean;
}

/** One move of a frame: `JOINT dx,dy`, or `ALL dx,dy` (joint is then "ALL"). */
export interface FrameMove {
  readonly joint: string;
  readonly dx: number;
  readonly dy: number;
  readonly piece: Piece;
}

export interface Frame {
  /** The key, upper-cased (`ANIM_RUN_2`). */
  readonly key: string;
  readonly number: number;
  readonly entry: PropEntry;
  readonly moves: readonly FrameMove[];
}

export interface Animation {
  /** The key, upper-cased (`ANIM_RUN`). */
  readonly name: string;
  readonly entry: PropEntry;
  /** Seconds per frame as written (the game holds a frame max(delay, 1/16) s); null if unusable. */
  readonly delay: number | null;
  /** Sheet row, starting at 1, truncated as the engine does; null if unusable. */
  readonly row: number | null;
  /** Upper-cased key of the skeleton; null if missing or invalid. */
  readonly skeleton: string | null;
  /** Highest frame number found (frames 1..frameCount are required). */
  readonly frameCount: number;
  readonly frames: ReadonlyMap<number, Frame>;
}

/** An entry with its value split into pieces. */
export interface KeyedEntry {
  readonly key: string;
  readonly entry: Entry;
  readonly pieces: readonly Piece[];
}

export interface AdlModel {
  readonly spritesheet: string | null;
  readonly extension: string | null;
  readonly sizeW: number | null;
  readonly sizeH: number | null;
  readonly originX: number | null;
  /** SIZE w + 32 and h + 16; 0 while unknown. */
  readonly frameWidth: number;
  readonly frameHeight: number;
  /** BODYPARTS in source order. */
  readonly parts: readonly Part[];
  /** Name (as written) to part; a later duplicate wins, as in the engine's map. */
  readonly partByName: ReadonlyMap<string, Part>;
  readonly skeletons: ReadonlyMap<string, Skeleton>;
  readonly animations: ReadonlyMap<string, Animation>;
  /** Highest ROW and highest `_N` over all keys; -1 with no animation. */
  readonly rows: number;
  readonly cols: number;
  /** Upper-cased key to its entry (the engine's propTable). */
  readonly table: ReadonlyMap<string, KeyedEntry>;
}

/** Everything the core derives from one ADL text. */
export interface AdlDocument {
  readonly text: string;
  readonly props: PropertiesResult;
  readonly model: AdlModel;
  readonly diagnostics: readonly Diagnostic[];
  /** The game would refuse to load this text (some diagnostic is an error). */
  readonly refused: boolean;
}

/** The game holds a frame max(DELAY, 1/16) s: at least this long, whatever DELAY says. */
export const MIN_DELAY = 0.0625;

/** The name of the joint the game draws the held item at. */
export const HELD_ITEM = 'HELD_ITEM';
export const RESERVED_KEYS = ['SPRITESHEET', 'EXTENSION', 'CONFIG', 'BODYPARTS'] as const;
