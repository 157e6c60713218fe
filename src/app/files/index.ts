// Files in and out of the editor: drops anywhere, Import files, Open, Open folder, the Parts and
// Preview panels, Save / Save as, exports, the autosaved session and its restore, and the
// unsaved-changes guard. app.ts calls mountFiles, prepare, initialState, start and replaced.
import './files.css';
import type { EditorState, Extension } from '@codemirror/state';
import type { DropSource } from '../../io/walk.ts';
import { canPickFolder, pickAndWalkFolder, walkDrop, walkInputFiles } from '../../io/walk.ts';
import { IMAGE_EXTENSIONS, splitExtension } from '../../io/files.ts';
import { EQUIPMENT_SLOTS, type EquipmentSlot } from '../../io/preview.ts';
import { emptyHeld, type Library } from './assets.ts';
import { createContext, type FilesHost } from './context.ts';
import { mountDropTarget, type DropTarget } from './drop.ts';
import { EXPORTS, runExport } from './exports.ts';
import { installFilesHook } from './hook.ts';
import { droppedLost } from './dialogs.ts';
import { createImporter } from './import.ts';
import { mountNewFromImages } from './from-images.ts';
import { mountMenu } from './menu.ts';
import { mountNotices } from './notices.ts';
import { mountPanels } from './panel.ts';
import { createSaver } from './save.ts';
import { createSession } from './session.ts';
import { installUnused } from './unused.ts';
import { mountUnusedList } from './unused-panel.ts';

export type { FilesHost } from './context.ts';

export interface Files {
  /** Reads the stored session; the editor is created after it. */
  prepare(): Promise<void>;
  /** The editor's first state (a restored session, or text), with the file features' own extension added. */
  initialState(text: string, extensions: Extension): EditorState;
  /** Once the editor exists: the demo's images (found by path), and the name the text came from. */
  start(library: Library, fileName: string): void;
  /** The text was replaced by New or Demo: a new, unsaved-free document of that name. */
  replaced(fileName: string): void;
}

const isImageName = (name: string): boolean => IMAGE_EXTENSIONS.includes(splitExtension(name)[1].toLowerCase());

export function mountFiles(host: FilesHost): Files {
  // The Parts column sits right of the stage only, so the toolbar and the timeline keep their width.
  const side = document.createElement('aside');
  side.className = 'side-column';
  const row = document.createElement('div');
  row.className = 'stage-row';
  host.shell.stage.replaceWith(row);
  row.append(host.shell.stage, side);
  const notices = mountNotices(side);
  const ctx = createContext(host, notices, emptyHeld());
  const importer = createImporter(ctx);
  const saver = createSaver(ctx, importer);
  const session = createSession(ctx);
  const panels = mountPanels(ctx, side);
  // Images that match no part: kept, listed in the Parts panel, matched again as the text changes (17.2).
  const unused = installUnused(ctx);
  const unusedList = mountUnusedList(side.querySelector<HTMLElement>('.parts-panel')!, unused);
  ctx.onStudio((s) => {
    panels.update(s);
    unusedList.update();
  });

  async function importFiles(files: File[]) {
    await importer.importWalked(await walkDrop({ entries: [], files }));
  }

  async function onDrop(source: DropSource<File>, target: DropTarget) {
    if (target.kind !== 'window') {
      const walk = await walkDrop(source);
      const only = walk.files.length === 1 ? walk.files[0]! : null;
      if (only && isImageName(only.file.name)) {
        if (target.kind === 'part') await importer.replacePart(target.part, only.file);
        else if ((EQUIPMENT_SLOTS as readonly string[]).includes(target.slot)) await importer.setEquipment(target.slot as EquipmentSlot, only.file);
        return;
      }
      if (target.kind === 'slot') {
        notices.show({ kind: 'error', key: 'import', title: `Drop one TGA or PNG image on the ${target.slot} slot`, lines: [{ text: 'Nothing was changed.' }] });
        return;
      }
      await importer.importWalked(walk);
      return;
    }
    await importer.importWalked(await walkDrop(source));
  }
  mountDropTarget((source, target) => void onDrop(source, target));

  host.commands.register(
    { id: 'file-open', label: 'Open', keyText: ['Ctrl+O'], run: () => void saver.open() },
    { id: 'file-save', label: 'Save', keyText: ['Ctrl+S'], run: () => void saver.save() },
    { id: 'file-save-as', label: 'Save as', keyText: ['Ctrl+Shift+S'], run: () => void saver.saveAs() },
    { id: 'file-import', label: 'Import files', run: () => document.getElementById('import-files')?.click() },
    {
      id: 'file-open-folder', label: 'Open folder',
      run: () => (canPickFolder()
        ? void pickAndWalkFolder<File>().then((walk) => walk && importer.importWalked(walk))
        : document.getElementById('import-folder')?.click()),
    },
    ...EXPORTS.map((item) => ({ id: item.id, label: item.label, run: () => void runExport(ctx, item) })),
  );
  // "New character from images" (17.1): a picker for part images, then the proposal.
  const pickImages = mountNewFromImages(ctx, side);
  host.commands.register({ id: 'new-from-images', label: 'New from images', run: pickImages });
  host.commands.describe({ group: 'Files', input: 'Drop part images on a New document', does: 'New character from images: a character proposed from them, to change and create' });
  mountMenu(host.shell.headerActions, host.commands, EXPORTS, {
    importFiles: (files) => void importFiles(files),
    importFolder: (files) => void walkInputFiles(files).then((walk) => importer.importWalked(walk)),
    openInput: saver.openInput,
  });

  addEventListener('keydown', (e) => {
    if (!(e.ctrlKey || e.metaKey) || e.altKey) return;
    const key = e.key.toLowerCase();
    const id = key === 's' ? (e.shiftKey ? 'file-save-as' : 'file-save') : key === 'o' && !e.shiftKey ? 'file-open' : null;
    if (!id) return;
    e.preventDefault();
    e.stopPropagation();
    host.commands.run(id);
  }, true);

  // Leaving with unsaved changes asks first (the browser shows its own question).
  addEventListener('beforeunload', (e) => {
    if (!ctx.dirty()) return;
    e.preventDefault();
    e.returnValue = '';
  });

  installFilesHook(ctx, session);

  return {
    prepare: () => session.prepare(),
    initialState(text, extensions) {
      ctx.extensions = [extensions, ctx.extension];
      return session.initialState(text, ctx.extensions);
    },
    start(library, fileName) {
      ctx.doc = { fileName, handle: null, lastSavedText: ctx.text(), lineEnding: '\n' };
      session.start(library);
      panels.update(ctx.studio());
      unusedList.update();
      ctx.updateTitle();
    },
    replaced(fileName) {
      ctx.doc = { fileName, handle: null, lastSavedText: ctx.text(), lineEnding: '\n' };
      // The images and layers belonged to the text that was replaced; images the user dropped on parts
      // stay where the new text has the part, and the others are named (undo brings the text back, not them).
      const model = ctx.model();
      const keep = new Set(ctx.held.parts.files.filter((f) => f.dropped && model.partByName.has(f.part)).map((f) => f.part));
      const lost = droppedLost(ctx.held.parts.files, (f) => keep.has(f.part));
      const old = ctx.held.parts;
      const parts = {
        images: new Map([...old.images].filter(([p]) => keep.has(p))),
        states: new Map([...old.states].filter(([p]) => keep.has(p))),
        files: old.files.filter((f) => keep.has(f.part)),
      };
      // Unused images stay: they are matched to the new text as to any other.
      ctx.setHeld({ ...emptyHeld(ctx.held.library), parts, equipment: ctx.held.equipment, unused: ctx.held.unused ?? [] });
      if (lost.length) {
        notices.show({ kind: 'warning', key: 'import', title: `${fileName} has no part for ${lost.length === 1 ? 'an image' : 'images'} you dropped`,
          lines: lost.map((l) => ({ path: l.name, text: `dropped on ${l.part}, no longer held: drop it again to use it` })) });
      }
      ctx.updateTitle();
    },
  };
}
