import type { Reporter } from './diagnostics.ts';
import type { Piece } from '../text/pieces.ts';
import type { Span } from '../text/span.ts';

/**
 * Checks that a piece is `NAME x,y` as the engine demands in BODYPARTS, skeletons and frames,
 * and explains the usual slips precisely. Returns true when the engine accepts the piece.
 * `label` names the place for messages, e.g. "BODYPARTS" or "frame ANIM_RUN_2"; it is a function
 * because valid pieces, by far the most common, never need it.
 */
export function checkVectorPiece(p: Piece, isLast: boolean, label: string | (() => string), sink: Reporter): boolean {
  if (p.kind === 'ivec2') {
    if (Number.isNaN(p.x) || Number.isNaN(p.y)) {
      const bad = Number.isNaN(p.x) ? p.xSpan : p.ySpan;
      sink.add('number-out-of-range', bad ?? p.span,
        `The number is too large: the game reads whole numbers only from -2147483648 to 2147483647 and fails to load this file.`);
      return false;
    }
    if (/\s/.test(p.name)) {
      sink.add('name-whitespace', p.nameSpan,
        `"${printable(p.name)}" contains a tab or other blank, which the game keeps as part of the name, so it never matches. Remove it.`);
    }
    if (p.restSpan) {
      sink.add('piece-extra-text', p.restSpan,
        `The game ignores this text after "${p.name} ${p.input}". Remove it, or put it in a comment line.`);
    }
    return true;
  }
  const what = typeof label === 'string' ? label : label();
  if (p.text === '') {
    if (isLast && p.from === 0) {
      sink.add('empty-piece', p.mark, `${what} is empty: the game fails to load this file. Give it at least one NAME x,y.`);
      return false;
    }
    const where = isLast ? 'a trailing ";"' : p.from === 0 ? 'a ";" at the start' : 'two ";" in a row';
    sink.add('empty-piece', p.mark,
      `Empty piece in ${what} from ${where}: the game fails to load this file. Remove the extra ";".`);
    return false;
  }
  if (p.name === '' && p.input !== null) {
    const to = p.inputSpan ? p.inputSpan.from : p.span.to;
    sink.add('space-after-semicolon', { from: p.span.from, to },
      `A space after ";" in ${what}: the game then reads "${p.input}" as a number and fails to load this file. ` +
      'Remove the space (to break a long line, end it with "\\" instead).');
    return false;
  }
  const tab = p.text.indexOf('\t');
  if (tab >= 0) {
    sink.add('tab-in-piece', p.span,
      `A tab in "${printable(p.text)}": the game only accepts spaces between a name and its x,y and fails to load this file. Use a space.`);
    return false;
  }
  if (p.input !== null) {
    const after = p.text.slice(p.name.length).replace(/ +/g, '');
    if (/^-?[0-9]+,-?[0-9]+$/.test(after)) {
      const span: Span = { from: p.inputSpan?.from ?? p.span.from, to: p.span.to };
      sink.add('space-in-vector', span,
        `Spaces inside "${p.text.slice(p.name.length).trim()}": write it as ${after} with no space, or the game fails to load this file.`);
      return false;
    }
  }
  const got = p.input === null ? 'no position' : `"${p.input}"`;
  sink.add('vector-expected', p.input === null ? p.span : (p.inputSpan ?? p.span),
    `"${p.name}" in ${what} needs a position x,y (two whole numbers with a comma, such as 0,12) but has ${got}: the game fails to load this file.`);
  return false;
}

/** Shows control characters and invisible marks in messages. */
export function printable(s: string): string {
  // eslint-disable-next-line no-control-regex -- showing control characters is the point
  return s.replace(/\t/g, '\\t').replace(/[\u0000-\u001f\u007f\ufeff]/g, (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`);
}
