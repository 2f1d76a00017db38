import { barError, characterNumber, describeCharAt, type BarRef } from './bar-ref';
import { combinedRepeat } from './repeat';
import { mod } from '../../math/modulo';

/**
 * Threading: which guides of a bar carry a yarn, as a repeat across the bar (issue 9 item 1).
 *
 *   "full"              every guide threaded (full set)
 *   "1 in 1 out"        N threaded then M empty, repeated ("2 in 2 out", "1 in 2 out", "1 in, 1 out";
 *                       case and spaces free; N 1–99, M 0–99)
 *   "|.|."  "1010"      an explicit repeat: | or 1 threaded, . or 0 empty; spaces ignored; one
 *                       alphabet per pattern (mixing "|" with "0" is rejected as a conflicting
 *                       threading); at least one threaded guide; at most MAX_THREADING_REPEAT marks
 *
 * Guides are counted from 0, left to right as the pattern is written, and the repeat is laid from
 * guide 0 on. Errors are SpecErrors at `bars[i].threading` with the character position.
 */
export interface Threading {
  /** One repeat: `pattern[g]` is true when guide g (mod the repeat) carries a yarn. */
  readonly pattern: readonly boolean[];
}

/** The longest threading repeat, in guides. */
export const MAX_THREADING_REPEAT = 100;

/** The most guides the threadings of all bars may repeat over together (their lcm). */
export const MAX_THREADING_LCM = 1000;

export const FULL_THREADING: Threading = { pattern: [true] };

const BARS = { on: '|', off: '.' } as const;
const DIGITS = { on: '1', off: '0' } as const;

/** Parse a bar's `threading` text. */
export function parseThreading(text: string, bar: BarRef): Threading {
  const fail = (at: number, message: string): never => {
    throw barError(bar, 'threading', characterNumber(text, at), message);
  };
  const trimmed = text.trim();
  if (trimmed.length === 0) fail(0, 'the threading is empty; write "full", "1 in 1 out" or a pattern such as "|.|.".');
  // Words ("full", "2 in 1 out") start with a letter or with a number and a word; the rest is a pattern.
  if (/^([a-z]|\d+\s*[a-z])/i.test(trimmed)) return parseWords(text, fail);
  return parsePattern(text, fail);
}

/** Is guide `guide` (0-based, any integer) threaded? */
export function isThreaded(threading: Threading, guide: number): boolean {
  return threading.pattern[mod(guide, threading.pattern.length)];
}

/** The repeat as an explicit `|` / `.` pattern. */
export function formatThreading(threading: Threading): string {
  return threading.pattern.map((on) => (on ? '|' : '.')).join('');
}

/** The guides over which all bars' threadings repeat together: the lcm of their lengths. */
export function threadingRepeat(threadings: readonly Threading[], path = 'bars'): number {
  return combinedRepeat(threadings.map((t) => t.pattern.length), MAX_THREADING_LCM, path, "the bars' threadings", 'guides');
}

type Fail = (at: number, message: string) => never;

function parsePattern(text: string, fail: Fail): Threading {
  const pattern: boolean[] = [];
  let alphabet: typeof BARS | typeof DIGITS | null = null;
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (/\s/.test(c)) continue;
    const style = c === BARS.on || c === BARS.off ? BARS : c === DIGITS.on || c === DIGITS.off ? DIGITS : null;
    if (style === null) {
      fail(i, `${describeCharAt(text, i, '')} is not a threading mark; use | or 1 for a threaded guide and . or 0 for an empty one.`);
    } else if (alphabet !== null && style !== alphabet) {
      fail(i, `"${c}" conflicts with the "${alphabet.on}${alphabet.off}" marks before it; write the pattern with | and . or with 1 and 0, not both.`);
    } else {
      alphabet = style;
      if (pattern.length === MAX_THREADING_REPEAT) fail(i, `a threading repeat may have at most ${MAX_THREADING_REPEAT} guides.`);
      pattern.push(c === style.on);
    }
  }
  if (!pattern.includes(true)) fail(0, 'the threading has no threaded guide, so the bar carries no yarn; mark at least one guide with | or 1.');
  return { pattern };
}

/** "full" or "N in M out". */
function parseWords(text: string, fail: Fail): Threading {
  if (/^\s*full\s*$/i.test(text)) return FULL_THREADING;
  let i = 0;
  const skipSpaces = (): void => {
    while (i < text.length && /\s/.test(text[i])) i++;
  };
  const got = (): string => describeCharAt(text, i, 'the end of the threading');
  const count = (what: string): number => {
    skipSpaces();
    const from = i;
    while (i < text.length && text[i] >= '0' && text[i] <= '9') i++;
    if (i === from) fail(i, `expected ${what}, got ${got()}; write "full", "1 in 1 out" or a pattern such as "|.|.".`);
    if (i - from > 2) fail(from, `${what} must be 0–99, got ${text.slice(from, Math.min(i, from + 6))}${i - from > 6 ? '…' : ''}.`);
    return Number(text.slice(from, i));
  };
  const word = (w: string, after: string): void => {
    skipSpaces();
    if (text.slice(i, i + w.length).toLowerCase() !== w) fail(i, `expected "${w}" after ${after}, got ${got()}.`);
    i += w.length;
  };
  skipSpaces();
  const start = i;
  const threaded = count('the number of threaded guides');
  word('in', String(threaded));
  skipSpaces();
  if (text[i] === ',') i++;
  const empty = count('the number of empty guides');
  word('out', String(empty));
  skipSpaces();
  if (i < text.length) fail(i, `nothing may follow "${threaded} in ${empty} out", got ${got()}.`);
  if (threaded === 0) fail(start, '"0 in" threads no guide, so the bar carries no yarn; thread at least one.');
  if (threaded + empty > MAX_THREADING_REPEAT) fail(start, `a threading repeat may have at most ${MAX_THREADING_REPEAT} guides, got ${threaded + empty}.`);
  return { pattern: [...Array<boolean>(threaded).fill(true), ...Array<boolean>(empty).fill(false)] };
}
