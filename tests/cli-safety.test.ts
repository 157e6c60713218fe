// `adl export` never destroys a file: not its own inputs, not through a symbolic link, not a
// read-only file; an interrupted write leaves no temporary file; the ADL argument never hangs
// or fills memory; big inputs are refused with their limit, and repeated warnings summed up.
import { spawn, spawnSync } from 'node:child_process';
import { chmodSync, linkSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { loadAdl } from '../src/adl/index.ts';
import { loadPartImages } from '../src/cli/fsassets.ts';
import { DECODED_IMAGE_BUDGET } from '../src/adl/index.ts';
import { run } from '../src/cli/main.ts';
import { REPEATS_SHOWN } from '../src/cli/output.ts';
import { solid } from './fixtures/sheet/characters.ts';
import { encodePart, put } from './fixtures/sheet/files.ts';

const ADL = fileURLToPath(new URL('../bin/adl.mjs', import.meta.url));
const tmp = mkdtempSync(join(tmpdir(), 'adl-safety-'));
afterAll(() => {
  spawnSync('chmod', ['-R', 'u+w', tmp]);
  rmSync(tmp, { recursive: true, force: true });
});
let n = 0;

const TEXT = `SPRITESHEET=sprites/kit_
EXTENSION=.tga
CONFIG=SIZE 8,4;ORIGINX 5
BODYPARTS=HEAD 0,0;BODY 0,0
SKELETON_STAND=HEAD 0,3;BODY 0,0
ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND
ANIM_RUN_1=
ANIM_IDLE=DELAY 1;ROW 2;SKELETON SKELETON_STAND
ANIM_IDLE_1=
`;

/** DIR/kit.properties with DIR/sprites/kit_head.tga and kit_body.tga. */
function character(text = TEXT, adlName = 'kit.properties') {
  const dir = join(tmp, `c${++n}`);
  const file = put(dir, adlName, text);
  const head = put(dir, 'sprites/kit_head.tga', encodePart(solid(1, 1, [0, 255, 0, 255]), 'engine-tga'));
  const body = put(dir, 'sprites/kit_body.tga', encodePart(solid(1, 1, [255, 0, 0, 255]), 'engine-tga'));
  return { dir, file, head, body };
}

async function adl(...args: string[]) {
  let stdout = '', stderr = '';
  const code = await run(args, { stdout: (s) => (stdout += s), stderr: (s) => (stderr += s) });
  return { code, stdout, stderr };
}

describe('adl export refuses to destroy its inputs', () => {
  it('refuses -o naming a part image, and leaves the image as it was', async () => {
    const c = character();
    const before = readFileSync(c.head);
    const r = await adl('export', c.file, '-o', c.head);
    expect(r.code).toBe(2);
    expect(r.stderr).toContain(`adl export: will not write ${c.head}: it is the image of part HEAD (${c.head}); writing there would destroy it; nothing written`);
    expect(readFileSync(c.head)).toEqual(before);
  });

  it('sees through another spelling of the path, a symlinked folder and a hard link', async () => {
    const c = character();
    const before = readFileSync(c.body);
    symlinkSync(join(c.dir, 'sprites'), join(c.dir, 'alias'));
    linkSync(c.body, join(c.dir, 'hard.tga'));
    for (const out of [join(c.dir, 'sprites/../sprites/./kit_body.tga'), join(c.dir, 'alias/kit_body.tga'), join(c.dir, 'hard.tga')]) {
      const r = await adl('export', c.file, '-o', out);
      expect(r.code, out).toBe(2);
      expect(r.stderr).toMatch(/it is the image of part BODY/);
    }
    expect(readFileSync(c.body)).toEqual(before);
  });

  it('refuses -o naming the ADL file itself, and leaves it as it was', async () => {
    const c = character(TEXT, 'kit.png');
    const r = await adl('export', c.file, '-o', c.file);
    expect(r.code).toBe(2);
    expect(r.stderr).toContain('it is the ADL file');
    expect(readFileSync(c.file, 'utf8')).toBe(TEXT);
  });

  it('refuses a symbolic link at -o, touching neither the link nor its target', async () => {
    const c = character();
    const target = put(c.dir, 'elsewhere/precious.tga', 'keep me');
    const link = join(c.dir, 'out.tga');
    symlinkSync(target, link);
    const r = await adl('export', c.file, '-o', link);
    expect(r.code).toBe(2);
    expect(r.stderr).toContain(`will not write ${link}: it is a symbolic link`);
    expect(readFileSync(target, 'utf8')).toBe('keep me');
    expect(readdirSync(c.dir).sort()).toEqual(['elsewhere', 'kit.properties', 'out.tga', 'sprites']);
  });

  it('refuses a read-only file at -o', async () => {
    const c = character();
    const out = put(c.dir, 'out.tga', 'old sheet');
    chmodSync(out, 0o444);
    const r = await adl('export', c.file, '-o', out);
    expect(r.code).toBe(2);
    expect(r.stderr).toContain(`will not write ${out}: it is read-only`);
    expect(readFileSync(out, 'utf8')).toBe('old sheet');
  });

  it('still replaces an ordinary writable output, naming the user\'s path', async () => {
    const c = character();
    const out = put(c.dir, 'out.tga', 'old sheet');
    const r = await adl('export', c.file, '-o', out);
    expect(r.code).toBe(0);
    expect(r.stdout).toBe(`${out}: sheet, 40 × 40, TGA\n`);
    expect(readFileSync(out).length).toBeGreaterThan(40 * 40 * 4);
    expect(readdirSync(c.dir).filter((f) => f.endsWith('.tmp'))).toEqual([]);
  });

  it('names the output path, not the temporary file, when the folder cannot be written', async () => {
    const c = character();
    const out = join(c.dir, 'nowhere/out.tga');
    const r = await adl('export', c.file, '-o', out);
    expect(r.code).toBe(2);
    expect(r.stderr).toBe(`adl export: cannot write ${out}: the folder ${join(c.dir, 'nowhere')} does not exist\n`);
    expect(r.stderr).not.toMatch(/\.tmp/);
  });
});

describe('the ADL argument', () => {
  it('a FIFO is refused at once (exit 2), not waited on', () => {
    const fifo = join(tmp, 'pipe.properties');
    spawnSync('mkfifo', [fifo]);
    for (const command of [['check'], ['inspect', '--json'], ['export']]) {
      const args = command[0] === 'export' ? ['export', fifo, '-o', join(tmp, 'fifo.tga')] : [...command, fifo];
      const r = spawnSync(process.execPath, [ADL, ...args], { encoding: 'utf8', timeout: 20000 });
      expect(r.signal, `${command[0]} hung`).toBeNull();
      expect(r.status).toBe(2);
      expect(r.stderr).toContain(`cannot read ${fifo}: it is a named pipe (FIFO), not a regular file`);
    }
  });

  it('/dev/zero is refused (exit 2) without reading it', async () => {
    const r = await adl('check', '/dev/zero');
    expect(r.code).toBe(2);
    expect(r.stderr).toBe('adl: cannot read /dev/zero: it is a device, not a regular file; give a file, or - to read standard input\n');
  });

  it('a file over the 8 MiB limit is refused, saying the limit', async () => {
    const big = join(tmp, 'big.properties');
    writeFileSync(big, 'A=' + 'x'.repeat(8 * 1024 * 1024));
    const r = await adl('check', big);
    expect(r.code).toBe(2);
    expect(r.stderr).toBe(`adl: cannot read ${big}: too large: 8.1 MiB; an ADL file may be at most 8 MiB\n`);
  });
});

describe('limits and leftovers', () => {
  it('a part image over 32 MiB is skipped unread, saying the limit', async () => {
    const c = character();
    writeFileSync(c.head, new Uint8Array(32 * 1024 * 1024 + 1));
    const r = await adl('export', c.file, '-o', join(c.dir, 'out.tga'));
    expect(r.code).toBe(0);
    expect(r.stderr).toContain('too large: 32.1 MiB; an image may be at most 32 MiB');
  });

  it('a SIZE too large for a frame says the limit', async () => {
    const c = character(TEXT.replace('SIZE 8,4', 'SIZE 5000,5000'));
    const r = await adl('export', c.file, '-o', join(c.dir, 'out.tga'));
    expect(r.code).toBe(1);
    expect(r.stderr).toContain('SIZE 5000,5000 gives a 5032 × 5016 frame, more than the limit of 4096 × 4096 (16777216) pixels a frame may have');
  });

  it('--assets naming a file says it is a file', async () => {
    const c = character();
    for (const command of [['export', c.file, '-o', join(c.dir, 'o.tga'), '--assets', c.head], ['check', '--assets', c.head, c.file]]) {
      const r = await adl(...command);
      expect(r.code).toBe(2);
      expect(r.stderr).toContain(`--assets ${c.head} is a file; --assets names the game's assets folder`);
    }
  });

  it('part images that would decode past the memory budget are refused before decoding, naming the budget', async () => {
    const c = character();
    // HEAD is 4 × 4 (64 bytes decoded), BODY 8 × 8 (256): a 300-byte budget holds HEAD, not both.
    writeFileSync(c.head, encodePart(solid(4, 4, [0, 255, 0, 255]), 'engine-tga'));
    writeFileSync(c.body, encodePart(solid(8, 8, [255, 0, 0, 255]), 'png'));
    const model = loadAdl(readFileSync(c.file, 'utf8')).model;
    const over = await loadPartImages(model, c.dir, 300);
    expect(over.overBudget).toBe(`the part images take more memory decoded than the 1 KiB an export may use (1 KiB with BODY's ${c.body}, 8 × 8)`);
    expect([...over.images.keys()]).toEqual(['HEAD']);
    const fits = await loadPartImages(model, c.dir, 320);
    expect(fits.overBudget).toBeUndefined();
    expect([...fits.images.keys()]).toEqual(['HEAD', 'BODY']);
    expect(DECODED_IMAGE_BUDGET).toBe(512 * 1024 * 1024);
  });

  it('200,000 BODYPARTS without images: each file looked for once, the warnings summed up', async () => {
    const many = Array.from({ length: 200000 }, (_, i) => `P${i} 0,0`).join(';');
    const c = character(TEXT.replace('BODYPARTS=HEAD 0,0;BODY 0,0', `BODYPARTS=${many};HEAD 0,0`));
    const r = await adl('export', c.file, '-o', join(c.dir, 'out.tga'));
    expect(r.code).toBe(0);
    const lines = r.stderr.trimEnd().split('\n');
    const missing = lines.filter((l) => l.endsWith('[part-image-missing]'));
    expect(missing).toHaveLength(REPEATS_SHOWN + 1);
    expect(missing.at(-1)).toBe(`${c.file}: ... and ${200000 - REPEATS_SHOWN} more like this [part-image-missing]`);
    expect(lines.length).toBeLessThan(60);
  });

  it('Ctrl+C (SIGINT) during the write removes the temporary file and writes nothing', async () => {
    // A 4096 × 8192 sheet (two rows of the largest frame): a 128 MiB TGA, written in chunks, so the write takes a while.
    const dir = join(tmp, 'sigint');
    mkdirSync(dir);
    const file = put(dir, 'big.properties', TEXT.replace('SIZE 8,4', 'SIZE 4064,4080'));
    const out = join(dir, 'big.tga');
    const child = spawn(process.execPath, [ADL, 'export', file, '-o', out], { stdio: 'ignore' });
    const exited = new Promise<{ code: number | null; signal: NodeJS.Signals | null }>((res) => child.on('exit', (code, signal) => res({ code, signal })));
    let sawTemp = false;
    let finished = false;
    void exited.then(() => (finished = true));
    while (!finished && !sawTemp) {
      sawTemp = readdirSync(dir).some((f) => f.endsWith('.tmp'));
      if (sawTemp) child.kill('SIGINT');
      else await new Promise((r) => setTimeout(r, 1));
    }
    const end = await exited;
    expect(sawTemp, 'the temporary file was never seen').toBe(true);
    expect(end.signal).toBe('SIGINT');
    expect(readdirSync(dir)).toEqual(['big.properties']);
  });
});
