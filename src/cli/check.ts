import { stat } from 'node:fs/promises';
import { resolve } from 'node:path';
import {
  fileRole, inspectModel, inspectProperties, layerDriftDiagnostics, loadAdl, positionDiagnostics, sortDiagnostics, withGameDiagnostics,
  type AdlDocument, type AdlModel, type PositionedDiagnostic,
} from '../adl/index.ts';
import { loadPortraitImages } from './fsassets.ts';
import { parseCommandArgs, UsageError, type OptionTable } from './args.ts';
import { readAdlFile, type CliIo } from './io.ts';
import { diagnosticLine } from './output.ts';
import { displayName } from './read.ts';
import { findSiblings } from './siblings.ts';

interface FileReport {
  file: string;
  doc: AdlDocument;
  diagnostics: PositionedDiagnostic[];
  error: boolean;
  /** Set for a layer file found beside a given main file (only its drift is reported). */
  besideOf?: string;
}

async function readAll(files: string[], io: CliIo): Promise<FileReport[] | null> {
  const reports: FileReport[] = [];
  for (const file of files) {
    let text: string;
    try {
      text = await readAdlFile(file);
    } catch (e) {
      io.stderr(`adl: cannot read ${displayName(file)}: ${(e as Error).message}\n`);
      return null;
    }
    const doc = loadAdl(text);
    reports.push({ file: displayName(file), doc, diagnostics: positionDiagnostics(text, doc.diagnostics), error: doc.refused });
  }
  return reports;
}

/** Reads a sibling found beside a given file; null when it cannot be read (it was not asked for). */
async function readSibling(path: string): Promise<{ text: string; doc: AdlDocument } | null> {
  try {
    const text = await readAdlFile(path);
    return { text, doc: loadAdl(text) };
  } catch {
    return null;
  }
}

/**
 * Adds the §8 diagnostics: ANIM_RUN/ANIM_IDLE by the file's name, the portrait's crash with
 * --assets, and each layer's drift from its main file (found beside it). Siblings not given are
 * reported too, with their drift only.
 */
async function addGameChecks(reports: FileReport[], assets: string | null): Promise<void> {
  const byPath = new Map(reports.map((r) => [resolve(r.file), r]));
  const models = new Map<string, AdlModel | null>();
  const modelOf = async (path: string): Promise<AdlModel | null> => {
    const key = resolve(path);
    if (byPath.has(key)) return byPath.get(key)!.doc.model;
    if (!models.has(key)) models.set(key, (await readSibling(path))?.doc.model ?? null);
    return models.get(key)!;
  };
  const extra: FileReport[] = [];
  for (const r of [...reports]) {
    const siblings = await findSiblings(r.file);
    const role = fileRole(r.file);
    const images = assets === null ? null : await loadPortraitImages(r.doc.model, assets);
    const main = role !== 'main' && siblings.main ? await modelOf(siblings.main) : null;
    const list = withGameDiagnostics(r.doc, { fileName: r.file, images: images && ((n) => images.get(n)), main });
    r.diagnostics = positionDiagnostics(r.doc.text, list);
    r.error = list.some((d) => d.severity === 'error');
    if (role !== 'main') continue;
    for (const kind of ['glow', 'emsv'] as const) {
      const path = siblings[kind];
      if (!path || byPath.has(resolve(path)) || extra.some((x) => resolve(x.file) === resolve(path))) continue;
      const sib = await readSibling(path);
      if (!sib) continue;
      const drift = layerDriftDiagnostics(sib.doc.model, r.doc.model, kind);
      if (drift.length) extra.push({ file: path, doc: sib.doc, diagnostics: positionDiagnostics(sib.text, sortDiagnostics(drift)), error: false, besideOf: r.file });
    }
  }
  reports.push(...extra);
}

export const CHECK_USAGE = 'usage: adl check [--json] [--assets DIR] FILE...\n';
export const INSPECT_USAGE = 'usage: adl inspect --json FILE...\n';

const CHECK_HELP = `${CHECK_USAGE}
Reports what the game would refuse (errors) or find surprising (warnings, infos), one line each:
FILE:LINE:COL: severity: message [code]. A FILE of - reads standard input.

  --json         one JSON object per file instead: { file, diagnostics }
  --assets DIR   the game's assets folder, to check what needs the images (the portrait)

exit status: 0 no file has an error, 1 a file has one, 2 bad usage or unreadable files
`;

const INSPECT_HELP = `${INSPECT_USAGE}
Prints, per file, the properties as the game's loader reads them, the model built from them and
the diagnostics, as JSON. A FILE of - reads standard input.

exit status: 0 no file has an error, 1 a file has one, 2 bad usage or unreadable files
`;

/** adl check's options: one line each. */
export const CHECK_OPTIONS: OptionTable = {
  help: { type: 'boolean', short: 'h' },
  json: { type: 'boolean' },
  assets: { type: 'string' },
};

/** adl inspect's options. */
export const INSPECT_OPTIONS: OptionTable = {
  help: { type: 'boolean', short: 'h' },
  json: { type: 'boolean' },
};

const HELP = { check: CHECK_HELP, inspect: INSPECT_HELP };
const USAGE = { check: CHECK_USAGE, inspect: INSPECT_USAGE };

/** The parsed arguments, or the exit status after printing help (0) or a usage error (2). */
function commandArgs(command: 'check' | 'inspect', args: string[], options: OptionTable, io: CliIo) {
  try {
    const parsed = parseCommandArgs(args, options);
    if (parsed.values.help) {
      io.stdout(HELP[command]);
      return 0;
    }
    if (command === 'inspect' && !parsed.values.json) throw new UsageError('inspect prints JSON only: give --json');
    if (parsed.positionals.length === 0) throw new UsageError('no ADL file given');
    if (parsed.positionals.filter((f) => f === '-').length > 1) throw new UsageError('standard input (-) can be read once only');
    return parsed;
  } catch (e) {
    if (!(e instanceof UsageError)) throw e;
    io.stderr(`adl ${command}: ${e.message}\n${USAGE[command]}`);
    return 2;
  }
}

/**
 * `adl check [--json] [--assets DIR] FILE...`: 0 when no file has an error, 1 when any has, 2
 * for usage or I/O. Errors include what loads but crashes the game (ADL-ENGINE.md §8).
 */
export async function runCheck(args: string[], io: CliIo): Promise<number> {
  const parsed = commandArgs('check', args, CHECK_OPTIONS, io);
  if (typeof parsed === 'number') return parsed;
  const { values, positionals: files } = parsed;
  const json = values.json === true;
  const assets = typeof values.assets === 'string' ? values.assets : null;
  if (assets !== null) {
    const info = await stat(assets).catch(() => null);
    if (!info?.isDirectory()) {
      io.stderr(info ? `adl check: --assets ${assets} is a file; --assets names the game's assets folder\n` : `adl check: the assets folder ${assets} does not exist\n`);
      return 2;
    }
  }
  const reports = await readAll(files, io);
  if (!reports) return 2;
  await addGameChecks(reports, assets);
  if (json) {
    io.stdout(JSON.stringify(reports.map((r) => ({ file: r.file, ...(r.besideOf ? { besideOf: r.besideOf } : {}), diagnostics: r.diagnostics })), null, 2) + '\n');
  } else {
    for (const r of reports) {
      for (const d of r.diagnostics) io.stdout(diagnosticLine(r.file, d));
    }
  }
  return reports.some((r) => r.error) ? 1 : 0;
}

/** `adl inspect --json FILE...`: the properties layer, the model and the diagnostics per file. */
export async function runInspect(args: string[], io: CliIo): Promise<number> {
  const parsed = commandArgs('inspect', args, INSPECT_OPTIONS, io);
  if (typeof parsed === 'number') return parsed;
  const files = parsed.positionals;
  const reports = await readAll(files, io);
  if (!reports) return 2;
  const out = reports.map((r) => ({
    file: r.file, properties: inspectProperties(r.doc), model: inspectModel(r.doc), diagnostics: r.diagnostics,
  }));
  io.stdout(JSON.stringify(out, null, 2) + '\n');
  return reports.some((r) => r.error) ? 1 : 0;
}
