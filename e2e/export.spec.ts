// Exports, built by the same core as `adl export`: the sheet (TGA, PNG) and the frame on stage are
// byte-identical to the CLI's output on the same files; the animation on stage as GIF or APNG at
// the game's timing. Downloads are named after the ADL file; the equipment preview never shows.
import type { Download, Page } from './support/test.ts';
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { decompressFrames, parseGIF } from 'gifuct-js';
import { decodeImage, encodeAnimation, encodePng, loadAdl, type RgbaImage } from '../src/adl/index.ts';
import { dropTree, expect, type FakeFile, foxText, KIT_PARTS, kitImages, publicFile, replaceEditorText, test } from './support/files.ts';
import { hook, openStudio, pause } from './support/studio.ts';

// The demo does not start playing: less drawing, steadier timing on slow machines.
test.use({ reducedMotion: 'reduce' });

const ROOT = fileURLToPath(new URL('../', import.meta.url));
const TREE: FakeFile[] = [{ path: 'game/chars/fox.properties', bytes: foxText() }, ...kitImages('fox_', 'game/sprites/fox/')];

let tmp = '';
test.beforeAll(() => {
  tmp = mkdtempSync(join(tmpdir(), 'adl-e2e-export-'));
  for (const f of TREE) {
    const path = join(tmp, f.path);
    mkdirSync(dirname(path), { recursive: true });
    writeFileSync(path, f.bytes!);
  }
});
test.afterAll(() => rmSync(tmp, { recursive: true, force: true }));

/** `adl export` on the same files, as an artist would run it. */
function cli(out: string, ...args: string[]): Buffer {
  const path = join(tmp, out);
  execFileSync(process.execPath, [join(ROOT, 'bin/adl.mjs'), 'export', join(tmp, 'game/chars/fox.properties'), '-o', path, ...args], { stdio: 'pipe' });
  return readFileSync(path);
}

async function exportVia(page: Page, label: string): Promise<Download> {
  const download = page.waitForEvent('download');
  await page.locator('.export-menu > summary').click();
  await page.getByRole('button', { name: label, exact: true }).click();
  return download;
}

async function bytesOf(d: Download): Promise<Buffer> {
  return readFileSync(await d.path());
}

async function openFox(page: Page): Promise<void> {
  await openStudio(page);
  await pause(page);
  await dropTree(page, TREE);
  await expect(page.locator('.file-name')).toHaveText('fox.properties');
}

async function showFrame(page: Page, n: number): Promise<void> {
  for (let i = 0; i < 8; i++) {
    const picked = (await hook(page, 'ui')).picked as { frame: number };
    if (picked.frame === n) return;
    await page.getByRole('button', { name: 'Next frame' }).click();
  }
  throw new Error(`frame ${n} not reached`);
}

function kitImagesByPart(): Map<string, RgbaImage> {
  const out = new Map<string, RgbaImage>();
  for (const p of KIT_PARTS) {
    const r = decodeImage(new Uint8Array(publicFile(`demo/kit/kit_${p}.tga`)), p);
    if (r.ok) out.set(p.toUpperCase(), r.image);
  }
  return out;
}

test('the sheet as TGA and PNG, byte for byte what adl export writes', async ({ page }) => {
  await openFox(page);
  const tga = await exportVia(page, 'Export sheet as TGA');
  expect(tga.suggestedFilename()).toBe('fox.tga');
  const ours = await bytesOf(tga);
  expect(ours.equals(cli('cli.tga'))).toBe(true);
  // The engine's TGA: uncompressed true colour, with the TerrarumHappyTGA footer.
  expect([...ours.subarray(0, 3)]).toEqual([0, 0, 2]);
  expect(ours.subarray(ours.length - 18, ours.length - 2).toString('latin1')).toBe('TerrarumHappyTGA');
  const png = await exportVia(page, 'Export sheet as PNG');
  expect(png.suggestedFilename()).toBe('fox.png');
  expect((await bytesOf(png)).equals(cli('cli.png'))).toBe(true);
});

test('the frame on stage as PNG, byte for byte what adl export --anim --frame writes', async ({ page }) => {
  await openFox(page);
  await showFrame(page, 2);
  const d = await exportVia(page, 'Export frame as PNG');
  expect(d.suggestedFilename()).toBe('fox_ANIM_RUN_2.png');
  expect((await bytesOf(d)).equals(cli('frame.png', '--anim', 'ANIM_RUN', '--frame', '2'))).toBe(true);
  // A rest pose is named after its skeleton.
  await page.getByLabel('Animation').selectOption({ label: 'Rest pose: SKELETON_STAND' });
  const rest = await exportVia(page, 'Export frame as PNG');
  expect(rest.suggestedFilename()).toBe('fox_SKELETON_STAND.png');
  expect((await bytesOf(rest)).equals(cli('rest.png', '--skeleton', 'SKELETON_STAND'))).toBe(true);
});

test('the animation on stage as GIF and APNG, at the game\'s timing', async ({ page }) => {
  await openFox(page);
  const model = loadAdl(foxText()).model;
  const images = kitImagesByPart();
  const gif = await exportVia(page, 'Export animation as GIF');
  expect(gif.suggestedFilename()).toBe('fox_ANIM_RUN.gif');
  const gifBytes = await bytesOf(gif);
  const want = encodeAnimation(model, 'ANIM_RUN', images, 'gif');
  expect(want.ok && Buffer.from(want.bytes).equals(gifBytes)).toBe(true);
  // DELAY 0.08: each of the four frames is held 8 hundredths of a second.
  const frames = decompressFrames(parseGIF(gifBytes.buffer.slice(gifBytes.byteOffset, gifBytes.byteOffset + gifBytes.length) as ArrayBuffer), true);
  expect(frames.map((f) => f.delay)).toEqual([80, 80, 80, 80]);
  const apng = await exportVia(page, 'Export animation as APNG');
  expect(apng.suggestedFilename()).toBe('fox_ANIM_RUN.png');
  const apngWant = encodeAnimation(model, 'ANIM_RUN', images, 'apng');
  expect(apngWant.ok && Buffer.from(apngWant.bytes).equals(await bytesOf(apng))).toBe(true);
});

test('the equipment preview is never exported', async ({ page }) => {
  await openFox(page);
  const item = { width: 4, height: 4, data: new Uint8Array(64).fill(255) };
  await page.getByRole('group', { name: 'HELD_ITEM slot' }).evaluate((el, b64) => {
    const dt = new DataTransfer();
    dt.items.add(new File([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], 'item.png'));
    for (const type of ['dragover', 'drop']) el.dispatchEvent(new DragEvent(type, { bubbles: true, cancelable: true, dataTransfer: dt }));
  }, Buffer.from(encodePng(item)).toString('base64'));
  await expect(page.getByRole('group', { name: 'HELD_ITEM slot' })).toContainText('item.png');
  const d = await exportVia(page, 'Export sheet as TGA');
  expect((await bytesOf(d)).equals(cli('plain.tga'))).toBe(true);
});

test('a file the game would refuse is not exported, as adl export refuses it', async ({ page }) => {
  await openFox(page);
  let downloads = 0;
  page.on('download', () => downloads++);
  const refused = foxText().replace('ANIM_RUN_2=', 'ANIM_RUN_2X=');
  await replaceEditorText(page, refused);
  await expect(page.locator('.load-state')).toHaveText(/Game would refuse/);
  await page.locator('.export-menu > summary').click();
  await page.getByRole('button', { name: 'Export sheet as TGA', exact: true }).click();
  await expect(page.getByRole('alert')).toContainText('Export sheet as TGA: nothing exported');
  await expect(page.getByRole('alert')).toContainText('The game would refuse this file');
  expect(downloads).toBe(0);
  // adl export on the same text: exit status 1, nothing written.
  writeFileSync(join(tmp, 'game/chars/refused.properties'), refused);
  let status = 0;
  try {
    execFileSync(process.execPath, [join(ROOT, 'bin/adl.mjs'), 'export', join(tmp, 'game/chars/refused.properties'), '-o', join(tmp, 'refused.tga')], { stdio: 'pipe' });
  } catch (e) {
    status = (e as { status: number }).status;
  }
  expect(status).toBe(1);
});
