import type { WovenCells } from './woven-cells';

/**
 * Weft trajectories of the segment-filling paper (Methods, Fig. 6–8): each weft weaves its own
 * cells row by row — a loom inserts pick after pick — and between rows turns back at a region
 * edge or floats across the back to the next cell it weaves. Its key points
 * Weft = [P1(X, Y, Z), …, N(…), Q(…), …] are recorded in order, X the end, Y the pick, Z the
 * interlacement (1 weft over, −1 under) of its cell.
 */
export type KeyKind = 'crossing' | 'return' | 'step' | 'float';

export interface KeyPoint {
  kind: KeyKind;
  /** end (fractional for auxiliary points). */
  x: number;
  /** pick (fractional for auxiliary points). */
  y: number;
  /** −1…1: the side of the cloth (crossings ±1); off the cloth (`back`: floats, carries) ≤ −1 behind it, ≥ 1 in front (beyond 1: further off, in float-plane steps). */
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
 * Where auxiliary points go, in ends (woven-geometry.ts sets them): a return turns `turnOut`
 * outside the edge end (clear of the edge warp: Eq. 2's X midpoint would put it inside the end);
 * beyond the selvedge each weft turns `selvedgeStep` further out than the one before it, so
 * several shuttles' turns and carries at one edge lie side by side.
 */
export interface TrajectoryOptions {
  turnOut: number;
  selvedgeStep: number;
}

/** Inside the cloth a return turns this much further out than just clear of the end (room for its curl; a one-end region between two others needs it). */
export const INNER_TURN = 1.2;

/** A float that runs back from P goes round P's own end this much further out than just clear of it (it dives there to the back). */
const ROUND_P = 1.5;

/** How far a float's first and last points move off their pick, in picks: the float leaving a gap passes the one arriving in it. */
export const FLOAT_OFFSET = 0.35;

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
    // Eq. 1: start at the row's end nearer the previous row's last point (the first row from the
    // left); a row of one cell is woven the other way round from the last, so the weft turns back
    const qm = segs[0].from;
    const qn = segs[segs.length - 1].to;
    const rightward = last === null ? true : qm === qn ? last.dir < 0 : nextRowStart(last.x, qm, qn) === 'Qm';
    const dir = rightward ? 1 : -1;
    const ordered = rightward ? segs : [...segs].reverse();
    for (let i = 0; i < ordered.length; i++) {
      const seg = ordered[i];
      const first = rightward ? seg.from : seg.to;
      const lastEnd = rightward ? seg.to : seg.from;
      const Q: KeyPoint = { kind: 'crossing', x: first, y: p, z: z(first, p), back: false, dir };
      if (last !== null) keys.push(...connect(last, Q, i > 0, cls, cells.ends, cells.classes, options));
      for (let e = first; ; e += dir) {
        keys.push({ kind: 'crossing', x: e, y: p, z: z(e, p), back: false, dir });
        if (e === lastEnd) break;
      }
      last = keys[keys.length - 1];
    }
  }
  return keys;
}

/**
 * The auxiliary points between the last crossing P and the next Q (Eq. 2's N and the float's).
 *  - A return (Q in the next row, the weft reversing, Q within an end of P, not further out):
 *    N past Q's end on the side the weft was travelling — INNER_TURN × clear of it inside the
 *    cloth, on the face P and Q share; at the selvedge Eq. 2 as the paper has it.
 *  - A step (the next row, the same direction, on the next end ahead, or on P's end on its other
 *    face): N as Eq. 2 gives it, in the gap between the ends (or, on the same end, round it).
 *  - A carry beyond the selvedge (Q in the same column further up): off the cloth outside every
 *    return there, behind it for the even layers, in front for the odd ones.
 *  - Anything else floats behind the cloth (floatRoute).
 */
function connect(P: KeyPoint, Q: KeyPoint, sameRow: boolean, layer: number, ends: number, classes: number, options: TrajectoryOptions): KeyPoint[] {
  const dx = Q.x - P.x;
  const dy = Q.y - P.y;
  const n = auxiliaryPoint(P, Q);
  const past = (edge: number, side: number, reach: number): number => {
    const x = edge + side * reach;
    return x < 0 || x > ends - 1 ? x + side * layer * options.selvedgeStep : x;
  };
  // a return that changes sides (N on the mid-plane) passes the edge end beside it; one that goes
  // round to the other face and back sweeps a wider arc, and turns half as far out again
  const turn = (n.z === 0 ? 1 : 1.5) * options.turnOut;
  if (!sameRow && dy === 1) {
    // (Q an end behind P travelling P's way — Eq. 1 starts the row at the end nearer P — or on
    // P's end and face is no step: the weft turns back past P's end and again before Q's, a
    // short float behind the cloth)
    if (Q.dir === P.dir && (dx === P.dir || (dx === 0 && P.z !== Q.z))) {
      const x = dx === 0 ? past(P.x, -P.dir, INNER_TURN * options.turnOut) : n.x;
      return [{ kind: 'step', x, y: n.y, z: n.z, back: false, dir: P.dir }];
    }
    if (Q.dir !== P.dir) {
      // the weft reverses: it turns round Q's end from the side it was travelling to
      if (Math.abs(dx) <= 1 && Math.sign(dx) !== P.dir) {
        // Eq. 2 is the paper's return at the cloth's edge: there its flip to the other face wraps
        // the selvedge end. Inside the cloth — a region's edge, two regions' returns in one gap, or
        // a row stepping in — N stays on the face P and Q share: a flip would take the yarn round
        // through its neighbour's turn, or down past the end P has just crossed.
        const atSelvedge = dx === 0 && (Q.x + P.dir < 0 || Q.x + P.dir > ends - 1);
        const z = atSelvedge || P.z * Q.z < 0 ? n.z : P.z;
        return [{ kind: 'return', x: past(Q.x, P.dir, atSelvedge ? turn : INNER_TURN * options.turnOut), y: n.y, z, back: false, dir: P.dir }];
      }
    }
  }
  const outsideCloth = (x: number): boolean => x < 0 || x > ends - 1;
  // (from the selvedge end only: from an end inside, the weft would pass over the next end's crossing)
  if (Math.abs(dx) <= 1 && dy > 1 && outsideCloth(P.x + P.dir)) {
    const edge = P.dir > 0 ? Math.max(P.x, Q.x) : Math.min(P.x, Q.x);
    const x = edge + P.dir * 2 * options.turnOut;
    if (outsideCloth(x)) {
      // a carry beyond the selvedge, outside every weft's returns there (it passes them all):
      // behind the cloth for the even layers, in front for the odd ones, off the cloth only
      // between the two picks
      const out = x + P.dir * (classes + layer) * options.selvedgeStep;
      const z = layer % 2 === 0 ? -1 : 1;
      return [
        { kind: 'float', x: out, y: P.y + FLOAT_OFFSET, z, back: true, dir: P.dir },
        { kind: 'float', x: out, y: Q.y - FLOAT_OFFSET, z, back: true, dir: P.dir },
      ];
    }
  }
  return floatRoute(P, Q, dy, (x, side) => past(x, side, ROUND_P * options.turnOut));
}

/**
 * A float behind the cloth from P to Q (segment-filling paper, Fig. 6 and 8: floats lie at the back).
 * It leaves P the way P was woven — under the next end — or, when the float runs back, round P's
 * own end to the back; it comes up under the end before Q, so it reaches Q travelling Q's way; and
 * between it runs straight, with a key a thread in from each end — an end across or a pick along,
 * whichever comes first; there it has sunk to its level (float-levels.ts: a float that passes
 * behind a shorter one lies further back) — or, when it is shorter than two threads but rows
 * apart, through Eq. 2's N, midway (taken between the float's two ends, so the run stays straight).
 * Off the cloth only near its two picks (FLOAT_OFFSET towards the other), so it never crosses a
 * pick between: within a row it leaves below its pick and arrives above it, away from a weft coming
 * up from the row below into that gap.
 */
function floatRoute(P: KeyPoint, Q: KeyPoint, dy: number, roundP: (x: number, side: number) => number): KeyPoint[] {
  const off = dy === 0 ? -FLOAT_OFFSET : Math.sign(dy) * FLOAT_OFFSET;
  const arrive = Q.x - Q.dir;
  const forward = Math.sign(arrive - P.x) === P.dir || arrive === P.x + P.dir;
  const leave = forward ? P.x + P.dir : roundP(P.x, P.dir);
  const first: KeyPoint = { kind: 'float', x: leave, y: P.y + off, z: -1, back: true, dir: P.dir };
  const last: KeyPoint = { kind: 'float', x: arrive, y: Q.y - off, z: -1, back: true, dir: Q.dir };
  const span = arrive - leave;
  const dir = Math.sign(span) || P.dir;
  const inner = (t: number): KeyPoint => ({ kind: 'float', x: leave + t * span, y: first.y + t * (last.y - first.y), z: -1, back: true, dir });
  // a thread in from each end (an end across, or a pick along, whichever comes first)
  const threads = Math.max(Math.abs(span), Math.abs(last.y - first.y));
  if (threads >= 2) return threads === 2 ? [first, inner(0.5), last] : [first, inner(1 / threads), inner(1 - 1 / threads), last];
  if (Math.abs(span) <= 1 && Math.abs(dy) <= 1) return [first, last];
  return [first, inner(0.5), last];
}
