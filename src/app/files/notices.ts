// Messages about files: what an import did not use and why, failures, autosave trouble. File names
// and reasons only ever reach textContent.
import { h } from '../dom.ts';

export type NoticeKind = 'error' | 'warning' | 'info' | 'ok';

export interface NoticeLine {
  /** A file or folder path, shown in monospace (optional). */
  path?: string;
  text: string;
}

export interface Notice {
  kind: NoticeKind;
  title: string;
  lines?: NoticeLine[];
  /** A notice with a key replaces the one shown under the same key. */
  key?: string;
  /** Buttons under the text; each dismisses the notice after running. */
  actions?: { label: string; run: () => void; primary?: boolean }[];
  /** Kept on screen when newer notices push older ones out. */
  sticky?: boolean;
}

export interface Notices {
  show(notice: Notice): HTMLElement;
  dismiss(key: string): void;
  /** The notices on screen, newest last (for tests and the hook). */
  current(): { kind: NoticeKind; title: string; lines: string[] }[];
}

/** Lines listed at most per notice; the rest are counted. */
const MAX_LINES = 40;
/** Notices kept on screen at once; older ones go first. */
const MAX_NOTICES = 4;
/** How long a notice that only says something worked stays. */
const OK_MS = 8000;

export function mountNotices(parent: HTMLElement): Notices {
  const root = h('div', { class: 'file-notices', role: 'log', 'aria-label': 'File messages' });
  parent.append(root);
  const shown: { el: HTMLElement; notice: Notice }[] = [];

  function remove(el: HTMLElement) {
    const i = shown.findIndex((s) => s.el === el);
    if (i >= 0) shown.splice(i, 1);
    el.remove();
  }

  return {
    show(notice) {
      if (notice.key) for (const s of [...shown]) if (s.notice.key === notice.key) remove(s.el);
      // Errors interrupt (alert); everything else is announced politely.
      const el = h('div', { class: `file-notice notice-${notice.kind}`, role: notice.kind === 'error' ? 'alert' : 'status' });
      const close = h('button', { type: 'button', class: 'notice-close', title: 'Dismiss this message', 'aria-label': 'Dismiss message', text: '×' });
      close.addEventListener('click', () => remove(el));
      el.append(h('div', { class: 'notice-head' }, h('strong', { class: 'notice-title', text: notice.title }), close));
      const lines = notice.lines ?? [];
      if (lines.length) {
        const list = h('ul', { class: 'notice-lines' });
        for (const line of lines.slice(0, MAX_LINES)) {
          list.append(h('li', {}, line.path ? h('span', { class: 'notice-path', text: line.path }) : null, line.path ? ': ' : null, line.text));
        }
        if (lines.length > MAX_LINES) list.append(h('li', { class: 'notice-more', text: `…and ${lines.length - MAX_LINES} more` }));
        // A long list scrolls: it must be reachable from the keyboard.
        if (lines.length > 6) list.tabIndex = 0;
        el.append(list);
      }
      if (notice.actions?.length) {
        const row = h('div', { class: 'notice-actions' });
        for (const a of notice.actions) {
          const b = h('button', { type: 'button', class: `tool${a.primary ? ' primary' : ''}`, text: a.label });
          b.addEventListener('click', () => {
            remove(el);
            a.run();
          });
          row.append(b);
        }
        el.append(row);
      }
      root.append(el);
      shown.push({ el, notice });
      // Good news goes away by itself; problems stay until dismissed.
      if (notice.kind === 'ok' && !notice.actions?.length) setTimeout(() => remove(el), OK_MS);
      while (shown.length > MAX_NOTICES) {
        const old = shown.find((s) => !s.notice.sticky) ?? shown[0]!;
        remove(old.el);
      }
      return el;
    },
    dismiss(key) {
      for (const s of [...shown]) if (s.notice.key === key) remove(s.el);
    },
    current() {
      return shown.map(({ el, notice }) => ({
        kind: notice.kind, title: notice.title,
        lines: [...el.querySelectorAll('.notice-lines li')].map((li) => li.textContent ?? ''),
      }));
    },
  };
}
