// Building DOM without HTML strings: user text and file names only ever reach textContent.

type Attrs = Record<string, string | number | boolean | null | undefined>;
type Child = Node | string | null | undefined | false;

/** Creates an element; attributes set with setAttribute (false/null skip), children appended as nodes or text. */
export function h<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Attrs = {}, ...children: Child[]): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === false || v === null || v === undefined) continue;
    if (k === 'class') el.className = String(v);
    else if (k === 'text') el.textContent = String(v);
    else el.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children) if (c !== null && c !== undefined && c !== false) el.append(c);
  return el;
}

/** Replaces an element's children. */
export function setChildren(el: Element, ...children: Child[]): void {
  el.replaceChildren(...children.filter((c): c is Node | string => c !== null && c !== undefined && c !== false));
}

/** A small inline SVG icon from path data (fixed strings in our code, never user text). */
export function icon(d: string, size = 16): SVGSVGElement {
  const ns = 'http://www.w3.org/2000/svg';
  const svg = document.createElementNS(ns, 'svg');
  svg.setAttribute('viewBox', '0 0 16 16');
  svg.setAttribute('width', String(size));
  svg.setAttribute('height', String(size));
  svg.setAttribute('aria-hidden', 'true');
  svg.setAttribute('class', 'icon');
  const path = document.createElementNS(ns, 'path');
  path.setAttribute('d', d);
  svg.append(path);
  return svg;
}

export const ICONS = {
  play: 'M4 2.5v11l9-5.5z',
  pause: 'M4 2.5h3v11H4zM9 2.5h3v11H9z',
  prev: 'M3 2.5h2v11H3zM14 2.5v11L6 8z',
  next: 'M11 2.5h2v11h-2zM2 2.5v11L10 8z',
  loop: 'M3 6a4 4 0 0 1 7-2.6V2h2v5H7V5h2A2.5 2.5 0 0 0 5 6.5H3zm10 4a4 4 0 0 1-7 2.6V14H4V9h5v2H7a2.5 2.5 0 0 0 4-1.5h2z',
  zoomIn: 'M7 2a5 5 0 0 1 4 8l3 3-1.4 1.4-3-3A5 5 0 1 1 7 2zm0 2a3 3 0 1 0 0 6 3 3 0 0 0 0-6zM6.3 5h1.4v1.3H9v1.4H7.7V9H6.3V7.7H5V6.3h1.3z',
  zoomOut: 'M7 2a5 5 0 0 1 4 8l3 3-1.4 1.4-3-3A5 5 0 1 1 7 2zm0 2a3 3 0 1 0 0 6 3 3 0 0 0 0-6zM5 6.3h4v1.4H5z',
  fit: 'M2 2h5v2H4v3H2zm7 0h5v5h-2V4H9zM2 9h2v3h3v2H2zm10 0h2v5H9v-2h3z',
  file: 'M3 1h6l4 4v10H3zm6 1.5V6h3.5z',
  demo: 'M8 1l2 4.5 5 .5-3.8 3.3 1.1 4.9L8 11.6 3.7 14.2l1.1-4.9L1 6l5-.5z',
  images: 'M1 2h14v12H1zm1.5 1.5v7l3-3 2.5 2.5 2-2 3.5 3.5v-8zM11 5a1.3 1.3 0 1 1 0 2.6A1.3 1.3 0 0 1 11 5z',
};

/**
 * Writes a property only when it changes. Panels refresh on every keystroke and drag move; an
 * unchanged write still invalidates style or layout, and those add up to dropped frames.
 */
export function setProp<T extends object, K extends keyof T>(el: T, key: K, value: T[K]): void {
  if (el[key] !== value) el[key] = value;
}

/** Paints an RGBA image into a canvas of its own size (the canvas is sized by the caller). */
export function putPixels(canvas: HTMLCanvasElement, image: { width: number; height: number; data: Uint8Array }): void {
  canvas.getContext('2d')?.putImageData(new ImageData(new Uint8ClampedArray(image.data), image.width, image.height), 0, 0);
}

/** setAttribute, only when the value changes (see setProp). */
export function setAttr(el: Element, name: string, value: string): void {
  if (el.getAttribute(name) !== value) el.setAttribute(name, value);
}
