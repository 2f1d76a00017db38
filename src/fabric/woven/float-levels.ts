import type { WeftTrajectory } from './segment-filling';
import type { WovenDims } from './woven-geometry';

/**
 * Which float lies nearer the cloth where two floats pass behind the same place (segment-filling
 * paper, Fig. 8: the floats of a pattern's wefts lie at the back, over each other). A float dives
 * from beside its crossing, just behind the cloth, to its level one thread in, runs there, and
 * rises again (segment-filling.ts floatRoute). Where two floats' paths come within
 * OVERLAP × (r1 + r2) of each other on the cloth's plane:
 *  - a float whose run passes over the deeper half of another weft's float's dive, that one's run
 *    not over its own, lies behind that one's whole depth (whichever is longer: the run of the
 *    other would cross its level there); for two floats of one weft only when the other is much
 *    shorter (it floats over a few cells inside the long one's span);
 *  - otherwise, where a run passes over the other's dive or run, the two lie on different levels
 *    (the same weft's floats in neighbouring rows come that near where one arrives and the next
 *    leaves: making each the deeper would stack a cloth's rows a level a row);
 *  - a run passing over the half of a dive next to the cloth lies off the first level.
 * Levels, shortest float first: each on the shallowest level that keeps all that. The contact
 * relaxation parts what is left, near the dives.
 */
const OVERLAP = 1.05;
/** a float this much shorter than another, or more, nests in it. */
const NESTED = 0.5;

interface Float {
  weft: number;
  /** its first and last key (both off the cloth, next to a crossing); the keys between take its level. */
  from: number;
  to: number;
  /**
   * its keys' projection on the cloth, mm (x, y pairs); that of the keys between its first and
   * last (null when none); and its two dives', each in the half next to its end (still near the
   * cloth, from the crossing it leaves) and the half next to its level (a float with no keys
   * between is all near the cloth).
   */
  xy: Float64Array;
  inner: Float64Array | null;
  shallowDives: Float64Array[];
  deepDives: Float64Array[];
  length: number;
  radius: number;
}

export function assignFloatLevels(trajectories: readonly WeftTrajectory[], dims: WovenDims): void {
  const floats = backFloats(trajectories, dims).sort((a, b) => a.length - b.length || a.weft - b.weft || a.from - b.from);
  const deeperThan = floats.map(() => [] as number[]);
  const differ = floats.map(() => [] as number[]);
  const offCloth = new Uint8Array(floats.length);
  for (const [i, j] of nearPairs(floats, Math.max(dims.sx, dims.sy))) {
    const [a, b] = [floats[i], floats[j]];
    const near = (p: Float64Array | null, q: readonly Float64Array[]): boolean => p !== null && q.some((line) => polylineDistance(p, line) < OVERLAP * (a.radius + b.radius));
    // (i < j: b is the longer)
    const bOverA = near(b.inner, a.deepDives);
    const aOverB = near(a.inner, b.deepDives);
    const otherWeft = a.weft !== b.weft;
    if (bOverA && !aOverB && (otherWeft || a.length < NESTED * b.length)) deeperThan[j].push(i);
    else if (aOverB && !bOverA && otherWeft) deeperThan[i].push(j);
    else if (bOverA || aOverB || near(a.inner, b.inner ? [b.inner] : [])) {
      differ[i].push(j);
      differ[j].push(i);
    }
    // passing over the other's dive where it has only just left the cloth: off the first level will do
    if (near(a.inner, b.shallowDives)) offCloth[i] = 1;
    if (near(b.inner, a.shallowDives)) offCloth[j] = 1;
  }
  const level = new Int32Array(floats.length).fill(-1);
  let left = floats.length;
  while (left > 0) {
    let placed = 0;
    for (let i = 0; i < floats.length; i++) {
      if (level[i] >= 0 || deeperThan[i].some((j) => level[j] < 0)) continue;
      level[i] = levelFor(floats[i], deeperThan[i], differ[i], offCloth[i], level);
      placed++;
    }
    // a ring of floats each over the next's dive: the shortest unplaced one goes first
    if (placed === 0) {
      const i = level.indexOf(-1);
      level[i] = levelFor(floats[i], deeperThan[i], differ[i], offCloth[i], level);
      placed = 1;
    }
    left -= placed;
  }
  floats.forEach((f, i) => {
    const keys = trajectories[f.weft].keys;
    for (let k = f.from + 1; k < f.to; k++) keys[k].z = -(1 + level[i]);
  });
}

/** The shallowest level behind every placed float this one must pass behind, and on none of the placed ones it must differ from (a float with no key between its ends stays at the cloth). */
function levelFor(f: Float, deeperThan: readonly number[], differ: readonly number[], offCloth: number, level: Int32Array): number {
  if (!f.inner) return 0;
  let l = offCloth;
  for (const j of deeperThan) if (level[j] >= 0) l = Math.max(l, level[j] + 1);
  const taken = new Set(differ.filter((j) => level[j] >= 0).map((j) => level[j]));
  while (taken.has(l)) l++;
  return l;
}

/** Pairs of floats (i < j) whose paths pass through neighbouring cells of a grid. */
function nearPairs(floats: readonly Float[], cell: number): Array<[number, number]> {
  const grid = new Map<number, number[]>();
  const cellsOf = floats.map((f) => coveredCells(f.xy, cell));
  cellsOf.forEach((cells, i) => {
    for (const k of cells) {
      const list = grid.get(k);
      if (list) list.push(i);
      else grid.set(k, [i]);
    }
  });
  const out: Array<[number, number]> = [];
  const met = new Set<number>();
  cellsOf.forEach((cells, i) => {
    met.clear();
    // (neighbouring cells: keys one apart in y, 100,003 apart in x)
    for (const k of cells) for (let a = -1; a <= 1; a++) for (let b = -1; b <= 1; b++) for (const j of grid.get(k + a * 100_003 + b) ?? []) if (j > i) met.add(j);
    for (const j of met) out.push([i, j]);
  });
  return out;
}

/** Every run of keys behind the cloth between two crossings (carries in front of it excepted). */
function backFloats(trajectories: readonly WeftTrajectory[], dims: WovenDims): Float[] {
  const out: Float[] = [];
  trajectories.forEach((t, weft) => {
    const keys = t.keys;
    for (let k = 0; k < keys.length; k++) {
      if (!keys[k].back || keys[k].z > 0) continue;
      let to = k;
      while (to + 1 < keys.length && keys[to + 1].back) to++;
      const xy = new Float64Array(2 * (to - k + 1));
      let length = 0;
      for (let i = k; i <= to; i++) {
        xy[2 * (i - k)] = keys[i].x * dims.sx;
        xy[2 * (i - k) + 1] = keys[i].y * dims.sy;
        if (i > k) length += Math.hypot(xy[2 * (i - k)] - xy[2 * (i - k) - 2], xy[2 * (i - k) + 1] - xy[2 * (i - k) - 1]);
      }
      const inner = to - k > 1 ? xy.slice(2, xy.length - 2) : null;
      const n = xy.length;
      const mid = (p: number, q: number): [number, number] => [(xy[p] + xy[q]) / 2, (xy[p + 1] + xy[q + 1]) / 2];
      const [m1, m2] = [mid(0, 2), mid(n - 4, n - 2)];
      // a dive starts where the weft leaves its crossing, not at its first key behind the cloth: a
      // run passing over that first stretch passes the weft still near the cloth
      const onCloth = (i: number): number[] => (i >= 0 && i < keys.length ? [keys[i].x * dims.sx, keys[i].y * dims.sy] : []);
      const [before, after] = [onCloth(k - 1), onCloth(to + 1)];
      const shallowDives = inner ? [Float64Array.of(...before, xy[0], xy[1], ...m1), Float64Array.of(...m2, xy[n - 2], xy[n - 1], ...after)] : [Float64Array.of(...before, ...xy, ...after)];
      const deepDives = inner ? [Float64Array.of(...m1, xy[2], xy[3]), Float64Array.of(xy[n - 4], xy[n - 3], ...m2)] : [];
      out.push({ weft, from: k, to, xy, inner, shallowDives, deepDives, length, radius: dims.classHalfWidth[t.cls] });
      k = to;
    }
  });
  return out;
}

/** The grid cells a polyline passes through (sampled at half a cell), as cellKey numbers. */
function coveredCells(xy: Float64Array, cell: number): number[] {
  const out = new Set<number>();
  const add = (x: number, y: number): void => void out.add(cellKey(Math.floor(x / cell), Math.floor(y / cell)));
  add(xy[0], xy[1]);
  for (let i = 2; i < xy.length; i += 2) {
    const steps = Math.ceil(Math.hypot(xy[i] - xy[i - 2], xy[i + 1] - xy[i - 1]) / (cell / 2));
    for (let s = 1; s <= steps; s++) add(xy[i - 2] + ((xy[i] - xy[i - 2]) * s) / steps, xy[i - 1] + ((xy[i + 1] - xy[i - 1]) * s) / steps);
  }
  return [...out];
}

/** A grid cell as one number (cells within ±50,000 of the origin). */
function cellKey(cx: number, cy: number): number {
  return (cx + 50_000) * 100_003 + (cy + 50_000);
}

/** The least distance between two polylines in the plane (0 where they cross); a polyline of one point is that point. */
export function polylineDistance(a: Float64Array, b: Float64Array): number {
  let best = Infinity;
  const last = (p: Float64Array): number => Math.max(2, p.length - 2);
  for (let i = 0; i < last(a); i += 2) {
    const i1 = Math.min(i + 2, a.length - 2);
    for (let j = 0; j < last(b); j += 2) {
      const j1 = Math.min(j + 2, b.length - 2);
      best = Math.min(best, segmentDistance(a[i], a[i + 1], a[i1], a[i1 + 1], b[j], b[j + 1], b[j1], b[j1 + 1]));
    }
  }
  return best;
}

function segmentDistance(ax: number, ay: number, bx: number, by: number, cx: number, cy: number, dx: number, dy: number): number {
  const cross = (px: number, py: number, qx: number, qy: number, rx: number, ry: number): number => (qx - px) * (ry - py) - (qy - py) * (rx - px);
  const d1 = cross(ax, ay, bx, by, cx, cy);
  const d2 = cross(ax, ay, bx, by, dx, dy);
  const d3 = cross(cx, cy, dx, dy, ax, ay);
  const d4 = cross(cx, cy, dx, dy, bx, by);
  if (d1 * d2 < 0 && d3 * d4 < 0) return 0;
  return Math.min(pointSegment(ax, ay, cx, cy, dx, dy), pointSegment(bx, by, cx, cy, dx, dy), pointSegment(cx, cy, ax, ay, bx, by), pointSegment(dx, dy, ax, ay, bx, by));
}

function pointSegment(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const vx = bx - ax;
  const vy = by - ay;
  const l2 = vx * vx + vy * vy;
  const t = l2 > 0 ? Math.max(0, Math.min(1, ((px - ax) * vx + (py - ay) * vy) / l2)) : 0;
  return Math.hypot(px - ax - t * vx, py - ay - t * vy);
}
