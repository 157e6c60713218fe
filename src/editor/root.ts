// The editor's shadow root. CodeMirror mounts its styles there as constructed style sheets,
// which the strict style-src allows (it forbids the <style> element it would add to a document).

/** What a shadow root's getSelection() gives when no selection is asked of the browser. */
const NO_SELECTION = Object.freeze({
  anchorNode: null, anchorOffset: 0, focusNode: null, focusOffset: 0, rangeCount: 0, isCollapsed: true, type: 'None',
});

/**
 * Attaches the shadow root the editor lives in. Chromium lays the page out to answer a shadow
 * root's getSelection(), and CodeMirror asks after every update; while `quiet()` holds (a drag on
 * the stage: the text is not focused and the pointer is captured) the answer cannot matter, so
 * the root answers "no selection" instead, and a drag move costs one layout, not two.
 */
export function editorShadowRoot(host: HTMLElement, quiet: () => boolean): ShadowRoot {
  const shadow = host.attachShadow({ mode: 'open' });
  const own = (shadow as ShadowRoot & { getSelection?: () => Selection | null }).getSelection;
  if (typeof own === 'function') {
    Object.defineProperty(shadow, 'getSelection', {
      value: () => (quiet() ? NO_SELECTION : own.call(shadow)),
    });
  }
  return shadow;
}
