import { describe, expect, it } from 'vitest';
import { dragHint, toolFor } from '../src/app/drag-hint.ts';

describe('the drag hint', () => {
  const run2 = { kind: 'animation', animation: 'ANIM_RUN', frame: 2 } as const;
  const rest = { kind: 'skeleton', skeleton: 'SKELETON_STAND' } as const;

  it('names the joint, the anchor or the whole body, and where it is written', () => {
    expect(dragHint(run2, 'joint', 'HEAD')).toBe("Drag moves HEAD's joint in ANIM_RUN frame 2");
    expect(dragHint(rest, 'joint', 'HEAD')).toBe("Drag moves HEAD's joint in SKELETON_STAND");
    expect(dragHint(run2, 'anchor', 'HEAD')).toBe("Drag moves HEAD's anchor in BODYPARTS (every frame)");
    expect(dragHint(run2, 'all', null)).toBe('Drag moves the whole body (ALL) in ANIM_RUN frame 2');
    expect(dragHint(rest, 'all', 'HEAD')).toBe('Drag moves every joint of SKELETON_STAND');
  });

  it('asks for a part when none is under the pointer or selected, and says when nothing is on stage', () => {
    expect(dragHint(run2, 'joint', null)).toBe('Point at a part: a drag moves its joint');
    expect(dragHint(run2, 'anchor', null)).toBe('Point at a part: a drag moves its anchor (every frame)');
    expect(dragHint(null, 'joint', 'HEAD')).toBe('Nothing on stage to drag.');
  });

  it('lets Alt and Shift switch the chosen tool while held, Alt first', () => {
    expect(toolFor('joint', { alt: false, shift: false })).toBe('joint');
    expect(toolFor('all', { alt: false, shift: false })).toBe('all');
    expect(toolFor('joint', { alt: true, shift: false })).toBe('anchor');
    expect(toolFor('anchor', { alt: false, shift: true })).toBe('all');
    expect(toolFor('joint', { alt: true, shift: true })).toBe('anchor');
  });
});
