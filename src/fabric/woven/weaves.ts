import { gcd } from '../period/minimal-period';

/**
 * The weave model of the segment-filling paper (Fig. 3, Fig. 5): an interlacement matrix per pick
 * and end, the weft on top 1, under −1, absent 0 ("Δ is 1, o is −1, blank 0"). Stored as an
 * Int8Array, `cells[p · ends + e]`, pick 0 the first pick woven (the bottom of the cloth), end 0
 * the leftmost. Built-in weaves follow the weaver's convention of naming what the warp does:
 * twill 2/1 is warp over two picks and under one, a satin's warp floats and a sateen's weft does.
 */
export interface Weave {
  ends: number;
  picks: number;
  cells: Int8Array;
}

/** Weft over (1), under (−1), absent (0): the spec's matrix rows write them "+", "-" and ".". */
export const OVER = 1;
export const UNDER = -1;
const SYMBOL: Record<string, number> = { '+': OVER, '-': UNDER, '.': 0 };

/** The largest repeat a built-in weave or a matrix may have, ends or picks. */
export const MAX_WEAVE_REPEAT = 64;

/** A weave from a function of (end, pick) that says whether the warp is up (weft under). */
function fromWarpUp(ends: number, picks: number, warpUp: (e: number, p: number) => boolean): Weave {
  const cells = new Int8Array(ends * picks);
  for (let p = 0; p < picks; p++) for (let e = 0; e < ends; e++) cells[p * ends + e] = warpUp(e, p) ? UNDER : OVER;
  return { ends, picks, cells };
}

export function plain(): Weave {
  return fromWarpUp(2, 2, (e, p) => (e + p) % 2 === 0);
}

/** Twill `up`/`down` (warp over `up` picks, under `down`), Z (the diagonal rising to the right) or S. */
export function twill(up: number, down: number, direction: 'Z' | 'S'): Weave {
  const n = up + down;
  const s = direction === 'Z' ? 1 : -1;
  return fromWarpUp(n, n, (e, p) => ((((p - s * e) % n) + n) % n) < up);
}

/**
 * Satin of `n` ends with move `step` (the counter): each pick the single interlacing moves `step`
 * ends on, so that no two interlacings touch (1 < step < n − 1, coprime with n). `warpFaced`:
 * the warp floats on the face (a satin), else the weft does (a sateen).
 */
export function satin(n: number, step: number, warpFaced: boolean): Weave {
  return fromWarpUp(n, n, (e, p) => ((e - p * step) % n + n) % n === 0 ? !warpFaced : warpFaced);
}

/** The smallest valid satin move for n ends, or null when n has none (n < 5, or n = 6). */
export function satinStep(n: number): number | null {
  for (let s = 2; s < n - 1; s++) if (gcd(n, s) === 1) return s;
  return null;
}

/** Basket (hopsack) n: plain weave with n ends and n picks working together. */
export function basket(n: number): Weave {
  return fromWarpUp(2 * n, 2 * n, (e, p) => (Math.floor(e / n) + Math.floor(p / n)) % 2 === 0);
}

/** Warp rib n: the warp over n picks and under n (ribs across the cloth); weft rib: ends work in groups of n. */
export function warpRib(n: number): Weave {
  return fromWarpUp(2, 2 * n, (e, p) => (e + Math.floor(p / n)) % 2 === 0);
}

export function weftRib(n: number): Weave {
  return fromWarpUp(2 * n, 2, (e, p) => (Math.floor(e / n) + p) % 2 === 0);
}

/**
 * A built-in weave by name: "plain", "twill 2/2" (Z) or "twill 3/1 S", "satin 5" or "satin 8/3",
 * "sateen 5", "basket 2", "warp rib 2", "weft rib 3". Returns the weave, or a sentence saying
 * what is wrong with the name.
 */
export function namedWeave(name: string): Weave | string {
  const t = name.trim().toLowerCase().replace(/\s+/g, ' ');
  if (t === 'plain') return plain();
  let m = /^twill (\d+)\/(\d+)(?: ([zs]))?$/.exec(t);
  if (m) {
    const up = Number(m[1]);
    const down = Number(m[2]);
    if (up < 1 || down < 1 || up + down > MAX_WEAVE_REPEAT) return `a twill's "up/down" must be whole numbers ≥ 1 adding up to at most ${MAX_WEAVE_REPEAT}, like "twill 2/1"`;
    if (up + down < 3) return 'a twill needs at least 3 ends in its repeat ("twill 1/1" is plain weave: write "plain")';
    return twill(up, down, m[3] === 's' ? 'S' : 'Z');
  }
  m = /^(satin|sateen) (\d+)(?:\/(\d+))?$/.exec(t);
  if (m) {
    const n = Number(m[2]);
    if (n < 5 || n > MAX_WEAVE_REPEAT) return `a ${m[1]} has 5–${MAX_WEAVE_REPEAT} ends, like "${m[1]} 5" or "${m[1]} 8/3"`;
    const step = m[3] === undefined ? satinStep(n) : Number(m[3]);
    if (step === null) return `a ${n}-end ${m[1]} has no move that keeps its interlacings apart (6 never does); use 5, 7 or 8 ends`;
    if (step < 2 || step > n - 2 || gcd(n, step) !== 1) return `a ${n}-end ${m[1]}'s move must be 2–${n - 2} with no common factor with ${n}, got ${step}`;
    return satin(n, step, m[1] === 'satin');
  }
  m = /^(basket|warp rib|weft rib) (\d+)$/.exec(t);
  if (m) {
    const n = Number(m[2]);
    if (n < 2 || 2 * n > MAX_WEAVE_REPEAT) return `a ${m[1]} works 2–${MAX_WEAVE_REPEAT / 2} threads together, like "${m[1]} 2"`;
    return m[1] === 'basket' ? basket(n) : m[1] === 'warp rib' ? warpRib(n) : weftRib(n);
  }
  return 'a weave is one of "plain", "twill 2/1" (or 2/2, 3/1 …, S or Z), "satin 5" (or "satin 8/3"), "sateen 5", "basket 2", "warp rib 2", "weft rib 2", or { "rows": [...] }';
}

/**
 * A weave from matrix rows as drawn (the top row is the last pick): strings over "+", "-", "."
 * or arrays of 1, −1, 0. Returns the weave or a sentence naming the row and column at fault.
 */
export function weaveFromRows(rows: ReadonlyArray<string | readonly number[]>): Weave | string {
  const picks = rows.length;
  if (picks === 0) return 'the matrix has no rows';
  const width = (r: string | readonly number[]): number => r.length;
  const ends = width(rows[0]);
  if (ends === 0) return 'row 1 is empty';
  const cells = new Int8Array(ends * picks);
  for (let i = 0; i < picks; i++) {
    const row = rows[i];
    if (width(row) !== ends) return `row ${i + 1} has ${width(row)} cells, row 1 has ${ends}; every row must be as wide`;
    const p = picks - 1 - i;
    for (let e = 0; e < ends; e++) {
      const raw = row[e];
      const v = typeof raw === 'string' ? SYMBOL[raw] : raw === 1 || raw === -1 || raw === 0 ? raw : undefined;
      if (v === undefined) return `row ${i + 1}, column ${e + 1} is ${JSON.stringify(raw)}; cells are "+" (weft over, 1), "-" (weft under, −1) or "." (absent, 0)`;
      cells[p * ends + e] = v;
    }
  }
  return { ends, picks, cells };
}

/** The weave's rows as the spec writes them (top row = last pick first). */
export function weaveRows(w: Weave): string[] {
  const rows: string[] = [];
  for (let p = w.picks - 1; p >= 0; p--) {
    let s = '';
    for (let e = 0; e < w.ends; e++) {
      const v = w.cells[p * w.ends + e];
      s += v === OVER ? '+' : v === UNDER ? '-' : '.';
    }
    rows.push(s);
  }
  return rows;
}

/** The cell at (end, pick) of the weave repeated from the bottom-left corner. */
export function weaveAt(w: Weave, end: number, pick: number): number {
  return w.cells[(pick % w.picks) * w.ends + (end % w.ends)];
}
