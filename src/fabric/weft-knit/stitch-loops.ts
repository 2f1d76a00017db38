import { SHAPE_P, type WeftLoopParams } from '../../loops/weft-loop';
import { Stitch } from '../chart/stitch-chart';
import type { KnitTopology } from './knit-topology';

/**
 * Control points of every stitch of a course from the knit topology (§4.2–4.3 of the
 * fuzzy-yarn paper: nine points per loop, P9 shared with the next loop's P1, so 8W + 1 per course).
 *
 * Every knit or purl loop is written in its OWN frame, where z points to the side its legs come
 * out on (+z for knit, −z for purl: a purl loop is a knit loop drawn through from the other side,
 * i.e. the same loop mirrored in z). The shape in that frame depends on the vertical context:
 * whether the loop it is drawn through and the loop drawing through it are of its own kind.
 * Same kind above and below is the jersey loop of weft-loop.ts; the other shapes (garter, seed,
 * the courses where a wale turns from knit to purl) were found the same way, by maximizing the
 * clearance under their topology. Next to a loop of the other kind (rib, seed) the loop also
 * steps toward its own side, so knit wales of a rib stand in front of its purl wales.
 */
export type LoopShape = ReadonlyArray<readonly [number, number, number]>;

export interface StitchShape {
  /** P1..P8 as (x/w, y/h, z/d) in the loop's own frame. P1's z is replaced by the shared sinker. */
  points: LoopShape;
  /** z step (loop depths, own frame) of a loop with a neighbour of the other kind in its course. */
  ribLayer: number;
}

/**
 * How a cable cross bends the loops it involves. A cross moves a stack of loops (the crossed
 * loop and the ones under it, the crossing loop and the ones over it; see knit-topology.ts)
 * from one set of needles to another. Every control point of a stack loop is displaced by a
 * smooth warp of its height t (in course heights above the cross course's baseline): sideways by
 * the travel × smoothstep(t) (minus the whole travel for the loops above the cross, which sit on
 * their new needles), and in z by a bump, toward the viewer for the front group and away for the
 * back group, so the groups pass each other in a smooth S. A warp that depends on height only
 * keeps each stack's own interlacing; the two groups are kept apart by the bump.
 */
export interface CableShape {
  /** height t where the travel is half done. */
  center: number;
  /** half the height over which the stack travels. */
  spread: number;
  /** z lift of the front group (loop depths) while it travels. */
  lift: number;
  /** z drop of the back group (loop depths) while it travels. */
  drop: number;
  /** share of the lift the sinker ends, legs, shoulders and head take. */
  liftShare: readonly [number, number, number, number];
  /** travel (wales) over which the lift comes in (and goes again at the end). */
  liftSpread: number;
  /** least reach (wales) of the sinker ends from the boundary where two stacks part; 0: the course may fold there. */
  unfold: number;
  /** share of the sideways warp that the sinker ends (P1, P2, P8) take: less folds the course less where the groups part. */
  sinkerShare: number;
  /** own-frame shape of a stack loop before the warp (legs kept apart, so sheared neighbours clear). */
  loop: LoopShape;
}

/** A float (miss): its depth behind the fabric and its rise above the course baseline. */
export interface FloatShape {
  /** z behind the fabric, loop depths, past a knit held loop. */
  depth: number;
  /** extra depth past a purl held loop (whose legs are behind). */
  purlDepth: number;
  /** rise above the baseline between the two sinker points, course heights. */
  rise: number;
}

export interface StitchLoopOptions {
  /** loops of a cable cross. */
  cable: CableShape;
  /** tuck loop, P1..P8 (x/w, y/h, z/d) in the frame of the loop that catches it (its head rises with a longer hold). */
  tuck: LoopShape;
  /** miss float. */
  float: FloatShape;
  /** a loop held over a tuck or miss (own frame, before its stretch; knit or purl in a wale of its kind). */
  held: LoopShape;
  /** share of a held loop's stretch that its legs take (the head takes all of it). */
  heldLegRise: number;
  /**
   * Own-frame shapes by context: index = vertical + 4·(a neighbour in the course is of the other
   * kind), vertical = 0 same kind above and below (jersey), 1 the other kind above, 2 the other
   * kind below, 3 the other kind above and below (garter; with the other kind beside it: seed).
   */
  shapes: readonly StitchShape[];
}

const JERSEY: StitchShape = { points: SHAPE_P, ribLayer: 0 };
const RIB: StitchShape = { points: SHAPE_P, ribLayer: 1.0 };

/** Mirror-symmetric shape from its left half: the sinker end P2, P3, P4 and the head P5 (x = 0.5). */
export function symmetricShape(p2: readonly [number, number, number], p3: readonly [number, number, number], p4: readonly [number, number, number], p5: readonly [number, number]): LoopShape {
  return [
    [0, p2[1], p2[2]],
    p2,
    p3,
    p4,
    [0.5, p5[0], p5[1]],
    [1 - p4[0], p4[1], p4[2]],
    [1 - p3[0], p3[1], p3[2]],
    [1 - p2[0], p2[1], p2[2]],
  ];
}

const GARTER: StitchShape = { points: symmetricShape([0.394, 0.08, -1.687], [0.437, 0.242, 2.331], [-0.053, 1.364, -1.982], [1.728, 2.92]), ribLayer: 0.187 };
const KNIT_UNDER_PURL: StitchShape = { points: symmetricShape([0.416, 0.07, -1.912], [0.412, 0.2, 1.876], [-0.044, 1.368, -1.69], [1.824, 2.741]), ribLayer: 0.37 };
const KNIT_OVER_PURL: StitchShape = { points: symmetricShape([0.435, 0.026, -1.583], [0.393, 0.282, 2.327], [-0.038, 1.391, -0.148], [1.875, -1.101]), ribLayer: -0.16 };
const RIB_UNDER_PURL: StitchShape = { points: symmetricShape([0.404, 0.011, -0.557], [0.374, 0.408, 3.474], [-0.047, 1.391, -4.076], [1.792, 3.377]), ribLayer: 0.521 };
const RIB_OVER_PURL: StitchShape = { points: symmetricShape([0.375, 0.15, -1.704], [0.407, 0.348, 2.586], [-0.071, 1.127, 1.216], [1.701, -0.19]), ribLayer: 0.002 };
const SEED: StitchShape = { points: symmetricShape([0.373, 0.016, -0.926], [0.478, 0.544, 2.131], [-0.198, 1.079, -3.572], [1.792, 4.267]), ribLayer: 0.094 };

export const STITCH_LOOP_DEFAULTS: StitchLoopOptions = {
  cable: { center: 0.5, spread: 1.5, lift: 1.5, drop: 1.5, liftShare: [1, 1, 1, 1], liftSpread: 0.3, sinkerShare: 1, unfold: 0, loop: SHAPE_P },
  tuck: symmetricShape([0.395, 0, -1], [0.431, 0.262, -1.6], [-0.044, 0.8, -1.6], [1.25, -1.6]),
  float: { depth: 1, purlDepth: 2, rise: 0 },
  held: SHAPE_P,
  heldLegRise: 0,
  shapes: [JERSEY, KNIT_UNDER_PURL, KNIT_OVER_PURL, GARTER, RIB, RIB_UNDER_PURL, RIB_OVER_PURL, SEED],
};

/** Stitch sign of a cell: +1 knit-like (legs in front), −1 purl. */
function sideOf(stitch: number): number {
  return stitch === Stitch.Purl ? -1 : 1;
}

function isLoop(stitch: number): boolean {
  return stitch === Stitch.Knit || stitch === Stitch.Purl;
}

/**
 * Shape index of a knit or purl cell (see StitchLoopOptions.shapes) from its vertical context and
 * whether its course holds loops of the other kind (`kinds`: bit 1 knit, bit 2 purl). A whole
 * run of one kind steps together, so a rib's (or a cable panel's) knit wales stand forward as one.
 */
function shapeIndex(topo: KnitTopology, cell: number, s: number, kinds: number): number {
  const above = topo.headSide[cell] * s; // +1: the loop drawing through this one is of its kind
  const below = topo.belowSide[cell] * s; // +1: the loop it is drawn through is of its kind (or none)
  const other = (kinds & (s > 0 ? 2 : 1)) !== 0;
  return (above < 0 ? 1 : 0) + (below < 0 ? 2 : 0) + (other ? 4 : 0);
}

/** Scratch for the loop across the course's left edge (written once per course). */
const edge = new Float64Array(24);

/**
 * Write P1..P8 of the loop at `cell` (wale k) into `out` from index `o` (P1 provisional: the
 * shared sinker is fixed up by the caller). Returns 1 when the loop's sinker ends P2, P8 sit at
 * the standard x (then the shared P1 stays exactly on the wale boundary), else 0.
 */
function writeLoop(out: Float64Array, o: number, topo: KnitTopology, cell: number, k: number, c: number, kinds: number, loop: WeftLoopParams, options: StitchLoopOptions): number {
  const { width: w, height: h, depth: d } = loop;
  const stitch = topo.stitch[cell];
  const xk = k * w;
  const yc = c * h;
  if (stitch === Stitch.Miss) {
    // A float: along the course, behind (−z) the loop its needle holds (deeper behind a purl).
    const f = options.float;
    let held = cell - topo.wales;
    while (held >= 0 && topo.stitch[held] === Stitch.Miss) held -= topo.wales;
    const zf = -(f.depth + (held >= 0 && topo.stitch[held] === Stitch.Purl ? f.purlDepth : 0)) * d;
    const yf = yc + f.rise * h;
    for (let i = 0; i < 8; i++) {
      out[o++] = xk + (i / 8) * w; out[o++] = i === 0 ? yc : yf; out[o++] = zf;
    }
    out[o - 2] = yc;
    out[o - 23] = yc;
    return 0;
  }
  const headRise = (topo.headCourse[cell] - c - 1) * h; // a held loop stretches up
  if (stitch === Stitch.Tuck) {
    // Tuck: a loop that is not drawn through anything; it is held with the needle's old loop and
    // caught with it by the loop that finally draws through both. In the frame of that loop
    // (mirrored for a purl) it lies behind the held loop; it steps with the wale like a rib.
    const t = topo.tuckSide[cell] || 1;
    const T = options.tuck;
    const layer = (kinds & (t > 0 ? 2 : 1)) !== 0 ? options.shapes[4].ribLayer : 0;
    for (let i = 0; i < 8; i++) {
      const p = T[i];
      out[o++] = xk + p[0] * w; out[o++] = yc + p[1] * h + (i >= 3 && i <= 5 ? headRise : 0); out[o++] = t * (p[2] + layer) * d;
    }
    return T[1][0] === SHAPE_P[1][0] && T[7][0] === SHAPE_P[7][0] ? STANDARD : 0;
  }
  const s = sideOf(stitch);
  const index = shapeIndex(topo, cell, s, kinds);
  const shape = options.shapes[index];
  const cross = topo.crossCourse[cell];
  // A loop held over a tuck or miss (its head drawn through a course later) has its own shape.
  const P = cross >= 0 ? options.cable.loop : headRise > 0 && (index & 3) === 0 ? options.held : shape.points;
  const layer = shape.ribLayer;
  const z2 = s * (P[1][2] + layer) * d;
  const o0 = o;
  out[o++] = xk + P[0][0] * w; out[o++] = yc + P[0][1] * h; out[o++] = z2;
  out[o++] = xk + P[1][0] * w; out[o++] = yc + P[1][1] * h; out[o++] = z2;
  // A loop held over a tuck or miss stretches up to the course that draws through it.
  const legRise = headRise * options.heldLegRise;
  out[o++] = xk + P[2][0] * w; out[o++] = yc + P[2][1] * h + legRise; out[o++] = s * (P[2][2] + layer) * d;
  out[o++] = xk + P[3][0] * w; out[o++] = yc + P[3][1] * h + headRise; out[o++] = s * (P[3][2] + layer) * d;
  out[o++] = xk + P[4][0] * w; out[o++] = yc + P[4][1] * h + headRise; out[o++] = s * (P[4][2] + layer) * d;
  out[o++] = xk + P[5][0] * w; out[o++] = yc + P[5][1] * h + headRise; out[o++] = s * (P[5][2] + layer) * d;
  out[o++] = xk + P[6][0] * w; out[o++] = yc + P[6][1] * h + legRise; out[o++] = s * (P[6][2] + layer) * d;
  out[o++] = xk + P[7][0] * w; out[o++] = yc + P[7][1] * h; out[o] = s * (P[7][2] + layer) * d;
  if (cross >= 0) {
    warpCable(out, o0, cross * h, h, w, topo.crossTravel[cell] * w, c >= cross ? topo.crossTravel[cell] * w : 0, topo.crossLayer[cell] * d, options.cable);
    return WARPED;
  }
  return P[1][0] === SHAPE_P[1][0] && P[7][0] === SHAPE_P[7][0] ? STANDARD : 0;
}

/** writeLoop's answer: the loop's sinker ends sit at the standard x (the shared P1 stays on the wale boundary). */
const STANDARD = 1;
/** writeLoop's answer: a cable stack loop (its sinkers meet their neighbours half-way, never flat). */
const WARPED = 2;

function smoothstep(t: number): number {
  if (t <= 0) return 0;
  if (t >= 1) return 1;
  return t * t * (3 - 2 * t);
}

/** Displace the 8 points from `o` of a cable stack loop (see CableShape). */
function warpCable(out: Float64Array, o: number, y0: number, h: number, w: number, travel: number, back: number, lift: number, cab: CableShape): void {
  for (let i = 0; i < 8; i++, o += 3) {
    const t = (out[o + 1] - y0) / h;
    const share = smoothstep((t - cab.center + cab.spread) / (2 * cab.spread));
    const dx = travel * share - back;
    out[o] += i < 2 || i === 7 ? dx * cab.sinkerShare : dx;
    // Lifted wherever the stack is under way, fully once it is a little way into its travel.
    const part = i < 2 || i === 7 ? 0 : i === 2 || i === 6 ? 1 : i === 4 ? 3 : 2;
    const away = Math.abs(travel) * Math.min(share, 1 - share); // mm from the nearer rest position
    out[o + 2] += lift * (lift > 0 ? cab.lift : cab.drop) * cab.liftShare[part] * smoothstep(away / (cab.liftSpread * w));
  }
}

/** Scratch for one shared sinker: P8 of the left loop, P9 = P1′, P2′ of the right loop (xyz each). */
const joint = new Float64Array(9);
/** Loop 0's own P2, kept for the sinker it shares across the right edge. */
const first2 = new Float64Array(3);

/**
 * Settle the sinker shared by two neighbouring loops in `joint` (left loop of stitch `sa`, right
 * loop of stitch `sb`, `kindA`/`kindB` from writeLoop, `xb` the wale boundary between them).
 * Two loops of one kind share a flat sinker (P8, P9 = P1′, P2′ at one z) at the deeper of their
 * own depths (a rib wale stepping forward next to a plain one keeps the plain one's sinker, which
 * the shoulders below pass in front of). Otherwise (a knit next to a purl crosses the fabric, a
 * tuck, a float, a cable stack) the shared point sits half-way. Either way P9 − P8 = P2′ − P1′: C¹.
 * Where two cable stacks part (or a stack leaves a plain neighbour) the sinker ends are kept at
 * least their standard reach from the boundary, so the course never folds back on itself.
 */
function shareSinker(sa: number, kindA: number, sb: number, kindB: number, xb: number, reach: number): void {
  const J = joint;
  if (isLoop(sa) && isLoop(sb) && sideOf(sa) === sideOf(sb) && ((kindA | kindB) & WARPED) === 0) {
    const z = sideOf(sa) > 0 ? Math.min(J[2], J[8]) : Math.max(J[2], J[8]);
    J[2] = z;
    J[5] = z;
    J[8] = z;
  } else {
    J[5] = (J[2] + J[8]) / 2;
  }
  if (reach > 0 && (kindA | kindB) & WARPED && J[6] - J[0] < 2 * reach) {
    J[0] = Math.min(J[0], xb - reach);
    J[6] = Math.max(J[6], xb + reach);
  }
  // x: on the wale boundary when both sinker ends are standard, else half-way; y likewise.
  J[3] = kindA & kindB & STANDARD ? xb : (J[0] + J[6]) / 2;
  if (J[1] !== J[7]) J[4] = (J[1] + J[7]) / 2;
}

/**
 * Write the 8W+1 control points of course `c` into `out` (xyz triples from point `offset`).
 * Wale k of course c sits at x = k·w, y = c·h. The course's yarn ends are shaped as if the chart
 * went on (the neighbour across an edge is the wale at the other edge), so edge loops are the
 * same as inner ones.
 */
export function writeStitchCourse(
  out: Float64Array,
  offset: number,
  topo: KnitTopology,
  c: number,
  loop: WeftLoopParams,
  options: StitchLoopOptions = STITCH_LOOP_DEFAULTS,
): void {
  const w = loop.width;
  const W = topo.wales;
  const row = c * W;
  const o0 = offset * 3;
  const reach = options.cable.unfold * w;
  let kinds = 0;
  for (let k = 0; k < W; k++) {
    const st = topo.stitch[row + k];
    if (st === Stitch.Knit) kinds |= 1;
    else if (st === Stitch.Purl) kinds |= 2;
  }
  const J = joint;
  const lastStitch = topo.stitch[row + W - 1];
  const kindEdge = writeLoop(edge, 0, topo, row + W - 1, W - 1, c, kinds, loop, options);
  let prevStitch = lastStitch;
  let prevKind = kindEdge;
  let kind0 = STANDARD;
  for (let k = 0; k < W; k++) {
    const o = o0 + 24 * k;
    const stitch = topo.stitch[row + k];
    const kind = writeLoop(out, o, topo, row + k, k, c, kinds, loop, options);
    // The sinker shared with the previous loop (across the left edge: loop W−1, one fabric width left).
    const src = k === 0 ? edge : out;
    const a8 = k === 0 ? 21 : o - 3;
    const dx = k === 0 ? -W * w : 0;
    J[0] = src[a8] + dx; J[1] = src[a8 + 1]; J[2] = src[a8 + 2];
    J[3] = out[o]; J[4] = out[o + 1]; J[5] = out[o + 2];
    J[6] = out[o + 3]; J[7] = out[o + 4]; J[8] = out[o + 5];
    if (k === 0) {
      kind0 = kind;
      first2[0] = J[6]; first2[1] = J[7]; first2[2] = J[8];
    }
    shareSinker(prevStitch, prevKind, stitch, kind, k * w, reach);
    if (k > 0) {
      out[a8] = J[0]; out[a8 + 2] = J[2];
    }
    out[o] = J[3]; out[o + 1] = J[4]; out[o + 2] = J[5];
    out[o + 3] = J[6]; out[o + 5] = J[8];
    prevStitch = stitch;
    prevKind = kind;
  }
  // P9 of the last loop: the sinker shared with the loop across the right edge (loop 0 as it was
  // before its own left sinker was settled, one fabric width right), settled the same way.
  const oEnd = o0 + 24 * W;
  J[0] = out[oEnd - 3]; J[1] = out[oEnd - 2]; J[2] = out[oEnd - 1];
  J[3] = W * w; J[4] = out[o0 + 1]; J[5] = out[o0 + 2];
  J[6] = first2[0] + W * w; J[7] = first2[1]; J[8] = first2[2];
  shareSinker(lastStitch, prevKind, topo.stitch[row], kind0, W * w, reach);
  out[oEnd - 3] = J[0]; out[oEnd - 1] = J[2];
  out[oEnd] = J[3]; out[oEnd + 1] = J[4]; out[oEnd + 2] = J[5];
}
