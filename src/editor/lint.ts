// A thin adapter from the core's diagnostics to @codemirror/lint marks. The marks ride along in
// the very transaction that changed the text (no lint timer, no second dispatch), so they are
// drawn in the same update as the keystroke.
import { linter, setDiagnosticsEffect, type Action, type Diagnostic as LintDiagnostic } from '@codemirror/lint';
import { EditorState, StateEffect, StateField, type ChangeSet, type Extension } from '@codemirror/state';
import type { AdlDocument, Diagnostic } from '../adl/index.ts';
import { quickFixes, type ImageSizes, type QuickFix } from '../adl/index.ts';
import type { EditorView } from '@codemirror/view';
import { assetsField, readingsOf, setAssets, studioOf, type AssetSet } from './state.ts';

const FIXABLE = new Set<string>([
  'frame-missing', 'reserved-key-case', 'missing-reserved-key', 'empty-piece', 'space-after-semicolon',
  'space-in-vector', 'tab-in-piece', 'piece-extra-text', 'bodypart-case', 'frame-unknown-joint', 'skeleton-missing',
  'anchor-outside-image',
]);
// ANIM_RUN or ANIM_IDLE missing (ADL-ENGINE.md §8): the fix adds the animation.
for (const code of ['player-run-missing', 'player-idle-missing', 'layer-run-missing', 'layer-idle-missing']) FIXABLE.add(code);
/** Beyond this many diagnostics, fixes are not offered (each search scans the entries). */
const FIX_LIMIT = 200;
/**
 * Marks drawn at most (the first in the text): 100,000 marks made every keystroke take seconds,
 * and no one reads past the first thousand. The Problems panel keeps the exact counts.
 */
export const MARK_LIMIT = 1000;

/** The core's quick fixes as lint actions; each applies as one undoable transaction. */
function actionsFor(doc: AdlDocument, d: Diagnostic, assets?: AssetSet): Action[] | undefined {
  if (!FIXABLE.has(d.code)) return undefined;
  const fixes = fixesFor(doc, d, assets);
  if (fixes.length === 0) return undefined;
  return fixes.map((f) => ({
    name: f.title,
    apply: (view, from, to) => {
      if (studioOf(view.state).doc === doc) {
        view.dispatch({ changes: f.changes, userEvent: 'input.fix', scrollIntoView: true });
        return;
      }
      // The marks outlive edits that leave them as they were (a drag elsewhere): the fix is
      // worked out again on the text as it is now, for the same problem at the same place.
      const now = studioOf(view.state);
      const same = now.diagnostics.find((x) => x.code === d.code && x.from === from && x.to === to);
      const fix = same && fixesFor(now.doc, same, now.assets).find((g) => g.title === f.title);
      if (fix) view.dispatch({ changes: fix.changes, userEvent: 'input.fix', scrollIntoView: true });
    },
  }));
}

/** The fixes offered for a diagnostic (none for codes without fixes), as the hover offers them. */
export function fixesOf(doc: AdlDocument, d: Diagnostic, assets?: AssetSet): QuickFix[] {
  return FIXABLE.has(d.code) ? fixesFor(doc, d, assets) : [];
}

/**
 * Applies a fix by title to the problem `d` as it is in the text now (worked out again on the
 * current text, so a fix offered before an edit elsewhere still applies where it belongs).
 */
export function applyFix(view: EditorView, d: Diagnostic, title: string): boolean {
  const now = studioOf(view.state);
  const same = now.diagnostics.find((x) => x.code === d.code && x.from === d.from && x.to === d.to && x.message === d.message);
  const fix = same && fixesFor(now.doc, same, now.assets).find((g) => g.title === title);
  if (!fix) return false;
  view.dispatch({ changes: fix.changes, userEvent: 'input.fix', scrollIntoView: true });
  return true;
}

function fixesFor(doc: AdlDocument, d: Diagnostic, assets?: AssetSet) {
  if (d.code === 'anchor-outside-image') return quickFixes(doc, d, assets ? { partSizes: partImageSizes(doc, assets) } : {});
  const imageSizes = d.code === 'missing-reserved-key' && assets ? jointImageSizes(doc, assets) : undefined;
  return quickFixes(doc, d, imageSizes ? { imageSizes } : {});
}

/** The size of the image each part is drawn with (the artist's, else the file's), by BODYPARTS name. */
export function partImageSizes(doc: AdlDocument, assets: AssetSet): ImageSizes {
  const sizes = new Map<string, { width: number; height: number }>();
  for (const p of doc.model.parts) {
    const img = assets.byPart?.get(p.name) ?? assets.images.get(p.file);
    if (img) sizes.set(p.name, { width: img.width, height: img.height });
  }
  return sizes;
}

/**
 * The sizes of the images the joints would use (SPRITESHEET + lower-case name + EXTENSION), for
 * the fix that writes BODYPARTS for an old file: it puts each anchor at its image's centre.
 */
export function jointImageSizes(doc: AdlDocument, assets: AssetSet): ImageSizes {
  const sizes = new Map<string, { width: number; height: number }>();
  const { spritesheet, extension } = doc.model;
  if (spritesheet === null || extension === null) return sizes;
  for (const s of doc.model.skeletons.values()) {
    for (const j of s.joints) {
      const img = assets.images.get(spritesheet + j.name.toLowerCase() + extension);
      if (img) sizes.set(j.name, { width: img.width, height: img.height });
    }
  }
  return sizes;
}

/** The core's diagnostics as lint diagnostics, clamped to the document. */
export function toLintDiagnostics(len: number, doc: AdlDocument, list: readonly Diagnostic[], assets?: AssetSet): LintDiagnostic[] {
  return list.map((d, i) => {
    const from = Math.min(Math.max(0, d.from), len);
    const to = Math.min(Math.max(from, d.to), len);
    const actions = i < FIX_LIMIT ? actionsFor(doc, d, assets) : undefined;
    return { from, to, severity: d.severity, message: d.message, source: d.code, ...(actions ? { actions } : {}) };
  });
}

/** The core's diagnostics the lint marks were last made from (null before the first). */
const shownField = StateField.define<readonly Diagnostic[] | null>({
  create: () => null,
  update(value, tr) {
    for (const e of tr.effects) if (e.is(shown)) value = e.value;
    return value;
  },
});
const shown = StateEffect.define<readonly Diagnostic[]>();

/**
 * Whether marks made from `before`, mapped through `changes`, are the marks `after` would make:
 * the same problems, where the mapping puts them, no change reaching a mark's ends (a drag move
 * rewrites a number and most often changes no diagnostic).
 */
function sameMarks(before: readonly Diagnostic[], after: readonly Diagnostic[], changes: ChangeSet): boolean {
  if (before.length !== after.length) return false;
  const ranges: number[] = [];
  changes.iterChangedRanges((fromA, toA) => ranges.push(fromA, toA));
  const touched = (pos: number) => {
    for (let i = 0; i < ranges.length; i += 2) if (pos >= ranges[i]! && pos <= ranges[i + 1]!) return true;
    return false;
  };
  for (let i = 0; i < after.length; i++) {
    const a = after[i]!, b = before[i]!;
    if (a.code !== b.code || a.severity !== b.severity || a.message !== b.message || touched(b.from) || touched(b.to)) return false;
    if (changes.mapPos(b.from) !== a.from || changes.mapPos(b.to) !== a.to) return false;
  }
  return true;
}

/**
 * Adds the new text's diagnostics to every transaction that changes the text or the images. The
 * reading is cached by document, so the model field reuses this very one instead of reading again.
 * When they would make the marks already shown, none are sent: remaking them redraws the
 * gutter's markers, on every move of a drag.
 */
const diagnosticsInTransaction = EditorState.transactionExtender.of((tr) => {
  const assetsChanged = tr.effects.some((e) => e.is(setAssets));
  if (!tr.docChanged && !assetsChanged) return null;
  let assets = tr.startState.field(assetsField);
  for (const e of tr.effects) if (e.is(setAssets)) assets = e.value;
  const readings = readingsOf(tr.startState);
  const doc = readings.adlOf(tr.newDoc, tr);
  const studio = readings.studio(doc, assets);
  const before = tr.startState.field(shownField, false);
  const marked = studio.head(MARK_LIMIT);
  if (!assetsChanged && before && sameMarks(before, marked, tr.changes)) return null;
  return { effects: [setDiagnosticsEffect.of(toLintDiagnostics(tr.newDoc.length, doc, marked, assets)), shown.of(marked)] };
});

/** The lint state (marks, hover, gutter data) without a lint source, fed by the extender. */
export const adlLint: Extension = [linter(null), shownField, diagnosticsInTransaction];
