// The model layer: the game's reading of an ADL text (loadAdl, as the engine's ADProperties),
// the model it builds and the diagnostics that come with it; its update after a one-value edit,
// the §8 checks that need no image (player, layers; render/game.ts adds the rest) and the CLI's inspection.
// Its memos of per-line readings are its own (line-memo.ts), kept in the lexer's entries' slots.
export * from './diagnostics.ts';
export * from './diagnostic-list.ts';
export * from './model.ts';
export * from './load.ts';
export * from './inspect.ts';
export * from './player.ts';
export * from './layers.ts';
