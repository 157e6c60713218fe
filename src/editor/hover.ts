// Hovering a joint name tells where that joint sits in the frame on stage right now.
import { hoverTooltip, type Tooltip } from '@codemirror/view';
import { layoutFrame, type AdlDocument, type View } from '../adl/index.ts';
import { entryAt, entryKind, pieceAt, piecesOf } from './entry-at.ts';
import { viewOfEntry } from './selection-sync.ts';
import { adlField } from './state.ts';

function viewName(view: View): string {
  return view.kind === 'animation' ? `${view.animation} frame ${view.frame}` : `the rest pose of ${view.skeleton}`;
}

/** The lines a joint tooltip shows, or null when pos is not on a joint name. */
export function jointInfo(doc: AdlDocument, pos: number, view: View | null): { from: number; to: number; lines: string[] } | null {
  const entry = entryAt(doc, pos);
  if (!entry || pos < entry.valueSpan.from) return null;
  const kind = entryKind(doc, entry);
  if (kind !== 'skeleton' && kind !== 'frame' && kind !== 'bodyparts') return null;
  const piece = pieceAt(piecesOf(doc, entry), pos);
  if (!piece || pos < piece.nameSpan.from || pos > piece.nameSpan.to || piece.name === '') return null;
  const name = kind === 'bodyparts' ? piece.name : piece.name.toUpperCase();
  if (name === 'ALL') return null;
  const { from, to } = piece.nameSpan;
  const lines: string[] = [];
  // A frame's line is about its own frame, whatever frame the stage shows.
  if (kind === 'frame') view = viewOfEntry(doc, entry) ?? view;
  const layout = view ? layoutFrame(doc.model, view) : null;
  const placed = layout?.joints.find((j) => j.joint === name);
  if (!view || !layout) {
    lines.push(`${name}: no frame on stage to measure it in.`);
  } else if (!placed) {
    const skel = view.kind === 'animation' ? doc.model.animations.get(view.animation)?.skeleton : view.skeleton;
    lines.push(`${name} is not a joint of ${skel ?? 'the skeleton'} used by ${viewName(view)}.`);
  } else {
    lines.push(`${name} in ${viewName(view)}:`);
    lines.push(`joint at ${placed.x},${placed.y} from the origin (y up)`);
    lines.push(`frame pixel column ${placed.col}, row ${placed.row} (from the top)`);
    if (placed.part) lines.push(`image top-left at ${placed.left},${placed.top}; anchor ${placed.part.anchorX},${placed.part.anchorY}`);
    else lines.push('no BODYPARTS image is drawn here');
  }
  return { from, to, lines };
}

/** A hover tooltip for joint names; `currentView` reports what the stage shows. */
export function jointHover(currentView: () => View | null) {
  return hoverTooltip((editor, pos): Tooltip | null => {
    const info = jointInfo(editor.state.field(adlField), pos, currentView());
    if (!info) return null;
    return {
      pos: info.from,
      end: info.to,
      above: true,
      create() {
        const dom = document.createElement('div');
        dom.className = 'cm-adl-hover';
        for (const [i, text] of info.lines.entries()) {
          const line = document.createElement('div');
          if (i === 0) line.className = 'cm-adl-hover-title';
          line.textContent = text;
          dom.append(line);
        }
        return { dom };
      },
    };
  }, { hoverTime: 250 });
}
