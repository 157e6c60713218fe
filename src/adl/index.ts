// The ADL core: DOM-free, shared by the editor, the stage, the exporter and the CLI.
export * from './span.ts';
export * from './properties.ts';
export * from './pieces.ts';
export * from './diagnostics.ts';
export * from './model.ts';
export * from './load.ts';
export type { TextSource } from './incremental.ts';
export * from './image.ts';
export * from './layout.ts';
export * from './compose.ts';
export * from './inspect.ts';
export * from './sheet.ts';
export * from './assets.ts';
export * from './codecs/index.ts';
export * from './animexport.ts';
