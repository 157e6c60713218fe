// Shared steps for the file tests: the demo's files as bytes, drops synthesised in the page (real
// File objects in a DataTransfer; folders as FileSystemEntry-like objects, which a page cannot
// build for real), the file hook, and a check that nothing leaves the site.
import { test as base, expect, type Locator, type Page } from './test.ts';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { FilesProbe } from '../../src/app/files/test-probe.ts';

const PUBLIC = fileURLToPath(new URL('../../public/', import.meta.url));

/** A file to drop: its path (folders with `/`) and bytes, or just a size (zero bytes). */
export interface FakeFile {
  path: string;
  bytes?: Uint8Array | string;
  size?: number;
}

export const KIT_PARTS = ['head', 'torso', 'arm_front', 'arm_back', 'leg_front', 'leg_back', 'tail', 'shadow', 'wisp'];

export function publicFile(rel: string): Buffer {
  return readFileSync(PUBLIC + rel);
}

export function kitText(): string {
  return publicFile('demo/kit.properties').toString('utf8');
}

/** The demo's part images under another character's name: `fox_head.tga`, … */
export function kitImages(prefix = 'fox_', folder = ''): FakeFile[] {
  return KIT_PARTS.map((p) => ({ path: `${folder}${prefix}${p}.tga`, bytes: publicFile(`demo/kit/kit_${p}.tga`) }));
}

/** The demo's text as character `fox`, its images at `sprites/fox/fox_*.tga`. */
export function foxText(text = kitText()): string {
  return text.replace('SPRITESHEET=demo/kit/kit_', 'SPRITESHEET=sprites/fox/fox_');
}

type Wire = { path: string; b64?: string; size?: number };

function wire(files: FakeFile[]): Wire[] {
  return files.map((f) => {
    if (f.bytes === undefined) return { path: f.path, size: f.size ?? 0 };
    const buf = typeof f.bytes === 'string' ? Buffer.from(f.bytes, 'utf8') : Buffer.from(f.bytes);
    return { path: f.path, b64: buf.toString('base64') };
  });
}

/**
 * Drops loose files (no folders) on target (the page body by default) as a browser would:
 * dragenter, dragover and drop, with a real DataTransfer holding real File objects.
 */
export async function dropFiles(page: Page, files: FakeFile[], target?: Locator): Promise<void> {
  const on = target ?? page.locator('body');
  await on.evaluate((el, list: Wire[]) => {
    const dt = new DataTransfer();
    for (const f of list) {
      const bytes = f.b64 !== undefined ? Uint8Array.from(atob(f.b64), (c) => c.charCodeAt(0)) : new Uint8Array(f.size ?? 0);
      dt.items.add(new File([bytes], f.path.split('/').pop()!));
    }
    for (const type of ['dragenter', 'dragover', 'drop']) {
      el.dispatchEvent(new DragEvent(type, { bubbles: true, cancelable: true, composed: true, dataTransfer: dt }));
    }
  }, wire(files));
}

/**
 * Drops a folder tree: what `DataTransferItem.webkitGetAsEntry()` gives for a real folder drop,
 * built from objects with the FileSystemEntry members (readEntries hands out 100 at a time, as
 * in Chromium). `paths` start with the dropped folder's name; top-level files drop as files.
 */
export async function dropTree(page: Page, files: FakeFile[], options: { count?: { folder: string; files: number } } = {}): Promise<void> {
  await page.evaluate(({ list, count }) => {
    type Dir = { name: string; dirs: Map<string, Dir>; files: { name: string; file: File }[] };
    const root: Dir = { name: '', dirs: new Map(), files: [] };
    const dirOf = (parts: string[]): Dir => {
      let d = root;
      for (const p of parts) {
        let next = d.dirs.get(p);
        if (!next) d.dirs.set(p, (next = { name: p, dirs: new Map(), files: [] }));
        d = next;
      }
      return d;
    };
    for (const f of list) {
      const parts = f.path.split('/');
      const name = parts.pop()!;
      const bytes = f.b64 !== undefined ? Uint8Array.from(atob(f.b64), (c) => c.charCodeAt(0)) : new Uint8Array(f.size ?? 0);
      dirOf(parts).files.push({ name, file: new File([bytes], name) });
    }
    if (count) {
      const d = dirOf(count.folder.split('/'));
      for (let i = 0; i < count.files; i++) d.files.push({ name: `note_${i}.txt`, file: new File(['x'], `note_${i}.txt`) });
    }
    const fileEntry = (f: { name: string; file: File }) => ({ name: f.name, isFile: true, isDirectory: false, file: (ok: (x: File) => void) => setTimeout(() => ok(f.file)) });
    const dirEntry = (d: Dir): object => {
      const children = () => [...[...d.dirs.values()].map(dirEntry), ...d.files.map(fileEntry)];
      return {
        name: d.name, isFile: false, isDirectory: true,
        createReader() {
          let all: object[] | null = null;
          return {
            readEntries(ok: (batch: object[]) => void) {
              all ??= children();
              const batch = all.splice(0, 100);
              setTimeout(() => ok(batch));
            },
          };
        },
      };
    };
    const entries = [...[...root.dirs.values()].map(dirEntry), ...root.files.map(fileEntry)];
    const dataTransfer = {
      types: ['Files'],
      files: [] as File[],
      dropEffect: 'none',
      items: entries.map((entry) => ({ kind: 'file', type: '', webkitGetAsEntry: () => entry, getAsFile: () => null })),
    };
    for (const type of ['dragenter', 'dragover', 'drop']) {
      const e = new DragEvent(type, { bubbles: true, cancelable: true, composed: true });
      Object.defineProperty(e, 'dataTransfer', { value: dataTransfer });
      document.body.dispatchEvent(e);
    }
  }, { list: wire(files), count: options.count ?? null });
}

/** Calls one function of the file features' test hook (window.__adlFiles). */
export function files<K extends keyof FilesProbe>(page: Page, name: K): Promise<Awaited<ReturnType<FilesProbe[K]>>> {
  return page.evaluate((n) => (window.__adlFiles as unknown as Record<string, () => unknown>)[n]!(), name) as Promise<Awaited<ReturnType<FilesProbe[K]>>>;
}

export function partsPanel(page: Page): Locator {
  return page.getByRole('region', { name: 'Parts' });
}

export function partRow(page: Page, part: string): Locator {
  return partsPanel(page).locator(`li[data-part="${part}"]`);
}

/** The newest notice's text (title and lines). */
export function lastNotice(page: Page): Locator {
  return page.locator('.file-notice').last();
}

/** Writes the whole editor text as a user would: select all, paste (studio.ts `pasteText`). */
export { pasteText as replaceEditorText } from './studio.ts';

/**
 * The file tests' `test`: every request any page of the context makes (service worker included)
 * must go to the app's own origin.
 */
export const test = base.extend<{ sameOrigin: void }>({
  sameOrigin: [async ({ context, baseURL }, use) => {
    const origin = new URL(baseURL!).origin;
    const foreign: string[] = [];
    context.on('request', (r) => {
      const url = new URL(r.url());
      if (url.protocol === 'data:') return;
      if (url.origin !== origin) foreign.push(r.url());
    });
    await use();
    expect(foreign, 'requests to another origin').toEqual([]);
  }, { auto: true }],
});

export { expect };
