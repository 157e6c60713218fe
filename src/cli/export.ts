// `adl export`: the sheet, one frame or a rest pose, composed exactly as the game builds it.
import { stat } from 'node:fs/promises';
import { join } from 'node:path';
import { baseName, partImageDiagnostics } from '../adl/index.ts';
import { encodePng, encodeTga } from '../adl/index.ts';
import { composeFrame } from '../adl/index.ts';
import { sortDiagnostics, type Diagnostic } from '../adl/index.ts';
import { gameDiagnostics } from '../adl/index.ts';
import { buildPortrait, PORTRAIT_PARTS, portraitFile } from '../adl/index.ts';
import type { RgbaImage } from '../adl/index.ts';
import { positionDiagnostics } from '../adl/index.ts';
import type { View } from '../adl/index.ts';
import { loadAdl } from '../adl/index.ts';
import type { AdlModel } from '../adl/index.ts';
import { composeSheet, sheetProblem } from '../adl/index.ts';
import { findAssetsDir, loadPartImages, loadPortraitImages } from './fsassets.ts';
import { parseCommandArgs, UsageError, type OptionTable } from './args.ts';
import { readAdlFile, type CliIo } from './io.ts';
import { summarisedLines } from './output.ts';
import { outputProblem, writeAtomically, WriteError, type InputFile } from './safe-write.ts';

export const EXPORT_USAGE =
  'usage: adl export FILE -o OUT.tga|OUT.png [--assets DIR] [--anim NAME --frame N | --skeleton NAME | --portrait]\n';

const HELP = `${EXPORT_USAGE}
Builds the sheet (cols × frame width by rows × frame height) as the game assembles it, or with
--anim and --frame one frame, or with --skeleton a skeleton's rest pose (frame size).
OUT ending in .tga is written as the engine's TGA, .png as an RGBA PNG.

  --assets DIR   the game's assets folder; a part's image is DIR/SPRITESHEET + name + EXTENSION,
                 or that file name directly in DIR. Default: the nearest folder above FILE
                 holding SPRITESHEET's folder, else FILE's folder.
  --anim NAME    an animation, in any case (anim_run = ANIM_RUN); needs --frame
  --frame N      a frame number, 1 to the animation's frame count
  --skeleton NAME  a skeleton's rest pose
  --portrait     the 48 × 48 portrait the game's menus show (HEAD, HAIR, HAIR_FORE images)

exit status: 0 written, 1 the ADL has errors (nothing written), 2 bad usage or I/O problems
`;

interface ExportArgs {
  file: string;
  out: string;
  format: 'tga' | 'png';
  assets: string | null;
  anim: string | null;
  frame: number | null;
  skeleton: string | null;
  portrait: boolean;
}

/** adl export's options: one line each. */
export const EXPORT_OPTIONS: OptionTable = {
  help: { type: 'boolean', short: 'h' },
  out: { type: 'string', short: 'o' },
  assets: { type: 'string' },
  anim: { type: 'string' },
  frame: { type: 'string' },
  skeleton: { type: 'string' },
  portrait: { type: 'boolean' },
};

function parseArgs(args: string[]): ExportArgs | 'help' {
  const { values: v, positionals: files } = parseCommandArgs(args, EXPORT_OPTIONS);
  if (v.help) return 'help';
  const str = (name: string): string | null => (typeof v[name] === 'string' ? v[name] : null);
  const portrait = v.portrait === true;
  if (files.length !== 1) throw new UsageError(files.length === 0 ? 'no ADL file given' : `one ADL file at a time, not ${files.length}`);
  if (files[0] === '-') throw new UsageError('export reads an ADL file, not standard input (its images are found from where it is)');
  const out = str('out');
  if (!out) throw new UsageError('no output file given (-o OUT.tga or -o OUT.png)');
  const ext = /\.(tga|png)$/i.exec(out)?.[1]?.toLowerCase();
  if (ext !== 'tga' && ext !== 'png') throw new UsageError(`the output file must end in .tga or .png: ${out}`);
  const anim = str('anim');
  const frameText = str('frame');
  const skeleton = str('skeleton');
  if ((anim === null) !== (frameText === null)) throw new UsageError('--anim and --frame go together');
  if (skeleton !== null && anim !== null) throw new UsageError('--skeleton cannot be combined with --anim/--frame');
  if (portrait && (anim !== null || skeleton !== null)) throw new UsageError('--portrait cannot be combined with --anim/--frame or --skeleton');
  let frame: number | null = null;
  if (frameText !== null) {
    if (!/^[0-9]{1,9}$/.test(frameText)) throw new UsageError(`--frame needs a whole number from 1, not ${frameText}`);
    frame = Number(frameText);
  }
  return { file: files[0]!, out, format: ext, assets: str('assets'), anim, frame, skeleton, portrait };
}

/** Prints diagnostics as FILE:LINE:COL: severity: message [code], many of one code summed up. */
function report(io: CliIo, file: string, text: string, list: Diagnostic[]): void {
  io.stderr(summarisedLines(file, positionDiagnostics(text, list)));
}

/** The view --anim/--frame or --skeleton ask for, or a usage message. */
function pickView(model: AdlModel, a: ExportArgs): View | null | string {
  if (a.anim !== null) {
    const name = a.anim.toUpperCase();
    const anim = model.animations.get(name);
    if (!anim) return `there is no animation ${a.anim}; the file has ${[...model.animations.keys()].join(', ')}`;
    if (a.frame! < 1 || a.frame! > anim.frameCount) return `${name} has frames 1 to ${anim.frameCount}, not ${a.frame}`;
    return { kind: 'animation', animation: name, frame: a.frame! };
  }
  if (a.skeleton !== null) {
    const name = a.skeleton.toUpperCase();
    if (!model.skeletons.has(name)) return `there is no skeleton ${a.skeleton}; the file has ${[...model.skeletons.keys()].join(', ') || 'none'}`;
    return { kind: 'skeleton', skeleton: name };
  }
  return null;
}

/**
 * `adl export FILE -o OUT [--assets DIR] [--anim NAME --frame N | --skeleton NAME]`: returns 0
 * when written, 1 when the ADL has errors (nothing written), 2 for bad usage or I/O problems.
 */
export async function runExport(args: string[], io: CliIo): Promise<number> {
  let a: ExportArgs | 'help';
  try {
    a = parseArgs(args);
  } catch (e) {
    if (!(e instanceof UsageError)) throw e;
    io.stderr(`adl export: ${e.message}\n${EXPORT_USAGE}`);
    return 2;
  }
  if (a === 'help') {
    io.stdout(HELP);
    return 0;
  }
  let text: string;
  try {
    text = await readAdlFile(a.file);
  } catch (e) {
    io.stderr(`adl export: cannot read ${a.file}: ${(e as Error).message}\n`);
    return 2;
  }
  const doc = loadAdl(text);
  if (doc.refused) {
    report(io, a.file, text, doc.diagnostics.filter((d) => d.severity === 'error'));
    io.stderr(`adl export: the game refuses ${a.file}; nothing written\n`);
    return 1;
  }
  const model = doc.model;
  const view = pickView(model, a);
  if (typeof view === 'string') {
    io.stderr(`adl export: ${view}\n`);
    return 2;
  }
  if (view === null && !a.portrait) {
    const problem = sheetProblem(model);
    if (problem) {
      io.stderr(`adl export: no sheet can be built from ${a.file}: ${problem}; nothing written\n`);
      return 1;
    }
  }
  let assets = a.assets;
  if (assets !== null) {
    const info = await stat(assets).catch(() => null);
    if (!info?.isDirectory()) {
      io.stderr(info ? `adl export: --assets ${assets} is a file; --assets names the game's assets folder\n` : `adl export: the assets folder ${assets} does not exist\n`);
      return 2;
    }
  } else assets = await findAssetsDir(a.file, model);

  const { images, statuses, overBudget } = await loadPartImages(model, assets);
  if (overBudget) {
    io.stderr(`adl export: ${overBudget}; nothing written\n`);
    return 2;
  }
  const named = await loadPortraitImages(model, assets);
  // What loads but crashes the game is said, and the picture still written: the game builds it too.
  report(io, a.file, text, sortDiagnostics([...partImageDiagnostics(model, statuses), ...gameDiagnostics(model, { fileName: a.file, images: (n) => named.get(n) })]));
  const inputs: InputFile[] = [{ path: a.file, role: 'the ADL file' }];
  for (const st of statuses) if (st.status !== 'missing') inputs.push({ path: st.path, role: `the image of part ${st.name}` });
  for (const name of PORTRAIT_PARTS) {
    const rel = portraitFile(model, name);
    if (rel !== null) for (const p of new Set([rel, baseName(rel)])) inputs.push({ path: join(assets, p), role: `the ${name} image` });
  }
  const refused = await outputProblem(a.out, inputs);
  if (refused) {
    io.stderr(`adl export: will not write ${a.out}: ${refused}; nothing written\n`);
    return 2;
  }
  let picture: RgbaImage | null;
  if (a.portrait) {
    const p = buildPortrait(model, (n) => named.get(n));
    if (!p.ok) {
      io.stderr(`adl export: no portrait: ${p.reason}${p.crash ? '' : ` (looked for ${portraitFile(model, 'HEAD') ?? 'HEAD'} in ${assets})`}; nothing written\n`);
      return 1;
    }
    picture = p.image;
  } else picture = view === null ? composeSheet(model, images) : composeFrame(model, view, images);
  if (!picture) {
    io.stderr(`adl export: this view cannot be built from ${a.file}; nothing written\n`);
    return 1;
  }
  const bytes = a.format === 'tga' ? encodeTga(picture) : encodePng(picture);
  try {
    await writeAtomically(a.out, bytes);
  } catch (e) {
    if (!(e instanceof WriteError)) throw e;
    io.stderr(`adl export: cannot write ${a.out}: ${e.message}\n`);
    return 2;
  }
  const what = a.portrait ? 'portrait' : view === null ? 'sheet' : view.kind === 'animation' ? `${view.animation} frame ${view.frame}` : `${view.skeleton} rest pose`;
  io.stdout(`${a.out}: ${what}, ${picture.width} × ${picture.height}, ${a.format.toUpperCase()}\n`);
  return 0;
}
