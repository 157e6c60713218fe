// The stage's editing interaction: state machine, picking and handles.
export * from './types.ts';
export * from './machine.ts';
export * from './target.ts';
export * from './pick.ts';
export * from './handle.ts';
