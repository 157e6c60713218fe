// The resizable split between source and stage: drag the separator, or focus it and use arrows.

/** Sets the source column to `percent` of the workspace (20–80). */
function apply(workspace: HTMLElement, splitter: HTMLElement, percent: number): number {
  const p = Math.min(80, Math.max(20, percent));
  // CSSOM, not a style attribute: allowed under the strict style-src policy.
  workspace.style.setProperty('--source-width', `${p}%`);
  splitter.setAttribute('aria-valuenow', String(Math.round(p)));
  return p;
}

export function mountSplit(workspace: HTMLElement, splitter: HTMLElement, onResize: () => void, initial = 37): void {
  let percent = apply(workspace, splitter, initial);
  let dragging = false;
  splitter.addEventListener('pointerdown', (e) => {
    if (e.button !== 0) return;
    dragging = true;
    splitter.setPointerCapture(e.pointerId);
    splitter.classList.add('dragging');
    e.preventDefault();
  });
  splitter.addEventListener('pointermove', (e) => {
    if (!dragging) return;
    const box = workspace.getBoundingClientRect();
    percent = apply(workspace, splitter, ((e.clientX - box.left) / box.width) * 100);
    onResize();
  });
  const end = () => {
    dragging = false;
    splitter.classList.remove('dragging');
  };
  splitter.addEventListener('pointerup', end);
  splitter.addEventListener('pointercancel', end);
  splitter.addEventListener('keydown', (e) => {
    const step = e.shiftKey ? 10 : 2;
    if (e.key === 'ArrowLeft') percent = apply(workspace, splitter, percent - step);
    else if (e.key === 'ArrowRight') percent = apply(workspace, splitter, percent + step);
    else if (e.key === 'Home') percent = apply(workspace, splitter, 20);
    else if (e.key === 'End') percent = apply(workspace, splitter, 80);
    else return;
    e.preventDefault();
    onResize();
  });
}
