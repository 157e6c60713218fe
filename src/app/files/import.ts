// From a drop, the file input, Open or a picked folder to a document and part images. Nothing is
// changed until what was read is usable: bad input leaves the text and the images as they were.
import { loadAdl } from '../../adl/index.ts';
import type { AdlModel } from '../../adl/index.ts';
import { PORTRAIT_PARTS, portraitFile } from '../../adl/index.ts';
import { baseName, IMAGE_EXTENSIONS, splitExtension, type AdlGroup, type Unmatched } from '../../io/files.ts';
import {
  loadImages, mergeImages, planDrop, readAdlSource, readImageSource, retainImages, sourceOf,
  type LoadedImages, type PartImageSet, type SourceFile,
} from '../../io/importer.ts';
import { expectedImage, MAX_IMAGE_BYTES, sizeProblem } from '../../io/match.ts';
import { keepUnused, type UnusedImage } from '../../io/unused.ts';
import { slotsInModel, type EquipmentSlot } from '../../io/preview.ts';
import type { WalkResult } from '../../io/walk.ts';
import type { HeldImages, LayerDoc } from './assets.ts';
import type { FilesContext } from './context.ts';
import type { BudgetLedger } from '../../io/budget.ts';
import { ledgerFor } from './budget.ts';
import { ask, confirmLoss, droppedLost } from './dialogs.ts';
import { isNewDocument, newFromImages } from './from-images.ts';
import type { FileHandle } from './fsa.ts';
import type { NoticeKind, NoticeLine } from './notices.ts';

const LAYER_LABEL = { glow: 'glow', emsv: 'emissive' } as const;

const ofGroup = (g: AdlGroup): string => baseName(g.main);

function groupDetail(g: AdlGroup): string {
  const where = g.main.includes('/') ? g.main : '';
  const layers = g.layers.map((l) => `${LAYER_LABEL[l.kind]} layer ${baseName(l.path)}`);
  return [where, layers.length ? `with ${layers.join(' and ')}` : ''].filter(Boolean).join(' · ');
}

/** Lines reporting what matching did: naming warnings, files left over, unreadable images. */
function matchLines(loaded: Omit<LoadedImages, 'unmatched'>, parts: string[]): NoticeLine[] {
  const lines: NoticeLine[] = [];
  for (const f of loaded.files) if (f.warning) lines.push({ path: f.name, text: `used for ${f.part}, but ${f.warning}` });
  for (const p of parts) {
    const s = loaded.states.get(p);
    if (s?.state === 'unreadable') lines.push({ path: s.path, text: `not used for ${p}: ${s.error}` });
  }
  return lines;
}

export interface ImportOptions {
  /** The handle of an ADL file opened with the File System Access API (Save writes back to it). */
  handle?: FileHandle | null;
  /** Words for the confirmation ("Opening fofu.properties"). */
  what?: string;
}

export interface Importer {
  /** Runs the whole flow on walked files (a drop, a folder, the file input). */
  importWalked(walk: WalkResult<File>, options?: ImportOptions): Promise<void>;
  /** A single image dropped onto a part's row. */
  replacePart(part: string, file: File): Promise<void>;
  /** A single image dropped onto an equipment slot. */
  setEquipment(slot: EquipmentSlot, file: File): Promise<void>;
}

export function createImporter(ctx: FilesContext): Importer {
  return {
    importWalked: (walk, options = {}) => importWalked(ctx, walk, options),
    replacePart: (part, file) => replacePart(ctx, part, file),
    setEquipment: (slot, file) => setEquipment(ctx, slot, file),
  };
}

function report(ctx: FilesContext, kind: NoticeKind, title: string, lines: NoticeLine[]) {
  ctx.notices.show({ kind, title, lines, key: 'import' });
}

const unmatchedLines = (list: readonly Unmatched[]): NoticeLine[] => list.map((u) => ({ path: u.path, text: u.reason }));

/** A drop, a folder or the file input: opens the ADL file it holds (asking which, if several) with its images, or adds the images. */
async function importWalked(ctx: FilesContext, walk: WalkResult<File>, options: ImportOptions) {
  if (walk.error) {
    report(ctx, 'error', walk.error, [...unmatchedLines(walk.problems), { text: 'The current document and images are unchanged.' }]);
    return;
  }
  const sources = walk.files.map((f) => sourceOf(f.path, f.file));
  const plan = planDrop(sources);
  if (plan.error) {
    report(ctx, 'error', plan.error, [...unmatchedLines(plan.other), ...unmatchedLines(walk.problems), { text: 'The current document and images are unchanged.' }]);
    return;
  }
  const byPath = new Map(sources.map((s) => [s.path, s]));
  if (plan.groups.length === 0) {
    await addImages(ctx, plan.images, plan.other, walk.problems);
    return;
  }
  let group: AdlGroup | null = plan.groups[0]!;
  if (plan.groups.length > 1) {
    group = await ask('Which character?', `This holds ${plan.groups.length} ADL files. Open one; the images are matched to it.`,
      plan.groups.map((g, i) => ({ label: ofGroup(g), detail: groupDetail(g) || undefined, value: g, primary: i === 0 })));
    if (!group) return;
  }
  await openGroup(ctx, group, byPath, plan.images, plan.other, walk.problems, options);
}

/**
 * Images that match no part are kept (issue 17.2): read and decoded within the budget, to be
 * listed under Unused images and matched again as the text changes. The ones that cannot be
 * kept (too large, unreadable, over the budget) say why.
 */
async function readLeftovers(leftover: readonly Unmatched[], images: readonly SourceFile[], ledger: BudgetLedger): Promise<{ kept: UnusedImage[]; lines: NoticeLine[] }> {
  const byPath = new Map(images.map((s) => [s.path, s]));
  const kept: UnusedImage[] = [];
  const lines: NoticeLine[] = [];
  for (const u of leftover) {
    const src = byPath.get(u.path);
    if (!src || sizeProblem(src.size, MAX_IMAGE_BYTES, 'an image')) continue;
    const r = await readImageSource(src, ledger);
    if (r.ok) kept.push({ name: u.path, bytes: r.bytes, image: r.image });
    else lines.push({ path: u.path, text: `not kept: ${r.error}` });
  }
  return { kept, lines };
}

const keptLine = (kept: readonly UnusedImage[]): NoticeLine => ({
  text: `${kept.length === 1 ? `${baseName(kept[0]!.name)} is` : `${kept.length} images are`} kept under Unused images in the Parts panel: matched again when SPRITESHEET, EXTENSION or a part's name changes, or used from there for a part.`,
});

/** Reads a sibling layer's text and its images; null (and a line) when it cannot be used. */
async function readLayer(kind: LayerDoc['kind'], src: SourceFile, images: SourceFile[], lines: NoticeLine[], ledger?: BudgetLedger): Promise<{ layer: LayerDoc; used: Set<string> } | null> {
  const r = await readAdlSource(src);
  if (!r.ok) {
    lines.push({ path: src.path, text: `the ${LAYER_LABEL[kind]} layer could not be read: ${r.error}` });
    return null;
  }
  const doc = loadAdl(r.text);
  const loaded = await loadImages(doc.model, images, ledger);
  const used = new Set(loaded.files.map((f) => f.name));
  const { unmatched: _u, ...set } = loaded;
  return { layer: { kind, fileName: baseName(src.path), text: r.text, model: doc.model, images: set, visible: false }, used };
}

/** A group's sibling layers that can be read, and the images they use. */
async function readLayers(group: AdlGroup, byPath: Map<string, SourceFile>, images: SourceFile[], lines: NoticeLine[], ledger: BudgetLedger): Promise<{ layers: LayerDoc[]; used: Set<string> }> {
  const layers: LayerDoc[] = [];
  const used = new Set<string>();
  for (const l of group.layers) {
    const r = await readLayer(l.kind, byPath.get(l.path)!, images, lines, ledger);
    if (!r) continue;
    layers.push(r.layer);
    for (const p of r.used) used.add(p);
  }
  return { layers, used };
}

/** Opens an ADL file with its layers and the images that match it, once unsaved work may go. */
async function openGroup(ctx: FilesContext, group: AdlGroup, byPath: Map<string, SourceFile>, images: SourceFile[], other: Unmatched[], problems: Unmatched[], options: ImportOptions) {
  const src = byPath.get(group.main)!;
  const name = baseName(group.main);
  const read = await readAdlSource(src);
  if (!read.ok) {
    report(ctx, 'error', `${name} could not be opened`, [
      { path: group.main, text: read.error },
      { text: 'The current document and images are unchanged.' },
    ]);
    return;
  }
  const model = loadAdl(read.text).model;
  // Images dropped on parts are unsaved work: kept where the new document has the part, else named first.
  const lost = droppedLost(ctx.held.parts.files, (f) => model.partByName.has(f.part));
  if (!(await confirmLoss(ctx.dirty() ? ctx.displayName() : null, options.what ?? `Opening ${name}`, lost, 'Open anyway'))) return;
  // The images kept from before count against the budget; the layers are replaced.
  const ledger = ledgerFor({ ...ctx.held, parts: retainImages(ctx.held.parts, model), layers: [] });
  const loaded = await loadImages(withPortraitFiles(model), images, ledger);
  const { unmatched, ...set } = loaded;
  const parts: PartImageSet = mergeImages(retainImages(ctx.held.parts, model), set);
  const lines: NoticeLine[] = [];
  const { layers, used: usedByLayers } = await readLayers(group, byPath, images, lines, ledger);
  const leftover = unmatched.filter((u) => !usedByLayers.has(u.path));
  const keep = await readLeftovers(leftover, images, ledger);
  const held: HeldImages = { ...ctx.held, parts, layers, unused: keepUnused(ctx.held.unused ?? [], keep.kept) };
  ctx.openDocument(read.text, { fileName: name, handle: options.handle ?? null }, held);
  const partNames = uniqueParts(model);
  const found = partNames.filter((p) => ctx.studio().partImages.has(p)).length;
  lines.unshift(...matchLines(set, partNames));
  lines.push(...unmatchedLines(leftover), ...keep.lines, ...(keep.kept.length ? [keptLine(keep.kept)] : []), ...unmatchedLines(other), ...unmatchedLines(problems));
  const layerWords = layers.length ? `; ${layers.map((l) => `${LAYER_LABEL[l.kind]} layer ${l.fileName}`).join(' and ')} can be shown from the Preview panel` : '';
  const summary = partNames.length ? `${found} of ${partNames.length} part images found${layerWords}.` : `No BODYPARTS to find images for${layerWords}.`;
  report(ctx, lines.length ? 'warning' : 'ok', `Opened ${name}`, [{ text: summary }, ...lines]);
}

/** Images alone, into the open document: its parts and its layers' take those that match. */
async function addImages(ctx: FilesContext, images: SourceFile[], other: Unmatched[], problems: Unmatched[]) {
  const model = ctx.model();
  const ledger = ledgerFor(ctx.held);
  const loaded = await loadImages(withPortraitFiles(model), images, ledger);
  const { unmatched, ...set } = loaded;
  const before = ctx.held;
  const parts = mergeImages(before.parts, set);
  const forLayers = await addToLayers(before.layers, images, ledger);
  const leftover = unmatched.filter((u) => !forLayers.used.has(u.path));
  // An unreadable file is recorded too (the part's row says why), but never replaces a good image.
  if (set.states.size > 0 || forLayers.touched) ctx.setHeld({ ...before, parts, layers: forLayers.layers });
  const partNames = uniqueParts(model);
  const lines = [...matchLines(set, partNames), ...unmatchedLines(leftover), ...unmatchedLines(other), ...unmatchedLines(problems)];
  const count = set.files.length;
  if (count === 0) {
    // Into the untouched New document, images that match no part may start a character (17.1).
    if (isNewDocument(ctx) && await newFromImages(ctx, images)) return;
    const keep = await keepLeftovers(ctx, leftover, images, ledger);
    const title = images.length === 1 ? 'The image was not used' : 'No image was used';
    if (keep.kept.length === 0) report(ctx, 'error', title, [...lines, ...keep.lines, { text: 'The part images are unchanged.' }]);
    else report(ctx, keep.lines.length ? 'error' : 'warning', title, [...lines, ...keep.lines, keptLine(keep.kept)]);
  } else {
    const keep = await keepLeftovers(ctx, leftover, images, ledger);
    const more = [...keep.lines, ...(keep.kept.length ? [keptLine(keep.kept)] : [])];
    report(ctx, lines.length ? 'warning' : 'ok', `${count} part image${count === 1 ? '' : 's'} loaded`, [...lines, ...more]);
  }
}

/** The layers with the images that match them added; `used`: those images' paths; `touched`: some layer matched one. */
async function addToLayers(before: readonly LayerDoc[], images: SourceFile[], ledger: BudgetLedger): Promise<{ layers: LayerDoc[]; used: Set<string>; touched: boolean }> {
  const layers: LayerDoc[] = [];
  const used = new Set<string>();
  let touched = false;
  for (const l of before) {
    const r = await loadImages(l.model, images, ledger);
    const { unmatched: _u, ...layerSet } = r;
    for (const f of r.files) used.add(f.name);
    if (layerSet.states.size > 0) touched = true;
    layers.push({ ...l, images: mergeImages(l.images, layerSet) });
  }
  return { layers, used, touched };
}

/** Keeps the leftovers of an import into the open document, beside the images kept before. */
async function keepLeftovers(ctx: FilesContext, leftover: readonly Unmatched[], images: readonly SourceFile[], ledger: BudgetLedger): Promise<{ kept: UnusedImage[]; lines: NoticeLine[] }> {
  const keep = await readLeftovers(leftover, images, ledger);
  if (keep.kept.length) ctx.setHeld({ ...ctx.held, unused: keepUnused(ctx.held.unused ?? [], keep.kept) });
  return keep;
}

/** A single image dropped onto a part's row. */
async function replacePart(ctx: FilesContext, part: string, file: File) {
  // The part's current image is let go, so it does not count.
  const r = await readImageSource(sourceOf(file.name, file), ledgerFor(ctx.held, new Set([part])));
  if (!r.ok) {
    report(ctx, 'error', `${file.name} was not used for ${part}`, [{ path: file.name, text: r.error }, { text: `${part} keeps its image.` }]);
    return;
  }
  const p = ctx.model().partByName.get(part);
  const expected = p ? expectedImage(p).base : null;
  let warning: string | undefined;
  if (expected && file.name !== expected) {
    warning = `the game looks for ${expected}; rename the file when you copy it to the game`;
  }
  const held = ctx.held;
  const states = new Map(held.parts.states);
  states.set(part, warning ? { state: 'loaded', path: file.name, warning } : { state: 'loaded', path: file.name });
  const images = new Map(held.parts.images);
  images.set(part, r.image);
  const files = held.parts.files.filter((f) => f.part !== part);
  files.push(warning ? { part, name: file.name, bytes: r.bytes, warning, dropped: true } : { part, name: file.name, bytes: r.bytes, dropped: true });
  ctx.setHeld({ ...held, parts: { images, states, files } });
  report(ctx, warning ? 'warning' : 'ok', `${part} now uses ${file.name}`, warning ? [{ path: file.name, text: warning }] : []);
}

/** A single image dropped onto an equipment slot: previewed there, never saved. */
async function setEquipment(ctx: FilesContext, slot: EquipmentSlot, file: File) {
  const ext = splitExtension(file.name)[1].toLowerCase();
  if (!IMAGE_EXTENSIONS.includes(ext)) {
    report(ctx, 'error', `${file.name} cannot be previewed`, [{ path: file.name, text: 'only TGA and PNG images can be read' }]);
    return;
  }
  const r = await readImageSource(sourceOf(file.name, file), ledgerFor(ctx.held));
  if (!r.ok) {
    report(ctx, 'error', `${file.name} cannot be previewed`, [{ path: file.name, text: r.error }]);
    return;
  }
  const equipment = new Map(ctx.held.equipment);
  equipment.set(slot, { slot, name: file.name, image: r.image, bytes: r.bytes });
  ctx.setHeld({ ...ctx.held, equipment });
  const missing = !slotsInModel(ctx.model()).has(slot);
  report(ctx, missing ? 'warning' : 'ok', `Previewing ${file.name} at ${slot}`, [
    ...(missing ? [{ text: `no skeleton has a ${slot} joint, so it is not drawn` }] : []),
    { text: 'A preview only: it is not part of the document or of any export.' },
  ]);
}

/** BODYPARTS names, first of each. */
/**
 * The model's parts for matching image files, with HEAD, HAIR and HAIR_FORE added where
 * BODYPARTS lacks them: the game's portrait opens their files all the same, and an image there
 * without its entry crashes it (ADL-ENGINE.md §8), which the editor can only say when it holds
 * the image. The added parts are for the file lookup only (name and file).
 */
export function withPortraitFiles(model: AdlModel): Pick<AdlModel, 'parts' | 'spritesheet' | 'extension'> {
  const first = model.parts[0];
  if (!first) return model;
  const extra = PORTRAIT_PARTS.filter((n) => !model.partByName.has(n)).map((name) => ({ ...first, name, file: portraitFile(model, name) ?? first.file }));
  return extra.length ? { parts: [...model.parts, ...extra], spritesheet: model.spritesheet, extension: model.extension } : model;
}

function uniqueParts(model: AdlModel): string[] {
  return [...new Set(model.parts.map((p) => p.name))];
}
