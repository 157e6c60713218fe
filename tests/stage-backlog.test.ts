// Scenes for the stage worker: a slow worker gets at most two at once and then only the newest.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { Backlog } from '../src/stage/backlog.ts';

describe('Backlog', () => {
  it('sends the first two at once, then holds only the newest until one is rendered', () => {
    const b = new Backlog<number>();
    expect(b.offer(1)).toBe(1);
    expect(b.offer(2)).toBe(2);
    expect(b.offer(3)).toBe(null);
    expect(b.offer(4)).toBe(null);
    expect(b.held).toBe(true);
    expect(b.inWorker).toBe(2);
    expect(b.rendered()).toBe(4);
    expect(b.held).toBe(false);
    expect(b.inWorker).toBe(2);
    expect(b.rendered()).toBe(null);
    expect(b.rendered()).toBe(null);
    expect(b.inWorker).toBe(0);
    expect(b.offer(5)).toBe(5);
  });

  it('in any order of offers and renders: never more than two in the worker, nothing lost but superseded items, and the newest always sent', () => {
    fc.assert(fc.property(fc.array(fc.boolean(), { maxLength: 200 }), (steps) => {
      const b = new Backlog<number>();
      const sent: number[] = [];
      let inWorker = 0, n = 0;
      for (const offer of steps) {
        if (offer) {
          const out = b.offer(++n);
          if (out !== null) { sent.push(out); inWorker++; }
        } else if (inWorker > 0) {
          inWorker--;
          const out = b.rendered();
          if (out !== null) { sent.push(out); inWorker++; }
        }
        expect(b.inWorker).toBe(inWorker);
        expect(inWorker).toBeLessThanOrEqual(2);
        // Whatever is held is the newest item asked for.
        if (b.held) expect(sent.at(-1)).not.toBe(n);
      }
      // Sent in the order asked for; once the worker has rendered what it has, the newest is sent.
      expect(sent).toEqual([...sent].sort((x, y) => x - y));
      while (inWorker > 0) {
        inWorker--;
        const out = b.rendered();
        if (out !== null) { sent.push(out); inWorker++; }
      }
      if (n > 0) expect(sent.at(-1)).toBe(n);
    }));
  });
});
