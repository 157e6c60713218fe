// The ADL core: DOM-free, shared by the editor, the stage, the exporter and the CLI, and the one
// module the code outside src/adl imports it from (eslint.config.js). Its layers, each of which
// imports only those listed before it:
//   text/    the .properties text: spans, the lexer, its entries, pieces, bytes to text
//   model/   the game's reading: loadAdl, the model, diagnostics, the game's checks
//   render/  layout, compositing, the sheet, the portrait, part images
//   export/  image codecs, GIF and APNG
//   edit/    text edits: each a list of changes for one editor transaction
export * from './text/index.ts';
export * from './model/index.ts';
export * from './render/index.ts';
export * from './export/index.ts';
export * from './edit/index.ts';
