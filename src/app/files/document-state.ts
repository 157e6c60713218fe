// The document's identity and the images held beside the text, as editor state next to the asset
// set: one transaction changes them, and the asset set follows them (never copied by hand).
import { EditorState, StateEffect, StateField } from '@codemirror/state';
import { setAssets } from '../../editor/index.ts';
import { emptyHeld, toAssetSet, type HeldImages } from './assets.ts';
import type { FileHandle } from './fsa.ts';

/** Which file the text belongs to. */
export interface DocIdentity {
  /** As opened or saved; null for a new document. */
  fileName: string | null;
  /** Where Save writes back (File System Access API); null means Save asks or downloads. */
  handle: FileHandle | null;
  /** The text (with `\n` breaks) as last read from or written to a file; null if never. */
  lastSavedText: string | null;
  /** The file's own line ending, written back on save. */
  lineEnding: string;
}

export const UNTITLED = 'untitled.properties';
const NO_IDENTITY: DocIdentity = { fileName: null, handle: null, lastSavedText: null, lineEnding: '\n' };
const NOTHING_HELD = emptyHeld();

export const setIdentity = StateEffect.define<DocIdentity>();
export const setHeld = StateEffect.define<HeldImages>();

const lastOf = <T>(tr: { effects: readonly StateEffect<unknown>[] }, type: ReturnType<typeof StateEffect.define<T>>): T | undefined => {
  let out: T | undefined;
  for (const e of tr.effects) if (e.is(type)) out = e.value;
  return out;
};

export const identityField = StateField.define<DocIdentity>({
  create: () => NO_IDENTITY,
  update: (value, tr) => lastOf(tr, setIdentity) ?? value,
});

export const heldField = StateField.define<HeldImages>({
  create: () => NOTHING_HELD,
  update: (value, tr) => lastOf(tr, setHeld) ?? value,
});

export const displayName = (id: DocIdentity): string => id.fileName ?? UNTITLED;

/** The images and the file name make the asset set: the name decides what the game asks of the file (a _glow/_emsv name is a layer). */
const assetsFollow = EditorState.transactionExtender.of((tr) => {
  const held = lastOf(tr, setHeld), id = lastOf(tr, setIdentity);
  if (held === undefined && id === undefined) return null;
  const name = displayName(id ?? tr.startState.field(identityField));
  if (held === undefined && name === displayName(tr.startState.field(identityField))) return null;
  return { effects: setAssets.of(toAssetSet(held ?? tr.startState.field(heldField), name)) };
});

export const documentState = [identityField, heldField, assetsFollow];

/** The identity and the held images of a state (before the file features are in: none). */
export const identityOf = (state: EditorState): DocIdentity => state.field(identityField, false) ?? NO_IDENTITY;
export const heldOf = (state: EditorState): HeldImages => state.field(heldField, false) ?? NOTHING_HELD;
