// Open, Save and Save as: the File System Access API where the browser has it (Save writes back
// to the opened file), a file input and downloads elsewhere. The text is written with the file's
// own line ending (the editor keeps `\n`).
import { encodeAdlText, ADL_EXTENSIONS, splitExtension } from '../../io/files.ts';
import type { FilesContext } from './context.ts';
import { canOpenFile, canSaveFile, pickAdlFile, pickSaveFile, reason, writeHandle, type FileHandle } from './fsa.ts';
import type { Importer } from './import.ts';

export interface Saver {
  open(): Promise<void>;
  save(): Promise<boolean>;
  saveAs(): Promise<boolean>;
  /** The fallback input Open uses where there is no file picker API. */
  openInput: HTMLInputElement;
}

/** A name to save under: the document's, with .properties when it has no ADL extension. */
function saveName(name: string): string {
  return ADL_EXTENSIONS.includes(splitExtension(name)[1].toLowerCase()) ? name : `${name}.properties`;
}

export function createSaver(ctx: FilesContext, importer: Importer): Saver {
  const openInput = document.createElement('input');
  openInput.type = 'file';
  openInput.accept = ADL_EXTENSIONS.join(',');
  // Only clicked from the Open button where there is no file picker API.
  openInput.hidden = true;
  openInput.setAttribute('aria-label', 'Open an ADL file');
  openInput.addEventListener('change', () => {
    const file = openInput.files?.[0];
    openInput.value = '';
    if (file) void importer.importWalked({ files: [{ path: file.name, file }], problems: [], error: null }, { what: `Opening ${file.name}` });
  });

  function saved(text: string, handle: FileHandle | null, fileName: string) {
    ctx.setIdentity({ ...ctx.doc, fileName, handle, lastSavedText: text });
  }

  async function writeTo(handle: FileHandle): Promise<boolean> {
    const text = ctx.text();
    try {
      await writeHandle(handle, encodeAdlText(text, ctx.doc.lineEnding));
    } catch (e) {
      ctx.notices.show({ kind: 'error', key: 'save', title: `${handle.name} could not be saved`, lines: [{ text: reason(e) }, { text: 'Your text is still here; try Save as.' }] });
      return false;
    }
    saved(text, handle, handle.name);
    ctx.notices.show({ kind: 'ok', key: 'save', title: `Saved ${handle.name}` });
    return true;
  }

  async function download(): Promise<boolean> {
    const text = ctx.text();
    const name = saveName(ctx.displayName());
    const { downloadBytes } = await import('../../io/exporter.ts');
    downloadBytes(encodeAdlText(text, ctx.doc.lineEnding), name, 'text/plain');
    saved(text, null, name);
    ctx.notices.show({ kind: 'ok', key: 'save', title: `Downloaded ${name}`, lines: [{ text: 'This browser cannot write files in place; move the download over the original.' }] });
    return true;
  }

  async function saveAs(): Promise<boolean> {
    if (!canSaveFile()) return download();
    let handle: FileHandle | null;
    try {
      handle = await pickSaveFile(saveName(ctx.displayName()));
    } catch (e) {
      ctx.notices.show({ kind: 'error', key: 'save', title: 'The file could not be saved', lines: [{ text: reason(e) }] });
      return false;
    }
    return handle ? writeTo(handle) : false;
  }

  return {
    openInput,
    async open() {
      if (!canOpenFile()) {
        openInput.click();
        return;
      }
      let handle: FileHandle | null;
      try {
        handle = await pickAdlFile();
        if (!handle) return;
        const file = await handle.getFile();
        await importer.importWalked({ files: [{ path: file.name, file }], problems: [], error: null }, { handle, what: `Opening ${file.name}` });
      } catch (e) {
        ctx.notices.show({ kind: 'error', key: 'import', title: 'The file could not be opened', lines: [{ text: reason(e) }] });
      }
    },
    save: () => (ctx.doc.handle ? writeTo(ctx.doc.handle) : saveAs()),
    saveAs,
  };
}
