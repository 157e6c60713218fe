// The header's file controls: Open, Save, Save as, Import files (a real multiple-file input whose
// own label says so), Open folder where the browser can pick one, and the Export menu.
import { ADL_EXTENSIONS, IMAGE_EXTENSIONS } from '../../io/files.ts';
import { canInputFolder, canPickFolder } from '../../io/walk.ts';
import { canSaveFile } from './fsa.ts';
import type { Commands } from '../commands.ts';
import { h, icon } from '../dom.ts';
import type { ExportItem } from './exports.ts';

const ICON = {
  open: 'M1 3h5l1.5 1.5H15V13H1zm1.5 3v5.5h11V6z',
  save: 'M2 2h9.5L14 4.5V14H2zm2 1.5V6h6V3.5zM5 9v3.5h6V9z',
  saveAs: 'M2 2h9.5L14 4.5V7h-1.5V5.1L10.9 3.5H10V6H4V3.5H3.5v9H7V14H2zm7 12v-2l4.3-4.3 2 2L11 14z',
  import: 'M7 1h2v7.2l2.3-2.3 1.4 1.4L8 12 3.3 7.3l1.4-1.4L7 8.2zM2 13h12v2H2z',
  folder: 'M1 3h5l1.5 1.5H15V13H1z',
  export: 'M7 12V4.8L4.7 7.1 3.3 5.7 8 1l4.7 4.7-1.4 1.4L9 4.8V12zM2 13h12v2H2z',
};

export interface MenuHandlers {
  importFiles(files: File[]): void;
  /** The files of a folder chosen with the directory input (where there is no folder picker). */
  importFolder(files: File[]): void;
  openInput: HTMLInputElement;
}

export function mountMenu(parent: HTMLElement, commands: Commands, exports: ExportItem[], handlers: MenuHandlers): void {
  const button = (id: string, text: string, title: string, path: string) => {
    const b = h('button', { type: 'button', class: 'tool', title }, icon(path), h('span', { text }));
    b.addEventListener('click', () => commands.run(id));
    return b;
  };
  const open = button('file-open', 'Open', 'Open an ADL file (Ctrl+O)', ICON.open);
  // Without the File System Access API (Firefox, Safari) saving is a download: the titles say so.
  const inPlace = canSaveFile();
  const save = button('file-save', 'Save', inPlace ? 'Save to the file (Ctrl+S)' : 'Download the file (Ctrl+S): this browser cannot write to the file you opened', ICON.save);
  const saveAs = button('file-save-as', 'Save as', inPlace ? 'Save to a new file (Ctrl+Shift+S)' : 'Download the file under a new name (Ctrl+Shift+S)', ICON.saveAs);

  // The label is the input's own: screen readers and getByLabel find the input by it.
  const input = h('input', {
    id: 'import-files', type: 'file', multiple: true, class: 'visually-hidden',
    accept: [...ADL_EXTENSIONS, ...IMAGE_EXTENSIONS].join(','),
  });
  input.addEventListener('change', () => {
    const files = [...(input.files ?? [])];
    input.value = '';
    if (files.length) handlers.importFiles(files);
  });
  const importLabel = h('label', { class: 'tool file-input-label', for: 'import-files', title: 'Import an ADL file and its part images (or drop them anywhere)' },
    icon(ICON.import), h('span', { text: 'Import files' }));

  const group = h('div', { class: 'file-actions' }, open, save, saveAs, importLabel, input, handlers.openInput);
  if (canPickFolder()) group.append(button('file-open-folder', 'Open folder', 'Open a character\'s folder: its ADL files and images', ICON.folder));
  else if (canInputFolder()) {
    // No folder picker (Firefox, Safari): the browser's directory input, which reads the folder's
    // files once (the browser asks to confirm the upload; nothing leaves the page).
    const folder = h('input', { id: 'import-folder', type: 'file', class: 'visually-hidden' });
    folder.webkitdirectory = true;
    folder.addEventListener('change', () => {
      const files = [...(folder.files ?? [])];
      folder.value = '';
      if (files.length) handlers.importFolder(files);
    });
    const label = h('label', { class: 'tool file-input-label', for: 'import-folder', title: 'Open a character\'s folder: its ADL files and images are read in (this browser reads a folder once; drop it again after changes)' },
      icon(ICON.folder), h('span', { text: 'Open folder' }));
    group.append(label, folder);
  }

  const menu = h('details', { class: 'menu export-menu' });
  const summary = h('summary', { class: 'tool', title: 'Export the sheet, the frame or the animation' }, icon(ICON.export), h('span', { text: 'Export' }));
  const items = h('div', { class: 'menu-list' });
  for (const item of exports) {
    const b = h('button', { type: 'button', class: 'menu-item', text: item.label });
    b.addEventListener('click', () => {
      menu.open = false;
      commands.run(item.id);
    });
    items.append(b);
  }
  menu.append(summary, items);
  document.addEventListener('pointerdown', (e) => {
    if (menu.open && e.target instanceof Node && !menu.contains(e.target)) menu.open = false;
  });
  menu.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && menu.open) {
      menu.open = false;
      summary.focus();
    }
  });
  group.append(menu);
  parent.append(group);
}
