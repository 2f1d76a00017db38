import type { Period } from './minimal-period';

/**
 * How a fabric is cut for minimal-period replication (§5.3, Table 1 of the fuzzy-yarn paper).
 *
 * A loop's shape depends on its neighbourhood only: the stitches beside it (shared sinkers,
 * cable groups), the loops it is drawn through and that draw through it, a loop held over tucks
 * and misses, and the fabric's edges. So along each axis the fabric splits into a border strip
 * `low` loops wide, `repeats` tiles of the tile size, and a border strip `high` wide, both strips
 * at least `margin` wide: every loop inside a tile is then as far from an edge as its shape can
 * see, and all tiles are the same up to a translation. Building the small "proxy" fabric
 * low + tile + high on each axis, loop by loop, gives all nine pieces (corners, edge strips, the
 * tile) exactly as they are in the whole fabric: the proxy has the same edges at the same distance,
 * and the same chart phase everywhere since the tile is a multiple of the period. The period
 * (minimal-period.ts) and the margins come from the family: how far a loop's shape can see is
 * the family's knowledge (weft-knit/context-margins.ts).
 */
export interface AxisSplit {
  low: number;
  tile: number;
  repeats: number;
  high: number;
}

export interface TilePlan {
  period: Period;
  wales: AxisSplit;
  courses: AxisSplit;
}

/**
 * Tiles are grown to at least this many loops a side (fewer instances, and a tile's arc holds
 * enough texture repeats that rounding them to a whole number hardly stretches the texture)…
 */
export const TILE_MIN = 6;
/** …and at most this many (or one period), choosing the size that leaves the smallest proxy. */
export const TILE_MAX = 16;

function splitAxis(size: number, period: number, margin: number): AxisSplit | null {
  const room = size - 2 * margin;
  // Multiples of the period from TILE_MIN to TILE_MAX loops (the period alone when it is larger):
  // the one whose tile + remainder — the proxy beyond its two margins — is smallest, the larger
  // tile on a tie. No smaller tile: its arc would hold too few texture repeats to round them to a
  // whole number without visibly stretching the texture (and a fabric that small has no need).
  const kMin = Math.max(1, Math.ceil(TILE_MIN / period));
  const kMax = Math.max(kMin, Math.floor(TILE_MAX / period));
  let best = 0;
  let bestCost = Infinity;
  for (let k = kMin; k <= kMax && period * k <= room; k++) {
    const tile = period * k;
    const cost = tile + (room % tile);
    if (cost <= bestCost) {
      best = tile;
      bestCost = cost;
    }
  }
  if (best === 0) return null;
  const repeats = Math.floor(room / best);
  return { low: margin, tile: best, repeats, high: size - margin - repeats * best };
}

/** The plan for a fabric of wales × courses, or null when no tile fits between the borders. */
export function planTiles(wales: number, courses: number, period: Period | null, margins: { wales: number; courses: number } | null): TilePlan | null {
  if (!period || !margins) return null;
  const w = splitAxis(wales, period.wales, margins.wales);
  const c = splitAxis(courses, period.courses, margins.courses);
  if (!w || !c) return null;
  return { period, wales: w, courses: c };
}

/** Loops of the proxy fabric (low + tile + high on each axis). */
export function proxySize(plan: TilePlan): { wales: number; courses: number } {
  return { wales: plan.wales.low + plan.wales.tile + plan.wales.high, courses: plan.courses.low + plan.courses.tile + plan.courses.high };
}

/**
 * An axis of a replicated build in three bands of the proxy: the low border drawn once, the tile
 * drawn at every repeat, the high border drawn once after the last repeat (steps in grid units).
 */
export function axisBands(axis: AxisSplit): Array<{ from: number; to: number; steps: number[] }> {
  const tileEnd = axis.low + axis.tile;
  return [
    { from: 0, to: axis.low, steps: [0] },
    { from: axis.low, to: tileEnd, steps: Array.from({ length: axis.repeats }, (_, j) => j * axis.tile) },
    { from: tileEnd, to: tileEnd + axis.high, steps: [(axis.repeats - 1) * axis.tile] },
  ].filter((b) => b.to > b.from);
}
