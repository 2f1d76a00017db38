import { hermitePoint } from '../../loops/hermite';
import type { KeyPoint, WeftTrajectory } from './segment-filling';
import type { WovenCells } from './woven-cells';
import { singleKeyStub, warpKeyArrays, weftKeyArrays, type WovenDims } from './woven-geometry';

/**
 * The points float-relaxation.ts checks for contacts: samples of every weft segment with an
 * auxiliary point at an end, and of a float's short run with one a key beyond (the Hermite tangents at
 * its ends look one key further: before, a run next to a moving dive kept its first shape in the
 * measure while the dive bent it), and of what stands still near them — the weft
 * segments between two crossings, a float's run at its level between its two dives (float-levels.ts
 * keeps those clear of each other: they only need to be seen by the moving ones), and the warps.
 * Samples lie SAMPLE_SPACING yarn diameters apart along the curve as laid out; how far along a
 * weft is measured on them (next to a short chord a long float starts slowly in u).
 */
export const SAMPLE_SPACING = 0.35;
/** a float's run up to this many threads long moves with the dives beside it. */
const SHORT_RUN = 2;
/** a warp's samples per pick. */
const WARP_SAMPLES = 8;

export interface MovingSamples {
  /** per sample: its weft (trajectory index), its segment's first key, and its place on the segment. */
  weft: Int32Array;
  key: Int32Array;
  u: Float64Array;
  /** how far along its weft, mm (as laid out: the moves are small). */
  along: Float64Array;
}

export interface FixedSamples {
  pos: Float64Array;
  radius: Float64Array;
  /** the weft a sample lies on (−1: a warp), how far along it, mm, and its segment's first key (−1: a warp). */
  weft: Int32Array;
  along: Float64Array;
  key: Int32Array;
}

/**
 * `reach`: how near a fixed sample must come to where a moving one may go (its key's bounds,
 * `maxMoveMm`) to be kept: the rest can never touch a moving sample.
 */
export function relaxationSamples(trajectories: readonly WeftTrajectory[], movable: readonly boolean[][], cells: WovenCells, dims: WovenDims, reach: number, maxMoveMm: number): { moving: MovingSamples; fixed: FixedSamples } {
  const moving = { weft: new Growable(Int32Array), key: new Growable(Int32Array), u: new Growable(Float64Array), along: new Growable(Float64Array), pos: new Growable(Float64Array) };
  const pending: Array<{ points: Float64Array; tangents: Float64Array; k: number; count: number; withEnd: boolean; arc: number; weft: number; radius: number }> = [];
  const at = new Float64Array(3);
  const prev = new Float64Array(3);
  trajectories.forEach((t, w) => {
    const r = dims.classHalfWidth[t.cls];
    const laid = weftKeyArrays(t.keys, dims, t.cls);
    if (t.keys.length === 1) {
      // a weft of one crossing is drawn as a stub along its end (woven-strands.ts)
      const [points, tangents] = singleKeyStub(laid.points, laid.tangents);
      pending.push({ points, tangents, k: 0, count: 4, withEnd: true, arc: 0, weft: w, radius: r });
      return;
    }
    const { points, tangents } = laid;
    // a segment moves with its two keys; a float's short run, with the keys beyond them too (the
    // tangents at its ends look one key further: a short run next to a dive bends as the dive moves;
    // a long one hardly does away from its ends, and would cost many samples)
    const run = (k: number): boolean => t.keys[k].back && t.keys[k + 1].back && chord(points, k) <= SHORT_RUN * Math.max(dims.sx, dims.sy);
    const moves = (k: number): boolean => movable[w][k] || movable[w][k + 1] || (run(k) && ((k > 0 && movable[w][k - 1]) || (k + 2 < t.keys.length && movable[w][k + 2])));
    let arc = 0;
    for (let k = 0; k + 1 < t.keys.length; k++) {
      // (between two crossings the curve is a gentle crimp wave: its chord will do)
      const length = moves(k) || t.keys[k].back ? curveLength(points, tangents, k) : chord(points, k);
      const count = Math.min(400, Math.max(4, Math.ceil(length / (SAMPLE_SPACING * 2 * r))));
      if (moves(k)) {
        // a segment's last sample is the next one's first: only the weft's last segment keeps it
        const end = k + 2 === t.keys.length ? count : count - 1;
        let along = arc;
        hermitePoint(points, tangents, k, 0, prev);
        for (let s = 0; s <= end; s++) {
          hermitePoint(points, tangents, k, s / count, at);
          along += Math.hypot(at[0] - prev[0], at[1] - prev[1], at[2] - prev[2]);
          prev.set(at);
          moving.weft.push(w);
          moving.key.push(k);
          moving.u.push(s / count);
          moving.along.push(along);
          moving.pos.push3(at[0], at[1], at[2]);
        }
      } else {
        pending.push({ points, tangents, k, count, withEnd: k + 2 === t.keys.length, arc, weft: w, radius: r });
      }
      arc += length;
    }
  });
  const near = new NearMask(moving.pos.view(), reach + maxMoveMm, dims);
  const fixed = { pos: new Growable(Float64Array), radius: new Growable(Float64Array), weft: new Growable(Int32Array), along: new Growable(Float64Array), key: new Growable(Int32Array) };
  const keep = (x: number, y: number, z: number, r: number, w: number, along: number, key: number): void => {
    if (!near.has(x, y)) return;
    fixed.pos.push3(x, y, z);
    fixed.radius.push(r);
    fixed.weft.push(w);
    fixed.along.push(along);
    fixed.key.push(key);
  };
  for (const p of pending) {
    // a segment whose Bézier hull (a Hermite segment lies in it) meets no cell near a moving sample keeps nothing
    if (!near.meetsHull(p.points, p.tangents, p.k)) continue;
    let along = p.arc;
    hermitePoint(p.points, p.tangents, p.k, 0, prev);
    for (let s = 0; s <= (p.withEnd ? p.count : p.count - 1); s++) {
      const u = s / p.count;
      hermitePoint(p.points, p.tangents, p.k, u, at);
      along += Math.hypot(at[0] - prev[0], at[1] - prev[1], at[2] - prev[2]);
      prev.set(at);
      keep(at[0], at[1], at[2], p.radius, p.weft, along, p.k);
    }
  }
  for (let e = 0; e < cells.ends; e++) {
    const arrays = warpKeyArrays(cells.interlacement, cells.classOf, cells.ends, e, 0, cells.picks, dims);
    const rw = dims.warpHalfWidth[e % dims.warpHalfWidth.length];
    for (let k = 0; k + 1 < cells.picks; k++) {
      // a pick of the warp far from every moving sample is passed over whole
      if (!near.has(e * dims.sx, k * dims.sy) && !near.has(e * dims.sx, (k + 1) * dims.sy)) continue;
      for (let s = 0; s < WARP_SAMPLES; s++) {
        hermitePoint(arrays.points, arrays.tangents, k, s / WARP_SAMPLES, at);
        keep(at[0], at[1], at[2], rw, -1, 0, -1);
      }
    }
  }
  return {
    moving: { weft: moving.weft.view(), key: moving.key.view(), u: moving.u.view(), along: moving.along.view() },
    fixed: { pos: fixed.pos.view(), radius: fixed.radius.view(), weft: fixed.weft.view(), along: fixed.along.view(), key: fixed.key.view() },
  };
}

/** A float point between its two dives: it lies at its level, off the cloth, with off-cloth neighbours both sides. */
export function atLevel(keys: readonly KeyPoint[], k: number): boolean {
  return keys[k].back && k > 0 && keys[k - 1].back && k + 1 < keys.length && keys[k + 1].back;
}

function chord(points: Float64Array, k: number): number {
  return Math.hypot(points[3 * k + 3] - points[3 * k], points[3 * k + 4] - points[3 * k + 1], points[3 * k + 5] - points[3 * k + 2]);
}

/** A Hermite segment's length, measured at 8 points. */
function curveLength(points: Float64Array, tangents: Float64Array, k: number): number {
  const a = new Float64Array(3);
  const b = new Float64Array(3);
  hermitePoint(points, tangents, k, 0, a);
  let length = 0;
  for (let s = 1; s <= 8; s++) {
    hermitePoint(points, tangents, k, s / 8, b);
    length += Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    a.set(b);
  }
  return length;
}

/** The cells of the cloth's plane within `distance` of a set of points (a grid, dilated). */
class NearMask {
  private readonly cell: number;
  private readonly x0: number;
  private readonly y0: number;
  private readonly nx: number;
  private readonly ny: number;
  private readonly grid: Uint8Array;

  constructor(points: Float64Array, distance: number, dims: WovenDims) {
    this.cell = distance;
    let [x0, x1, y0, y1] = [Infinity, -Infinity, Infinity, -Infinity];
    for (let i = 0; i < points.length; i += 3) {
      x0 = Math.min(x0, points[i]);
      x1 = Math.max(x1, points[i]);
      y0 = Math.min(y0, points[i + 1]);
      y1 = Math.max(y1, points[i + 1]);
    }
    if (!Number.isFinite(x0)) [x0, x1, y0, y1] = [0, dims.sx, 0, dims.sy];
    this.x0 = x0 - 2 * distance;
    this.y0 = y0 - 2 * distance;
    this.nx = Math.ceil((x1 - this.x0 + 2 * distance) / distance) + 1;
    this.ny = Math.ceil((y1 - this.y0 + 2 * distance) / distance) + 1;
    const marked = new Uint8Array(this.nx * this.ny);
    for (let i = 0; i < points.length; i += 3) marked[this.index(points[i], points[i + 1])] = 1;
    // dilated by one cell each way: a point within `distance` of a marked one lies in a neighbouring cell
    this.grid = new Uint8Array(this.nx * this.ny);
    for (let cy = 0; cy < this.ny; cy++) {
      for (let cx = 0; cx < this.nx; cx++) {
        if (!marked[cy * this.nx + cx]) continue;
        for (let b = Math.max(0, cy - 1); b <= Math.min(this.ny - 1, cy + 1); b++) for (let a = Math.max(0, cx - 1); a <= Math.min(this.nx - 1, cx + 1); a++) this.grid[b * this.nx + a] = 1;
      }
    }
  }

  /** Whether the plane box round Hermite segment k's Bézier control points (P0, P0 + T0/3, P1 − T1/3, P1) meets a near cell. */
  meetsHull(points: Float64Array, tangents: Float64Array, k: number): boolean {
    const b = Math.min(k + 1, points.length / 3 - 1);
    const [ax, ay, bx, by] = [points[3 * k], points[3 * k + 1], points[3 * b], points[3 * b + 1]];
    const [cx, cy, dx, dy] = [ax + tangents[3 * k] / 3, ay + tangents[3 * k + 1] / 3, bx - tangents[3 * b] / 3, by - tangents[3 * b + 1] / 3];
    const ix0 = Math.max(0, Math.floor((Math.min(ax, bx, cx, dx) - this.x0) / this.cell));
    const ix1 = Math.min(this.nx - 1, Math.floor((Math.max(ax, bx, cx, dx) - this.x0) / this.cell));
    const iy0 = Math.max(0, Math.floor((Math.min(ay, by, cy, dy) - this.y0) / this.cell));
    const iy1 = Math.min(this.ny - 1, Math.floor((Math.max(ay, by, cy, dy) - this.y0) / this.cell));
    for (let iy = iy0; iy <= iy1; iy++) for (let ix = ix0; ix <= ix1; ix++) if (this.grid[iy * this.nx + ix] === 1) return true;
    return false;
  }

  has(x: number, y: number): boolean {
    const cx = Math.floor((x - this.x0) / this.cell);
    const cy = Math.floor((y - this.y0) / this.cell);
    return cx >= 0 && cy >= 0 && cx < this.nx && cy < this.ny && this.grid[cy * this.nx + cx] === 1;
  }

  private index(x: number, y: number): number {
    return Math.floor((y - this.y0) / this.cell) * this.nx + Math.floor((x - this.x0) / this.cell);
  }
}

type TypedArrayOf<T> = T extends Float64ArrayConstructor ? Float64Array : Int32Array;

/** A typed array that grows as it is pushed to. */
class Growable<C extends Float64ArrayConstructor | Int32ArrayConstructor> {
  private data: TypedArrayOf<C>;
  private used = 0;

  constructor(private readonly type: C) {
    this.data = new type(1024) as TypedArrayOf<C>;
  }

  push(v: number): void {
    if (this.used === this.data.length) this.grow();
    this.data[this.used++] = v;
  }

  push3(x: number, y: number, z: number): void {
    if (this.used + 3 > this.data.length) this.grow();
    this.data[this.used++] = x;
    this.data[this.used++] = y;
    this.data[this.used++] = z;
  }

  private grow(): void {
    const grown = new this.type(2 * this.data.length + 3) as TypedArrayOf<C>;
    grown.set(this.data);
    this.data = grown;
  }

  view(): TypedArrayOf<C> {
    return this.data.subarray(0, this.used) as TypedArrayOf<C>;
  }
}
