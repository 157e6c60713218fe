import { readAnimations, readUnusedSkeletons } from './read-animations.ts';
import { countDiagnostics, MovedDiagnostics, movedDiagnostic, type DiagnosticCounts } from './diagnostic-list.ts';
import { DiagnosticSink, sortDiagnostics, type Diagnostic } from './diagnostics.ts';
import type { ModelDraft } from './draft.ts';
import { keyedOf } from './line-memo.ts';
import { RESERVED_KEYS, type AdlDocument, type Part } from './model.ts';
import { movedOnly, reparseEdit, reparseProperties, type TextSource } from '../text/reparse.ts';
import { floatToInt } from '../text/pieces.ts';
import { parseProperties, type PropEntry, type PropertiesResult } from '../text/properties.ts';
import { LineFinder } from '../text/lines.ts';
import type { Span } from '../text/span.ts';
import { checkVectorPiece, printable } from './piece-checks.ts';
import { crossChecks } from './cross-checks.ts';
import { EditedDocument, valueEdit } from './value-update.ts';
import { scanFrameKeys } from './read-frames.ts';

/**
 * Reads an ADL text as the game's loader (ADProperties) does, building as much of the model as
 * can be trusted and reporting every problem with its source range. Never throws.
 * With `previous` (the document of an earlier text, typically before an edit), what did not
 * change is reused; the result is the same as without it.
 */
export function loadAdl(text: string, previous?: AdlDocument): AdlDocument {
  if (previous && previous.text === text) return previous;
  const props = previous ? reparseProperties(text, previous.text, previous.props) : parseProperties(text);
  return (previous && valueEdit(text.length, () => text, previous, props)) || readDocument(text, props);
}

/**
 * loadAdl(whole(), previous) for a text held elsewhere (the editor's lines) after one edit of
 * `previous`'s text: old [from, to) became `inserted` characters. A drag step or a digit typed
 * over reads only the lines it touched from `source`; the whole text is built only when the
 * document needs it (a full reading, or a caller asking for `text`).
 */
export function editAdl(previous: AdlDocument, from: number, to: number, inserted: number, source: TextSource, whole: () => string, removed?: string): AdlDocument {
  const props = reparseEdit(source, previous.props, from, to, inserted);
  if (!props) return loadAdl(whole(), previous);
  return valueEdit(source.length, whole, previous, props) ??
    movedEdit(previous, props, from, to, inserted, source, whole, removed) ?? readDocument(whole(), props);
}

/**
 * An edit that changed no entry but moved those after it (typing in a comment, spaces between
 * lines): the model is read again from the table alone, whose winners stay the same, and the
 * diagnostics move with the entries, without the per-entry checks (slow
 * with many repeated keys). Null when the edit may change anything else: an entry, the line
 * numbers the messages name (a line break removed or added), or the first character (a BOM).
 * `removed` is the old [from, to), read from `previous` when not given.
 */
function movedEdit(previous: AdlDocument, props: PropertiesResult, from: number, to: number, inserted: number, source: TextSource, whole: () => string, removed?: string): AdlDocument | null {
  const delta = inserted - (to - from);
  if (from === 0 || !movedOnly(previous.props, props, to, delta)) return null;
  const gone = removed ?? previous.text.slice(from, to);
  if (breaks(gone) || breaks(source.slice(from, from + inserted)) || source.slice(from - 1, from) === '\r') return null;
  const table: ModelDraft['table'] = new Map();
  for (const [key, keyed] of previous.model.table) {
    const e = props.entryAt(keyed.entry.index)!;
    table.set(key, e === keyed.entry ? keyed : keyedOf(e));
  }
  const model = { ...emptyModel(), table };
  readModel(model, new DiagnosticSink());
  return new EditedDocument(source.length, whole, props, model, delta === 0 ? listedOf(previous) : movedAfter(previous, to, delta), previous.refused);
}

/** The first `count` diagnostics of a document, without listing them all after edits that only moved them. */
export function diagnosticsHead(doc: AdlDocument, count: number): readonly Diagnostic[] {
  const listed = listedOf(doc);
  if (listed instanceof MovedDiagnostics) return listed.head(count);
  return listed.length > count ? listed.slice(0, count) : listed;
}

/** The counts of a document's diagnostics (the same after edits that only moved them). */
export function diagnosticCounts(doc: AdlDocument): DiagnosticCounts {
  const listed = listedOf(doc);
  return listed instanceof MovedDiagnostics ? listed.counts : countDiagnostics(listed);
}

/** A document's diagnostics as they are held (the moves not yet applied, after edits that only moved them). */
function listedOf(doc: AdlDocument): readonly Diagnostic[] | MovedDiagnostics {
  return doc instanceof EditedDocument ? doc.listed : doc.diagnostics;
}

/**
 * The diagnostics at or after `to` moved by `delta`: noted, not done (100,000 of them moved on
 * every keystroke), unless the list's order would change; then moved one by one.
 */
function movedAfter(previous: AdlDocument, to: number, delta: number): readonly Diagnostic[] | MovedDiagnostics {
  const list = MovedDiagnostics.of(listedOf(previous))?.moveAfter(to, delta);
  return list ?? previous.diagnostics.map((d) => (d.from >= to ? movedDiagnostic(d, delta) : d));
}

const breaks = (s: string) => s.includes('\n') || s.includes('\r');

/** The model and diagnostics of a text from its entries. */
function readDocument(text: string, props: PropertiesResult): AdlDocument {
  const sink = new DiagnosticSink();
  for (const e of props.errors) sink.add(e.code, e.span, e.message);
  const model = emptyModel();
  const lines = new LineFinder(text);
  const lineOf = (offset: number) => lines.line(offset);

  // The engine's propTable: upper-cased keys. Usually no key repeats, even in upper case.
  const table = model.table;
  let distinct = true;
  for (const entry of props.entries) {
    const keyed = keyedOf(entry);
    const size = table.size;
    if (table.set(keyed.key, keyed).size === size) {
      distinct = false;
      break;
    }
  }
  if (!distinct) {
    table.clear();
    readRepeatedKeys(props, table, sink, lineOf);
  }
  checkReserved(props.entries, distinct ? (name) => table.get(name)?.entry.key === name : (name) => props.map.has(name), sink, text);
  readModel(model, sink);
  if (model.animations.size === 0) {
    const first = props.entries[0];
    sink.add('no-animation', first ? first.keySpan : { from: 0, to: 0 },
      'This file has no animation (a key such as ANIM_IDLE=DELAY 1;ROW 1;SKELETON SKELETON_STAND), so the game cannot build the sprite.');
  }
  const diagnostics = sortDiagnostics(sink.list);
  return { text, props, model, diagnostics, refused: sink.hasError };
}

/** The model from its table, and the checks that come with reading it. */
function readModel(model: ModelDraft, sink: DiagnosticSink) {
  readHeader(model, sink);
  readBodyparts(model, sink);
  readAnimations(model, scanFrameKeys(model, sink), sink);
  readUnusedSkeletons(model);
  crossChecks(model, sink);
  if (model.animations.size === 0) model.cols = -1; // as the engine: with no animation there is no sheet to size
}

/**
 * The table when keys repeat. Which of two case variants wins is decided by a hash order in the
 * engine; the later one in the text is taken here, and both are flagged. (A key's slot in the
 * table is where its first variant was met.)
 */
function readRepeatedKeys(props: PropertiesResult, table: ModelDraft['table'], sink: DiagnosticSink, lineOf: (offset: number) => number) {
  for (const entry of props.entries) {
    const winner = props.map.get(entry.key);
    if (winner !== entry) {
      sink.add('duplicate-key', entry.keySpan,
        `"${printable(entry.key)}" is given again on line ${lineOf(winner!.span.from)}; the game keeps only the last one and ignores this one.`);
      continue;
    }
    const keyed = keyedOf(entry);
    const other = table.get(keyed.key);
    if (other) {
      sink.add('duplicate-key-case', entry.keySpan,
        `"${printable(entry.key)}" and "${printable(other.entry.key)}" (line ${lineOf(other.entry.span.from)}) are the same key to the game, which ignores case here; ` +
        'which one it uses is unpredictable. Keep one.');
    }
    table.set(keyed.key, keyed);
  }
}

function emptyModel(): ModelDraft {
  return {
    spritesheet: null, extension: null, sizeW: null, sizeH: null, originX: null,
    frameWidth: 0, frameHeight: 0, parts: [], partByName: new Map(), skeletons: new Map(),
    animations: new Map(), rows: -1, cols: -1, table: new Map(),
  };
}

/** The loader first demands the four reserved keys, spelled exactly in upper case. */
function checkReserved(entries: readonly PropEntry[], exact: (key: string) => boolean, sink: DiagnosticSink, text: string) {
  for (const name of RESERVED_KEYS) {
    if (exact(name)) continue;
    const variant = entries.find((e) => e.key.toUpperCase() === name);
    if (variant) {
      sink.add('reserved-key-case', variant.keySpan,
        `The game needs "${name}" spelled exactly in upper case; "${printable(variant.key)}" does not count, so it fails to load this file.`);
      continue;
    }
    const bom = text.charCodeAt(0) === 0xfeff ? entries.find((e) => e.index === 0 && e.key === '\ufeff' + name) : undefined;
    if (bom) {
      sink.add('missing-reserved-key', bom.keySpan,
        `The file starts with an invisible byte-order mark, so the game reads this key as "\\ufeff${name}" and finds no ${name}. Save the file as UTF-8 without BOM.`, name);
      continue;
    }
    const where = placeForMissing(entries, name);
    const hint = name === 'BODYPARTS'
      ? ' List every body-part image with its anchor, e.g. BODYPARTS=HEAD 11,11;TORSO 10,4 (older files without BODYPARTS no longer load).'
      : name === 'CONFIG' ? ' Add e.g. CONFIG=SIZE 48,56;ORIGINX 29.'
      : name === 'EXTENSION' ? ' Add e.g. EXTENSION=.tga.' : ' Add e.g. SPRITESHEET=mods/basegame/sprites/name/name_.';
    sink.add('missing-reserved-key', where, `${name} is missing: the game refuses a file without it.${hint}`, name);
  }
  if (text.charCodeAt(0) === 0xfeff && !sinkHasBomError(sink)) {
    sink.add('byte-order-mark', { from: 0, to: Math.min(1, text.length) },
      'The file starts with an invisible byte-order mark, which the game keeps as part of the first line. Save as UTF-8 without BOM.');
  }
}

function sinkHasBomError(sink: DiagnosticSink): boolean {
  return sink.list.some((d) => d.code === 'missing-reserved-key' && d.message.includes('byte-order mark'));
}

/** Where a missing reserved key would go: the first entry that is not one of the others. */
function placeForMissing(entries: readonly PropEntry[], name: string): Span {
  const order = RESERVED_KEYS.indexOf(name as (typeof RESERVED_KEYS)[number]);
  const later = entries.find((e) => {
    const k = e.key.toUpperCase();
    const i = RESERVED_KEYS.indexOf(k as (typeof RESERVED_KEYS)[number]);
    return i < 0 || i > order;
  });
  const at = later ?? entries[entries.length - 1];
  return at ? at.keySpan : { from: 0, to: 0 };
}

function readHeader(model: ModelDraft, sink: DiagnosticSink) {
  const sheet = model.table.get('SPRITESHEET');
  if (sheet) model.spritesheet = sheet.pieces[0]!.name;
  const ext = model.table.get('EXTENSION');
  if (ext) model.extension = ext.pieces[0]!.name;
  const config = model.table.get('CONFIG');
  if (!config) return;
  const valueSpan = nonEmpty(config.entry);
  const size = config.pieces.find((p) => p.name === 'SIZE');
  if (!size) {
    sink.add('config-size-missing', valueSpan,
      'CONFIG needs SIZE w,h (in upper case), the drawing area of a frame, e.g. SIZE 48,56: the game fails to load without it.');
  } else if (size.kind !== 'ivec2') {
    // Mark everything after SIZE when the slip is a space inside the vector ("48, 56").
    const spaced = size.inputSpan && /^-?[0-9]+,-?[0-9]+$/.test(size.text.slice(4).replace(/ +/g, ''));
    const written = spaced ? size.text.slice(4).trim() : size.input ?? '';
    sink.add('config-size-invalid', spaced ? { from: size.inputSpan!.from, to: size.span.to } : size.inputSpan ?? size.span,
      `SIZE needs two whole numbers with a comma and no space, such as 48,56, but has "${written}": the game fails to load this file.`);
  } else if (Number.isNaN(size.x) || Number.isNaN(size.y)) {
    sink.add('number-out-of-range', (Number.isNaN(size.x) ? size.xSpan : size.ySpan) ?? size.span,
      'SIZE is too large: the game reads whole numbers only from -2147483648 to 2147483647 and fails to load this file.');
  } else if (size.x + 32 <= 0 || size.y + 16 <= 0 || (size.x + 32) * (size.y + 16) > 4096 * 4096) {
    sink.add('frame-size-invalid', size.inputSpan ?? size.span,
      size.x + 32 <= 0 || size.y + 16 <= 0
        ? `SIZE ${size.x},${size.y} gives a ${size.x + 32} × ${size.y + 16} frame, which the game cannot build: a frame needs a positive width and height. Use a positive size of a sprite's scale.`
        : `SIZE ${size.x},${size.y} gives a ${size.x + 32} × ${size.y + 16} frame, more than the limit of 4096 × 4096 (16777216) pixels a frame may have. Use a size of a sprite's scale.`);
  } else {
    model.sizeW = size.x;
    model.sizeH = size.y;
    model.frameWidth = size.x + 32;
    model.frameHeight = size.y + 16;
  }
  const origin = config.pieces.find((p) => p.name === 'ORIGINX');
  if (!origin) {
    sink.add('config-originx-missing', valueSpan,
      'CONFIG needs ORIGINX n (in upper case), the column of the character\'s feet, e.g. ORIGINX 29: the game fails to load without it.');
  } else if (origin.kind !== 'float') {
    sink.add('config-originx-invalid', origin.inputSpan ?? origin.span,
      `ORIGINX needs a number such as 29, but has "${origin.input ?? ''}": the game fails to load this file.`);
  } else {
    model.originX = floatToInt(origin.num);
    if (!Number.isInteger(origin.num)) {
      sink.add('originx-fraction', origin.inputSpan!, `The game drops the fraction: ORIGINX ${origin.input} is column ${model.originX}.`);
    }
    if (model.frameWidth > 0 && (model.originX < 0 || model.originX >= model.frameWidth)) {
      sink.add('originx-outside', origin.inputSpan!,
        `ORIGINX ${model.originX} lies outside the ${model.frameWidth}-pixel-wide frame (SIZE width + 32), so the character is drawn off to the side.`);
    }
  }
}

function nonEmpty(entry: PropEntry): Span {
  return entry.valueSpan.from < entry.valueSpan.to ? entry.valueSpan : entry.keySpan;
}

function readBodyparts(model: ModelDraft, sink: DiagnosticSink) {
  const bp = model.table.get('BODYPARTS');
  if (!bp) return;
  bp.pieces.forEach((p, i) => {
    if (!checkVectorPiece(p, i === bp.pieces.length - 1, 'BODYPARTS', sink)) return;
    const part: Part = {
      name: p.name, anchorX: p.x, anchorY: p.y, piece: p,
      file: `${model.spritesheet ?? ''}${p.name.toLowerCase()}${model.extension ?? ''}`,
    };
    const dup = model.partByName.get(p.name);
    if (dup) {
      sink.add('bodypart-duplicate', dup.piece.nameSpan, `${p.name} is listed twice in BODYPARTS; the game uses the later anchor ${p.x},${p.y}.`);
      model.parts.splice(model.parts.indexOf(dup), 1);
    }
    model.parts.push(part);
    model.partByName.set(p.name, part);
    if (p.name !== p.name.toUpperCase()) {
      sink.add('bodypart-case', p.nameSpan,
        `"${p.name}" is not in upper case, so it never matches a skeleton joint (joints are upper-cased) and is never drawn. Write ${p.name.toUpperCase()}.`);
    }
  });
}

