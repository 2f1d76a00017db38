import type { WovenCells } from './woven-cells';

/**
 * Weft trajectories of the segment-filling paper (Methods, Fig. 6–8): each weft weaves its own
 * cells row by row — a loom inserts pick after pick — and between rows turns back at a region
 * edge or floats across the back to the next cell it weaves. Its key points
 * Weft = [P1(X, Y, Z), …, N(…), Q(…), …] are recorded in order, X the end, Y the pick, Z the
 * interlacement (1 weft over, −1 under) of its cell.
 */
export type KeyKind = 'crossing' | 'return' | 'float';

export interface KeyPoint {
  kind: KeyKind;
  /** end (fractional for auxiliary points). */
  x: number;
  /** pick (fractional for auxiliary points). */
  y: number;
  /** −1…1: the side of the cloth (crossings ±1); a float lies behind the cloth (`back`). */
  z: number;
  back: boolean;
  /** crossings: the travel direction in the row (+1 rightward, −1 leftward); auxiliary points: the side they turn out to. */
  dir: number;
}

export interface WeftTrajectory {
  /** the weft class (cells.classOf) it weaves. */
  cls: number;
  keys: KeyPoint[];
}

/** One row's run of a class's cells, ends from..to inclusive. */
export interface Segment {
  pick: number;
  from: number;
  to: number;
}

/**
 * Eq. 1: the next row's start Q, its left end Qm or its right end Qn, from the previous row's last
 * point P: Qm when P is left of the row or nearer Qm (a tie goes to Qm), Qn otherwise.
 */
export function nextRowStart(xP: number, xQm: number, xQn: number): 'Qm' | 'Qn' {
  if (xP <= xQm) return 'Qm';
  if (xP >= xQn) return 'Qn';
  return (xP - xQm) ** 2 - (xP - xQn) ** 2 <= 0 ? 'Qm' : 'Qn';
}

/**
 * Eq. 2: the auxiliary point N between P and Q, in the middle of them in X and Y. The paper's
 * Z_N reads ±(Y_P + Y_Q)/2, a misprint for Z (a height cannot come from pick numbers): N lies
 * halfway between P and Q when they are on opposite sides (Z_P·Z_Q < 0, the yarn passes the
 * cloth there), and on the other side when they are on the same one (−(Z_P + Z_Q)/2), so the
 * yarn goes round the edge thread instead of through it.
 */
export function auxiliaryPoint(P: { x: number; y: number; z: number }, Q: { x: number; y: number; z: number }): { x: number; y: number; z: number } {
  const z = P.z * Q.z < 0 ? (P.z + Q.z) / 2 : -(P.z + Q.z) / 2;
  return { x: (P.x + Q.x) / 2, y: (P.y + Q.y) / 2, z };
}

/** The segments of class `cls` in row `pick`, left to right. */
export function rowSegments(cells: WovenCells, cls: number, pick: number): Segment[] {
  const out: Segment[] = [];
  const base = pick * cells.ends;
  let from = -1;
  for (let e = 0; e <= cells.ends; e++) {
    const mine = e < cells.ends && cells.classOf[base + e] === cls;
    if (mine && from < 0) from = e;
    if (!mine && from >= 0) {
      out.push({ pick, from, to: e - 1 });
      from = -1;
    }
  }
  return out;
}

/**
 * Where a return's auxiliary point lies outside the edge end, in ends: the yarn must clear the
 * edge warp (its centre r_warp + r_weft from the warp's) — Eq. 2's X midpoint would put it inside
 * the edge end. Set by the geometry (woven-geometry.ts).
 */
export interface TrajectoryOptions {
  turnOut: number;
}

/** Every class's weft, in class order (one weft per class: each region woven by one continuous yarn). */
export function weftTrajectories(cells: WovenCells, options: TrajectoryOptions): WeftTrajectory[] {
  const out: WeftTrajectory[] = [];
  for (let cls = 0; cls < cells.classes; cls++) {
    const keys = classTrajectory(cells, cls, options);
    if (keys.length > 0) out.push({ cls, keys });
  }
  return out;
}

function classTrajectory(cells: WovenCells, cls: number, options: TrajectoryOptions): KeyPoint[] {
  const keys: KeyPoint[] = [];
  const z = (e: number, p: number): number => cells.interlacement[p * cells.ends + e];
  let last: KeyPoint | null = null;
  for (let p = 0; p < cells.picks; p++) {
    const segs = rowSegments(cells, cls, p);
    if (segs.length === 0) continue;
    // Eq. 1: start at the row's end nearer the previous row's last point (the first row from the left)
    const qm = segs[0].from;
    const qn = segs[segs.length - 1].to;
    const rightward = last === null || nextRowStart(last.x, qm, qn) === 'Qm';
    const dir = rightward ? 1 : -1;
    const ordered = rightward ? segs : [...segs].reverse();
    for (let i = 0; i < ordered.length; i++) {
      const seg = ordered[i];
      const first = rightward ? seg.from : seg.to;
      const lastEnd = rightward ? seg.to : seg.from;
      const Q: KeyPoint = { kind: 'crossing', x: first, y: p, z: z(first, p), back: false, dir };
      if (last !== null) keys.push(...connect(last, Q, i === 0 ? rowTurnSide(last, Q) : dir, i > 0, options));
      for (let e = first; ; e += dir) {
        keys.push({ kind: 'crossing', x: e, y: p, z: z(e, p), back: false, dir });
        if (e === lastEnd) break;
      }
      last = keys[keys.length - 1];
    }
  }
  return keys;
}

/** Which way a turn between rows goes out: the way the weft was travelling (it turns past its last end). */
function rowTurnSide(P: KeyPoint, Q: KeyPoint): number {
  return Q.x === P.x ? P.dir : Math.sign(Q.x - P.x) || P.dir;
}

/**
 * The auxiliary points between the last crossing P and the next Q. A return (Q in the next row,
 * or the same column rows further up) gets Eq. 2's N, pushed out past the edge end. A float —
 * to a distant cell, or between two segments of one row — runs behind the cloth: down under the
 * end next to P, along the back through N, and up under the end next to Q.
 */
function connect(P: KeyPoint, Q: KeyPoint, side: number, sameRow: boolean, options: TrajectoryOptions): KeyPoint[] {
  const dx = Q.x - P.x;
  if (!sameRow && Math.abs(dx) <= 1) {
    const n = auxiliaryPoint(P, Q);
    // a return that changes sides (N on the mid-plane) passes the edge end beside it; one that goes
    // round to the other face and back sweeps a wider arc, and turns half as far out again
    const reach = n.z === 0 ? options.turnOut : 1.5 * options.turnOut;
    const out = side > 0 ? Math.max(P.x, Q.x) + reach : Math.min(P.x, Q.x) - reach;
    return [{ kind: 'return', x: out, y: n.y, z: n.z, back: false, dir: side }];
  }
  const s = Math.sign(dx) || side;
  const n = auxiliaryPoint(P, Q);
  const mid: KeyPoint = { kind: 'float', x: n.x, y: n.y, z: -1, back: true, dir: s };
  if (Math.abs(dx) <= 2) return [mid];
  return [
    { kind: 'float', x: P.x + s, y: P.y, z: -1, back: true, dir: s },
    mid,
    { kind: 'float', x: Q.x - s, y: Q.y, z: -1, back: true, dir: s },
  ];
}
