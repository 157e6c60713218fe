import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  adlBytesProblem, classifyDrop, decodeAdlBytes, dropCountProblem, encodeAdlText, exportFileName, looksLikeText,
  MAX_ADL_BYTES, MAX_DROP_FILES, normalisePath, pickAdlFiles, readAdlText, sizeProblem,
} from '../src/io/match.ts';

const utf8 = (s: string) => new TextEncoder().encode(s);

describe('classifyDrop', () => {
  it('sorts ADL texts, images, other files and system files', () => {
    const r = classifyDrop([
      'fofu.properties', 'FOFU_GLOW.PROPERTIES', 'a.adl', 'notes.txt', 'fofu_head.tga', 'x/fofu_torso.PNG',
      'fofu_head.bmp', 'readme.md', '.DS_Store', 'x/._fofu_head.tga', 'Thumbs.db', 'noext',
    ]);
    expect(r.adl).toEqual(['fofu.properties', 'FOFU_GLOW.PROPERTIES', 'a.adl', 'notes.txt']);
    expect(r.images).toEqual(['fofu_head.tga', 'x/fofu_torso.PNG']);
    expect(r.other).toEqual([
      { path: 'fofu_head.bmp', reason: 'only TGA and PNG images can be read; save it as .tga or .png' },
      { path: 'readme.md', reason: 'not an ADL or image file' },
      { path: 'noext', reason: 'not an ADL or image file' },
    ]);
    expect(r.ignored).toEqual(['.DS_Store', 'x/._fofu_head.tga', 'Thumbs.db']);
  });
});

describe('pickAdlFiles', () => {
  it('groups a character with its glow and emissive siblings', () => {
    expect(pickAdlFiles(['fofu/fofu_glow.properties', 'fofu/fofu.properties', 'fofu/fofu_emsv.properties'])).toEqual([
      { name: 'fofu', main: 'fofu/fofu.properties', layers: [{ kind: 'glow', path: 'fofu/fofu_glow.properties' }, { kind: 'emsv', path: 'fofu/fofu_emsv.properties' }] },
    ]);
  });

  it('keeps characters apart, by folder too, and sorts them', () => {
    const g = pickAdlFiles(['b/taimu.properties', 'a/fofu.properties', 'b/fofu_glow.properties', 'a/fofu_GLOW.properties']);
    expect(g.map((x) => [x.main, x.layers.map((l) => l.path)])).toEqual([
      ['a/fofu.properties', ['a/fofu_GLOW.properties']],
      ['b/fofu_glow.properties', []],
      ['b/taimu.properties', []],
    ]);
  });

  it('drops .txt notes when real ADL files are present, keeps them otherwise', () => {
    expect(pickAdlFiles(['readme.txt', 'fofu.properties']).map((g) => g.main)).toEqual(['fofu.properties']);
    expect(pickAdlFiles(['fofu.txt']).map((g) => g.main)).toEqual(['fofu.txt']);
  });

  it('prefers .properties when two files share a stem, offering both', () => {
    const g = pickAdlFiles(['fofu.adl', 'fofu.properties', 'fofu_glow.properties']);
    expect(g.map((x) => x.main)).toEqual(['fofu.adl', 'fofu.properties']);
    expect(g.find((x) => x.main === 'fofu.properties')!.layers).toHaveLength(1);
  });

  it('never loses or duplicates a file', () => {
    const name = fc.constantFrom('fofu', 'fofu_glow', 'fofu_emsv', 'FOFU_Glow', 'taimu', 'taimu_emsv', 'x_glow_glow');
    const path = fc.tuple(fc.constantFrom('', 'a/', 'b/'), name, fc.constantFrom('.properties', '.adl')).map((p) => p.join(''));
    fc.assert(fc.property(fc.uniqueArray(path, { maxLength: 12 }), (paths) => {
      const out = pickAdlFiles(paths).flatMap((g) => [g.main, ...g.layers.map((l) => l.path)]);
      expect(out.sort()).toEqual([...paths].sort());
    }));
  });
});

describe('limits', () => {
  it('word sizes and counts clearly', () => {
    expect(sizeProblem(10, 10, 'an image')).toBeNull();
    expect(sizeProblem(50 * 1024 * 1024, 32 * 1024 * 1024, 'an image')).toBe('too large: 50 MiB; an image may be at most 32 MiB');
    expect(sizeProblem(3000, 2048, 'a file')).toBe('too large: 3 KiB; a file may be at most 2 KiB');
    expect(dropCountProblem(MAX_DROP_FILES)).toBeNull();
    expect(dropCountProblem(MAX_DROP_FILES + 1)).toMatch(/more than 5000 files/);
  });
});

describe('ADL bytes', () => {
  it('accepts text, a BOM and a few Latin-1 bytes', () => {
    expect(looksLikeText(utf8('SPRITESHEET=a_\nEXTENSION=.tga\r\n\tCONFIG=\f'))).toBe(true);
    expect(looksLikeText(utf8('\uFEFFKEY=é → ✓ 𝄞'))).toBe(true);
    const latin1 = utf8('BODYPARTS=HEAD 1,1 # caf?  and more text to make it long enough');
    latin1[23] = 0xe9;
    expect(looksLikeText(latin1)).toBe(true);
  });

  it('refuses binary junk, images, UTF-16, empty and huge files with a clear message', () => {
    const junk = Uint8Array.from({ length: 400 }, (_, i) => ((i * 2654435761) >>> 13) & 255 || 1);
    expect(looksLikeText(junk)).toBe(false);
    expect(adlBytesProblem(junk)).toBe('this is not a text file (it holds binary data), so it cannot be an ADL file');
    expect(adlBytesProblem(Uint8Array.of(0x89, 0x50, 0x4e, 0x47, 13, 10, 26, 10, 0, 0))).toBe('this is a PNG image, not an ADL text file');
    expect(adlBytesProblem(utf8('KEY=1\u0000'))).toMatch(/binary/);
    expect(adlBytesProblem(Uint8Array.of(0xff, 0xfe, 0x4b, 0))).toMatch(/UTF-16/);
    expect(adlBytesProblem(new Uint8Array(0))).toBe('the file is empty');
    expect(adlBytesProblem(new Uint8Array(MAX_ADL_BYTES + 1))).toMatch(/^too large: 8.1 MiB; an ADL file may be at most 8 MiB$/);
    // Overlong encodings and surrogates are not UTF-8.
    expect(looksLikeText(Uint8Array.of(0xc0, 0xaf, 0xed, 0xa0, 0x80, 0x41))).toBe(false);
  });

  it('decodes as the game does, keeping the BOM and replacing bad bytes', () => {
    expect(decodeAdlBytes(Uint8Array.of(0xef, 0xbb, 0xbf, 0x41))).toBe('\uFEFFA');
    expect(decodeAdlBytes(Uint8Array.of(0x41, 0xe9, 0x42))).toBe('A\uFFFDB');
    expect(readAdlText(utf8('A=1'))).toEqual({ ok: true, text: 'A=1' });
    expect(readAdlText(new Uint8Array(0))).toEqual({ ok: false, error: 'the file is empty' });
  });
});

describe('names', () => {
  it('normalises paths', () => {
    expect(normalisePath('.\\a\\\\b/c.tga')).toBe('a/b/c.tga');
    expect(normalisePath('/a/b')).toBe('a/b');
  });

  it('names downloads after the ADL file', () => {
    const frame = { kind: 'animation', animation: 'ANIM_RUN', frame: 2 } as const;
    expect(exportFileName('fofu.properties', 'sheet-tga')).toBe('fofu.tga');
    expect(exportFileName('chars/fofu.properties', 'sheet-png')).toBe('fofu.png');
    expect(exportFileName('fofu.properties', 'frame-png', frame)).toBe('fofu_ANIM_RUN_2.png');
    expect(exportFileName('fofu.adl', 'frame-png', { kind: 'skeleton', skeleton: 'SKELETON_STAND' })).toBe('fofu_SKELETON_STAND.png');
    expect(exportFileName('fofu.properties', 'animation-gif', frame)).toBe('fofu_ANIM_RUN.gif');
    expect(exportFileName('fofu.properties', 'animation-apng', frame)).toBe('fofu_ANIM_RUN.png');
    expect(exportFileName(null, 'sheet-tga')).toBe('untitled.tga');
    expect(exportFileName('fofu.v2', 'sheet-tga')).toBe('fofu.v2.tga');
    expect(exportFileName('a.properties', 'frame-png', { kind: 'skeleton', skeleton: 'A/B:C' })).toBe('a_A_B_C.png');
  });
});

describe('encodeAdlText', () => {
  const text = '\uFEFFA=1\nB=\u00e9\n';
  it('writes the file\'s own line ending, and the kept BOM back as a BOM', () => {
    expect(Array.from(encodeAdlText(text, '\r\n'))).toEqual([0xef, 0xbb, 0xbf, ...utf8('A=1\r\nB=\u00e9\r\n')]);
    expect(Array.from(encodeAdlText(text, '\r'))).toEqual([0xef, 0xbb, 0xbf, ...utf8('A=1\rB=\u00e9\r')]);
    expect(Array.from(encodeAdlText(text))).toEqual([0xef, 0xbb, 0xbf, ...utf8('A=1\nB=\u00e9\n')]);
  });

  it('round-trips with decodeAdlBytes for any text and ending', () => {
    fc.assert(fc.property(fc.string({ unit: 'binary' }), fc.constantFrom('\n', '\r\n', '\r'), (s, eol) => {
      const lf = s.replace(/\r\n?/g, '\n');
      const back = decodeAdlBytes(encodeAdlText(lf, eol));
      expect(back.replace(/\r\n?/g, '\n')).toBe(lf.replace(/[\ud800-\udfff]/gu, '\ufffd'));
    }));
  });
});
