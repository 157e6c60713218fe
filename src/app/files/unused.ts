// Unused images (issue 17.2) in the editor: matched again after every change of SPRITESHEET,
// EXTENSION or a part's name (typing, Rename joint, undo), and the list's actions: "Use for
// part …", "Add as a new part" (one undo step) and Remove.
import { isolateHistory } from '@codemirror/commands';
import { addPart } from '../../adl/index.ts';
import type { AdlModel } from '../../adl/index.ts';
import { PORTRAIT_PARTS } from '../../adl/index.ts';
import { expectedImage } from '../../io/match.ts';
import {
  assignUnused, defaultAnchor, matchKey, newPartName, rematch, removeUnused, renameNote, unusedItems, type ImagePool, type UnusedItem,
} from '../../io/unused.ts';
import { baseName } from '../../io/files.ts';
import type { FilesContext } from './context.ts';
import { ask } from './dialogs.ts';
import { withPortraitFiles } from './import.ts';

export interface UnusedImages {
  /** The list as it stands for the current text. */
  items(): UnusedItem[];
  useForPart(item: UnusedItem): Promise<void>;
  addAsPart(item: UnusedItem): void;
  remove(item: UnusedItem): void;
}

const poolOf = (ctx: FilesContext): ImagePool => ({ parts: ctx.held.parts, unused: ctx.held.unused ?? [] });

export function installUnused(ctx: FilesContext): UnusedImages {
  let lastKey = '';
  let lastHeld = ctx.held;
  let queued = false;

  /**
   * Whether anything could be listed or matched: kept images, or part images under a name the text
   * lacks. Checked first on every change, so typing in a huge file pays for nothing more.
   */
  function anyCandidates(): boolean {
    if ((ctx.held.unused ?? []).length > 0) return true;
    const model = ctx.model();
    return ctx.held.parts.files.some((f) => !model.partByName.has(f.part) && !(PORTRAIT_PARTS as readonly string[]).includes(f.part));
  }

  /** Matches the pool to the current text; the stage and the list follow at once. */
  function rematchNow() {
    if (!anyCandidates()) {
      lastKey = '';
      lastHeld = ctx.held;
      return;
    }
    const model = withPortraitFiles(ctx.model());
    const key = matchKey(model);
    if (key === lastKey && ctx.held === lastHeld) return;
    lastKey = key;
    const next = rematch(model, poolOf(ctx));
    if (next) ctx.setHeld({ ...ctx.held, parts: next.parts, unused: next.unused });
    lastHeld = ctx.held;
  }

  // Studio changes are reported during an editor update, which must not dispatch: right after it.
  ctx.onStudio(() => {
    if (queued) return;
    queued = true;
    queueMicrotask(() => {
      queued = false;
      rematchNow();
    });
  });

  const current = (item: UnusedItem): UnusedItem | undefined => unusedItems(withPortraitFiles(ctx.model()), poolOf(ctx)).find((i) => i.key === item.key);

  function partsOf(model: AdlModel) {
    const seen = new Set<string>();
    return model.parts.filter((p) => !seen.has(p.name) && seen.add(p.name));
  }

  return {
    items: () => (anyCandidates() ? unusedItems(withPortraitFiles(ctx.model()), poolOf(ctx)) : []),

    async useForPart(item) {
      const model = ctx.model();
      const parts = partsOf(model);
      const file = baseName(item.name);
      if (parts.length === 0) {
        ctx.notices.show({ kind: 'error', key: 'unused', title: `${file} cannot be used for a part`, lines: [{ text: 'The text has no BODYPARTS yet: "Add as a new part" adds one.' }] });
        return;
      }
      const held = ctx.held.parts;
      const part = await ask(`Use ${file} for which part?`,
        `The part shows ${file} at once, here in the editor. The game finds a part's image by its file name: where the part expects another name, the part's row says so, and you rename the file when you copy it to the game. An image of your own the part had stays under Unused images.`,
        parts.map((p) => {
          const expected = expectedImage(p).base;
          const has = held.states.get(p.name);
          return { label: p.name, value: p.name, detail: `the game opens ${expected}${has?.state === 'loaded' ? ` · now ${baseName(has.path)}` : ''}` };
        }));
      if (!part) return;
      const now = current(item);
      const target = ctx.model().partByName.get(part);
      if (!now || !target) return;
      const expected = expectedImage(target).base;
      ctx.setHeld({ ...ctx.held, ...assignUnused(poolOf(ctx), now, part, expected) });
      const note = renameNote(expected, now.name);
      ctx.notices.show({ kind: note ? 'warning' : 'ok', key: 'unused', title: `${part} now uses ${file}`, lines: note ? [{ path: file, text: note }] : [] });
    },

    addAsPart(item) {
      const doc = ctx.studio().doc;
      const name = newPartName(withPortraitFiles(doc.model), item.name);
      const r = addPart(doc, { name, ...defaultAnchor(item.image) });
      if (!r.ok) {
        ctx.notices.show({ kind: 'error', key: 'unused', title: `${baseName(item.name)} was not added as a part`, lines: [{ text: r.reason }] });
        return;
      }
      // One transaction, its own undo step.
      ctx.editor.dispatch({ changes: r.changes, userEvent: 'input.part.add', annotations: isolateHistory.of('full'), scrollIntoView: true });
      // Matched by name where the file is named as the game looks it up; else given to the part by hand.
      rematchNow();
      const now = current(item);
      const part = ctx.model().partByName.get(name);
      if (now && part && ctx.held.parts.states.get(name)?.state !== 'loaded') ctx.setHeld({ ...ctx.held, ...assignUnused(poolOf(ctx), now, name, expectedImage(part).base) });
      const state = ctx.held.parts.states.get(name);
      const note = state?.state === 'loaded' ? state.warning : undefined;
      ctx.notices.show({
        kind: note ? 'warning' : 'ok', key: 'unused', title: `Added ${name} for ${baseName(item.name)}`,
        lines: [{ text: `${name} is in BODYPARTS (anchor at the bottom centre of the image) and in every skeleton, right of the body; drag it into place. Undo takes it out again.` },
          ...(note ? [{ path: baseName(item.name), text: note }] : [])],
      });
    },

    remove(item) {
      const now = current(item);
      if (now) ctx.setHeld({ ...ctx.held, ...removeUnused(poolOf(ctx), now) });
    },
  };
}
