#!/usr/bin/env node
// `npm run bench`: runs every benchmark (Vitest benches of the core, Playwright-measured editor
// figures) and writes bench/results.md with the machine, the date and each figure beside its goal.
// `--skip-browser` runs only the Vitest benches; `--report-only` rewrites the table from bench/*.json.
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';

const args = new Set(process.argv.slice(2));
mkdirSync('bench', { recursive: true });

function run(cmd, cmdArgs, env = {}) {
  console.log(`$ ${cmd} ${cmdArgs.join(' ')}`);
  const r = spawnSync(cmd, cmdArgs, { stdio: 'inherit', env: { ...process.env, ...env } });
  if (r.status !== 0) {
    console.error(`bench: ${cmd} ${cmdArgs.join(' ')} failed with status ${r.status}`);
    process.exitCode = 1;
  }
}

/**
 * Waits (at most 90 s) for the 1-minute load average to fall below 1.5: the Vitest benches and
 * the build just kept both cores busy, and frame rates measured right after them read that load.
 */
async function settle() {
  const until = Date.now() + 90000;
  while (os.loadavg()[0] >= 1.5 && Date.now() < until) await new Promise((r) => setTimeout(r, 5000));
  console.log(`bench: load average ${os.loadavg().map((l) => l.toFixed(2)).join(', ')} before the browser runs`);
}

if (!args.has('--report-only')) {
  run('npx', ['vitest', 'bench', '--run', '--outputJson', 'bench/vitest.json']);
  if (!args.has('--skip-browser')) {
    run('npx', ['vite', 'build', '--mode', 'e2e', '--outDir', 'dist-bench', '--emptyOutDir']);
    await settle();
    run('npx', ['playwright', 'test', '-c', 'e2e/bench/playwright.config.ts'], { E2E_DIST: 'dist-bench', E2E_PORT: '4190' });
  }
}

const readJson = (p) => (existsSync(p) ? JSON.parse(readFileSync(p, 'utf8')) : null);
const vitest = readJson('bench/vitest.json');
const editor = readJson('bench/editor.json');
const drag = readJson('bench/drag.json');
const dragCpu = readJson('bench/drag-cpu.json');

/** Every Vitest benchmark as {group, name, mean, p99, hz}. */
function benches() {
  const out = [];
  for (const file of vitest?.files ?? []) {
    for (const group of file.groups ?? []) {
      for (const b of group.benchmarks ?? []) out.push({ file: file.filepath, group: group.fullName, ...b });
    }
  }
  return out;
}
const all = benches();
const find = (group, name) => all.find((b) => group.test(b.group) && b.name.startsWith(name));

const ms = (v) => (v === undefined || v === null ? 'not measured' : `${Number(v).toFixed(v < 10 ? 2 : 1)} ms`);
const verdict = (v, goal) => (v === undefined || v === null ? '–' : v < goal ? 'met' : '**missed**');

const oneMb = find(/> 1 MB \(/, 'loadAdl');
const sheet = find(/sheet assembly/, 'composeSheet');
const keystroke = editor?.keystroke5000Ms?.p95;
const firstFrame = editor?.firstFrameMs?.p50;
const gzipKb = editor?.startupJs?.totalGzip !== undefined ? editor.startupJs.totalGzip / 1024 : undefined;
const dragFps = typeof drag?.fps5000 === 'number' ? drag.fps5000 : drag?.demo?.fps;
const keystrokeWork = editor?.keystroke5000WorkMs?.p95;
/** Steady drag runs (demo and 5,000 lines, rest pose and frame) as [label, figures]. */
const dragRuns = ['demo', 'lines5000'].flatMap((k) => ['restPose', 'frame'].map((v) => [`${k} ${v}`, drag?.[k]?.[v]])).filter(([, r]) => r);
/** The first drag of each page, while V8 is still compiling the code a drag runs. */
const firstRuns = ['demo', 'lines5000'].flatMap((k) => ['restPose', 'frame'].map((v) => [`${k} ${v}, first drag`, drag?.[k]?.[`${v}FirstDrag`]])).filter(([, r]) => r);
const sumOf = (runs, key) => (runs.length ? runs.reduce((n, [, r]) => n + (r[key] ?? 0), 0) : undefined);
const framesOf = (runs) => runs.reduce((n, [, r]) => n + (r.frameWorkMs?.n ?? 0), 0);
const overBudget = sumOf(dragRuns, 'framesOverBudget');
const dragFrames = framesOf(dragRuns);
const firstOverBudget = sumOf(firstRuns, 'framesOverBudget');
const dragHandled = drag?.lines5000?.frame?.moveHandledMs?.p95;
/** The stage's worker, from a move's scene posted to its picture on the canvas: the worst p95 of the runs. */
const stageLags = dragRuns.map(([, r]) => r.stageLagMs?.p95).filter((v) => typeof v === 'number');
const stageLag = stageLags.length ? Math.max(...stageLags) : undefined;
const stageBy = dragRuns.map(([, r]) => r.stageDrawnBy).find((b) => b);
const appDrops = sumOf(dragRuns, 'droppedAfterBusyFrame');

/** A row of drag figures: a run with DRAG_CPU_SLOWDOWN says so in each. */
const slowed = drag?.cpuSlowdown ? ` (page CPU slowed ×${drag.cpuSlowdown})` : '';
const dragRow = (label, ...cells) => [label + slowed, ...cells];
/** Frames whose own work overran the budget, against the goal of none. */
const overrunRow = (label, over, frames) =>
  dragRow(label, over === undefined ? 'not measured' : `${over} of ${frames}`, '0', over === undefined ? '–' : over === 0 ? 'met' : '**missed**');
const goals = [
  ['1 MB ADL: lex + model + diagnostics (mean)', ms(oneMb?.mean), '< 50 ms', verdict(oneMb?.mean, 50)],
  ['Sheet 8 × 16 frames × 20 parts (mean)', ms(sheet?.mean), '< 30 ms', verdict(sheet?.mean, 30)],
  ['Keystroke to stage, 5,000-line file (p95)', ms(keystroke), '< 16 ms', verdict(keystroke, 16)],
  ['Keystroke to stage, 5,000-line file: handling only (p95)', ms(keystrokeWork), '< 16 ms', verdict(keystrokeWork, 16)],
  dragRow('Drag frame rate, 5,000-line file, steady drags (observed; control: same path, app idle)',
    dragFps === undefined ? 'not measured' : `${Number(dragFps).toFixed(1)} fps${drag?.control ? ` (control ${Number(drag.control.fps).toFixed(1)})` : ''}`,
    '60 fps, no frame dropped by the app',
    dragFps === undefined ? '–' : dragFps >= 59.5 || (appDrops === 0 && overBudget === 0) ? 'met' + (dragFps < 59.5 ? ': every drop came with the main thread idle' : '') : '**missed**'),
  dragRow('Drag: one move handled, 5,000-line file (p95)', ms(dragHandled), '< 16 ms', verdict(dragHandled, 16)),
  overrunRow('Drag: frames whose own work overran 16.7 ms, steady drags', overBudget, dragFrames),
  overrunRow('Drag: frames whose own work overran 16.7 ms, the first drag after opening', firstOverBudget, framesOf(firstRuns)),
  dragRow(`Drag: a move's picture on the stage canvas after its scene is posted (p95, worst run; drawn by ${stageBy ?? 'unknown'})`, ms(stageLag), '< 16.7 ms (keeps up with every frame)', verdict(stageLag, 1000 / 60)),
  ['Navigation to first drawn frame (p50)', ms(firstFrame), '< 1 s', verdict(firstFrame, 1000)],
  ['JavaScript loaded at start (gzip)', gzipKb === undefined ? 'not measured' : `${gzipKb.toFixed(0)} KB`, '< 350 KB', verdict(gzipKb, 350)],
];

let chromium = 'unknown';
try {
  const path = process.env.CHROMIUM_PATH || '/usr/bin/chromium';
  chromium = execFileSync(path, ['--version'], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }).trim();
} catch { /* not installed */ }

const lines = [
  '# Benchmark results',
  '',
  `- Date: ${new Date().toISOString()}`,
  `- Machine: ${os.cpus()[0]?.model ?? 'unknown CPU'}, ${os.cpus().length} cores, ${(os.totalmem() / 2 ** 30).toFixed(0)} GiB, ${os.platform()} ${os.release()}`,
  `- Node ${process.version}; ${chromium} (software GL)`,
  `- Load average when written: ${os.loadavg().map((l) => l.toFixed(2)).join(', ')}`,
  '',
  'Produced by `npm run bench`. The core figures are Vitest benches (`tests/*.bench.ts`); the',
  'editor figures are Playwright runs against the built app (`e2e/bench/*.bench.ts`).',
  '',
  '## Goals',
  '',
  '| figure | measured | goal | |',
  '| --- | --- | --- | --- |',
  ...goals.map((g) => `| ${g.join(' | ')} |`),
  '',
  '## Every Vitest benchmark',
  '',
  '| group | benchmark | mean | p99 | ops/s |',
  '| --- | --- | --- | --- | --- |',
  ...all.map((b) => `| ${b.group} | ${b.name} | ${ms(b.mean)} | ${ms(b.p99)} | ${Math.round(b.hz ?? 0)} |`),
  '',
];
if (editor) {
  lines.push('## Editor (Playwright)', '', '```json', JSON.stringify({ ...editor, startupJs: { ...editor.startupJs, files: undefined } }, null, 2), '```', '');
}
if (drag) {
  const f = (v) => (v === undefined ? '–' : String(v));
  lines.push('## Drag (Playwright)', '',
    ...(drag.cpuSlowdown ? [`These drags ran with the page's CPU slowed ×${drag.cpuSlowdown} (DRAG_CPU_SLOWDOWN), as on a slower machine.`, ''] : []),
    'Each row is the median of five runs by frame rate (every run\'s rate in brackets). A steady',
    'drag is a page\'s fourth (after a short one, its first, and two more); a first drag runs while',
    'V8 is still compiling the code it runs.',
    'Observed frames include drops while the page\'s main thread had nothing to do: the software GPU',
    'process, the display compositor and the test runner share the two cores. `after an overrun`',
    'counts drops that followed a frame whose own main-thread work took longer than a frame. The',
    'control row moves the mouse along the same path with the stage canvas hidden, so the app does',
    'nothing: what it drops is the ceiling of this machine and of scripted input. `longFrames` in the',
    'JSON lists the run\'s frames of 50 ms or more as Chrome reports them (long animation frames):',
    'the scripts in each, and when it began rendering; a long frame with little script in it waited',
    'on something other than the page.',
    '`stage drawn after` is the stage worker\'s side: from a move\'s scene posted to its picture on',
    'the canvas (the page\'s frame work no longer includes rendering it, nor reading it back).', '',
    '| run | fps | dropped | after an overrun | while idle | move handled p50 / p95 | frame work p95 / max | stage drawn after p50 / p95 |',
    '| --- | --- | --- | --- | --- | --- | --- | --- |',
    ...[...dragRuns, ...firstRuns].map(([label, r]) => `| ${label} | ${f(r.fps)}${r.runsFps ? ` (runs ${r.runsFps.join(', ')})` : ''} | ${f(r.droppedFrames)} | ${f(r.droppedAfterBusyFrame)} | ${f(r.droppedWhileIdle)} | ${f(r.moveHandledMs?.p50)} / ${f(r.moveHandledMs?.p95)} ms | ${f(r.frameWorkMs?.p95)} / ${f(r.frameWorkMs?.max)} ms | ${f(r.stageLagMs?.p50)} / ${f(r.stageLagMs?.p95)} ms |`),
    ...(drag.control ? [`| control: same path, app idle | ${f(drag.control.fps)}${drag.control.runsFps ? ` (runs ${drag.control.runsFps.join(', ')})` : ''} | ${f(drag.control.droppedFrames)} | – | ${f(drag.control.droppedFrames)} | no moves handled | ${f(drag.control.frameWorkMs?.p95)} / ${f(drag.control.frameWorkMs?.max)} ms | – |`] : []),
    '', '```json', JSON.stringify(drag, null, 2), '```', '');
}
if (dragCpu?.moves) {
  const total = dragCpu.threads.reduce((n, t) => n + t.cpuMs, 0);
  lines.push('## Where a drag move\'s CPU time goes (Playwright, traced)', '',
    `A steady drag of ${dragCpu.moves} moves in a frame of the 5,000-line file, traced (${dragCpu.spanMs} ms from the first move to the`,
    'last: tracing slows everything, so this is no frame rate). Per move, each thread\'s CPU time and',
    'its time running a task (CPU time plus waiting for one of the two cores), the threads of all',
    `the browser's processes together: ${total.toFixed(1)} ms of CPU per move.`, '',
    '| process | thread | CPU per move | running per move |',
    '| --- | --- | --- | --- |',
    ...dragCpu.threads.slice(0, 12).map((t) => `| ${t.process} | ${t.thread} | ${t.cpuMs} ms | ${t.wallMs} ms |`),
    '', 'The page\'s main thread by step (CPU per move; style and layout forced by a script are inside its step):', '',
    '| step | CPU per move |',
    '| --- | --- |',
    ...Object.entries(dragCpu.main).map(([step, v]) => `| ${step} | ${v} ms |`),
    '',
    ...(dragCpu.layouts ? [`Layouts of the page in the drag: ${dragCpu.layouts.runs}; ${dragCpu.layouts.partial} of them began at a box whose size and layout`,
      `are contained (the editor's block, the status values), not at the document; median ${dragCpu.layouts.dirtyObjects} objects marked for layout.`, ''] : []));
}
writeFileSync('bench/results.md', lines.join('\n'));
console.log(lines.slice(0, 22).join('\n'));
