import { SHAPE_P, type WeftLoopParams } from './weft-loop';
import { Stitch } from './chart/stitch-chart';
import type { KnitTopology } from './knit-topology';
import { CROSS_OFFSETS, LATTICE_OFFSETS, ROPE_OFFSETS, cableTablesInstalled } from './cable-tables';

/**
 * Control points of every stitch of a course from the knit topology (§4.2–4.3 of the fuzzy-yarn
 * paper: nine points per loop, P9 shared with the next loop's P1, so 8W + 1 per course).
 *
 * Every knit or purl loop is written in its OWN frame, where z points to the side its legs come
 * out on (+z for a knit, −z for a purl: a purl is a knit loop drawn through from the other side,
 * the same loop mirrored in z). Its shape in that frame comes from a table by context: whether
 * the loop it is drawn through and the loop drawing through it are of its own kind, and whether
 * its course holds the other kind (then the whole run steps toward its own side, so a rib's knit
 * wales stand in front of its purl wales). Same kind above and below is the jersey loop of
 * weft-loop.ts, unchanged; the other shapes (rib, garter, seed, a wale turning from knit to purl)
 * were found the way the jersey loop was: a search over the control points maximizing the least
 * centerline distance under the context's topology, checked to keep the xy crossings in the
 * right z order (tests/unit/fabric/stitch-clearance.test.ts); the rib-under/over-purl and seed shapes on
 * double moss, basketweave, double seed and seed in 1- to 3-stitch blocks together
 * (scripts/search-stitch-shapes.ts, whose header gives the commands).
 *
 * Neighbouring loops share their sinker point: flat (P8, P9 = P1′, P2′ at one depth) between
 * loops of one kind, half-way between the two ends otherwise, so every join is C¹
 * (P9 − P8 = P2′ − P1′). A loop held over a tuck or a miss is stretched up to the course that
 * draws through it; a tuck lies behind the held loop and is caught with it; a miss floats behind.
 * Cables: see CableShape. Edge loops are shaped as if the chart went on past the edges.
 */
export type LoopShape = ReadonlyArray<readonly [number, number, number]>;

export interface StitchShape {
  /** P1..P8 as (x/w, y/h, z/d) in the loop's own frame. P1's z is replaced by the shared sinker. */
  points: LoopShape;
  /** z step (loop depths, own frame) of every point; the rib step for the contexts whose course holds the other kind. */
  ribLayer: number;
}

/**
 * How a cable cross of one size bends the loops it involves. A cross moves a stack of loops (the
 * crossed loop and the ones under it, the crossing loop and the ones over it; see
 * knit-topology.ts) from one set of needles to another. Every control point of a stack loop is
 * warped by its height t (in course heights above the cross course's baseline): its group's path
 * moves sideways by the travel × smoothstep (the loops over the cross stand on their new needles),
 * and, while under way, toward the viewer for the front group and away from it for the back
 * group, so the groups pass each other in a smooth S. A pure sideways shift (a shear) lays the
 * crossing loops' legs side by side: two flat strands instead of a V. So the group's width also
 * turns with its path (`bend`): across the group, a point sits along the path's normal rather
 * than along x, so a loop on the diagonal is leaned, not sheared, and keeps its V (as the
 * diagonal V's of a real cable; ../shared/references/). A warp of the stack as a whole keeps each
 * stack's own interlacing.
 */
export interface CrossWarp {
  /** height t where the travel is half done. */
  center: number;
  /** half the height over which the stack travels. */
  spread: number;
  /** z lift of the front group (loop depths) while it travels. */
  lift: number;
  /** z drop of the back group (loop depths) while it travels. */
  drop: number;
  /** travel (wales) over which the lift comes in (and goes again at the end). */
  liftSpread: number;
  /** z step (loop depths) between neighbouring columns of one group while under way (alternating), so slanted neighbours clear. */
  stagger: number;
  /** how far the group's width turns with its path: 0 a shear (x only), 1 along the path's normal (a bend without stretch across it). */
  bend: number;
  /** how far a loop well under way goes: the share it takes of the stack-loop shape `CableShape.loop`, of the lift and of the stagger. */
  loopShare: number;
}

/**
 * The warps of the cross sizes, and what each leaves. What the warp leaves too close where the
 * groups part and the leaning loops crowd is corrected by per-loop `offsets`, one table per cross
 * size (cable-offsets.json), found by contact relaxation of lone left and right crosses, of
 * the presets using the size and, for 1/1 and 2/2, of cables crossed every few rows
 * (scripts/relax-cable-offsets.ts): close centerline samples pushed
 * apart to a little over one core diameter, the pushes pooled per table entry, a crossing loop's
 * V kept open, a stretch that adds interlacing errors undone.
 */
export interface CableShape extends CrossWarp {
  /** the warp of a size (index: stitches per group) that has its own; the others take the fields above. */
  sizes: ReadonlyArray<CrossWarp | undefined>;
  /** share of the lift the sinker ends, legs, shoulders and head take. */
  liftShare: readonly [number, number, number, number];
  /** own-frame shape of a stack loop before the warp (legs kept apart, so neighbours clear). */
  loop: LoopShape;
  /**
   * Relaxed corrections per cross size (index: stitches per group), added after the warp: for
   * each course from 3 under to 2 over the cross, group (front, back) and column, P1..P8 as
   * (x/w, y/h, z/d), for a cross whose front group moves right (mirrored for the other way).
   */
  offsets: ReadonlyArray<ArrayLike<number> | undefined>;
  /**
   * The same, for the loops of a rope (a cable crossed again 6 rows away or closer, whose stacks
   * meet: KnitTopology.crossRope), per size that has its own (cable-rope-offsets.json); the other
   * sizes' ropes take `offsets`, which were relaxed on ropes too.
   */
  ropeOffsets: ReadonlyArray<ArrayLike<number> | undefined>;
  /**
   * The same, for the loops of a cross with another cross beside it (a lattice:
   * KnitTopology.crossLattice), per size that has its own (cable-lattice-offsets.json); they
   * take it before a rope table. Relaxed with each cross held within its wales: neighbours are
   * mirror images across the wale line between them, so a loop past it meets its mirror.
   */
  latticeOffsets: ReadonlyArray<ArrayLike<number> | undefined>;
}

/** The table of corrections the loop at `cell` (in a cable stack of `half` stitches a group) takes, if any. */
export function crossTableOf(cable: CableShape, topo: Pick<KnitTopology, 'crossLattice' | 'crossRope'>, cell: number, half: number): ArrayLike<number> | undefined {
  return (topo.crossLattice[cell] ? cable.latticeOffsets[half] : undefined) ?? (topo.crossRope[cell] ? cable.ropeOffsets[half] : undefined) ?? cable.offsets[half];
}

/** The warp of an n/n cross. */
export function crossWarp(cable: CableShape, n: number): CrossWarp {
  return cable.sizes[n] ?? cable;
}

/** A float (miss): its depth behind the fabric and its rise above the course baseline. */
export interface FloatShape {
  /** z behind the fabric, loop depths, past a knit held loop. */
  depth: number;
  /** extra depth past a purl held loop (whose legs are behind). */
  purlDepth: number;
  /** rise above the baseline between the two sinker points, course heights. */
  rise: number;
  /** the loop held over the float (own frame, before its stretch). */
  held: LoopShape;
  /** share of its stretch that the held loop's legs take. */
  legRise: number;
}

export interface StitchLoopOptions {
  /** loops of a cable cross. */
  cable: CableShape;
  /** tuck loop, P1..P8 (x/w, y/h, z/d) in the frame of the loop that catches it (its head rises with a longer hold). */
  tuck: LoopShape;
  /** miss float. */
  float: FloatShape;
  /** a loop held over a tuck (own frame, before its stretch; knit or purl in a wale of its kind). */
  held: LoopShape;
  /** share of a held loop's stretch that its legs take (the head takes all of it). */
  heldLegRise: number;
  /**
   * Own-frame shapes by context: index = vertical + 4·(the course holds loops of the other kind),
   * vertical = 0 same kind above and below (jersey), 1 the other kind above, 2 the other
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
const RIB_UNDER_PURL: StitchShape = { points: symmetricShape([0.456, -0.014, -0.52], [0.377, 0.496, 3.421], [-0.026, 1.443, -4.034], [1.791, 3.52]), ribLayer: 0.614 };
const RIB_OVER_PURL: StitchShape = { points: symmetricShape([0.326, 0.323, -1.793], [0.521, 0.221, 2.722], [-0.082, 1.18, 1.182], [1.663, -0.106]), ribLayer: 0.022 };
const SEED: StitchShape = { points: symmetricShape([0.361, -0.046, -0.92], [0.496, 0.454, 2.211], [-0.079, 1.127, -3.513], [1.767, 4.27]), ribLayer: 0.146 };

/**
 * The sizes with a warp of their own, searched with scripts/search-cable-warp.ts (on lone left and
 * right crosses and the presets using the size: legs that open ≥ 25°, or 23° for 4/4 and 5/5, and
 * no loop drawn through the wrong way) from the shared warp (2/2), from 3/3's (4/4, 5/5) or from
 * 5/5's (6/6: no warp keeps its V, the best found opens 7.7° with no error), then relaxed (which
 * opens the V's the warp leaves narrower: 6/6's to 26°). 1/1, whose loops travel one wale and keep
 * their V, takes the shared warp.
 */
const CROSS_WARPS: (CrossWarp | undefined)[] = [];
CROSS_WARPS[2] = { center: 0.032, spread: 1.4757, lift: 2.5588, drop: 0.5963, liftSpread: 0.3613, stagger: 0.0003, bend: 0.0764, loopShare: 1 };
CROSS_WARPS[3] = { center: -0.4172, spread: 2.188, lift: 2.9376, drop: 0.982, liftSpread: 0.3611, stagger: 0.0522, bend: 0.338, loopShare: 0.4997 };
CROSS_WARPS[4] = { center: -0.4811, spread: 2.0945, lift: 3.5487, drop: 0.8431, liftSpread: 0.5548, stagger: 0.039, bend: 0.2694, loopShare: 1 };
CROSS_WARPS[5] = { center: -0.5031, spread: 1.812, lift: 3.6177, drop: 0.8144, liftSpread: 0.4837, stagger: 0.0555, bend: 0.1035, loopShare: 1 };
CROSS_WARPS[6] = { center: -0.4908, spread: 1.7286, lift: 4.1042, drop: 0.6737, liftSpread: 0.3663, stagger: -0.0118, bend: 0.0655, loopShare: 1 };

export const STITCH_LOOP_DEFAULTS: StitchLoopOptions = {
  cable: {
    center: -0.114,
    spread: 0.858,
    lift: 3.008,
    drop: 0.846,
    liftShare: [0.979, 0.807, 1.111, 0.739],
    liftSpread: 0.325,
    stagger: 0.019,
    bend: 0,
    loopShare: 1,
    sizes: CROSS_WARPS,
    loop: symmetricShape([0.409, 0.078, -1.394], [0.436, 0.543, 1.694], [-0.077, 1.615, 0.19], [1.844, -2.022]),
    offsets: CROSS_OFFSETS,
    ropeOffsets: ROPE_OFFSETS,
    latticeOffsets: LATTICE_OFFSETS,
  },
  tuck: symmetricShape([0.357, 0.042, -1.732], [0.438, 0.12, 2.226], [-0.169, 1.932, -1.525], [1.665, -3.844]),
  float: { depth: 0.979, purlDepth: 2.056, rise: 0.128, held: symmetricShape([0.401, -0.072, -1.043], [0.424, 0.098, 1.557], [-0.056, 1.641, 0.016], [1.851, -1.292]), legRise: 0 },
  held: symmetricShape([0.422, 0.082, -1.574], [0.407, 0.932, 3.665], [-0.136, 1.758, -0.349], [1.798, -0.678]),
  heldLegRise: 0.321,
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
 * shared sinker is settled by the caller). Returns STANDARD when the loop's sinker ends P2, P8
 * sit at the standard x (then the shared P1 stays exactly on the wale boundary), WARPED for a
 * cable stack loop, else 0.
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
  // A loop held over a tuck or a miss (its head drawn through a course later) has its own shape.
  const overMiss = headRise > 0 && cell + topo.wales < topo.stitch.length && topo.stitch[cell + topo.wales] === Stitch.Miss;
  const P = headRise > 0 && (index & 3) === 0 ? (overMiss ? options.float.held : options.held) : shape.points;
  const layer = shape.ribLayer;
  const z2 = s * (P[1][2] + layer) * d;
  const o0 = o;
  out[o++] = xk + P[0][0] * w; out[o++] = yc + P[0][1] * h; out[o++] = z2;
  out[o++] = xk + P[1][0] * w; out[o++] = yc + P[1][1] * h; out[o++] = z2;
  // A loop held over a tuck or miss stretches up to the course that draws through it.
  const legRise = headRise * (overMiss ? options.float.legRise : options.heldLegRise);
  out[o++] = xk + P[2][0] * w; out[o++] = yc + P[2][1] * h + legRise; out[o++] = s * (P[2][2] + layer) * d;
  out[o++] = xk + P[3][0] * w; out[o++] = yc + P[3][1] * h + headRise; out[o++] = s * (P[3][2] + layer) * d;
  out[o++] = xk + P[4][0] * w; out[o++] = yc + P[4][1] * h + headRise; out[o++] = s * (P[4][2] + layer) * d;
  out[o++] = xk + P[5][0] * w; out[o++] = yc + P[5][1] * h + headRise; out[o++] = s * (P[5][2] + layer) * d;
  out[o++] = xk + P[6][0] * w; out[o++] = yc + P[6][1] * h + legRise; out[o++] = s * (P[6][2] + layer) * d;
  out[o++] = xk + P[7][0] * w; out[o++] = yc + P[7][1] * h; out[o] = s * (P[7][2] + layer) * d;
  if (cross >= 0) {
    const column = k - (c >= cross ? topo.crossTravel[cell] : 0); // the needle the stack stood on below the cross
    const warp = crossWarp(options.cable, topo.crossHalf[cell]);
    const step = (column & 1 ? 0.5 : -0.5) * warp.stagger * d;
    const u0 = (topo.crossColumn[cell] - topo.crossHalf[cell] / 2) * w - xk; // a point's x across its group, less its own x
    warpCable(out, o0, P, s, cross * h, loop, topo.crossTravel[cell] * w, c >= cross ? topo.crossTravel[cell] * w : 0, topo.crossLayer[cell] * d, step, u0, warp, options.cable);
    const half = topo.crossHalf[cell];
    if (!cableTablesInstalled()) throw new Error('the cable tables are not loaded (cable-tables.ts): import cable-table-data.ts or await loadCableTables() before building a cross.');
    const table = crossTableOf(options.cable, topo, cell, half);
    const row = crossTableRow(topo, cell, c);
    if (table !== undefined && row !== null) {
      // (P1 is settled with the neighbour afterwards: its entry is not used.)
      for (let i = 1, q = o0 + 3; i < 8; i++, q += 3) {
        const e = crossTableEntry(row, i);
        out[q] += row.dir * table[e] * w;
        out[q + 1] += table[e + 1] * h;
        out[q + 2] += table[e + 2] * d;
      }
    }
    return WARPED;
  }
  return P[1][0] === SHAPE_P[1][0] && P[7][0] === SHAPE_P[7][0] ? STANDARD : 0;
}

/** A cable stack loop's row in its cross's offsets table (see CableShape.offsets), and the mirror sign. */
export interface CrossTableRow {
  /** index of the row's first number (P1's x). */
  base: number;
  /** +1 for a cross whose front group moves right; −1 mirrored (x and the order of the points). */
  dir: number;
}

/** The table row of the stack loop at `cell` in course `c`, or null when the table holds no row for it (beyond courses −3 … +2). */
export function crossTableRow(topo: KnitTopology, cell: number, c: number): CrossTableRow | null {
  const slot = c - topo.crossCourse[cell] + 3;
  if (topo.crossCourse[cell] < 0 || slot < 0 || slot >= 6) return null;
  const half = topo.crossHalf[cell];
  const dir = topo.crossTravel[cell] * topo.crossLayer[cell] > 0 ? 1 : -1;
  const col = dir > 0 ? topo.crossColumn[cell] : half - 1 - topo.crossColumn[cell];
  return { base: ((slot * 2 + (topo.crossLayer[cell] > 0 ? 0 : 1)) * half + col) * 24, dir };
}

/** The entry (its x; y and z follow) of control point P(i + 1) in a table row. */
export function crossTableEntry(row: CrossTableRow, i: number): number {
  return row.base + 3 * (row.dir > 0 ? i : 8 - i);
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

/**
 * Displace the 8 points from `o` of a cable stack loop written from shape `P` (own side `s`) by
 * the warp `cw` (see CrossWarp). `u0` + a point's x is its x across its group (from the group's
 * middle, before the cross). While the loop is under way it also takes the stack-loop shape.
 */
function warpCable(out: Float64Array, o: number, P: LoopShape, s: number, y0: number, loop: WeftLoopParams, travel: number, back: number, lift: number, step: number, u0: number, cw: CrossWarp, cab: CableShape): void {
  const { width: w, height: h, depth: d } = loop;
  const C = cab.loop;
  for (let i = 0; i < 8; i++, o += 3) {
    const t = (out[o + 1] - y0) / h;
    const a = (t - cw.center + cw.spread) / (2 * cw.spread);
    const share = smoothstep(a);
    const away = Math.abs(travel) * Math.min(share, 1 - share); // mm from the nearer rest position
    const under = cw.loopShare * smoothstep(away / (cw.liftSpread * w)); // 0 at rest, 1 well under way
    const dx = travel * share - back;
    // The group's width along its path's normal (rotated by `bend` of the path's slope dX/dy):
    // the path of the group's middle is X(y) = travel · smoothstep(a), and across it a point at u
    // moves to X + u·(1, −k)/√(1 + k²), k = bend · dX/dy.
    const u = out[o] + u0;
    const k = a > 0 && a < 1 ? (cw.bend * travel * 6 * a * (1 - a)) / (2 * cw.spread * h) : 0;
    const norm = Math.sqrt(1 + k * k);
    out[o] += dx + u * (1 / norm - 1) + under * (C[i][0] - P[i][0]) * w;
    out[o + 1] += (-u * k) / norm + under * (C[i][1] - P[i][1]) * h;
    // Lifted (front group) or dropped (back group) while under way.
    const part = i < 2 || i === 7 ? 0 : i === 2 || i === 6 ? 1 : i === 4 ? 3 : 2;
    out[o + 2] += under * (s * (C[i][2] - P[i][2]) * d + lift * (lift > 0 ? cw.lift : cw.drop) * cab.liftShare[part] + step);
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
 */
function shareSinker(sa: number, kindA: number, sb: number, kindB: number, xb: number): void {
  const J = joint;
  if (isLoop(sa) && isLoop(sb) && sideOf(sa) === sideOf(sb) && ((kindA | kindB) & WARPED) === 0) {
    const z = sideOf(sa) > 0 ? Math.min(J[2], J[8]) : Math.max(J[2], J[8]);
    J[2] = z;
    J[5] = z;
    J[8] = z;
  } else {
    J[5] = (J[2] + J[8]) / 2;
  }
  // x: on the wale boundary when both sinker ends are standard, else half-way; y half-way.
  J[3] = kindA & kindB & STANDARD ? xb : (J[0] + J[6]) / 2;
  J[4] = (J[1] + J[7]) / 2;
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
    shareSinker(prevStitch, prevKind, stitch, kind, k * w);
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
  shareSinker(lastStitch, prevKind, topo.stitch[row], kind0, W * w);
  out[oEnd - 3] = J[0]; out[oEnd - 1] = J[2];
  out[oEnd] = J[3]; out[oEnd + 1] = J[4]; out[oEnd + 2] = J[5];
}
