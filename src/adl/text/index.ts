// The text layer: what a .properties text says, read as java.util.Properties.load reads it.
// Spans and maps back to the source, the lexer and its re-reading after an edit, the lexer's
// entries and the pieces of a value, and the one reader of ADL bytes. It knows nothing of
// animations or skeletons: the model layer reads those from these entries.
export * from './span.ts';
export * from './properties.ts';
export * from './pieces.ts';
export type { TextSource } from './reparse.ts';
export { sameLine } from './entry.ts';
export { rereadRange } from './reparse.ts';
export * from './read-bytes.ts';
