// Which way the stage draws, apart from the renderer so the page can ask without loading PixiJS.

/**
 * `auto` is WebGL on a GPU and PixiJS's 2D canvas where WebGL is drawn by the CPU; `webgl` and
 * `canvas` force one (the URL's `?stage=`, for tests and comparisons).
 */
export type StageBackend = 'auto' | 'webgl' | 'canvas';

/** The backend a page URL asks for (`?stage=webgl` or `?stage=canvas`), else auto. */
export function backendOf(search: string): StageBackend {
  const asked = new URLSearchParams(search).get('stage');
  return asked === 'webgl' || asked === 'canvas' ? asked : 'auto';
}
