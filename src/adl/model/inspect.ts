import type { Diagnostic, Severity } from './diagnostics.ts';
import type { AdlDocument } from './model.ts';
import { LineFinder } from '../text/lines.ts';

/** A diagnostic with 1-based line and column positions, as the CLI prints it. */
export interface PositionedDiagnostic {
  severity: Severity;
  code: string;
  message: string;
  line: number;
  column: number;
  endLine: number;
  endColumn: number;
}

/** The model as `adl inspect --json` reports it (the engine's view of a loadable file). */
export interface InspectModel {
  frameWidth: number;
  frameHeight: number;
  originX: number;
  rows: number;
  cols: number;
  bodyparts: Record<string, [number, number]>;
  files: Record<string, string>;
  skeletons: Record<string, [string, number, number][]>;
  animations: Record<string, { delay: number; row: number; frames: number; skeleton: string }>;
}

/** Adds line/column positions to diagnostics. */
export function positionDiagnostics(text: string, list: readonly Diagnostic[]): PositionedDiagnostic[] {
  const lines = new LineFinder(text);
  return list.map((d) => {
    const a = lines.position(d.from);
    const b = lines.position(d.to);
    return { severity: d.severity, code: d.code, message: d.message, line: a.line, column: a.column, endLine: b.line, endColumn: b.column };
  });
}

/** The properties layer as the game sees it: escapes resolved, last key wins; null if it fails. */
export function inspectProperties(doc: AdlDocument): Record<string, string> | null {
  if (doc.props.errors.length > 0) return null;
  const out: Record<string, string> = {};
  for (const [key, entry] of doc.props.map) out[key] = entry.value;
  return out;
}

/** The engine's model of the file, or null when the game would refuse it. */
export function inspectModel(doc: AdlDocument): InspectModel | null {
  if (doc.refused) return null;
  const m = doc.model;
  const bodyparts: InspectModel['bodyparts'] = {};
  const files: InspectModel['files'] = {};
  for (const p of m.parts) {
    bodyparts[p.name] = [p.anchorX, p.anchorY];
    files[p.name] = p.file;
  }
  const skeletons: InspectModel['skeletons'] = {};
  for (const s of m.skeletons.values()) {
    if (s.used) skeletons[s.name] = s.joints.map((j) => [j.name, j.x, j.y]);
  }
  const animations: InspectModel['animations'] = {};
  for (const a of m.animations.values()) {
    animations[a.name] = { delay: shortestFloat32(a.delay ?? 0), row: a.row ?? 0, frames: a.frameCount, skeleton: a.skeleton ?? '' };
  }
  return {
    frameWidth: m.frameWidth, frameHeight: m.frameHeight, originX: m.originX ?? 0,
    rows: m.rows, cols: m.cols, bodyparts, files, skeletons, animations,
  };
}

/** The shortest decimal that reads back as the same 32-bit float, as Java prints a Float. */
function shortestFloat32(f: number): number {
  for (let p = 1; p <= 9; p++) {
    const v = Number(f.toPrecision(p));
    if (Math.fround(v) === f) return v;
  }
  return f;
}
