// The engine keeps frames in java.util.HashMaps and draws the sheet in their iteration order, so
// overlapping animations on one ROW stack as that order says. This replays OpenJDK's HashMap
// (8 to 21) for String keys: table growth, bucket lists and the red-black tree bins that a
// crowded bucket becomes, because a tree bin reorders its bucket's iteration.

/** Java's `String.hashCode()`: s[0]·31^(n-1) + … + s[n-1] in 32-bit int over UTF-16 units. */
export function javaStringHash(s: string): number {
  let h = 0;
  for (let i = 0; i < s.length; i++) h = (Math.imul(h, 31) + s.charCodeAt(i)) | 0;
  return h;
}

/** HashMap.hash(): the high half folded into the low half, as the bucket index uses low bits. */
export function javaSpreadHash(s: string): number {
  const h = javaStringHash(s);
  return h ^ (h >>> 16);
}

const DEFAULT_CAPACITY = 16;
const TREEIFY_THRESHOLD = 8;
const UNTREEIFY_THRESHOLD = 6;
const MIN_TREEIFY_CAPACITY = 64;

/** A HashMap.Node, or a TreeNode when `tree` is set (the tree links are then meaningful). */
interface HNode {
  key: string;
  hash: number;
  next: HNode | null;
  tree: boolean;
  parent: HNode | null;
  left: HNode | null;
  right: HNode | null;
  red: boolean;
}

/** String.compareTo's sign: UTF-16 units, then length, which is how JS compares strings too. */
function compareKeys(a: string, b: string): number {
  return a < b ? -1 : a > b ? 1 : 0;
}

/** The direction HashMap takes from p for a new key (hash first, then compareTo). */
function direction(h: number, k: string, p: HNode): number {
  return p.hash > h ? -1 : p.hash < h ? 1 : compareKeys(k, p.key);
}

function rotateLeft(root: HNode, p: HNode): HNode {
  const r = p.right;
  if (!r) return root;
  const rl = (p.right = r.left);
  if (rl) rl.parent = p;
  const pp = (r.parent = p.parent);
  if (!pp) (root = r).red = false;
  else if (pp.left === p) pp.left = r;
  else pp.right = r;
  r.left = p;
  p.parent = r;
  return root;
}

function rotateRight(root: HNode, p: HNode): HNode {
  const l = p.left;
  if (!l) return root;
  const lr = (p.left = l.right);
  if (lr) lr.parent = p;
  const pp = (l.parent = p.parent);
  if (!pp) (root = l).red = false;
  else if (pp.right === p) pp.right = l;
  else pp.left = l;
  l.right = p;
  p.parent = l;
  return root;
}

/** TreeNode.balanceInsertion, line for line: the root it returns decides the bucket's head. */
function balanceInsertion(root: HNode, x: HNode): HNode {
  x.red = true;
  for (;;) {
    let xp = x.parent;
    if (!xp) {
      x.red = false;
      return x;
    }
    let xpp = xp.parent;
    if (!xp.red || !xpp) return root;
    const xppl = xpp.left;
    if (xp === xppl) {
      const xppr = xpp.right;
      if (xppr && xppr.red) {
        xppr.red = false;
        xp.red = false;
        xpp.red = true;
        x = xpp;
        continue;
      }
      if (x === xp.right) {
        root = rotateLeft(root, (x = xp));
        xp = x.parent;
        xpp = xp ? xp.parent : null;
      }
      if (xp) {
        xp.red = false;
        if (xpp) {
          xpp.red = true;
          root = rotateRight(root, xpp);
        }
      }
    } else {
      if (xppl && xppl.red) {
        xppl.red = false;
        xp.red = false;
        xpp.red = true;
        x = xpp;
        continue;
      }
      if (x === xp.left) {
        root = rotateRight(root, (x = xp));
        xp = x.parent;
        xpp = xp ? xp.parent : null;
      }
      if (xp) {
        xp.red = false;
        if (xpp) {
          xpp.red = true;
          root = rotateLeft(root, xpp);
        }
      }
    }
  }
}

/** A small replica of a HashMap<String, ?> that tracks only its structure. */
class JavaHashMap {
  private table: (HNode | null)[] = new Array<HNode | null>(DEFAULT_CAPACITY).fill(null);
  private threshold = DEFAULT_CAPACITY * 0.75;
  private size = 0;
  private readonly keys = new Set<string>();

  put(key: string): void {
    if (this.keys.has(key)) return; // a key put again keeps its place
    this.keys.add(key);
    const hash = javaSpreadHash(key);
    const tab = this.table;
    const i = hash & (tab.length - 1);
    const first = tab[i];
    const node: HNode = { key, hash, next: null, tree: false, parent: null, left: null, right: null, red: false };
    if (!first) tab[i] = node;
    else if (first.tree) this.putTreeVal(i, first, node);
    else {
      let p = first;
      let binCount = 0;
      while (p.next) {
        p = p.next;
        binCount++;
      }
      p.next = node;
      if (binCount >= TREEIFY_THRESHOLD - 1) this.treeifyBin(i);
    }
    if (++this.size > this.threshold) this.resize();
  }

  /** Keys in iteration order: by bucket, then along each bucket's next links. */
  order(): string[] {
    const out: string[] = [];
    for (let e of this.table) {
      for (; e; e = e.next) out.push(e.key);
    }
    return out;
  }

  private putTreeVal(i: number, root: HNode, x: HNode): void {
    x.tree = true;
    for (let p = root; ;) {
      const dir = direction(x.hash, x.key, p);
      const child = dir <= 0 ? p.left : p.right;
      if (child) {
        p = child;
        continue;
      }
      // The new node joins the bucket's list right after its tree parent, not at the end.
      if (dir <= 0) p.left = x;
      else p.right = x;
      x.next = p.next;
      p.next = x;
      x.parent = p;
      this.moveRootToFront(i, balanceInsertion(root, x));
      return;
    }
  }

  private treeifyBin(i: number): void {
    if (this.table.length < MIN_TREEIFY_CAPACITY) {
      this.resize();
      return;
    }
    for (let e = this.table[i] ?? null; e; e = e.next) e.tree = true;
    this.treeify(i, this.table[i]!);
  }

  /** Builds the tree over the bucket's list in list order, then moves the root to the front. */
  private treeify(i: number, head: HNode): void {
    let root: HNode | null = null;
    for (let x: HNode | null = head; x; x = x.next) {
      x.left = x.right = null;
      if (!root) {
        x.parent = null;
        x.red = false;
        root = x;
        continue;
      }
      for (let p: HNode = root; ;) {
        const dir = direction(x.hash, x.key, p);
        const child = dir <= 0 ? p.left : p.right;
        if (child) {
          p = child;
          continue;
        }
        x.parent = p;
        if (dir <= 0) p.left = x;
        else p.right = x;
        root = balanceInsertion(root, x);
        break;
      }
    }
    this.moveRootToFront(i, root!);
  }

  private moveRootToFront(i: number, root: HNode): void {
    const first = this.table[i]!;
    if (first === root) return;
    let prev = first;
    while (prev.next !== root) prev = prev.next!;
    prev.next = root.next;
    root.next = first;
    this.table[i] = root;
  }

  private resize(): void {
    const old = this.table;
    const bit = old.length;
    this.table = new Array<HNode | null>(bit * 2).fill(null);
    this.threshold *= 2;
    old.forEach((head, j) => {
      if (!head) return;
      // Split into the nodes that stay at j and those that move to j + bit, keeping list order.
      const lo: HNode[] = [];
      const hi: HNode[] = [];
      for (let e: HNode | null = head; e; e = e.next) (e.hash & bit ? hi : lo).push(e);
      const wasTree = head.tree; // read first: placing the low half may turn head into a list node
      this.place(j, lo, wasTree, hi.length > 0);
      this.place(j + bit, hi, wasTree, lo.length > 0);
    });
  }

  /** TreeNode.split's tail: a small half becomes a list again; a tree half is rebuilt if cut. */
  private place(i: number, nodes: HNode[], wasTree: boolean, cut: boolean): void {
    if (nodes.length === 0) return;
    nodes.forEach((n, k) => (n.next = nodes[k + 1] ?? null));
    this.table[i] = nodes[0]!;
    if (!wasTree) return;
    if (nodes.length <= UNTREEIFY_THRESHOLD) {
      for (const n of nodes) {
        n.tree = false;
        n.parent = n.left = n.right = null;
      }
    } else if (cut) this.treeify(i, nodes[0]!);
  }
}

/**
 * The iteration order of a `new HashMap<String, …>()` filled by put() in the given order (a key
 * put again keeps its first place), as OpenJDK 8–21 iterate it.
 */
export function hashMapOrder(keysInInsertionOrder: Iterable<string>): string[] {
  const map = new JavaHashMap();
  for (const k of keysInInsertionOrder) map.put(k);
  return map.order();
}
