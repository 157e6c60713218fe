import { describe, expect, it } from 'vitest';
import { loadAdl } from '../src/adl/index.ts';

const BASE = [
  'SPRITESHEET=s/a_', 'EXTENSION=.tga', 'CONFIG=SIZE 8,8;ORIGINX 20', 'BODYPARTS=HEAD 1,1',
  'SKELETON_STAND=HEAD 0,4', 'ANIM_RUN=DELAY 0.1;ROW 1;SKELETON SKELETON_STAND', 'ANIM_RUN_1=',
];
const withLine = (i: number, line: string) => BASE.map((l, k) => (k === i ? line : l)).join('\n');
const messages = (text: string, code: string) => loadAdl(text).diagnostics.filter((d) => d.code === code).map((d) => d.message);

// The message must name the slip the artist made, not a neighbouring one.
describe('empty-piece wording', () => {
  it('a frame that is only ";" has a ";" at the start', () => {
    expect(messages(withLine(6, 'ANIM_RUN_1=;'), 'empty-piece')[0]).toContain('";" at the start');
  });
  it('an empty BODYPARTS is called empty, with no ";" mentioned', () => {
    const [m] = messages(withLine(3, 'BODYPARTS='), 'empty-piece');
    expect(m).toContain('BODYPARTS is empty');
    expect(m).not.toContain('";"');
  });
  it('a trailing ";" and a doubled ";" are told apart', () => {
    expect(messages(withLine(3, 'BODYPARTS=HEAD 1,1;'), 'empty-piece')[0]).toContain('a trailing ";"');
    expect(messages(withLine(3, 'BODYPARTS=HEAD 1,1;;TORSO 1,1'), 'empty-piece')[0]).toContain('two ";" in a row');
  });
  it('the missing key is carried as data, not only in the message', () => {
    const d = loadAdl(BASE.filter((l) => !l.startsWith('BODYPARTS')).join('\n')).diagnostics.find((x) => x.code === 'missing-reserved-key');
    expect(d?.subject).toBe('BODYPARTS');
  });
});
