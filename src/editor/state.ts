// The ADL model lives in the editor state: derived from the text on every change, so the text
// stays the single source of truth and undo covers everything that edits it.
import { StateEffect, StateField, type EditorState } from '@codemirror/state';
import { loadAdl, sortDiagnostics, type AdlDocument, type Diagnostic, type Part, type RgbaImage } from '../adl/index.ts';

/** Part images the app could find, keyed by file path (SPRITESHEET + lower-case name + EXTENSION). */
export interface AssetSet {
  images: ReadonlyMap<string, RgbaImage>;
  /** Files that exist but could not be decoded, with the reason. */
  unreadable: ReadonlyMap<string, string>;
  /** False while images are still loading (no missing-image warnings yet). */
  ready: boolean;
}

export const EMPTY_ASSETS: AssetSet = { images: new Map(), unreadable: new Map(), ready: false };

/** Replaces the set of known part images. Not a text change, so it never enters undo history. */
export const setAssets = StateEffect.define<AssetSet>();

export const assetsField = StateField.define<AssetSet>({
  create: () => EMPTY_ASSETS,
  update(value, tr) {
    for (const e of tr.effects) if (e.is(setAssets)) value = e.value;
    return value;
  },
});

/** The core's reading of the current text. */
export const adlField = StateField.define<AdlDocument>({
  create: (state) => loadAdl(state.doc.toString()),
  update: (value, tr) => (tr.docChanged ? loadAdl(tr.newDoc.toString()) : value),
});

/** Everything the editor, stage and panels need, derived from the text and the images. */
export interface Studio {
  doc: AdlDocument;
  assets: AssetSet;
  /** Images by BODYPARTS name, as composeFrame wants them. */
  partImages: Map<string, RgbaImage>;
  /** The core's diagnostics plus the ones only the app can know (missing images), sorted. */
  diagnostics: Diagnostic[];
  /** The game would refuse this text. */
  refused: boolean;
  /** Bumps on every new derivation (cheap change detection for views). */
  version: number;
}

let versions = 0;

/** Joints that some skeleton an animation uses actually has, so a missing image matters. */
function drawnParts(doc: AdlDocument): Part[] {
  const used = new Set<string>();
  for (const s of doc.model.skeletons.values()) if (s.used) for (const j of s.joints) used.add(j.name);
  return doc.model.parts.filter((p) => used.has(p.name));
}

export function deriveStudio(doc: AdlDocument, assets: AssetSet): Studio {
  const partImages = new Map<string, RgbaImage>();
  const extra: Diagnostic[] = [];
  for (const part of doc.model.parts) {
    const image = assets.images.get(part.file);
    if (image) partImages.set(part.name, image);
  }
  if (assets.ready) {
    for (const part of drawnParts(doc)) {
      if (partImages.has(part.name)) continue;
      const why = assets.unreadable.get(part.file);
      const span = part.piece.nameSpan;
      extra.push({
        severity: 'warning', code: 'part-image-missing', from: span.from, to: span.to,
        message: why
          ? `The image for ${part.name}, ${part.file}, cannot be read (${why}); the game skips this part.`
          : `No image for ${part.name}: the game looks for ${part.file} and skips the part when it is missing.`,
      });
    }
  }
  const diagnostics = extra.length ? sortDiagnostics([...doc.diagnostics, ...extra]) : doc.diagnostics;
  return { doc, assets, partImages, diagnostics, refused: doc.refused, version: ++versions };
}

export const studioField = StateField.define<Studio>({
  create: (state) => deriveStudio(state.field(adlField), state.field(assetsField)),
  update(value, tr) {
    const doc = tr.state.field(adlField), assets = tr.state.field(assetsField);
    return doc === value.doc && assets === value.assets ? value : deriveStudio(doc, assets);
  },
});

/** The fields, in dependency order. */
export const studioState = [assetsField, adlField, studioField];

export const studioOf = (state: EditorState): Studio => state.field(studioField);
