// Debounced autosave: rapid changes coalesce into one write, and no change waits long for one.
import type { SessionRecord } from './session.ts';
import type { SessionStore, StorageResult } from './storage.ts';

export interface AutosaverOptions {
  /** Quiet time after the last change before writing. */
  delayMs?: number;
  /** Longest a change waits while changes keep coming (typing never postpones saving forever). */
  maxWaitMs?: number;
  /** While true (a drag under way), a due write waits another delayMs; flush() never waits. */
  busy?: () => boolean;
  /** Told the outcome of every write, for the UI's storage status. */
  onResult?: (result: StorageResult<void>) => void;
  /**
   * Characters in the session's text. A write serialises all of it on the page's thread (about
   * 200 ms for a 5 MB text), so both waits grow with it: per MiB, the quiet time by
   * QUIET_PER_MIB and the longest wait by WAIT_PER_MIB. Typing in such a text then writes when
   * it pauses, and at most about every 10 s while it goes on; the page's synchronous copy on
   * leaving (session.ts keepText) still keeps the last keystroke.
   */
  size?: () => number;
}

/** Added per MiB of text to the quiet time before a write, and to the longest wait. */
export const QUIET_PER_MIB = 200;
export const WAIT_PER_MIB = 2000;

export interface Autosaver {
  /** Notes a change; snapshot is called once, when the write happens, and the latest one wins. */
  schedule(snapshot: () => SessionRecord): void;
  /** Writes any pending change now (for `pagehide`, `visibilitychange`, before a reload); null if none was pending. */
  flush(): Promise<StorageResult<void> | null>;
  /** A change is waiting to be written, or being written. */
  readonly pending: boolean;
  /** Stops the timer; later schedule() calls are ignored. */
  dispose(): void;
}

/**
 * Writes at most every delayMs of quiet, and at the latest maxWaitMs after the first unsaved
 * change: with the defaults (300, 500) every change to a small text is written within half a
 * second unless the previous write is still running, in which case the next one starts as soon
 * as it ends. A large text waits longer (options.size).
 */
export function createAutosaver(store: Pick<SessionStore, 'save'>, options: AutosaverOptions = {}): Autosaver {
  const baseDelay = options.delayMs ?? 300;
  const baseWait = Math.max(options.maxWaitMs ?? 500, baseDelay);
  let delayMs = baseDelay, maxWaitMs = baseWait;
  let snapshot: (() => SessionRecord) | null = null;
  let firstChangeAt = 0;
  let timer: ReturnType<typeof setTimeout> | null = null;
  let writing: Promise<StorageResult<void>> | null = null;
  let writeWhenDone = false;
  let disposed = false;

  function stopTimer(): void {
    if (timer !== null) clearTimeout(timer);
    timer = null;
  }

  function write(): Promise<StorageResult<void>> {
    const take = snapshot!;
    snapshot = null;
    stopTimer();
    writing = (async (): Promise<StorageResult<void>> => {
      let result: StorageResult<void>;
      try {
        result = await store.save(take());
      } catch (e) {
        result = { ok: false, error: { kind: 'failed', message: `Autosave failed: ${e instanceof Error ? e.message : String(e)}` } };
      }
      options.onResult?.(result);
      return result;
    })();
    const mine = writing;
    void mine.then(() => {
      if (writing === mine) writing = null;
      if (writeWhenDone && snapshot && !disposed) {
        writeWhenDone = false;
        void write();
      }
    });
    return mine;
  }

  function due(): void {
    timer = null;
    if (!snapshot || disposed) return;
    if (options.busy?.()) {
      timer = setTimeout(due, delayMs);
      return;
    }
    if (writing) writeWhenDone = true;
    else void write();
  }

  return {
    schedule(next) {
      if (disposed) return;
      const now = Date.now();
      if (!snapshot) firstChangeAt = now;
      snapshot = next;
      const mib = (options.size?.() ?? 0) / 1_048_576;
      delayMs = baseDelay + Math.round(QUIET_PER_MIB * mib);
      maxWaitMs = baseWait + Math.round(WAIT_PER_MIB * mib);
      stopTimer();
      const wait = Math.max(0, Math.min(now + delayMs, firstChangeAt + maxWaitMs) - now);
      timer = setTimeout(due, wait);
    },

    async flush() {
      stopTimer();
      if (writing) {
        writeWhenDone = false;
        const last = await writing;
        if (!snapshot) return last;
      }
      if (!snapshot) return null;
      return write();
    },

    get pending() {
      return snapshot !== null || writing !== null;
    },

    dispose() {
      disposed = true;
      stopTimer();
    },
  };
}

/** What `window` and `document` offer for leaving the page, as far as it is used here. */
export interface HideTargets {
  window: Pick<EventTarget, 'addEventListener' | 'removeEventListener'>;
  document: Pick<EventTarget, 'addEventListener' | 'removeEventListener'> & { visibilityState: string };
}

/**
 * Flushes when the page is hidden or left (`visibilitychange` to hidden, `pagehide`): the last
 * moments a browser reliably gives a page, on mobile especially. Returns the uninstaller.
 */
export function flushOnHide(saver: Pick<Autosaver, 'flush'>, targets: HideTargets): () => void {
  const onVisibility = (): void => {
    if (targets.document.visibilityState === 'hidden') void saver.flush();
  };
  const onPageHide = (): void => void saver.flush();
  targets.document.addEventListener('visibilitychange', onVisibility);
  targets.window.addEventListener('pagehide', onPageHide);
  return () => {
    targets.document.removeEventListener('visibilitychange', onVisibility);
    targets.window.removeEventListener('pagehide', onPageHide);
  };
}
