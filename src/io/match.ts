// Matching dropped image files to BODYPARTS parts by the game's naming rule (ADL-ENGINE.md §3):
// a part's image is SPRITESHEET + lower-case(NAME) + EXTENSION. Pure: no DOM.
import type { AdlModel, Part } from '../adl/index.ts';
import { baseName, IMAGE_EXTENSIONS, MAX_IMAGE_BYTES, normalisePath, sizeProblem, splitExtension, type Unmatched } from './files.ts';

export * from './files.ts';

/** A dropped or walked file, as far as matching needs it. */
export interface DroppedFile {
  /** Relative to the dropped folder's parent (`fofu/fofu_head.tga`), or a bare name. */
  path: string;
  size: number;
}

export interface ImageMatch {
  /** BODYPARTS name as written. */
  part: string;
  path: string;
  /** Set when the game itself would not find this file under this name. */
  warning?: string;
}

export interface MatchResult {
  matches: ImageMatch[];
  unmatched: Unmatched[];
}

/** How far a file's name is from what the game looks for; lower is better. */
const Fit = { Exact: 0, OtherExtension: 1, Case: 2, CaseAndExtension: 3 } as const;
type Fit = (typeof Fit)[keyof typeof Fit];

interface PartGroup {
  /** The path the game opens, as SPRITESHEET and EXTENSION spell it. */
  expected: string;
  expectedBase: string;
  /** Every part (unique by name) that opens this same file. */
  parts: Part[];
}

interface Candidate {
  file: number;
  group: number;
  fit: Fit;
  score: number;
}

/** What the game looks for, per part: the expected path and its base name. */
export function expectedImage(part: Part): { path: string; base: string } {
  const path = normalisePath(part.file);
  return { path, base: baseName(path) };
}

/** Groups parts by expected file: `HEAD` and `head` both open `…_head.tga`, so one file serves both. */
function groupParts(model: Pick<AdlModel, 'parts'>): PartGroup[] {
  const groups = new Map<string, PartGroup>();
  const seen = new Set<string>();
  for (const part of model.parts) {
    if (seen.has(part.name)) continue;
    seen.add(part.name);
    const { path, base } = expectedImage(part);
    const g = groups.get(path);
    if (g) g.parts.push(part);
    else groups.set(path, { expected: path, expectedBase: base, parts: [part] });
  }
  return [...groups.values()];
}

/** How a file's base name relates to an expected base name, or null if it is another file. */
function fitOf(fileBase: string, expectedBase: string): Fit | null {
  if (fileBase === expectedBase) return Fit.Exact;
  const [fStem, fExt] = splitExtension(fileBase);
  const [eStem, eExt] = splitExtension(expectedBase);
  const otherExt = IMAGE_EXTENSIONS.includes(fExt.toLowerCase()) && fExt.toLowerCase() !== eExt.toLowerCase();
  if (fStem === eStem && otherExt) return Fit.OtherExtension;
  if (fileBase.toLowerCase() === expectedBase.toLowerCase()) return Fit.Case;
  if (fStem.toLowerCase() === eStem.toLowerCase() && otherExt) return Fit.CaseAndExtension;
  return null;
}

/** Directory names that agree, counted from the file's folder upwards (case-insensitive). */
function agreeingFolders(filePath: string, expected: string): number {
  const f = filePath.toLowerCase().split('/').slice(0, -1).reverse();
  const e = expected.toLowerCase().split('/').slice(0, -1).reverse();
  let n = 0;
  while (n < f.length && n < e.length && f[n] === e[n]) n++;
  return n;
}

function warningFor(fit: Fit, fileBase: string, expectedBase: string): string | undefined {
  const ext = splitExtension(fileBase)[1];
  const wantExt = splitExtension(expectedBase)[1];
  switch (fit) {
    case Fit.Exact: return undefined;
    case Fit.OtherExtension:
      return `the game looks for ${expectedBase}, not ${fileBase}: rename the file to ${wantExt} or set EXTENSION=${ext}`;
    case Fit.Case:
      return `the game looks for ${expectedBase}; ${fileBase} differs in case, which works on Windows and macOS but not on case-sensitive file systems (Linux)`;
    case Fit.CaseAndExtension:
      return `the game looks for ${expectedBase}, not ${fileBase}: the extension differs, and so does the case (case-sensitive file systems such as Linux would not find it)`;
  }
}

/**
 * Matches image files to parts: the exact name first (and among those, the file whose folders
 * agree most with SPRITESHEET's path), then the other image extension, then a case-only
 * difference, each fuzzy match with a warning. One file per part; every file not taken is
 * listed with the reason.
 */
export function matchImages(model: Pick<AdlModel, 'parts' | 'spritesheet' | 'extension'>, files: readonly DroppedFile[]): MatchResult {
  const unmatched: Unmatched[] = [];
  const matches: ImageMatch[] = [];
  const paths = files.map((f) => normalisePath(f.path));
  if (model.spritesheet === null || model.extension === null) {
    for (const f of files) unmatched.push({ path: f.path, reason: 'the ADL file has no SPRITESHEET or EXTENSION, so it names no image files' });
    return { matches, unmatched };
  }
  const groups = groupParts(model);
  const candidates: Candidate[] = [];
  const rejected = new Map<number, string>();
  files.forEach((f, i) => {
    const base = baseName(paths[i]!);
    if (!IMAGE_EXTENSIONS.includes(splitExtension(base)[1].toLowerCase())) {
      rejected.set(i, 'not a TGA or PNG image');
      return;
    }
    const tooBig = sizeProblem(f.size, MAX_IMAGE_BYTES, 'an image');
    if (tooBig) {
      rejected.set(i, tooBig);
      return;
    }
    groups.forEach((g, gi) => {
      const fit = fitOf(base, g.expectedBase);
      if (fit === null) return;
      candidates.push({ file: i, group: gi, fit, score: fit * 1000 - agreeingFolders(paths[i]!, g.expected) });
    });
  });
  // Best fit first; ties keep the order of the drop, then of BODYPARTS.
  candidates.sort((a, b) => a.score - b.score || a.file - b.file || a.group - b.group);
  const fileTaken = new Map<number, number>();
  const groupTaken = new Set<number>();
  const lostTo = new Map<number, number>();
  for (const c of candidates) {
    if (fileTaken.has(c.file)) continue;
    if (groupTaken.has(c.group)) {
      if (!lostTo.has(c.file)) lostTo.set(c.file, c.group);
      continue;
    }
    fileTaken.set(c.file, c.group);
    groupTaken.add(c.group);
    const g = groups[c.group]!;
    const warning = warningFor(c.fit, baseName(paths[c.file]!), g.expectedBase);
    for (const part of g.parts) matches.push(warning ? { part: part.name, path: files[c.file]!.path, warning } : { part: part.name, path: files[c.file]!.path });
  }
  const example = groups[0]?.expectedBase;
  files.forEach((f, i) => {
    if (fileTaken.has(i)) return;
    const lost = lostTo.get(i);
    let reason = rejected.get(i);
    if (reason === undefined && lost !== undefined) reason = `another file already matched ${groups[lost]!.parts.map((p) => p.name).join(', ')}`;
    reason ??= example
      ? `no body part uses this file name; the game looks for names such as ${example}`
      : 'the ADL file has no BODYPARTS, so no image is used';
    unmatched.push({ path: f.path, reason });
  });
  const order = new Map(model.parts.map((p, i) => [p.name, i]));
  matches.sort((a, b) => order.get(a.part)! - order.get(b.part)!);
  return { matches, unmatched };
}
