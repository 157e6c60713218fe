// The edit layer: pure functions from an ADL text (and its loaded document) to the changes of
// one editor transaction, keeping comments, order, spacing and case; and a new character proposed
// from image names (propose.ts).
export * from './changes.ts';
export * from './drag.ts';
export * from './frames.ts';
export * from './animations.ts';
export * from './animation-edit.ts';
export * from './delete-part.ts';
export * from './reorder.ts';
export * from './add-part.ts';
export * from './rename.ts';
export * from './bodyparts.ts';
export * from './quickfix.ts';
export { lineEnding } from './text.ts';
export * from './propose.ts';
