// Import files, Open, Save (Ctrl+S), Save as, Open folder: the File System Access API where the
// browser has it (a stand-in here, as a headless browser cannot show pickers), downloads
// otherwise; the file keeps its line ending; the header and title show the name and an unsaved
// mark; leaving with unsaved changes asks first.
import type { Page } from './support/test.ts';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { expect, files, foxText, kitImages, lastNotice, partRow, test } from './support/files.ts';
import { editorContent, hook, openStudio } from './support/studio.ts';

// The demo does not start playing: less drawing, steadier timing on slow machines.
test.use({ reducedMotion: 'reduce' });

/** Replaces the pickers with stand-ins that record what is written; `__fsa.open` is what Open reads. */
async function fakePickers(page: Page): Promise<void> {
  await page.addInitScript(() => {
    type Rec = { open: { name: string; bytes: number[] } | null; written: Record<string, number[]>; writes: number; saveName: string; suggested: string[] };
    const fsa: Rec = { open: null, written: {}, writes: 0, saveName: 'copy.properties', suggested: [] };
    (window as unknown as { __fsa: Rec }).__fsa = fsa;
    const handle = (name: string, initial: Uint8Array<ArrayBuffer>) => {
      let data = initial;
      return {
        kind: 'file', name,
        getFile: async () => new File([data], name),
        queryPermission: async () => 'granted',
        createWritable: async () => {
          const chunks: Uint8Array<ArrayBuffer>[] = [];
          return {
            write: async (d: Uint8Array | Blob | string) => {
              chunks.push(d instanceof Blob ? new Uint8Array(await d.arrayBuffer()) : typeof d === 'string' ? new TextEncoder().encode(d) : new Uint8Array(d));
            },
            close: async () => {
              const out = new Uint8Array(chunks.reduce((n, c) => n + c.length, 0));
              let at = 0;
              for (const c of chunks) { out.set(c, at); at += c.length; }
              data = out;
              fsa.written[name] = Array.from(out);
              fsa.writes++;
            },
          };
        },
      };
    };
    Object.assign(window, {
      showOpenFilePicker: async () => {
        if (!fsa.open) throw new DOMException('cancelled', 'AbortError');
        return [handle(fsa.open.name, new Uint8Array(fsa.open.bytes))];
      },
      showSaveFilePicker: async (o: { suggestedName: string }) => {
        fsa.suggested.push(o.suggestedName);
        return handle(fsa.saveName, new Uint8Array());
      },
    });
  });
}

/** A browser without the File System Access API. */
async function noPickers(page: Page): Promise<void> {
  await page.addInitScript(() => {
    for (const name of ['showOpenFilePicker', 'showSaveFilePicker', 'showDirectoryPicker']) {
      delete (Window.prototype as unknown as Record<string, unknown>)[name];
      delete (window as unknown as Record<string, unknown>)[name];
    }
  });
}

const crlf = (text: string) => text.replace(/\n/g, '\r\n');

async function typeAtEnd(page: Page, text: string): Promise<void> {
  await editorContent(page).click();
  await page.keyboard.press('Control+End');
  await page.keyboard.type(text);
}

test('Import files: a multiple-file input labelled by its own label', async ({ page }) => {
  await openStudio(page);
  const input = page.getByLabel('Import files', { exact: true });
  await expect(input).toHaveAttribute('type', 'file');
  await expect(input).toHaveAttribute('multiple', '');
  expect(await input.evaluate((el) => el.tagName)).toBe('INPUT');
  await input.setInputFiles([
    { name: 'fox.properties', mimeType: 'text/plain', buffer: Buffer.from(foxText()) },
    ...kitImages('fox_').map((f) => ({ name: f.path, mimeType: 'image/x-tga', buffer: Buffer.from(f.bytes as Uint8Array) })),
    { name: 'stray.tga', mimeType: 'image/x-tga', buffer: Buffer.from('x') },
  ]);
  await expect(page.locator('.file-name')).toHaveText('fox.properties');
  await expect(lastNotice(page)).toContainText('9 of 9 part images found');
  await expect(lastNotice(page)).toContainText('stray.tga: no body part uses this file name');
  await expect(partRow(page, 'WISP').locator('.part-status')).toHaveText('loaded');
  expect(await hook(page, 'text')).toBe(foxText());
});

test('without the File System Access API: Open reads a file, Save downloads it with its CRLF line endings', async ({ page }) => {
  await noPickers(page);
  await openStudio(page);
  // No folder picker: Open folder is the browser's directory input instead; saving downloads.
  await expect(page.getByRole('button', { name: 'Open folder' })).toHaveCount(1);
  await expect(page.getByRole('button', { name: 'Open folder' })).toHaveAttribute('webkitdirectory', '');
  await expect(page.getByRole('button', { name: 'Save', exact: true })).toHaveAttribute('title', /^Download the file/);
  const chooser = page.waitForEvent('filechooser');
  await page.getByRole('button', { name: 'Open', exact: true }).click();
  await (await chooser).setFiles({ name: 'fox.properties', mimeType: 'text/plain', buffer: Buffer.from(crlf(foxText())) });
  await expect(page.locator('.file-name')).toHaveText('fox.properties');
  // The editor keeps `\n`; the file's own ending is remembered for saving.
  expect(await hook(page, 'text')).toBe(foxText());
  expect(await files(page, 'lineEnding')).toBe('\r\n');
  await expect(page.locator('.unsaved-mark')).toBeHidden();
  await typeAtEnd(page, '\n# saved with CRLF');
  await expect(page.locator('.unsaved-mark')).toBeVisible();
  await expect(page).toHaveTitle('● fox.properties — ADL Studio');
  const download = page.waitForEvent('download');
  await page.keyboard.press('Control+s');
  const d = await download;
  expect(d.suggestedFilename()).toBe('fox.properties');
  const bytes = readFileSync(await d.path());
  expect(bytes.toString('utf8')).toBe(crlf(`${foxText()}\n# saved with CRLF`));
  await expect(page.locator('.unsaved-mark')).toBeHidden();
  await expect(page).toHaveTitle('fox.properties — ADL Studio');
});

test('with the File System Access API: Save writes back to the opened file, Save as to a new one', async ({ page }) => {
  await fakePickers(page);
  await openStudio(page);
  const bom = `\uFEFF${foxText()}`;
  await page.evaluate((b) => { (window as unknown as { __fsa: { open: unknown } }).__fsa.open = { name: 'fox.properties', bytes: b }; }, [...Buffer.from(crlf(bom))]);
  await page.getByRole('button', { name: 'Open', exact: true }).click();
  await expect(page.locator('.file-name')).toHaveText('fox.properties');
  expect(await files(page, 'hasHandle')).toBe(true);
  await typeAtEnd(page, '\n# one');
  await page.keyboard.press('Control+s');
  await expect(page.locator('.unsaved-mark')).toBeHidden();
  const fsa = () => page.evaluate(() => (window as unknown as { __fsa: { written: Record<string, number[]>; writes: number; suggested: string[] } }).__fsa);
  // The BOM and the CRLF line endings are written back as they were read.
  expect(Buffer.from((await fsa()).written['fox.properties']!).toString('utf8')).toBe(crlf(`${bom}\n# one`));
  expect((await fsa()).suggested).toEqual([]);
  // Save as: a new file, which Save then writes to.
  await page.getByRole('button', { name: 'Save as' }).click();
  await expect(page.locator('.file-name')).toHaveText('copy.properties');
  expect((await fsa()).suggested).toEqual(['fox.properties']);
  await typeAtEnd(page, '\n# two');
  await expect(page).toHaveTitle('● copy.properties — ADL Studio');
  await page.getByRole('button', { name: 'Save', exact: true }).click();
  await expect(page).toHaveTitle('copy.properties — ADL Studio');
  const w = await fsa();
  expect(Buffer.from(w.written['copy.properties']!).toString('utf8')).toBe(crlf(`${bom}\n# one\n# two`));
  expect(Buffer.from(w.written['fox.properties']!).toString('utf8')).toBe(crlf(`${bom}\n# one`));
  expect(w.writes).toBe(3);
  // Reopening the saved file gives back exactly the text that was saved, as a clean document.
  const saved = await hook(page, 'text');
  await page.evaluate((b) => { (window as unknown as { __fsa: { open: unknown } }).__fsa.open = { name: 'copy.properties', bytes: b }; }, w.written['copy.properties']!);
  await page.keyboard.press('Control+o');
  await expect(page.locator('.file-name')).toHaveText('copy.properties');
  expect(await hook(page, 'text')).toBe(saved);
  expect(await files(page, 'lineEnding')).toBe('\r\n');
  await expect(page.locator('.unsaved-mark')).toBeHidden();
});

test('a new document saves through the save picker, named untitled.properties', async ({ page }) => {
  await fakePickers(page);
  await openStudio(page);
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await expect(page.locator('.file-name')).toHaveText('untitled.properties');
  await typeAtEnd(page, '\n# mine');
  await page.keyboard.press('Control+s');
  await expect(page.locator('.file-name')).toHaveText('copy.properties');
  const suggested = await page.evaluate(() => (window as unknown as { __fsa: { suggested: string[] } }).__fsa.suggested);
  expect(suggested).toEqual(['untitled.properties']);
});

// @chromium: Playwright sets a folder on a directory input over CDP only; over Firefox's BiDi
// setInputFiles(folder) retried until the test's time ran out. The folder walk itself is
// tests/io-walk-input.test.ts; this runs the same app path with the pickers taken away.
test('without the File System Access API (Firefox), Open folder reads the folder chosen in the directory input', { tag: '@chromium' }, async ({ page }, info) => {
  await noPickers(page);
  await openStudio(page);
  // A character's folder on disk: its ADL file, its images in sprites/fox, a hidden file.
  const root = info.outputPath('fox');
  mkdirSync(join(root, 'sprites', 'fox'), { recursive: true });
  writeFileSync(join(root, 'fox.properties'), foxText());
  writeFileSync(join(root, '.DS_Store'), 'x');
  for (const f of kitImages('fox_', 'sprites/fox/')) writeFileSync(join(root, f.path), f.bytes as Uint8Array);
  await page.getByLabel('Open folder').setInputFiles(root);
  await expect(page.locator('.file-name')).toHaveText('fox.properties');
  await expect(lastNotice(page)).toContainText('9 of 9 part images found');
  await expect(partRow(page, 'WISP').locator('.part-status')).toHaveText('loaded');
  expect(await hook(page, 'text')).toBe(foxText());
});

test('Open folder walks the picked folder (File System Access API)', async ({ page }) => {
  await page.addInitScript(({ text }) => {
    const file = (name: string, body: BlobPart) => ({ kind: 'file', name, getFile: async () => new File([body], name) });
    const dir = (name: string, children: object[]) => ({ kind: 'directory', name, async *values() { yield* children; } });
    Object.assign(window, {
      showDirectoryPicker: async () => dir('fox', [file('fox.properties', text), dir('sprites', []), file('.DS_Store', 'x')]),
    });
  }, { text: foxText() });
  await openStudio(page);
  await page.getByRole('button', { name: 'Open folder' }).click();
  await expect(page.locator('.file-name')).toHaveText('fox.properties');
  await expect(lastNotice(page)).toContainText('0 of 9 part images found');
});

test('leaving with unsaved changes asks first; leaving a saved document does not', async ({ page, context }) => {
  await openStudio(page);
  await typeAtEnd(page, '\n# not saved');
  const seen: string[] = [];
  page.on('dialog', (d) => {
    seen.push(d.type());
    void d.dismiss();
  });
  await page.close({ runBeforeUnload: true });
  await expect.poll(() => seen).toEqual(['beforeunload']);
  expect(page.isClosed()).toBe(false);
  expect(await hook(page, 'text')).toContain('# not saved');

  const clean = await context.newPage();
  await openStudio(clean);
  let asked = false;
  clean.on('dialog', (d) => {
    asked = true;
    void d.dismiss();
  });
  await clean.close({ runBeforeUnload: true });
  await expect.poll(() => clean.isClosed()).toBe(true);
  expect(asked).toBe(false);
});
