// The core run in Node on the same files the app serves: what the game would compose.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { composeFrame, decodeImage, loadAdl, type RgbaImage, type View } from '../../src/adl/index.ts';

const PUBLIC = fileURLToPath(new URL('../../public/', import.meta.url));

export function demoText(): string {
  const manifest = JSON.parse(readFileSync(PUBLIC + 'demo/demo.json', 'utf8')) as { adl: string };
  return readFileSync(PUBLIC + manifest.adl, 'utf8');
}

/** The demo's part images by BODYPARTS name, decoded by the core's own codecs. */
export function partImages(text: string): Map<string, RgbaImage> {
  const doc = loadAdl(text);
  const out = new Map<string, RgbaImage>();
  for (const part of doc.model.parts) {
    try {
      const r = decodeImage(new Uint8Array(readFileSync(PUBLIC + part.file)), part.file);
      if (r.ok) out.set(part.name, r.image);
    } catch {
      // a missing file is skipped, as in the game
    }
  }
  return out;
}

export function expectedFrame(text: string, view: View): RgbaImage {
  const f = composeFrame(loadAdl(text).model, view, partImages(text));
  if (!f) throw new Error('the core cannot build this view');
  return f;
}
