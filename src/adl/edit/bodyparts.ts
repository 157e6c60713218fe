import type { AdlDocument } from '../model/model.ts';
import { RESERVED_KEYS } from '../model/model.ts';
import type { TextChange } from './changes.ts';
import { lineEnding, lineStart } from './text.ts';

/** Width and height of a part image, keyed by joint name (upper case). */
export type ImageSizes = ReadonlyMap<string, { width: number; height: number }>;

/** A titled set of changes, offered as a quick fix. */
export interface QuickFix {
  title: string;
  changes: TextChange[];
}

/** The joints of the skeletons animations use (all skeletons if none is used), first listing first. */
function usedJoints(doc: AdlDocument): string[] {
  const skels = [...doc.model.skeletons.values()];
  const used = skels.filter((s) => s.used);
  const names: string[] = [];
  for (const s of used.length > 0 ? used : skels) {
    for (const j of s.joints) if (j.name !== 'ALL' && !names.includes(j.name)) names.push(j.name);
  }
  return names;
}

/** True when the file has no BODYPARTS in any spelling (an old-format file). */
function lacksBodyparts(doc: AdlDocument): boolean {
  return !doc.props.entries.some((e) => {
    const k = e.key.toUpperCase();
    return k === 'BODYPARTS' || k === '\ufeffBODYPARTS';
  });
}

/**
 * For old files without BODYPARTS: a BODYPARTS entry from the joints of the used skeletons, one
 * piece per joint with an image, anchored at the image centre. With no images known, a template
 * with every joint at 0,0, titled so nobody takes it for real anchors.
 */
export function bodypartsFixes(doc: AdlDocument, imageSizes?: ImageSizes): QuickFix[] {
  if (!lacksBodyparts(doc)) return [];
  const joints = usedJoints(doc);
  const withImages = joints.filter((j) => imageSizes?.has(j));
  const pieces = withImages.length > 0
    ? withImages.map((j) => {
        const { width, height } = imageSizes!.get(j)!;
        return `${j} ${Math.floor(width / 2)},${Math.floor(height / 2)}`;
      })
    : joints.map((j) => `${j} 0,0`);
  if (pieces.length === 0) return [];
  const title = withImages.length > 0
    ? `Add BODYPARTS for the ${withImages.length} joint${withImages.length === 1 ? '' : 's'} with images (anchors at the image centres)`
    : `Add a BODYPARTS template listing every joint at anchor 0,0 (no images found: set each anchor)`;
  const text = doc.text;
  const eol = lineEnding(text);
  // One piece per line, as the game's own files write BODYPARTS.
  const value = pieces.join(`;\\${eol}${' '.repeat('BODYPARTS='.length)}`);
  const header = doc.props.entries
    .filter((e) => (RESERVED_KEYS as readonly string[]).includes(e.key))
    .sort((a, b) => b.span.to - a.span.to)[0];
  const first = doc.props.entries[0];
  let change: TextChange;
  if (header) change = { from: header.span.to, to: header.span.to, insert: `${eol}BODYPARTS=${value}` };
  else if (first) {
    const at = lineStart(text, first.span.from);
    change = { from: at, to: at, insert: `BODYPARTS=${value}${eol}` };
  } else change = { from: text.length, to: text.length, insert: `BODYPARTS=${value}${eol}` };
  return [{ title, changes: [change] }];
}
