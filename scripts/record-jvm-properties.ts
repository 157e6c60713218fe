// Records what a real JVM's java.util.Properties.load makes of a seeded corpus of tricky
// .properties texts, into tests/fixtures/properties-jvm.json. The suite compares parseProperties
// against that fixture, so it needs no JVM. Run after changing the corpus:
//   npx tsx scripts/record-jvm-properties.ts
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const SEED = 0x5eed_ad1;
const GENERATED = 400;

/** mulberry32: small, seeded, good enough to vary a corpus reproducibly. */
function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const NEWLINES = ['\n', '\r', '\r\n'];
const WS = [' ', '\t', '\f', '  ', ' \t '];
const SEPS = ['=', ':', ' ', ' = ', ': ', '\t', ' :', '==', '=:', ' ='];
const WORDS = ['KEY', 'a', 'ANIM_RUN_1', 'x', 'é', '😀', 'b c', 'HEAD 11,11;TORSO 0,1', ''];
const ESCAPES = ['\\t', '\\n', '\\r', '\\f', '\\u0041', '\\u00e9', '\\uD83D\\uDE00', '\\ ', '\\=', '\\:', '\\#', '\\!',
  '\\\\', '\\q', '\\U0041', '\\uffff', '\\uAbCd'];
// Malformed \u escapes make the whole load throw; rarer, so most texts still load.
const BAD_ESCAPES = ['\\u', '\\u1', '\\u12', '\\u123', '\\uGHIJ', '\\u12G4', '\\u004'];
// Raw fragments for token soup: anything the line reader treats specially.
const SOUP = ['\n', '\r', '\r\n', '\\', '\\\n', '\\\r', '\\\r\n', '\\\\', '\\\\\\\n', ' ', '\t', '\f', '#', '!', '=', ':',
  '\\u0030', 'k', 'v', '1,2', ';', '\ufeff', 'é', '\u0000', '\\ ', '\\\t', ' \\', '#\\', '!\\\n'];

function escape(r: () => number): string {
  return r() < 0.12 ? pick(r, BAD_ESCAPES) : pick(r, ESCAPES);
}

function pick<T>(r: () => number, xs: readonly T[]): T {
  return xs[Math.floor(r() * xs.length)]!;
}

/** A line-structured text: entries, comments and blanks with random continuations and escapes. */
function structured(r: () => number): string {
  let s = r() < 0.1 ? '\ufeff' : '';
  const lines = 1 + Math.floor(r() * 6);
  for (let i = 0; i < lines; i++) {
    const nl = pick(r, NEWLINES);
    const roll = r();
    if (roll < 0.15) s += (r() < 0.5 ? '' : pick(r, WS)) + pick(r, ['#', '!']) + ' note' + (r() < 0.3 ? '\\' : '');
    else if (roll < 0.22) s += r() < 0.5 ? '' : pick(r, WS);
    else if (roll < 0.27) s += pick(r, WS) + '\\';
    else {
      if (r() < 0.4) s += pick(r, WS);
      s += pick(r, WORDS);
      if (r() < 0.3) s += escape(r);
      s += pick(r, SEPS);
      const parts = 1 + Math.floor(r() * 3);
      for (let p = 0; p < parts; p++) {
        s += pick(r, WORDS);
        if (r() < 0.35) s += escape(r);
        if (p < parts - 1) {
          // A continuation, sometimes followed by a comment-looking or blank line.
          s += (r() < 0.2 ? pick(r, ['\\\\', '\\\\\\']) : '\\') + pick(r, NEWLINES);
          const next = r();
          if (next < 0.15) s += '# not a comment' + pick(r, NEWLINES);
          else if (next < 0.25) s += pick(r, NEWLINES);
          else if (next < 0.6) s += pick(r, WS);
        }
      }
      if (r() < 0.2) s += pick(r, WS);
    }
    // The last line sometimes has no newline, or ends in a continuation.
    if (i < lines - 1 || r() < 0.5) s += nl;
    else if (r() < 0.4) s += pick(r, ['\\', '\\\\', '\\\\\\', '\\' + nl, '\\' + nl + pick(r, WS)]);
  }
  return s;
}

function soup(r: () => number): string {
  let s = '';
  const n = 1 + Math.floor(r() * 24);
  for (let i = 0; i < n; i++) s += r() < 0.03 ? pick(r, BAD_ESCAPES) : pick(r, SOUP);
  return s;
}

/** Hand-picked cases the random ones may miss. */
const HANDWRITTEN = [
  '', '\n', '\r\n', '\\', '  \\', '\\\n', '\\\n#x\nk=v', '\\\n!x\nk=v', 'a=b\\', 'a=b\\\\', 'a=b\\\\\\',
  'a=b\\\n', 'a=b\\\r', 'a=b\\\r\n', 'a=b\\\n  c', 'a=b\\\r\n\tc', 'a=b\\\r\r\nc', 'a=b\\\n\nc=d',
  'a=b\\\n#c', 'a=b\\\n   #c\nd', '# c\\\nk=v', '  ! c\rk=v', 'k', 'k=', 'k:', 'k ', '=v', ':v', ' = v',
  'a\\=b=c', 'a\\ b c', 'a\\:b:c', 'a\\\\=b', 'k=\\u0041\\u00e9', 'k=\\u12', 'k=\\u', 'k\\u=v', 'k=\\uzzzz',
  'k=v\\u', 'k=\\u004', 'k=\\u0041x', 'k=tail   ', 'k=a\\\n   \\u0041', 'k=\\u00\\\n41', 'k=v\nk=w', 'k= =v',
  'k==v', 'k::v', 'k =:v', '\ufeffk=v', 'k=\\t\\n\\r\\f\\a\\ \\#', 'a=1\rb=2\nc=3\r\nd=4', '\f\t k\f=\tv',
  'a=b\\\n\\\n\\\nc', 'a=\\\\\nb=c', 'a=b\\\n \\\n d', '\\\n\\\nk=v', 'k=v\\\n\r\n', 'k=v\\\r\n\r\nx=y',
];

function main(): void {
  const r = rng(SEED);
  const texts = [...HANDWRITTEN];
  for (let i = 0; i < GENERATED; i++) texts.push(i % 4 === 3 ? soup(r) : structured(r));
  const dir = mkdtempSync(join(tmpdir(), 'props-jvm-'));
  try {
    execFileSync('javac', ['-d', dir, join('tests', 'jvm', 'PropsDump.java')], { stdio: 'inherit' });
    const files = texts.map((t, i) => {
      const f = join(dir, `case${i}.properties`);
      writeFileSync(f, t, 'utf8');
      return f;
    });
    const out = execFileSync('java', ['-cp', dir, 'PropsDump', ...files], { encoding: 'utf8', maxBuffer: 64 << 20 });
    const results = JSON.parse(out) as ({ props: Record<string, string> } | { error: string })[];
    if (results.length !== texts.length) throw new Error(`expected ${texts.length} results, got ${results.length}`);
    const java = spawnSync('java', ['-version'], { encoding: 'utf8' }).stderr.split('\n')[0] ?? 'unknown';
    const fixture = {
      about: 'What java.util.Properties.load(Reader, UTF-8) makes of each text; recorded by scripts/record-jvm-properties.ts.',
      jvm: java.trim(),
      seed: SEED,
      cases: texts.map((text, i) => ({ text, ...results[i]! })),
    };
    writeFileSync(join('tests', 'fixtures', 'properties-jvm.json'), JSON.stringify(fixture, null, 1) + '\n');
    console.log(`recorded ${texts.length} cases`);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

main();
