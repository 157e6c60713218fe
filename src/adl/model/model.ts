import type { Diagnostic } from './diagnostics.ts';
import type { Piece } from '../text/pieces.ts';
import type { PropEntry, PropertiesResult } from '../text/properties.ts';

/** A BODYPARTS piece: an image and the anchor pixel inside it (from its top-left, y down). */
export interface Part {
  /** As written; it only meets a joint when written in upper case. */
  name: string;
  anchorX: number;
  anchorY: number;
  /** SPRITESHEET + lower-case name + EXTENSION, relative to the game's assets folder. */
  file: string;
  piece: Piece;
}

/** A skeleton joint in ADL space: origin-relative, y up. */
export interface Joint {
  /** Upper-cased, as the engine keeps it. */
  name: string;
  x: number;
  y: number;
  piece: Piece;
}

export interface Skeleton {
  /** The key, upper-cased. */
  name: string;
  entry: PropEntry;
  joints: Joint[];
  /** Named by some animation's SKELETON (only those are loaded by the engine). */
  used: boolean;
}

/** One move of a frame: `JOINT dx,dy`, or `ALL dx,dy` (joint is then "ALL"). */
export interface FrameMove {
  joint: string;
  dx: number;
  dy: number;
  piece: Piece;
}

export interface Frame {
  /** The key, upper-cased (`ANIM_RUN_2`). */
  key: string;
  number: number;
  entry: PropEntry;
  moves: FrameMove[];
}

export interface Animation {
  /** The key, upper-cased (`ANIM_RUN`). */
  name: string;
  entry: PropEntry;
  /** Seconds per frame as written (the game holds a frame max(delay, 1/16) s); null if unusable. */
  delay: number | null;
  /** Sheet row, starting at 1, truncated as the engine does; null if unusable. */
  row: number | null;
  /** Upper-cased key of the skeleton; null if missing or invalid. */
  skeleton: string | null;
  /** Highest frame number found (frames 1..frameCount are required). */
  frameCount: number;
  frames: Map<number, Frame>;
}

/** An entry with its value split into pieces. */
export interface KeyedEntry {
  key: string;
  entry: PropEntry;
  pieces: Piece[];
}

export interface AdlModel {
  spritesheet: string | null;
  extension: string | null;
  sizeW: number | null;
  sizeH: number | null;
  originX: number | null;
  /** SIZE w + 32 and h + 16; 0 while unknown. */
  frameWidth: number;
  frameHeight: number;
  /** BODYPARTS in source order. */
  parts: Part[];
  /** Name (as written) to part; a later duplicate wins, as in the engine's map. */
  partByName: Map<string, Part>;
  skeletons: Map<string, Skeleton>;
  animations: Map<string, Animation>;
  /** Highest ROW and highest `_N` over all keys; -1 with no animation. */
  rows: number;
  cols: number;
  /** Upper-cased key to its entry (the engine's propTable). */
  table: Map<string, KeyedEntry>;
}

/** Everything the core derives from one ADL text. */
export interface AdlDocument {
  text: string;
  props: PropertiesResult;
  model: AdlModel;
  diagnostics: Diagnostic[];
  /** The game would refuse to load this text (some diagnostic is an error). */
  refused: boolean;
}

/** The game holds a frame max(DELAY, 1/16) s: at least this long, whatever DELAY says. */
export const MIN_DELAY = 0.0625;

/** The name of the joint the game draws the held item at. */
export const HELD_ITEM = 'HELD_ITEM';
export const RESERVED_KEYS = ['SPRITESHEET', 'EXTENSION', 'CONFIG', 'BODYPARTS'] as const;
