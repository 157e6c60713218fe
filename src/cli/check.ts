import { stat } from 'node:fs/promises';
import { resolve } from 'node:path';
import {
  fileRole, inspectModel, inspectProperties, layerDriftDiagnostics, loadAdl, positionDiagnostics, sortDiagnostics, withGameDiagnostics,
  type AdlDocument, type AdlModel, type PositionedDiagnostic,
} from '../adl/index.ts';
import { loadPortraitImages } from './fsassets.ts';
import { readAdlFile, type CliIo } from './io.ts';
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
      io.stderr(`adl: cannot read ${file}: ${(e as Error).message}\n`);
      return null;
    }
    const doc = loadAdl(text);
    reports.push({ file, doc, diagnostics: positionDiagnostics(text, doc.diagnostics), error: doc.refused });
  }
  return reports;
}

/** The value after `--assets` (or `--assets=DIR`), and the arguments without it; a string is a usage problem. */
function takeAssets(args: string[]): { assets: string | null; rest: string[] } | string {
  const rest: string[] = [];
  let assets: string | null = null;
  for (let i = 0; i < args.length; i++) {
    const a = args[i]!;
    if (a !== '--assets' && !a.startsWith('--assets=')) {
      rest.push(a);
      continue;
    }
    if (assets !== null) return '--assets is given twice';
    const value = a === '--assets' ? args[++i] : a.slice('--assets='.length);
    if (value === undefined || value === '') return '--assets needs a folder';
    assets = value;
  }
  return { assets, rest };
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

/**
 * `adl check [--json] [--assets DIR] FILE...`: 0 when no file has an error, 1 when any has, 2
 * for usage or I/O. Errors include what loads but crashes the game (ADL-ENGINE.md §8).
 */
export async function runCheck(args: string[], io: CliIo): Promise<number> {
  const taken = takeAssets(args);
  const usage = 'usage: adl check [--json] [--assets DIR] FILE...\n';
  if (typeof taken === 'string') {
    io.stderr(`adl check: ${taken}\n${usage}`);
    return 2;
  }
  const json = taken.rest.includes('--json');
  const files = taken.rest.filter((a) => a !== '--json');
  const bad = files.find((f) => f.startsWith('-') && f !== '-');
  if (files.length === 0 || bad) {
    io.stderr(bad ? `adl check: unknown option ${bad}\n` : usage);
    return 2;
  }
  if (taken.assets !== null && !(await stat(taken.assets).catch(() => null))?.isDirectory()) {
    io.stderr(`adl check: --assets ${taken.assets}: no such folder\n`);
    return 2;
  }
  const reports = await readAll(files, io);
  if (!reports) return 2;
  await addGameChecks(reports, taken.assets);
  if (json) {
    io.stdout(JSON.stringify(reports.map((r) => ({ file: r.file, ...(r.besideOf ? { besideOf: r.besideOf } : {}), diagnostics: r.diagnostics })), null, 2) + '\n');
  } else {
    for (const r of reports) {
      for (const d of r.diagnostics) io.stdout(`${r.file}:${d.line}:${d.column}: ${d.severity}: ${d.message} [${d.code}]\n`);
    }
  }
  return reports.some((r) => r.error) ? 1 : 0;
}

/** `adl inspect --json FILE...`: the properties layer, the model and the diagnostics per file. */
export async function runInspect(args: string[], io: CliIo): Promise<number> {
  const files = args.filter((a) => a !== '--json');
  const bad = files.find((f) => f.startsWith('-'));
  if (!args.includes('--json') || files.length === 0 || bad) {
    io.stderr(bad ? `adl inspect: unknown option ${bad}\n` : 'usage: adl inspect --json FILE...\n');
    return 2;
  }
  const reports = await readAll(files, io);
  if (!reports) return 2;
  const out = reports.map((r) => ({
    file: r.file, properties: inspectProperties(r.doc), model: inspectModel(r.doc), diagnostics: r.diagnostics,
  }));
  io.stdout(JSON.stringify(out, null, 2) + '\n');
  return reports.some((r) => r.error) ? 1 : 0;
}
