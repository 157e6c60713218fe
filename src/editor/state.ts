// The ADL model lives in the editor state: derived from the text on every change, so the text
// stays the single source of truth and undo covers everything that edits it.
import { StateEffect, StateField, type ChangeSet, type EditorState, type Text } from '@codemirror/state';
import {
  anchorDiagnostics, countDiagnostics, diagnosticCounts, diagnosticsHead, editAdl, gameDiagnostics, gameVerdict, loadAdl, partImageDiagnostics, portraitFile, positionDiagnostics, sortDiagnostics,
  type AdlDocument, type AdlModel, type Diagnostic, type DiagnosticCounts, type GameVerdict, type PartImageStatus, type PortraitImages, type PositionedDiagnostic,
  type RgbaImage, type TextSource,
} from '../adl/index.ts';
import type { PreviewExtras } from '../io/preview.ts';

/** Part images the app could find, keyed by file path (SPRITESHEET + lower-case name + EXTENSION). */
export interface AssetSet {
  images: ReadonlyMap<string, RgbaImage>;
  /** Files that exist but could not be decoded, with the reason. */
  unreadable: ReadonlyMap<string, string>;
  /** False while images are still loading (no missing-image warnings yet). */
  ready: boolean;
  /** Images the artist gave to parts (dropped, imported), by BODYPARTS name; they win over `images`. */
  byPart?: ReadonlyMap<string, RgbaImage>;
  /** Parts whose given file could not be decoded, with the reason (only shown when no image is found). */
  unreadableByPart?: ReadonlyMap<string, string>;
  /** Drawn on stage beyond the document (equipment, sibling layers); never exported. */
  preview?: PreviewExtras | null;
  /** The document's file name: a `_glow`/`_emsv` name makes it a layer file (ADL-ENGINE.md §8). */
  fileName?: string | null;
  /** Every glow/emissive sibling held beside the document (shown or not), to compare with it. */
  siblings?: readonly SiblingSource[];
}

/** A sibling layer file as the editor holds it: its text, its reading and its images. */
export interface SiblingSource {
  kind: 'glow' | 'emsv';
  fileName: string | null;
  text: string;
  model: AdlModel;
  /** Images by BODYPARTS name. */
  byPart: ReadonlyMap<string, RgbaImage>;
}

/** What the game says about a sibling layer file, where the editor does not show its text. */
export interface SiblingProblems {
  kind: 'glow' | 'emsv';
  fileName: string;
  diagnostics: PositionedDiagnostic[];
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

/** What a transaction changed, for building its new text from the old one. */
export interface DocUpdate {
  startState: { doc: Text };
  changes: ChangeSet;
}

/** The document's lines as the core reads an edit: slices, the whole text only when asked. */
function sourceOf(doc: Text): TextSource {
  return { length: doc.length, slice: (from, to) => doc.sliceString(from, to) };
}

/**
 * One editor's memos of its document versions: their texts, the core's readings and the derived
 * studio, each made once per version (the state carries it: readingsField). The last text and
 * reading are kept because the lint extender rebuilds each transaction with an equal document.
 */
export class EditorReadings {
  private readonly texts = new WeakMap<Text, string>();
  private last: { doc: Text; text: string } | null = null;
  /** For documents whose text was not built (drag steps), the last built text before them and the changes since. */
  private readonly unbuilt = new WeakMap<Text, { text: string; changes: ChangeSet }>();
  private readonly readings = new WeakMap<Text, AdlDocument>();
  private lastReading: { doc: Text; adl: AdlDocument } | null = null;
  private lastStudio: Studio | null = null;
  private versions = 0;
  private readonly siblings = new WeakMap<SiblingSource, { main: AdlModel; problems: SiblingProblems }>();
  /** How many times a document's whole text was built (drag steps build none). */
  textsBuilt = 0;

  /** Notes how `update`'s new document's text can be built from an older one, if it is ever asked for. */
  private track(doc: Text, update: DocUpdate): void {
    const text = this.texts.get(update.startState.doc);
    if (text !== undefined) this.unbuilt.set(doc, { text, changes: update.changes });
    else {
      const older = this.unbuilt.get(update.startState.doc);
      if (older) this.unbuilt.set(doc, { text: older.text, changes: older.changes.compose(update.changes) });
    }
  }

  /**
   * The document as one string, built once per document version when asked for (a keystroke's
   * full reading, autosave, the unsaved mark after opening). Given the transaction, or after drag
   * steps, an older text with the changes spliced in (cheaper than joining the lines).
   */
  docText(doc: Text, from?: DocUpdate): string {
    let s = this.texts.get(doc);
    if (s === undefined) {
      const before = from && this.texts.get(from.startState.doc);
      const older = this.unbuilt.get(doc);
      // An equal document rebuilt by a transaction: comparing shared lines is cheap, and gives the same string.
      if (this.last && this.last.doc.length === doc.length && this.last.doc.eq(doc)) s = this.last.text;
      else {
        this.textsBuilt++;
        if (before !== undefined && from!.changes.length === before.length) s = spliced(before, from!.changes);
        else if (older) s = spliced(older.text, older.changes);
        else s = narrow(doc.toJSON().join('\n'));
      }
      this.texts.set(doc, s);
    }
    this.last = { doc, text: s };
    return s;
  }

  /**
   * The core's reading of a document version. Given the transaction, an edit of the reading
   * before it: one change (a drag step, a keystroke) is read from the lines it touched, without
   * joining the document's lines (which made most of what a drag step allocated).
   */
  adlOf(doc: Text, from?: DocUpdate): AdlDocument {
    let adl = this.readings.get(doc);
    if (adl) return adl;
    const last = this.lastReading;
    if (last && last.doc.length === doc.length && last.doc.eq(doc)) {
      adl = last.adl;
      const chain = this.unbuilt.get(last.doc);
      if (chain) this.unbuilt.set(doc, chain);
    } else {
      if (from) this.track(doc, from);
      const before = from && this.readings.get(from.startState.doc);
      const change = before ? onlyChange(from!.changes) : null;
      if (before && change) {
        // The thunk must not hold the transaction (its start state holds every reading before it).
        adl = editAdl(before, change.from, change.to, change.inserted, sourceOf(doc), () => this.docText(doc), from!.startState.doc.sliceString(change.from, change.to));
      } else adl = loadAdl(this.docText(doc, from), before ?? last?.adl);
    }
    this.readings.set(doc, adl);
    this.lastReading = { doc, adl };
    return adl;
  }

  /** The studio of a document and images: the same inputs give the same object, a new one the next version. */
  studio(doc: AdlDocument, assets: AssetSet): Studio {
    const last = this.lastStudio;
    if (last && last.doc === doc && last.assets === assets) return last;
    return (this.lastStudio = deriveStudio(doc, assets, ++this.versions, (s) => this.siblingProblems(s, doc.model, assets.images)));
  }

  private siblingProblems(s: SiblingSource, main: AdlModel, images: ReadonlyMap<string, RgbaImage>): SiblingProblems {
    const memo = this.siblings.get(s);
    if (memo && memo.main === main) return memo.problems;
    const problems = siblingProblemsOf(s, main, images);
    this.siblings.set(s, { main, problems });
    return problems;
  }
}

/** Each editor's readings, made with its first state and kept by every later one. */
export const readingsField = StateField.define<EditorReadings>({
  create: () => new EditorReadings(),
  update: (value) => value,
});

/** The editor's readings (a state made without studioState gets fresh ones, which keep nothing). */
export const readingsOf = (state: EditorState): EditorReadings => state.field(readingsField, false) ?? new EditorReadings();

/** The current document's text, built once per version. */
export const docText = (state: EditorState): string => readingsOf(state).docText(state.doc);

/** How many whole texts this editor built (the test probe reports it: drag steps build none). */
export const textsBuilt = (state: EditorState): number => readingsOf(state).textsBuilt;

/**
 * The same text, one byte per character where it can be. V8 keeps the width a string was made
 * with, and a pasted text comes two bytes wide even when it is plain ASCII: every text spliced
 * from it (one per drag move) would be twice the size. JSON gives back exactly the string it was
 * given (lone surrogates included), and V8's parser makes it narrow when it can.
 */
function narrow(text: string): string {
  return text.length < 4096 ? text : (JSON.parse(JSON.stringify(text)) as string);
}

/** `text` with the changes applied (positions count a line break as one character, as here). */
function spliced(text: string, changes: ChangeSet): string {
  const parts: string[] = [];
  let at = 0;
  changes.iterChanges((fromA, toA, _fromB, _toB, inserted) => {
    parts.push(text.slice(at, fromA), narrow(inserted.toJSON().join('\n')));
    at = toA;
  });
  parts.push(text.slice(at));
  return parts.join('');
}

/** The transaction's change when it made just one. */
function onlyChange(changes: ChangeSet): { from: number; to: number; inserted: number } | null {
  let one: { from: number; to: number; inserted: number } | null = null, count = 0;
  changes.iterChanges((fromA, toA, fromB, toB) => {
    count++;
    one = { from: fromA, to: toA, inserted: toB - fromB };
  });
  return count === 1 ? one : null;
}

/** The core's reading of the current text. */
export const adlField = StateField.define<AdlDocument>({
  create: (state) => state.field(readingsField).adlOf(state.doc),
  update: (value, tr) => (tr.docChanged ? tr.startState.field(readingsField).adlOf(tr.newDoc, tr) : value),
});

/** Everything the editor, stage and panels need, derived from the text and the images. */
export interface Studio {
  doc: AdlDocument;
  assets: AssetSet;
  /** Images by BODYPARTS name, as composeFrame wants them. */
  partImages: Map<string, RgbaImage>;
  /** The core's diagnostics plus the ones only the app can know (missing images), sorted; listed when first read. */
  readonly diagnostics: readonly Diagnostic[];
  /** Their counts, known without listing them (100,000 of them, moved by a keystroke). */
  counts: DiagnosticCounts;
  /** The first `count` of them, without listing them all. */
  head(count: number): readonly Diagnostic[];
  /** The game would refuse this text. */
  refused: boolean;
  /** Refused, loads but crashes (ADL-ENGINE.md §8), or loads. */
  verdict: GameVerdict;
  /** HEAD, HAIR and HAIR_FORE as the game's file lookup finds them, for the portrait. */
  portraitImages: PortraitImages;
  /** The §8 warnings of each held sibling layer against this document, in the layer's lines. */
  siblingProblems: SiblingProblems[];
  /** Bumps on every new derivation (cheap change detection for views). */
  version: number;
}

/** The derived view of a document and images; `version` numbers it for its editor. */
export function deriveStudio(doc: AdlDocument, assets: AssetSet, version = 0, siblingProblems = (s: SiblingSource) => siblingProblemsOf(s, doc.model, assets.images)): Studio {
  const partImages = new Map<string, RgbaImage>();
  const statuses: PartImageStatus[] = [];
  for (const part of doc.model.parts) {
    const image = assets.byPart?.get(part.name) ?? assets.images.get(part.file);
    if (image) partImages.set(part.name, image);
    const error = assets.unreadableByPart?.get(part.name) ?? assets.unreadable.get(part.file);
    statuses.push(image ? { name: part.name, path: part.file, status: 'loaded' }
      : error ? { name: part.name, path: part.file, status: 'unreadable', error }
      : { name: part.name, path: part.file, status: 'missing' });
  }
  // Until images have loaded, a missing one is not yet known to be missing.
  const extra = assets.ready ? partImageDiagnostics(doc.model, statuses) : [];
  extra.push(...anchorDiagnostics(doc.model, (p) => partImages.get(p.name)));
  const portraitImages = portraitLookup(doc.model, assets.byPart, assets.images);
  extra.push(...gameDiagnostics(doc.model, { fileName: assets.fileName ?? null, images: assets.ready ? portraitImages : null, refused: doc.refused }));
  const added = sortDiagnostics(extra);
  const counts = addCounts(diagnosticCounts(doc), countDiagnostics(added));
  let listed: readonly Diagnostic[] | null = null;
  return {
    doc, assets, partImages, refused: doc.refused, verdict: gameVerdict(doc.refused, counts), portraitImages,
    siblingProblems: (assets.siblings ?? []).map(siblingProblems), version, counts,
    get diagnostics() {
      return (listed ??= added.length ? mergeSorted(doc.diagnostics, added) : doc.diagnostics);
    },
    // The first `count` of the merged list are among the first `count` of each.
    head: (count) => (listed ? listed.slice(0, count) : added.length ? mergeSorted(diagnosticsHead(doc, count), added).slice(0, count) : diagnosticsHead(doc, count)),
  };
}

function addCounts(a: DiagnosticCounts, b: DiagnosticCounts): DiagnosticCounts {
  if (b.total === 0) return a;
  return { total: a.total + b.total, errors: a.errors + b.errors, warnings: a.warnings + b.warnings, infos: a.infos + b.infos, errorCodes: new Set([...a.errorCodes, ...b.errorCodes]) };
}

const RANK = { error: 0, warning: 1, info: 2 } as const;

/** sortDiagnostics([...a, ...b]) for sorted a and b, in one pass (a keystroke must not sort them all again). */
export function mergeSorted(a: readonly Diagnostic[], b: readonly Diagnostic[]): Diagnostic[] {
  const out: Diagnostic[] = new Array<Diagnostic>(a.length + b.length);
  let i = 0, j = 0, k = 0;
  while (i < a.length && j < b.length) {
    const x = a[i]!, y = b[j]!;
    // Ties keep a's first, as the stable sort of a's then b's does.
    const c = x.from - y.from || RANK[x.severity] - RANK[y.severity] || x.to - y.to;
    out[k++] = c <= 0 ? (i++, x) : (j++, y);
  }
  while (i < a.length) out[k++] = a[i++]!;
  while (j < b.length) out[k++] = b[j++]!;
  return out;
}

/** The portrait's images: the artist's image for the name, else the file the game would open. */
export function portraitLookup(model: AdlModel, byPart: ReadonlyMap<string, RgbaImage> | undefined, images: ReadonlyMap<string, RgbaImage>): PortraitImages {
  return (name) => byPart?.get(name) ?? images.get(portraitFile(model, name) ?? '');
}

/** A sibling's §8 diagnostics (its own ANIM_RUN/ANIM_IDLE, its drift from the document), positioned in its text. */
function siblingProblemsOf(s: SiblingSource, main: AdlModel, images: ReadonlyMap<string, RgbaImage>): SiblingProblems {
  const fileName = s.fileName ?? `untitled_${s.kind}.properties`;
  const list = gameDiagnostics(s.model, { fileName: `x_${s.kind}.properties`, main, images: portraitLookup(s.model, s.byPart, images) });
  return { kind: s.kind, fileName, diagnostics: positionDiagnostics(s.text, sortDiagnostics(list)) };
}

export const studioField = StateField.define<Studio>({
  create: (state) => state.field(readingsField).studio(state.field(adlField), state.field(assetsField)),
  update(value, tr) {
    const doc = tr.state.field(adlField), assets = tr.state.field(assetsField);
    return doc === value.doc && assets === value.assets ? value : tr.state.field(readingsField).studio(doc, assets);
  },
});

/** The fields, in dependency order. */
export const studioState = [readingsField, assetsField, adlField, studioField];

export const studioOf = (state: EditorState): Studio => state.field(studioField);
