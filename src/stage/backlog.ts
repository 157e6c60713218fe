// Flow control for scenes sent to a worker: at most `limit` wait in the worker at once; past that
// only the newest is kept, so a slow worker always draws the latest state next, never a queue of
// stale ones (on a loaded machine the queue had grown to seconds behind the text).
export class Backlog<T> {
  private unrendered = 0;
  private newest: T | null = null;

  constructor(private readonly limit = 2) {}

  /** The item to send now, or null when it is held (replacing any item held before it). */
  offer(item: T): T | null {
    if (this.unrendered < this.limit) {
      this.unrendered++;
      return item;
    }
    this.newest = item;
    return null;
  }

  /** The worker has rendered one item: the held item to send now, if any. */
  rendered(): T | null {
    if (this.unrendered > 0) this.unrendered--;
    const next = this.newest;
    if (next === null) return null;
    this.newest = null;
    this.unrendered++;
    return next;
  }

  /** Items sent and not yet rendered. */
  get inWorker(): number {
    return this.unrendered;
  }

  get held(): boolean {
    return this.newest !== null;
  }
}
