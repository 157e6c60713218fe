// "New character from images" (issue 17.1): part images that match no part of the document New
// gives, or images picked with the "New from images" command, become a proposed character, shown
// assembled in a dialog before anything is written. "Create character" writes the whole text as
// one undo step and holds the images as the parts. File names only ever reach textContent.
import { isolateHistory } from '@codemirror/commands';
import type { RgbaImage } from '../../adl/index.ts';
import { loadAdl } from '../../adl/index.ts';
import { proposeCharacter, type Proposal } from '../../adl/index.ts';
import { baseName, IMAGE_EXTENSIONS, splitExtension } from '../../io/files.ts';
import { emptyImageSet, readImageSource, sourceOf, type PartImageSet, type SourceFile } from '../../io/importer.ts';
import { NEW_TEMPLATE } from '../../io/templates.ts';
import { h, putPixels } from '../dom.ts';
import { composeForDisplay } from '../frames.ts';
import { defaultView } from '../view-choice.ts';
import { emptyHeld, type HeldImages } from './assets.ts';
import { ledgerFor } from './budget.ts';
import type { FilesContext } from './context.ts';
import { setHeld, setIdentity } from './document-state.ts';
import { confirmLoss, droppedLost } from './dialogs.ts';
import './from-images.css';

/** Said in the dialog and in the README: how the proposal places each image. */
export const ANCHOR_RULE = 'Each anchor (the pixel that sits on the joint) is the bottom centre of its image, so a part stands on its joint; '
  + 'a head, hair or face is anchored at its centre. Joints are placed by name: legs below, the torso on them, the head on top, '
  + 'arms at the torso\'s sides; other names stand beside the body. Move any of them on the stage afterwards.';

interface Decoded {
  path: string;
  image: RgbaImage;
  bytes: Uint8Array;
}

const isImageName = (name: string): boolean => IMAGE_EXTENSIONS.includes(splitExtension(name)[1].toLowerCase());

/** The document New gives, untouched (or an empty one): images dropped here may start a character. */
export function isNewDocument(ctx: FilesContext): boolean {
  const text = ctx.text();
  return text === NEW_TEMPLATE || text.trim() === '';
}

/**
 * Proposes a character made of these images and, when the artist accepts it, writes it. True
 * when the character was created; false when nothing was written (cancelled, nothing readable).
 */
export async function newFromImages(ctx: FilesContext, sources: readonly SourceFile[]): Promise<boolean> {
  // The images become the document's only part images: the ones held now do not count.
  const ledger = ledgerFor({ ...ctx.held, parts: emptyImageSet(), layers: [] });
  const decoded: Decoded[] = [];
  const unreadable: { path: string; error: string }[] = [];
  for (const s of sources) {
    const r = await readImageSource(s, ledger);
    if (r.ok) decoded.push({ path: s.path, image: r.image, bytes: r.bytes });
    else unreadable.push({ path: s.path, error: r.error });
  }
  if (decoded.length === 0) {
    ctx.notices.show({ kind: 'error', key: 'import', title: 'No character could be made: no image could be read',
      lines: [...unreadable.map((u) => ({ path: u.path, text: u.error })), { text: 'Nothing was changed.' }] });
    return false;
  }
  const proposal = await proposalDialog(decoded, unreadable);
  if (!proposal) return false;
  // It replaces the document, as Open does: unsaved text and images dropped on parts are asked about.
  const lost = droppedLost(ctx.held.parts.files, () => false);
  if (!(await confirmLoss(ctx.dirty() ? ctx.displayName() : null, 'Creating the character', lost, 'Create anyway'))) return false;
  create(ctx, proposal, decoded, unreadable);
  return true;
}

/** The file picker of the "New from images" command: several PNG or TGA images. */
export function mountNewFromImages(ctx: FilesContext, parent: HTMLElement): () => void {
  const input = h('input', { id: 'new-from-images-input', type: 'file', multiple: true, class: 'visually-hidden', accept: IMAGE_EXTENSIONS.join(','), 'aria-label': 'Part images for a new character', tabindex: '-1' });
  input.addEventListener('change', () => {
    const files = [...(input.files ?? [])].filter((f) => isImageName(f.name));
    input.value = '';
    if (files.length) void newFromImages(ctx, files.map((f) => sourceOf(f.webkitRelativePath || f.name, f)));
  });
  parent.append(input);
  return () => input.click();
}

/** The name Save offers: the prefix without its separator (`bob_` -> bob.properties). */
function suggestedName(p: Proposal): string {
  const stem = baseName(p.spritesheet).replace(/[_-]+$/, '');
  return `${stem || 'untitled'}.properties`;
}

function create(ctx: FilesContext, proposal: Proposal, images: readonly Decoded[], unreadable: readonly { path: string; error: string }[]) {
  const byPath = new Map(images.map((d) => [d.path, d]));
  const parts: PartImageSet = emptyImageSet();
  for (const p of proposal.parts) {
    const d = byPath.get(p.path)!;
    const expected = `${proposal.spritesheet}${p.name.toLowerCase()}${proposal.extension}`;
    const warning = p.path === expected ? undefined : `the game looks for ${expected}; rename the file when you copy it to the game`;
    parts.images.set(p.name, d.image);
    parts.states.set(p.name, warning ? { state: 'loaded', path: p.path, warning } : { state: 'loaded', path: p.path });
    parts.files.push(warning ? { part: p.name, name: p.path, bytes: d.bytes, warning } : { part: p.name, name: p.path, bytes: d.bytes });
  }
  // Images kept unused from before stay kept (issue 17.2); these ones are parts now.
  const held: HeldImages = { ...emptyHeld(ctx.held.library), parts, equipment: ctx.held.equipment, unused: ctx.held.unused ?? [] };
  const fileName = suggestedName(proposal);
  const view = ctx.editor;
  // One transaction, its own undo step (never joined with a New just before it); the images and
  // the name come with it (the title and the autosave follow the text's change).
  view.dispatch({
    changes: { from: 0, to: view.state.doc.length, insert: proposal.text },
    effects: [setHeld.of(held), setIdentity.of({ fileName, handle: null, lastSavedText: null, lineEnding: '\n' })],
    selection: { anchor: 0 },
    annotations: isolateHistory.of('full'),
    userEvent: 'input.replace',
    scrollIntoView: true,
  });
  const ui = ctx.host.ui;
  ui.set({ picked: defaultView(ctx.model()), selectedPart: null, run: ui.get().playing ? { startedAt: performance.now(), startFrame: 1 } : null });
  ctx.host.fit();
  ctx.host.refresh();
  const lines = [...proposal.notes.map((text) => ({ text })), ...unreadable.map((u) => ({ path: u.path, text: `not used: ${u.error}` }))];
  ctx.notices.show({
    kind: lines.length ? 'warning' : 'ok', key: 'import',
    title: `Created a character from ${proposal.parts.length} image${proposal.parts.length === 1 ? '' : 's'}`,
    lines: [...lines, { text: 'Save it next to the images (Ctrl+S); Ctrl+Z takes the whole text back.' }],
  });
}

let made = 0;

/** The dialog: the proposal assembled, its SPRITESHEET and EXTENSION, one name field per image. */
function proposalDialog(images: readonly Decoded[], unreadable: readonly { path: string; error: string }[]): Promise<Proposal | null> {
  return new Promise((resolve) => {
    const id = `from-images-${++made}`;
    const files = images.map((d) => ({ path: d.path, width: d.image.width, height: d.image.height }));
    const names = new Map<string, string>();
    let proposal = proposeCharacter(files);

    const canvas = h('canvas', { class: 'from-images-canvas', role: 'img', 'aria-label': 'The proposed character, assembled' });
    const sheet = h('code', { class: 'from-images-value' });
    const extension = h('code', { class: 'from-images-value' });
    const others = h('p', { class: 'from-images-others' });
    const notes = h('ul', { class: 'from-images-notes' });
    const text = h('pre', { class: 'from-images-text' });
    const fields = images.map((d, i) => {
      const input = h('input', { id: `${id}-name-${i}`, type: 'text', autocomplete: 'off', spellcheck: 'false', autocapitalize: 'characters' });
      input.value = proposal.parts.find((p) => p.path === d.path)!.name;
      input.addEventListener('input', () => {
        names.set(d.path, input.value);
        update();
      });
      return h('div', { class: 'from-images-field' }, h('label', { for: input.id, text: d.path }), input);
    });

    const update = () => {
      proposal = proposeCharacter(files, names);
      sheet.textContent = proposal.spritesheet === '' ? '(none: the images share no prefix)' : proposal.spritesheet;
      extension.textContent = proposal.extension;
      others.hidden = proposal.otherExtension.length === 0;
      others.textContent = `Not ${proposal.extension}, so the game would not open them as they are: ${proposal.otherExtension.join(', ')}`;
      notes.replaceChildren(...proposal.notes.map((n) => h('li', { text: n })),
        ...unreadable.map((u) => h('li', { text: `${u.path} is not used: ${u.error}` })));
      notes.hidden = notes.childElementCount === 0;
      text.textContent = proposal.text;
      draw(canvas, proposal, images);
    };

    const cancel = h('button', { type: 'button', class: 'tool', text: 'Cancel' });
    const createButton = h('button', { type: 'submit', class: 'tool primary', text: 'Create character' });
    const form = h('form', { method: 'dialog', class: 'from-images-form' },
      h('div', { class: 'from-images-body' },
        h('div', { class: 'from-images-stage' }, canvas),
        h('div', { class: 'from-images-facts' },
          h('dl', { class: 'from-images-summary' }, h('dt', { text: 'SPRITESHEET' }), h('dd', {}, sheet), h('dt', { text: 'EXTENSION' }), h('dd', {}, extension)),
          others,
          h('fieldset', { class: 'from-images-names' }, h('legend', { text: 'Part name for each image' }), ...fields),
          notes,
          h('p', { id: `${id}-anchors`, class: 'from-images-anchors', text: ANCHOR_RULE }))),
      h('details', { class: 'from-images-details' }, h('summary', { text: 'The text it writes' }), text),
      h('div', { class: 'dialog-buttons' }, cancel, createButton));
    const dialog = h('dialog', { class: 'edit-dialog from-images', 'aria-labelledby': `${id}-title`, 'aria-describedby': `${id}-anchors` },
      h('h2', { id: `${id}-title`, text: 'New character from images' }),
      h('p', { class: 'from-images-intro', text: `A character made of ${images.length} image${images.length === 1 ? '' : 's'}, as the game would draw it. Nothing is written until you create it.` }),
      form);

    let result: Proposal | null = null;
    const returnFocus = document.activeElement instanceof HTMLElement ? document.activeElement : null;
    cancel.addEventListener('click', () => dialog.close());
    form.addEventListener('submit', (e) => {
      e.preventDefault();
      result = proposal;
      dialog.close();
    });
    dialog.addEventListener('close', () => {
      dialog.remove();
      if (returnFocus?.isConnected) returnFocus.focus({ preventScroll: true });
      resolve(result);
    });
    update();
    document.body.append(dialog);
    dialog.showModal();
    createButton.focus();
  });
}

/** The rest pose composed by the core, on the stage's backdrop, scaled up whole pixels. */
function draw(canvas: HTMLCanvasElement, proposal: Proposal, images: readonly Decoded[]) {
  const model = loadAdl(proposal.text).model;
  const byName = new Map(proposal.parts.map((p) => [p.name, images.find((d) => d.path === p.path)!.image]));
  const shown = composeForDisplay(model, { kind: 'animation', animation: 'ANIM_IDLE', frame: 1 }, byName,
    { checker: true, headroom: true, cell: 4 }, { flip: false, onion: null, count: 1 });
  if (!shown) return;
  const { width, height } = shown.display;
  canvas.width = width;
  canvas.height = height;
  putPixels(canvas, shown.display);
  const scale = Math.max(1, Math.min(8, Math.floor(Math.min(320 / width, 320 / height))));
  canvas.style.width = `${width * scale}px`;
  canvas.style.height = `${height * scale}px`;
}
