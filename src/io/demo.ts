// Loads the bundled demo character: its ADL text and part images, listed in public/demo/demo.json.
// Only listed files are fetched, so editing SPRITESHEET never sends a request that 404s.
import { decodeImage } from '../adl/index.ts';
import type { RgbaImage } from '../adl/index.ts';

export interface DemoManifest {
  name: string;
  adl: string;
  files: string[];
}

export interface LoadedAssets {
  images: Map<string, RgbaImage>;
  unreadable: Map<string, string>;
}

export interface Demo extends LoadedAssets {
  name: string;
  /** Where the ADL came from, for the title. */
  path: string;
  text: string;
}

/** A path relative to the app, with nothing that could leave the site. */
export function isSafeAssetPath(path: string): boolean {
  return path.length > 0 && path.length < 512 && !/^[/\\]|:|\.\.|[\\?#]/.test(path);
}

async function fetchOk(url: string): Promise<Response> {
  const r = await fetch(url);
  if (!r.ok) throw new Error(`${url}: ${r.status} ${r.statusText}`);
  return r;
}

/** Decodes each file; a file that fails is recorded as unreadable, as the game would skip it. */
export async function loadImages(base: string, files: readonly string[]): Promise<LoadedAssets> {
  const images = new Map<string, RgbaImage>();
  const unreadable = new Map<string, string>();
  await Promise.all(files.filter(isSafeAssetPath).map(async (file) => {
    try {
      const bytes = new Uint8Array(await (await fetchOk(base + file)).arrayBuffer());
      const r = decodeImage(bytes, file);
      if (r.ok) images.set(file, r.image);
      else unreadable.set(file, r.error);
    } catch (e) {
      unreadable.set(file, e instanceof Error ? e.message : String(e));
    }
  }));
  return { images, unreadable };
}

/** Fetches the demo's manifest, text and images; rejects only when the text itself is unavailable. */
export async function loadDemo(base: string = import.meta.env.BASE_URL): Promise<Demo> {
  const manifest = (await (await fetchOk(`${base}demo/demo.json`)).json()) as DemoManifest;
  const [text, assets] = await Promise.all([
    fetchOk(base + manifest.adl).then((r) => r.text()),
    loadImages(base, manifest.files),
  ]);
  return { name: manifest.name, path: manifest.adl, text, ...assets };
}
