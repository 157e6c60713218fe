#!/usr/bin/env node
// Runs npm scripts side by side (`node scripts/parallel.mjs typecheck lint`): on a 2-core CI
// machine the type check and the lint, each single-threaded, take the time of the longer one.
// Each script's output is printed whole when it ends; the exit status fails if any failed.
import { spawn } from 'node:child_process';

const names = process.argv.slice(2);
const npm = process.platform === 'win32' ? 'npm.cmd' : 'npm';
const results = await Promise.all(names.map((name) => new Promise((resolve) => {
  const started = Date.now();
  const child = spawn(npm, ['run', '--silent', name], { stdio: ['ignore', 'pipe', 'pipe'] });
  const out = [];
  child.stdout.on('data', (d) => out.push(d));
  child.stderr.on('data', (d) => out.push(d));
  child.on('close', (code) => {
    const text = Buffer.concat(out).toString();
    process.stdout.write(`> ${name}: ${code === 0 ? 'ok' : `failed (${code})`} in ${((Date.now() - started) / 1000).toFixed(1)} s\n${text}${text && !text.endsWith('\n') ? '\n' : ''}`);
    resolve(code);
  });
})));
process.exitCode = results.some((c) => c !== 0) ? 1 : 0;
