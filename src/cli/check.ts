import { inspectModel, inspectProperties, loadAdl, positionDiagnostics, type AdlDocument, type PositionedDiagnostic } from '../adl/index.ts';
import { readAdlFile, type CliIo } from './io.ts';

interface FileReport {
  file: string;
  doc: AdlDocument;
  diagnostics: PositionedDiagnostic[];
  error: boolean;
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

/** `adl check [--json] FILE...`: 0 when no file has an error, 1 when any has, 2 for usage or I/O. */
export async function runCheck(args: string[], io: CliIo): Promise<number> {
  const json = args.includes('--json');
  const files = args.filter((a) => a !== '--json');
  const bad = files.find((f) => f.startsWith('-') && f !== '-');
  if (files.length === 0 || bad) {
    io.stderr(bad ? `adl check: unknown option ${bad}\n` : 'usage: adl check [--json] FILE...\n');
    return 2;
  }
  const reports = await readAll(files, io);
  if (!reports) return 2;
  if (json) {
    io.stdout(JSON.stringify(reports.map((r) => ({ file: r.file, diagnostics: r.diagnostics })), null, 2) + '\n');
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
