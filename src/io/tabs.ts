// Which tab owns which autosaved session. Each tab keeps an id in sessionStorage (a reload of the
// same tab finds it again) and holds a Web Lock named after it for as long as it lives, so any
// tab can tell the records of open tabs (live) from those of closed or crashed ones (abandoned).

/** sessionStorage key of this tab's session id. */
export const TAB_ID_KEY = 'adl-studio-tab';
const LOCK_PREFIX = 'adl-studio-session:';
/** IndexedDB key prefix of a tab's session record. */
export const TAB_RECORD_PREFIX = 'tab:';

export const recordKey = (id: string): string => `${TAB_RECORD_PREFIX}${id}`;
export const idOfKey = (key: string): string | null => (key.startsWith(TAB_RECORD_PREFIX) ? key.slice(TAB_RECORD_PREFIX.length) : null);

/** The parts of LockManager used here. */
export interface Locks {
  request(name: string, options: { ifAvailable?: boolean; signal?: AbortSignal }, callback: (lock: unknown) => Promise<unknown> | unknown): Promise<unknown>;
  query(): Promise<{ held?: { name?: string }[] }>;
}

export interface TabEnv {
  session: Pick<Storage, 'getItem' | 'setItem'> | null;
  locks: Locks | null;
  newId: () => string;
}

export function browserTabEnv(): TabEnv {
  let session: Storage | null = null;
  try { session = globalThis.sessionStorage ?? null; } catch { /* storage disabled */ }
  const nav = globalThis.navigator as (Navigator & { locks?: Locks }) | undefined;
  const newId = (): string => (globalThis.crypto?.randomUUID?.() ?? `${Date.now().toString(36)}-${Math.random().toString(36).slice(2)}`);
  return { session, locks: nav?.locks ?? null, newId };
}

/**
 * Holds the lock for id until the page goes; false when another tab holds it. With waitMs, waits
 * that long for it: on a reload the page that went may still hold it for a moment.
 */
function hold(locks: Locks, id: string, waitMs = 0): Promise<boolean> {
  return new Promise<boolean>((resolve) => {
    const options = waitMs > 0 && typeof AbortSignal.timeout === 'function' ? { signal: AbortSignal.timeout(waitMs) } : { ifAvailable: true };
    locks.request(LOCK_PREFIX + id, options, (lock) => {
      resolve(lock !== null);
      // Never settles while the page lives: the browser releases it when the page goes.
      return lock === null ? null : new Promise(() => undefined);
    }).catch((e: unknown) => resolve(!(e instanceof DOMException && e.name === 'AbortError')));
  });
}

/** How long a reloaded page waits for its own lock to be let go by the page it replaces. */
const RELOAD_WAIT_MS = 2000;

export interface Tab {
  id: string;
  /** The id came from this tab's sessionStorage (a reload or back/forward), not made afresh. */
  reused: boolean;
}

/**
 * This tab's session id: the one in sessionStorage if no other tab holds it (a duplicated tab
 * copies sessionStorage, and must not share the original's record), else a new one.
 */
export async function claimTab(env: TabEnv = browserTabEnv()): Promise<Tab> {
  let stored: string | null = null;
  try { stored = env.session?.getItem(TAB_ID_KEY) ?? null; } catch { /* unavailable */ }
  if (stored && (!env.locks || (await hold(env.locks, stored, RELOAD_WAIT_MS)))) return { id: stored, reused: true };
  const id = env.newId();
  try { env.session?.setItem(TAB_ID_KEY, id); } catch { /* unavailable: the id lives for this page only */ }
  if (env.locks) await hold(env.locks, id);
  return { id, reused: false };
}

/** Ids of the tabs open now (their lock is held); null when the browser cannot tell. */
export async function liveTabIds(locks: Locks | null = browserTabEnv().locks): Promise<Set<string> | null> {
  if (!locks) return null;
  try {
    const q = await locks.query();
    const ids = new Set<string>();
    for (const l of q.held ?? []) if (l.name?.startsWith(LOCK_PREFIX)) ids.add(l.name.slice(LOCK_PREFIX.length));
    return ids;
  } catch {
    return null;
  }
}
