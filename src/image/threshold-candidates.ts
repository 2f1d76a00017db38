import type { CoreDiameter } from './core-diameter';
import { histogram256, otsuThreshold } from './otsu';
import type { Band } from './rotate-crop';

/**
 * Further thresholds for the automatic one (issue 11, item 4). Otsu parts yarn from background;
 * on a heavily fuzzy yarn over a light ground the halo next to the core passes it too, and the
 * core comes out too wide — or no solid core is found at all. The candidates above it: Otsu again
 * on the yarn's own scores (two-level Otsu: halo against core), and a ladder of LADDER steps up to
 * the top of the score range. Where no core shows at Otsu's T, the lowest candidate that finds one
 * is kept. Where Otsu's core is far wider than the rows that repeat with the twist (periodic-core.ts:
 * a halo as dense as the core passed T with it), the lowest candidate whose core is about as wide
 * as those rows is kept (`repeatMatch`); when none is, the verdict says so. (Without the repeat to
 * go by, no candidate tried — the steadiest core along the yarn, the highest T still finding one,
 * the flattest stretch of width against T — beat Otsu's on generated dense halos without failing
 * bouclé yarns.)
 */
const LADDER = 12;

/** Candidates above T, ascending: two-level Otsu and the ladder to the top of the score range. */
export function thresholdsAbove(band: Band, T: number): number[] {
  const upper = histogram256(band.score);
  for (let v = 0; v < Math.min(256, T + 1); v++) upper[v] = 0;
  const out = new Set<number>([otsuThreshold(upper).threshold]);
  const top = 254;
  for (let k = 1; k <= LADDER; k++) out.add(Math.round(T + ((top - T) * k) / LADDER));
  return [...out].filter((t) => t > T && t <= top).sort((a, b) => a - b);
}

/** The first candidate (ascending) at which a core is found, for an automatic threshold that found none. */
export function firstWithCore(candidates: readonly number[], measure: (t: number) => CoreDiameter | null): { threshold: number; core: CoreDiameter } | null {
  for (const t of candidates) {
    const core = measure(t);
    if (core) return { threshold: t, core };
  }
  return null;
}

/**
 * The repeating rows come out up to a fifth short of the core (periodic-core.ts): a core from
 * REPEAT_LOW to REPEAT_HIGH × their width is the core they belong to.
 */
const REPEAT_LOW = 0.9;
const REPEAT_HIGH = 1.25;

/** The first candidate (ascending) whose core is about as wide as the rows that repeat with the twist. */
export function repeatMatch(candidates: readonly number[], measure: (t: number) => CoreDiameter | null, repeatRows: number): { threshold: number; core: CoreDiameter } | null {
  for (const t of candidates) {
    const core = measure(t);
    if (core && core.diameterRows >= REPEAT_LOW * repeatRows && core.diameterRows <= REPEAT_HIGH * repeatRows) return { threshold: t, core };
  }
  return null;
}
