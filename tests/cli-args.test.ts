// The `adl` command's conventions: --version, -h/--help, COMMAND --help, - for standard input,
// unknown options exit 2 with the command's usage; every printed line escapes control characters.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { run } from '../src/cli/main.ts';
import { escapeControls } from '../src/cli/output.ts';
import { VALID, variant } from './support/adl.ts';

const ADL = fileURLToPath(new URL('../bin/adl.mjs', import.meta.url));
const pkg = JSON.parse(readFileSync(new URL('../package.json', import.meta.url), 'utf8')) as { version: string };
const tmp = mkdtempSync(join(tmpdir(), 'adl-args-'));
afterAll(() => rmSync(tmp, { recursive: true, force: true }));

const good = join(tmp, 'good.properties');
writeFileSync(good, VALID);
const refused = join(tmp, 'refused.properties');
writeFileSync(refused, variant({ 3: null }));

async function adl(...args: string[]): Promise<{ code: number; stdout: string; stderr: string }> {
  let stdout = '', stderr = '';
  const code = await run(args, { stdout: (s) => (stdout += s), stderr: (s) => (stderr += s) });
  return { code, stdout, stderr };
}

/** The command as users run it, in its own process. */
function spawnAdl(args: string[], input?: string) {
  return spawnSync(process.execPath, [ADL, ...args], { encoding: 'utf8', timeout: 30000, ...(input === undefined ? {} : { input }) });
}

describe('adl --version and help', () => {
  it('prints the package version and exits 0', () => {
    const r = spawnAdl(['--version']);
    expect(r.status).toBe(0);
    expect(r.stdout).toBe(`${pkg.version}\n`);
  });

  it.each([['-h'], ['--help'], ['help']])('adl %s prints the usage on stdout and exits 0', async (flag) => {
    const r = await adl(flag);
    expect(r.code).toBe(0);
    expect(r.stdout).toMatch(/^usage: adl <command>/);
    expect(r.stdout).toMatch(/check .*inspect .*export/s);
    expect(r.stderr).toBe('');
  });

  it.each([
    ['check', /^usage: adl check \[--json\]/],
    ['inspect', /^usage: adl inspect --json/],
    ['export', /^usage: adl export FILE -o OUT/],
  ])('adl %s --help (and -h, and adl help COMMAND) prints that command\'s help and exits 0', async (command, usage) => {
    for (const args of [[command, '--help'], [command, '-h'], ['help', command]]) {
      const r = await adl(...args);
      expect(r.code, args.join(' ')).toBe(0);
      expect(r.stdout).toMatch(usage);
      expect(r.stdout).toMatch(/exit status/);
      expect(r.stderr).toBe('');
    }
  });

  it('an unknown command exits 2 with the usage on stderr', async () => {
    const r = await adl('chekc', good);
    expect(r.code).toBe(2);
    expect(r.stderr).toMatch(/^adl: unknown command chekc\n\nusage: adl <command>/);
  });
});

describe('unknown options and bad values', () => {
  it.each([
    [['check', '--jsn', 'F'], 'adl check: unknown option --jsn\nusage: adl check'],
    [['check', '-x', 'F'], 'adl check: unknown option -x\nusage: adl check'],
    [['check', '--json=yes', 'F'], 'adl check: --json takes no value\nusage: adl check'],
    [['check', '--assets'], 'adl check: --assets needs a value\nusage: adl check'],
    [['check'], 'adl check: no ADL file given\nusage: adl check'],
    [['check', '-', '-'], 'adl check: standard input (-) can be read once only\nusage: adl check'],
    [['inspect', '--verbose', '--json', 'F'], 'adl inspect: unknown option --verbose\nusage: adl inspect'],
    [['inspect', 'F'], 'adl inspect: inspect prints JSON only: give --json\nusage: adl inspect'],
    [['export', 'F', '-o', 'a.tga', '--fram', '1'], 'adl export: unknown option --fram\nusage: adl export'],
    [['export', 'F', '-o', 'a.tga', '-o', 'b.tga'], 'adl export: -o is given twice\nusage: adl export'],
    [['export', 'F', '-o'], 'adl export: -o needs a value\nusage: adl export'],
    [['export', 'F', '--out='], 'adl export: --out needs a value\nusage: adl export'],
    [['export', '-', '-o', 'a.tga'], 'adl export: export reads an ADL file, not standard input'],
  ])('%j exits 2 with the message and the command\'s usage on stderr', async (args, message) => {
    const r = await adl(...args.map((a) => (a === 'F' ? good : a)));
    expect(r.code).toBe(2);
    expect(r.stdout).toBe('');
    expect(r.stderr.startsWith(message)).toBe(true);
  });

  it('reads a file named like an option after --', async () => {
    const odd = join(tmp, '--odd.properties');
    writeFileSync(odd, variant({ 3: null }));
    const r = await adl('check', '--', odd);
    expect(r.code).toBe(1);
    expect(r.stdout).toContain(`${odd}:`);
    expect(r.stderr).toBe('');
  });
});

describe('- reads standard input', () => {
  it('adl check - reports the text piped in, as <stdin>', () => {
    const r = spawnAdl(['check', '-'], variant({ 3: null }));
    expect(r.status).toBe(1);
    expect(r.stdout).toMatch(/^<stdin>:\d+:\d+: error: .* \[[a-z-]+\]$/m);
  });

  it('adl inspect --json - prints the model of the text piped in', () => {
    const r = spawnAdl(['inspect', '--json', '-'], VALID);
    expect(r.status).toBe(0);
    const out = JSON.parse(r.stdout) as { file: string; model: { parts: unknown[] } }[];
    expect(out[0]!.file).toBe('<stdin>');
    expect(JSON.stringify(out[0]!.model)).toContain('TORSO');
  });

  it('refuses UTF-16 on standard input with the editor\'s words', () => {
    const r = spawnSync(process.execPath, [ADL, 'check', '-'], { input: Buffer.from('\ufeffA=1', 'utf16le'), encoding: 'utf8', timeout: 30000 });
    expect(r.status).toBe(2);
    expect(r.stderr).toBe('adl: cannot read <stdin>: the file is saved as UTF-16; the game reads ADL files as UTF-8, so save it as UTF-8\n');
  });
});

describe('control and bidi characters never reach the terminal', () => {
  const nasty = ['\u001b[2J', '\u009b31m', '\u202e', '\u2066', '\u200f', '\u0007', '\u0085', '\u2028'];

  it('escapes C0, C1 (CSI U+009B), DEL and bidi controls as \\uXXXX, keeping tabs, line feeds and other text', () => {
    expect(escapeControls('a\u001b[31mb\u009bc\u202ed\u007fe\tf\ng ü 日本')).toBe('a\\u001b[31mb\\u009bc\\u202ed\\u007fe\tf\ng ü 日本');
    expect(escapeControls('one\ntwo', true)).toBe('one\\u000atwo');
  });

  it('adl check prints a key holding escapes without them', async () => {
    const file = join(tmp, 'nasty\u001b]0;title\u0007.properties');
    writeFileSync(file, variant({}, ...nasty.map((c, i) => `SKELETON_X${i}${c}=HEAD 0,0`), `ANIM_Z=DELAY 1;ROW 1;SKELETON SKELETON_\u202eSTAND`));
    const r = await adl('check', file);
    expect(r.stdout).not.toBe('');
    for (const s of [r.stdout, r.stderr]) {
      // eslint-disable-next-line no-control-regex -- looking for the raw characters is the point
      expect(s).not.toMatch(/[\u0000-\u0008\u000b-\u001f\u007f-\u009f\u200e\u200f\u2028-\u202e\u2066-\u2069]/);
    }
    expect(r.stdout).toContain('nasty\\u001b]0;title\\u0007.properties:');
    expect(r.stdout).toContain('\\u202e');
  });

  it('adl check --json stays valid JSON and keeps the characters (escaped)', async () => {
    const file = join(tmp, 'json.properties');
    writeFileSync(file, variant({}, 'ANIM_Z=DELAY 1;ROW 1;SKELETON SKELETON_\u202e\u009bSTAND'));
    const r = await adl('check', '--json', file);
    expect(r.stdout).not.toMatch(/[\u009b\u202e]/);
    expect(JSON.stringify(JSON.parse(r.stdout))).toMatch(/\u202e\u009b/);
  });

  it('adl export prints SPRITESHEET\'s escapes escaped', async () => {
    const file = join(tmp, 'sheet.properties');
    writeFileSync(file, variant({ 0: 'SPRITESHEET=x/\u001b[31mred\u009b1m_\u202e' }));
    const r = await adl('export', file, '-o', join(tmp, 'sheet.tga'));
    expect(r.stderr).toContain('\\u001b[31mred\\u009b1m_\\u202e');
    // eslint-disable-next-line no-control-regex -- looking for the raw characters is the point
    expect(r.stderr).not.toMatch(/[\u001b\u009b\u202e]/);
  });
});
