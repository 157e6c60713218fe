// What the file features share: the document's identity (name, file handle, last saved text, line
// ending) and the held images, both kept in the editor state (document-state.ts), and the one way
// each of them changes, so the title, the parts panel, the stage and the autosave always follow.
import { EditorState, Text, type Extension } from '@codemirror/state';
import { EditorView } from '@codemirror/view';
import type { AdlModel } from '../../adl/index.ts';
import { lineEnding } from '../../adl/index.ts';
import { docText, studioField, studioOf, type Studio } from '../../editor/state.ts';
import type { Commands } from '../commands.ts';
import { setProp } from '../dom.ts';
import { defaultView, type Resolved } from '../view-choice.ts';
import type { Shell } from '../shell.ts';
import type { Ui } from '../ui.ts';
import type { HeldImages } from './assets.ts';
import { displayName, documentState, heldOf, identityOf, setHeld, setIdentity, type DocIdentity } from './document-state.ts';
import type { Notices } from './notices.ts';

export { UNTITLED, type DocIdentity } from './document-state.ts';

/** What the app gives the file features. */
export interface FilesHost {
  shell: Shell;
  ui: Ui;
  commands: Commands;
  editor: EditorView;
  /** The app's editor extensions, for building fresh states (Open, restore). */
  extensions: () => Extension;
  /** Adds to the editor's extensions. */
  extend: (extension: Extension) => void;
  /** Redraws the stage and the panels from the current state. */
  refresh: () => void;
  fit: () => void;
  resolved: () => Resolved;
}

export interface FilesContext {
  readonly host: FilesHost;
  readonly notices: Notices;
  /** The one editor (made before the files features). */
  readonly editor: EditorView;
  /** The images held beside the text (editor state). */
  readonly held: HeldImages;
  /** Which file the text belongs to (editor state). */
  readonly doc: DocIdentity;
  model(): AdlModel;
  studio(): Studio;
  text(): string;
  dirty(): boolean;
  displayName(): string;
  /** Replaces the held images: the stage, the panel and the autosave follow. */
  setHeld(next: HeldImages): void;
  /** Makes text a new document (fresh undo history), read from a file named by id. */
  openDocument(raw: string, id: Pick<DocIdentity, 'fileName' | 'handle'>, held: HeldImages): void;
  /** Installs a whole editor state (session restore), with identity and images. */
  installState(state: EditorState, id: DocIdentity, held: HeldImages): void;
  /** The identity changed (saved, renamed): title and autosave follow. */
  setIdentity(id: DocIdentity): void;
  /** Sets the identity and the images as they are, without title or autosave (start, a replaced text). */
  put(next: { doc?: DocIdentity; held?: HeldImages }): void;
  /** Something worth autosaving changed. */
  changed(): void;
  /** Refreshes the header's file name, its unsaved mark and the window title. */
  updateTitle(): void;
  /** Called with the studio after every change of text or images. */
  onStudio(listener: (studio: Studio) => void): void;
  /** Called when the session should be written (autosave hooks in here). */
  onChange(listener: () => void): void;
  /** An editor extension that reports text and image changes. */
  extension: Extension;
}

export function createContext(host: FilesHost, notices: Notices): FilesContext {
  const studioListeners: ((s: Studio) => void)[] = [];
  const changeListeners: (() => void)[] = [];
  const mark = host.shell.fileName.ownerDocument.createElement('span');
  mark.className = 'unsaved-mark';
  mark.textContent = 'unsaved';
  mark.title = 'Changes not saved to a file (Ctrl+S saves)';
  mark.hidden = true;
  host.shell.fileName.after(mark);

  // The saved text as a document, so that the unsaved mark compares lines (and skips the ones both
  // share) instead of joining them on every keystroke and drag step: after opening or saving it is
  // the document itself.
  let saved: { text: string; doc: Text } | null = null;
  const savedDoc = (text: string, now: EditorState): Text => {
    if (saved?.text !== text) saved = { text, doc: docText(now) === text ? now.doc : Text.of(text.split('\n')) };
    return saved.doc;
  };
  const ctx: FilesContext = {
    host,
    notices,
    get held() {
      return heldOf(host.editor.state);
    },
    get doc() {
      return identityOf(host.editor.state);
    },
    editor: host.editor,
    model: () => studioOf(ctx.editor.state).doc.model,
    studio: () => studioOf(ctx.editor.state),
    text: () => docText(ctx.editor.state),
    dirty() {
      const e = host.editor;
      const saved = ctx.doc.lastSavedText;
      return saved === null ? e.state.doc.length > 0 : !e.state.doc.eq(savedDoc(saved, e.state));
    },
    displayName: () => displayName(ctx.doc),
    setHeld(next) {
      ctx.put({ held: next });
      ctx.changed();
    },
    put(next) {
      host.editor.dispatch({ effects: [...(next.doc ? [setIdentity.of(next.doc)] : []), ...(next.held ? [setHeld.of(next.held)] : [])] });
    },
    openDocument(raw, id, next) {
      const state = EditorState.create({ doc: raw, extensions: host.extensions() });
      const doc: DocIdentity = { fileName: id.fileName, handle: id.handle, lastSavedText: docText(state), lineEnding: lineEnding(raw) };
      ctx.installState(state, doc, next);
      const ui = host.ui;
      ui.set({ picked: defaultView(studioOf(state).doc.model), selectedPart: null, run: ui.get().playing ? { startedAt: performance.now(), startFrame: 1 } : null });
      host.fit();
      host.refresh();
    },
    installState(state, id, next) {
      ctx.editor.setState(state.update({ effects: [setIdentity.of(id), setHeld.of(next)] }).state);
      updateTitle();
      for (const l of studioListeners) l(ctx.studio());
      host.refresh();
      ctx.changed();
    },
    setIdentity(id) {
      ctx.put({ doc: id });
      updateTitle();
      ctx.changed();
    },
    changed() {
      for (const l of changeListeners) l();
    },
    updateTitle: () => updateTitle(),
    onStudio: (l) => void studioListeners.push(l),
    onChange: (l) => void changeListeners.push(l),
    extension: [documentState, EditorView.updateListener.of((u) => {
      const studioChanged = u.state.field(studioField) !== u.startState.field(studioField);
      if (studioChanged) for (const l of studioListeners) l(u.state.field(studioField));
      if (u.docChanged) {
        updateTitle();
        ctx.changed();
      }
    })],
  };

  let lastTitle = '';
  function updateTitle() {
    const dirty = ctx.dirty();
    const name = ctx.displayName();
    setProp(host.shell.fileName, 'textContent', name);
    setProp(host.shell.fileName, 'title', ctx.doc.handle ? `${name} (Save writes back to this file)` : name);
    setProp(mark, 'hidden', !dirty);
    const title = `${dirty ? '● ' : ''}${name} — ADL Studio`;
    if (title !== lastTitle) document.title = lastTitle = title;
  }
  return ctx;
}
