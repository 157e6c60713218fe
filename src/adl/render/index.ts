// The render layer: from a model to pixels, as the game draws them. Frame layout, the one
// compositor, the sheet (in the engine's HashMap order), the portrait, what part images
// are looked for and how their anchors sit in them, and the game's checks that need those images
// (game.ts: ADL-ENGINE.md §8 for one file). Straight RGBA8888 images, no DOM.
export * from './image.ts';
export * from './image-budget.ts';
export * from './layout.ts';
export * from './compose.ts';
export * from './sheet.ts';
export * from './assets.ts';
export * from './anchors.ts';
export * from './portrait.ts';
export * from './game.ts';
