import { quoteUserText } from '../../math/user-text';
import { barError, characterNumber, describeCharAt, type BarRef } from './bar-ref';

/**
 * Chain notation: a guide bar's lapping movement per course, as warp knitters write it (warp-knit
 * paper §"Spatial Structure"; Spencer, Knitting Technology, 3rd ed., §23 "lapping diagrams and
 * chain notations"). `1-0/1-2//` reads: in course 1 the guide overlaps from needle space 1 to
 * needle space 0, underlaps to space 1, in course 2 overlaps from 1 to 2, then underlaps back to
 * the start of the repeat. "-" is an overlap, "/" an underlap, "//" ends the repeat.
 *
 * Accepted forms (all give the same movements):
 *   1-0/1-2//     1-0/1-2     1 - 0 / 1 - 2 //     1-0,1-2     1-0, 1-2     1-0 1-2
 * - Needle numbers are 0–99 (one or two digits, as on chain links and pattern discs; MAX_NEEDLE).
 * - Courses are separated by "/", "," or whitespace; one chain uses one separator throughout.
 *   A whitespace separator is unambiguous because a movement always has its "-": "1 - 0 1 - 2"
 *   is two courses, "1 0-1 2" is an error (digits are never joined across a space).
 * - "//" ends the repeat and is optional; nothing may follow it. A lone trailing "/" or "," is an
 *   error (a course is missing). Whitespace (spaces, tabs, newlines) may stand anywhere between
 *   tokens. The dash may also be typed as ‐ – — or − (pasted from a document).
 * - At most MAX_CHAIN_COURSES courses.
 * - Double needle bed (`cycles: 2`, a spec with "beds": 2): each course is a front-bed and a
 *   back-bed knitting cycle, written with four numbers `a-b-c-d` — the guide overlaps a-b on the
 *   front bed, then c-d on the back bed (c = d: it does not lap the back bed that course), as
 *   double-needle-bar raschel notation lists them. parseChain returns one movement per cycle:
 *   [a, b], [c, d], …
 *
 * Errors are SpecErrors at `bars[i].chain`, one sentence naming the bar and the 1-based
 * character position (issue 9 item 13).
 */

/** One course of a chain: the guide overlaps from needle space `a` to needle space `b` ("a-b"). */
export type Movement = readonly [a: number, b: number];

/** The largest needle (space) number a chain may use: two digits, 0–99. */
export const MAX_NEEDLE = 99;

/** The most courses one chain may list. */
export const MAX_CHAIN_COURSES = 256;

export interface ChainOptions {
  /** A tighter upper bound on needle numbers for this bar (the pattern range of its machine); default MAX_NEEDLE. */
  maxNeedle?: number;
  /** Knitting cycles per course: 1 (one needle bed, "a-b") or 2 (front and back bed, "a-b-c-d"). */
  cycles?: 1 | 2;
}

const DASHES = new Set(['-', '\u2010', '\u2013', '\u2014', '\u2212']);
const isDigit = (c: string): boolean => c >= '0' && c <= '9';
const isSpace = (c: string): boolean => /\s/.test(c);

type Separator = '/' | ',' | ' ';
const SEPARATOR_NAME: Record<Separator, string> = { '/': '"/"', ',': '","', ' ': 'spaces' };

/** Parse a bar's chain notation into its movements, one per course of the bar's repeat. */
export function parseChain(text: string, bar: BarRef, options: ChainOptions = {}): Movement[] {
  const cycles = options.cycles ?? 1;
  const limit = options.maxNeedle;
  const maxNeedle = limit !== undefined && Number.isInteger(limit) && limit >= 0 ? Math.min(MAX_NEEDLE, limit) : MAX_NEEDLE;
  let i = 0;
  const fail = (at: number, message: string): never => {
    throw barError(bar, 'chain', characterNumber(text, at), message);
  };
  const got = (at: number): string => describeCharAt(text, at, 'the end of the chain');
  const skipSpaces = (): boolean => {
    const from = i;
    while (i < text.length && isSpace(text[i])) i++;
    return i > from;
  };
  const needle = (after: string): number => {
    if (i >= text.length || !isDigit(text[i])) fail(i, `expected a needle number${after}, got ${got(i)}.`);
    const from = i;
    while (i < text.length && isDigit(text[i])) i++;
    const digits = text.slice(from, i);
    const n = digits.length <= 2 ? Number(digits) : Infinity;
    if (n > maxNeedle) {
      const shown = digits.length <= 6 ? digits : `${digits.slice(0, 5)}…`;
      fail(from, `needle ${shown} is outside the range 0–${maxNeedle}${maxNeedle === MAX_NEEDLE ? ' (two digits)' : ' of this bar'}.`);
    }
    return n;
  };

  skipSpaces();
  if (i >= text.length) fail(i, 'the chain is empty; write one movement per course, e.g. "1-0/1-2//".');
  const movements: Movement[] = [];
  let separator: Separator | null = null;
  let after = '';
  for (;;) {
    const start = i;
    const a = needle(after);
    skipSpaces();
    if (i >= text.length || !DASHES.has(text[i])) fail(i, `expected "-" after needle ${a}, got ${got(i)}.`);
    i++;
    skipSpaces();
    const b = needle(' after "-"');
    if (movements.length === MAX_CHAIN_COURSES * cycles) fail(start, `a chain may list at most ${MAX_CHAIN_COURSES} courses.`);
    movements.push([a, b]);
    const afterFront = i;
    skipSpaces();
    if (cycles === 2) {
      if (i >= text.length || !DASHES.has(text[i])) fail(i, `expected "-" and the back bed's lapping after ${quoteUserText(text.slice(start, afterFront), 12)} (on two needle beds a course is written a-b-c-d: front bed a-b, back bed c-d), got ${got(i)}.`);
      i++;
      skipSpaces();
      const c = needle(' for the back bed');
      skipSpaces();
      if (i >= text.length || !DASHES.has(text[i])) fail(i, `expected "-" after needle ${c}, got ${got(i)}.`);
      i++;
      skipSpaces();
      movements.push([c, needle(' after "-"')]);
    } else {
      if (i < text.length && DASHES.has(text[i])) {
        fail(i, `expected "/", "," or the end after ${quoteUserText(text.slice(start, afterFront), 12)}, got "-" (a course written a-b-c-d laps a back needle bed, and this fabric has one: set "beds": 2 for a double-bed fabric).`);
      }
      i = afterFront;
    }

    const moveEnd = i;
    const spaced = skipSpaces();
    if (i >= text.length) return movements;
    let next: Separator;
    if (text.startsWith('//', i)) {
      i += 2;
      skipSpaces();
      if (i < text.length) fail(i, `nothing may follow the repeat end "//", got ${got(i)}.`);
      return movements;
    } else if (text[i] === '/' || text[i] === ',') next = text[i] as Separator;
    else if (spaced && isDigit(text[i])) next = ' ';
    else return fail(i, `expected "/", "," or the end after ${quoteUserText(text.slice(start, moveEnd), 12)}, got ${got(i)}.`);

    if (separator !== null && next !== separator) {
      fail(next === ' ' ? moveEnd : i, `${next === ' ' ? 'a space' : SEPARATOR_NAME[next]} separates courses here but ${SEPARATOR_NAME[separator]} did before; use one separator.`);
    }
    separator = next;
    if (next !== ' ') {
      i++;
      skipSpaces();
      after = ` after ${SEPARATOR_NAME[next]}`;
    } else after = '';
  }
}

/** Movements back to notation in the canonical form `a-b/a-b//` (`a-b-c-d/…//` for two cycles; parseChain reads it back unchanged). */
export function formatChain(movements: readonly Movement[], cycles: 1 | 2 = 1): string {
  const links: string[] = [];
  for (let i = 0; i < movements.length; i += cycles) links.push(movements.slice(i, i + cycles).map(([a, b]) => `${a}-${b}`).join('-'));
  return links.join('/') + '//';
}
