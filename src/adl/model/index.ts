// The model layer: the game's reading of an ADL text (loadAdl, as the engine's ADProperties),
// the model it builds and the diagnostics that come with it; its update after a one-value edit,
// the checks of ADL-ENGINE.md §8 (player, layers, the whole game) and the CLI's inspection.
// Its caches of per-line readings are its own (line-memo.ts), keyed by the lexer's entries.
export * from './diagnostics.ts';
export * from './diagnostic-list.ts';
export * from './model.ts';
export * from './load.ts';
export * from './inspect.ts';
export * from './player.ts';
export * from './layers.ts';
export * from './game.ts';
