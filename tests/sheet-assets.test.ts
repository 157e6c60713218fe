import { describe, expect, it } from 'vitest';
import { baseName, partImageDiagnostics, partImageRefs, spritesheetFolder } from '../src/adl/index.ts';
import { loadAdl } from '../src/adl/index.ts';

const TEXT = `SPRITESHEET=mods/basegame/sprites/fofu/fofu_
EXTENSION=.tga
CONFIG=SIZE 48,56;ORIGINX 29
BODYPARTS=HEAD 11,11;Arm_Left 4,2;TAIL_0 20,1
SKELETON_STAND=HEAD 0,32;TAIL_0 0,13
ANIM_IDLE=DELAY 2;ROW 1;SKELETON SKELETON_STAND
ANIM_IDLE_1=
`;

describe('part image paths', () => {
  const model = loadAdl(TEXT).model;

  it('is SPRITESHEET + lower-case name + EXTENSION, with its bare file name as fallback', () => {
    expect(partImageRefs(model).map(({ name, path, fallback }) => ({ name, path, fallback }))).toEqual([
      { name: 'HEAD', path: 'mods/basegame/sprites/fofu/fofu_head.tga', fallback: 'fofu_head.tga' },
      { name: 'Arm_Left', path: 'mods/basegame/sprites/fofu/fofu_arm_left.tga', fallback: 'fofu_arm_left.tga' },
      { name: 'TAIL_0', path: 'mods/basegame/sprites/fofu/fofu_tail_0.tga', fallback: 'fofu_tail_0.tga' },
    ]);
  });

  it('finds SPRITESHEET\'s folder', () => {
    expect(spritesheetFolder(model)).toBe('mods/basegame/sprites/fofu/');
    expect(spritesheetFolder(loadAdl(TEXT.replace('mods/basegame/sprites/fofu/fofu_', 'fofu_')).model)).toBe('');
    expect(baseName('a\\b/c\\d.tga')).toBe('d.tga');
    expect(baseName('plain.tga')).toBe('plain.tga');
  });
});

describe('partImageDiagnostics', () => {
  const doc = loadAdl(TEXT);
  const model = doc.model;

  it('warns at the part\'s name in BODYPARTS, naming the path; loaded images give nothing', () => {
    const list = partImageDiagnostics(model, [
      { name: 'HEAD', path: 'assets/fofu_head.tga', status: 'loaded' },
      { name: 'Arm_Left', path: 'assets/mods/fofu_arm_left.tga', status: 'missing' },
      { name: 'TAIL_0', path: 'assets/tail.tga', status: 'unreadable', error: 'not a TGA or PNG image' },
    ]);
    expect(list.map((d) => [d.code, d.severity, TEXT.slice(d.from, d.to)])).toEqual([
      ['part-image-missing', 'warning', 'Arm_Left'],
      ['part-image-unreadable', 'warning', 'TAIL_0'],
    ]);
    expect(list[0]!.message).toBe('Arm_Left: no image at assets/mods/fofu_arm_left.tga; the game skips this part.');
    expect(list[1]!.message).toContain('assets/tail.tga cannot be read (not a TGA or PNG image)');
  });

  it('survives a status for a part that is not in the model', () => {
    const [d] = partImageDiagnostics(model, [{ name: 'GONE', path: 'x', status: 'missing' }]);
    expect([d!.from, d!.to]).toEqual([0, 0]);
  });
});
