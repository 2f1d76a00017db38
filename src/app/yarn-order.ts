/**
 * A woven fabric's yarn order as the designer types it: a yarn letter per thread (end or pick),
 * repeated across the cloth, the way a weaver writes a warp colour order — "a a b", "a, b", or
 * with counts "4a 2b" (also "a*4", "a×4"). Letters are yarn positions (YarnListEditor: a, b,
 * c, …). A token that is not a letter, with or without a count, is passed on as written, so the
 * spec parser names it ("warp.yarns[2] "z?" is not a yarn id; …").
 */
import { YARN_LETTERS } from './yarn-letters';

/** One thread's yarn: a place in the yarn list, or a token as typed that is not a letter. */
export type OrderItem = number | string;

/** Threads one token may stand for (the spec's own limit on a yarn order is 10,000). */
const MAX_COUNT = 10_000;

function letterIndex(letter: string): number {
  return letter.length === 1 ? YARN_LETTERS.indexOf(letter) : -1;
}

/** Order text → one item per thread. */
export function parseOrder(text: string): OrderItem[] {
  const out: OrderItem[] = [];
  for (const token of text.split(/[\s,;]+/).filter((t) => t.length > 0)) {
    const m = /^(\d+)[*x×]?([a-z])$/.exec(token) ?? /^([a-z])[*x×](\d+)$/.exec(token);
    if (m) {
      const [count, letter] = /^\d/.test(m[1]) ? [Number(m[1]), m[2]] : [Number(m[2]), m[1]];
      const index = letterIndex(letter);
      if (index >= 0 && count >= 1) {
        for (let i = 0; i < Math.min(count, MAX_COUNT + 1 - out.length); i++) out.push(index);
        continue;
      }
    }
    const index = letterIndex(token);
    out.push(index >= 0 ? index : token);
    if (out.length > MAX_COUNT) break; // the parser names the overlong order
  }
  return out;
}

/** Yarn places → order text: single letters, a run of three or more as "3a" ("a a b b", "8a 8b"). */
export function formatOrder(items: readonly OrderItem[]): string {
  const parts: string[] = [];
  for (let i = 0; i < items.length; ) {
    let j = i + 1;
    while (j < items.length && items[j] === items[i]) j++;
    const item = items[i];
    const name = typeof item === 'number' ? YARN_LETTERS[item] ?? String(item) : item;
    if (typeof item === 'number' && j - i >= 3) parts.push(`${j - i}${name}`);
    else for (let k = i; k < j; k++) parts.push(name);
    i = j;
  }
  return parts.join(' ');
}

/** Order text in its canonical form (what a spec would show again), for comparing drafts. */
export function canonicalOrder(text: string): string {
  return formatOrder(parseOrder(text));
}

/** A spec's yarn ids → places in its yarn list (an id not in the list stays as it is). */
export function orderOfIds(ids: readonly string[], yarnIds: readonly string[]): OrderItem[] {
  return ids.map((id) => {
    const i = yarnIds.indexOf(id);
    return i >= 0 ? i : id;
  });
}

/** Places → the ids of `yarnIds` (a place past the list becomes its letter, which the parser names). */
export function idsOfOrder(items: readonly OrderItem[], yarnIds: readonly string[]): string[] {
  return items.map((item) => (typeof item === 'number' ? yarnIds[item] ?? YARN_LETTERS[item] ?? String(item) : item));
}

/** Yarn `removed` left the list: its threads take yarn a, later yarns move up one letter. */
export function orderAfterRemoval(items: readonly OrderItem[], removed: number): OrderItem[] {
  return items.map((item) => (typeof item !== 'number' ? item : item === removed ? 0 : item > removed ? item - 1 : item));
}

/** The shortest prefix whose repetition gives `items` (the order a weaver would write). */
export function shortestRepeat<T>(items: readonly T[]): T[] {
  for (let q = 1; q < items.length; q++) {
    let ok = true;
    for (let i = q; i < items.length && ok; i++) ok = items[i] === items[i - q];
    if (ok) return items.slice(0, q);
  }
  return items.slice();
}
