import { takeFloat64 } from '../../yarn/typed-array-pool';
import type { AppearanceInfo, FamilyGeometry, Patch, PatchInstance, Strand } from '../family';
import { proxySize, type AxisSplit } from '../period/tile-plan';
import type { WeftKnitSpec, YarnSpec } from '../spec-types';
import { baseRepeatLength } from '../sweep-strands';
import { knitCenterlines } from './knit-centerlines';
import type { KnitPlan } from './knit-plan';
import { carryTurns, courseRuns, type CarryTurn, type YarnRun } from './layout/yarn-runs';
import { selvedgeTurns } from './layout/selvedge-turns';

/** A piece of one axis of the fabric: loops [from, to) of the built grid, drawn at these steps. */
interface AxisRegion {
  from: number;
  to: number;
  steps: number[];
}

/** Loop by loop: the whole axis, once. Replicated: low strip, tile (repeated), high strip (after the last tile). */
function axisRegions(size: number, split: AxisSplit | null): AxisRegion[] {
  if (!split) return [{ from: 0, to: size, steps: [0] }];
  const { low, tile, repeats } = split;
  const steps = Array.from({ length: repeats }, (_, i) => i * tile);
  return [
    { from: 0, to: low, steps: [0] },
    { from: low, to: low + tile, steps },
    { from: low + tile, to: low + tile + split.high, steps: [(repeats - 1) * tile] },
  ];
}

/** Samples of a turn up one course; a carry past more courses gets more (it runs further). */
export const TURN_SAMPLES = 9;
/** how far (× loop height) a selvedge turn reaches out past the edge sinker. */
const SELVEDGE_REACH = 0.3;

/** Samples of a hop of a carry (from a course end out to the carry's lane, or back in). */
const HOP_SAMPLES = 8;

export function turnSamples(t: CarryTurn): number {
  const g = t.upper - t.course;
  // a carry past other yarns' courses: a hop out, the run up its lane (two samples a course), a hop in
  return g === 1 ? TURN_SAMPLES : 2 * HOP_SAMPLES - 2 + 2 * g + 1;
}

/** Where a turn starts and ends: a sample of each course, with its tangent, in fabric mm. */
interface TurnEnds {
  p0: ArrayLike<number>;
  t0: ArrayLike<number>;
  p3: ArrayLike<number>;
  t3: ArrayLike<number>;
}

/**
 * A yarn carried up to a later course (a turn of layout/yarn-runs.ts or selvedge-turns.ts): a
 * cubic Bézier leaving the lower course at the wale boundary the way the yarn was going, and
 * entering the upper course the way that course is knitted (back the other way). Inside the
 * fabric (intarsia) it is bowed behind the fabric by `back` (a core diameter) so it passes behind
 * the loops' sinkers instead of through them; at a selvedge nothing lies beyond the edge loop.
 */
function writeTurn(out: Float64Array, tangents: Float64Array, e: TurnEnds, samples: number, rightward: boolean, reach: number, back: number): void {
  const sign = rightward ? 1 : -1;
  const n0 = Math.hypot(e.t0[0], e.t0[1], e.t0[2]);
  const n3 = Math.hypot(e.t3[0], e.t3[1], e.t3[2]);
  const c0 = [0, 1, 2].map((k) => e.p0[k]);
  const c3 = [0, 1, 2].map((k) => e.p3[k]);
  const c1 = [0, 1, 2].map((k) => c0[k] + ((sign * e.t0[k]) / n0) * reach + (k === 2 ? -back : 0));
  const c2 = [0, 1, 2].map((k) => c3[k] + ((sign * e.t3[k]) / n3) * reach + (k === 2 ? -back : 0));
  for (let i = 0; i < samples; i++) {
    const u = i / (samples - 1);
    const v = 1 - u;
    for (let k = 0; k < 3; k++) {
      out[3 * i + k] = v * v * v * c0[k] + 3 * v * v * u * c1[k] + 3 * v * u * u * c2[k] + u * u * u * c3[k];
      tangents[3 * i + k] = 3 * (v * v * (c1[k] - c0[k]) + 2 * v * u * (c2[k] - c1[k]) + u * u * (c3[k] - c2[k]));
    }
  }
}

/**
 * A selvedge carry (a stripe's yarn carried up the side past the courses other yarns knit): it
 * hops from the lower course's end to its own lane beside the edge, runs straight up the lane and
 * hops into the upper course. Two yarns carried over interleaved courses must cross in the
 * fabric's plane (one enters a course between the other's ends); the lanes lie round the
 * deepest course end of the side (knit and purl courses end at different depths) at one radius,
 * from straight out to 45° out-and-back, spaced so that every hop, running to its own lane,
 * passes the others' lanes more than a core diameter away (measured ≥ 0.96·(r1 + r2) over
 * jersey, ribs, garter and seed with 2–4 yarns, tests/unit/fabric/selvedge.test.ts).
 * The hops leave and enter along the course's own tangent, turned toward the lane.
 */
function writeCarry(out: Float64Array, tangents: Float64Array, e: TurnEnds, samples: number, rightward: boolean, lane: { x: number; z: number }, back: number): void {
  const sign = rightward ? 1 : -1;
  const g = samples - 2 * HOP_SAMPLES + 2; // vertical samples
  const a = [e.p0[0] + sign * lane.x, 0, back + lane.z];
  const rise = e.p3[1] - e.p0[1];
  const lift = Math.min(0.2 * rise, 0.5 * Math.hypot(lane.x, lane.z));
  const A = [a[0], e.p0[1] + lift, a[2]];
  const B = [a[0], e.p3[1] - lift, a[2]];
  const hop = (from: ArrayLike<number>, tan: ArrayLike<number>, to: number[], up: number, at: number, reverse: boolean): void => {
    const n = Math.hypot(tan[0], tan[1], tan[2]);
    const chord = Math.hypot(to[0] - from[0], to[2] - from[2]);
    // leave along the course tangent, bent halfway toward the lane
    const dir = [0, 1, 2].map((k) => (sign * tan[k]) / n + (k === 1 ? 0 : (to[k] - from[k]) / Math.max(chord, 1e-9)));
    const dl = Math.hypot(dir[0], dir[1], dir[2]);
    const c1 = [0, 1, 2].map((k) => from[k] + (dir[k] / dl) * 0.4 * chord);
    const c2 = [to[0], to[1] - up * 0.4 * lift, to[2]];
    const c0 = [from[0], from[1], from[2]];
    for (let i = 0; i < HOP_SAMPLES; i++) {
      const u0 = i / (HOP_SAMPLES - 1);
      const u = reverse ? 1 - u0 : u0;
      const v = 1 - u;
      const o = 3 * (at + i);
      for (let k = 0; k < 3; k++) {
        out[o + k] = v * v * v * c0[k] + 3 * v * v * u * c1[k] + 3 * v * u * u * c2[k] + u * u * u * to[k];
        const d = 3 * (v * v * (c1[k] - c0[k]) + 2 * v * u * (c2[k] - c1[k]) + u * u * (to[k] - c2[k]));
        tangents[o + k] = reverse ? -d : d;
      }
    }
  };
  hop(e.p0, e.t0, A, 1, 0, false);
  for (let i = 1; i < g - 1; i++) {
    const u = i / (g - 1);
    const o = 3 * (HOP_SAMPLES - 1 + i);
    for (let k = 0; k < 3; k++) {
      out[o + k] = A[k] + u * (B[k] - A[k]);
      tangents[o + k] = B[k] - A[k];
    }
  }
  // the hop in, made from the upper course end out to the lane and written backwards (the
  // stored course runs the other way from how it is entered, so sign × its tangent points out)
  hop(e.p3, e.t3, B, -1, samples - HOP_SAMPLES, true);
}

/** The lanes spread from straight out (0) to this far round toward the back; the radius keeps neighbours 1.6 D apart. */
const LANE_SPREAD = Math.PI / 4;
/** the least lane radius, core diameters. */
const LANE_RADIUS = 2.5;

/** The lane of a carry, round the edge sinker (see writeCarry), for lane `i` of `lanes`. */
function carryLane(i: number, lanes: number, D: number): { x: number; z: number } {
  if (lanes <= 1) return { x: LANE_RADIUS * D, z: 0 };
  const step = LANE_SPREAD / (lanes - 1);
  const radius = Math.max(LANE_RADIUS, 1.6 / Math.sin(step)) * D;
  const angle = i * step;
  return { x: radius * Math.cos(angle), z: -radius * Math.sin(angle) };
}

/**
 * Where a course of the whole fabric lies in the built grid: its row there and the offset (mm)
 * that carries it back. Loop by loop the grid is the fabric; replicated, a course inside the tiles
 * is a tile's course moved up by whole tiles, and one in the top strip the proxy's moved up by
 * the tiles left out.
 */
function builtCourse(c: number, split: AxisSplit | null, h: number): { row: number; dy: number } {
  if (!split) return { row: c, dy: 0 };
  const { low, tile, repeats } = split;
  if (c < low) return { row: c, dy: 0 };
  const k = c >= low + repeats * tile ? repeats - 1 : Math.floor((c - low) / tile);
  return { row: c - k * tile, dy: k * tile * h };
}

/**
 * A weft knit's strands (§4.3 of the fuzzy-yarn paper): every course a chain of 9-point NURBS
 * loops, sampled; each run of stitches of one yarn is a strand framed loop by loop (tubes
 * rotation-minimizing with the twist taken out per loop, ribbons fabric-aligned so they face the
 * viewer as in Fig. 7), and each intarsia turn another.
 *
 * Loop by loop, every course is built. Replicated (§5.3, Table 1), only the small proxy fabric of
 * tile-plan.ts is built and cut into nine patches — corners, edge strips and the tile — each
 * drawn at its instances' translations; a patch's geometry is exactly the whole fabric's there.
 * Texture: u runs with arc length along each course; where the fabric has a tile, each yarn's
 * repeat length in course c is stretched (by under half a repeat per tile) so that a tile's arc
 * holds a whole number of repeats, in both modes, so instances continue the texture seamlessly.
 */
export function knitStrands(spec: WeftKnitSpec, plan: KnitPlan, appearanceOf: (yarn: YarnSpec) => AppearanceInfo, onProgress?: (fraction: number) => void): FamilyGeometry {
  const { loop, mesh } = spec;
  const S = mesh.samplesPerLoop;
  const tiles = plan.tiles;
  const size = plan.replicated && tiles ? proxySize(tiles) : { wales: spec.wales, courses: spec.courses };
  const lines = knitCenterlines(spec.chart, size.wales, size.courses, loop, S, spec.edges === 'selvedge');
  const n = lines.samplesPerCourse;
  onProgress?.(0.25);

  // Arc length from each course's start, per sample (texture u and the tile's repeat count).
  const arcs = takeFloat64(n * size.courses);
  for (let c = 0; c < size.courses; c++) {
    const p = lines.positions;
    let a = 0;
    arcs[c * n] = 0;
    for (let i = 1, q = 3 * c * n + 3; i < n; i++, q += 3) {
      const dx = p[q] - p[q - 3];
      const dy = p[q + 1] - p[q - 2];
      const dz = p[q + 2] - p[q - 1];
      a += Math.sqrt(dx * dx + dy * dy + dz * dz);
      arcs[c * n + i] = a;
    }
  }
  const yarnInfo = spec.yarns.map((yarn) => ({ yarn, repeat: baseRepeatLength(yarn, appearanceOf(yarn)), frames: yarn.model === 'tube' || yarn.model === 'plied' ? ('rmf' as const) : ('fabric' as const) }));
  const repeatIn = (yi: number, c: number): number => {
    const base = yarnInfo[yi].repeat;
    if (!tiles) return base;
    // course c's tile arc, in the grid being built (the real fabric's course maps to the same row)
    const from = tiles.wales.low * S;
    const L = arcs[c * n + from + tiles.wales.tile * S] - arcs[c * n + from];
    return L / Math.max(1, Math.round(L / base));
  };

  const xs = axisRegions(size.wales, plan.replicated ? tiles!.wales : null);
  const ys = axisRegions(size.courses, plan.replicated ? tiles!.courses : null);

  // Intarsia turns (blocks only: stripes and yarns in turn knit whole courses).
  const turns: CarryTurn[][] = [];
  if (spec.blocks) {
    let lower = courseRuns(plan.assignment, 0, 0, size.wales);
    for (let c = 0; c + 1 < size.courses; c++) {
      const upper = courseRuns(plan.assignment, c + 1, 0, size.wales);
      turns.push(carryTurns(lower, upper, c, size.wales));
      lower = upper;
    }
  }
  const turnCount = turns.reduce((k, t) => k + t.length, 0);
  const turnLines = takeFloat64(3 * TURN_SAMPLES * turnCount);
  const turnTangents = takeFloat64(3 * TURN_SAMPLES * turnCount);
  let turnsMade = 0;
  const P = lines.positions;
  const T = lines.tangents;

  // Selvedges: the turns at the fabric's sides, over the whole fabric's courses. Each goes into
  // the patch that holds its lower course's first copy (the side strips), so its copies are the
  // patch's; the upper end is read from the built course the real one is a copy of, moved back
  // into the patch's frame, so a copy of the turn ends where that copy's upper course starts.
  const courseSplit = plan.replicated ? tiles!.courses : null;
  const sides = spec.edges === 'selvedge' ? selvedgeTurns(plan.assignment, spec.courses, spec.wales, spec.blocks !== undefined) : [];
  const sidesAt = new Map<number, CarryTurn[]>();
  for (const t of sides) {
    const { row, dy } = builtCourse(t.course, courseSplit, loop.height);
    const ry = ys.find((r) => row >= r.from && row < r.to)!;
    // one representative per built row: the copy the patch's first instance draws
    if (dy !== ry.steps[0] * loop.height) continue;
    sidesAt.set(row, [...(sidesAt.get(row) ?? []), t]);
  }
  const sideCount = [...sidesAt.values()].reduce((k, list) => k + list.reduce((j, t) => j + turnSamples(t), 0), 0);
  const sideLines = takeFloat64(3 * sideCount);
  const sideTangents = takeFloat64(3 * sideCount);
  let sideAt = 0;
  // the yarns carried up the sides, each in its own lane (sized by the thickest)
  const laneOf = new Map<number, number>();
  for (const t of sides) if (t.upper - t.course > 1 && !laneOf.has(t.yarn)) laneOf.set(t.yarn, laneOf.size);
  const laneDiameter = Math.max(...spec.yarns.map((y) => y.coreDiameter));
  // the lanes lie round the deepest course end of their side (knit and purl courses end at different depths)
  let backLeft = Infinity;
  let backRight = Infinity;
  for (let c = 0; c < size.courses; c++) {
    backLeft = Math.min(backLeft, P[3 * c * n + 2]);
    backRight = Math.min(backRight, P[3 * (c * n + size.wales * S) + 2]);
  }
  /** A selvedge turn's end at wale boundary `wale` of real course `course`, in the frame of a patch whose first copy is `step` courses up. */
  const sideEnd = (course: number, wale: number, step: number): { p: number[]; t: ArrayLike<number> } => {
    const { row, dy } = builtCourse(course, courseSplit, loop.height);
    const q = 3 * (row * n + (wale === 0 ? 0 : size.wales * S));
    return { p: [P[q], P[q + 1] + dy - step * loop.height, P[q + 2]], t: T.subarray(q, q + 3) };
  };

  const patches: Patch[] = [];
  for (const ry of ys) {
    for (const rx of xs) {
      const strands: Strand[] = [];
      // Runs of one yarn along each course of this patch, then the block turns that start in it.
      const runs: YarnRun[] = [];
      for (let c = ry.from; c < ry.to; c++) runs.push(...courseRuns(plan.assignment, c, rx.from, rx.to));
      for (const r of runs) {
        const first = r.from * S;
        const c = r.course;
        const repeatLength = repeatIn(r.yarn, c);
        strands.push({
          yarn: r.yarn,
          positions: lines.positions.subarray(c * n * 3, (c + 1) * n * 3),
          tangents: lines.tangents.subarray(c * n * 3, (c + 1) * n * 3),
          offset: first,
          count: (r.to - r.from) * S + 1,
          frames: { kind: yarnInfo[r.yarn].frames, span: S },
          repeatLength,
          uStart: arcs[c * n + first] / repeatLength,
          row: c,
          firstSample: first,
        });
      }
      for (let c = ry.from; c < ry.to; c++) {
        for (const t of turns[c] ?? []) {
          if (!(t.from > rx.from && t.from <= rx.to)) continue;
          const at = 3 * TURN_SAMPLES * turnsMade++;
          const line = turnLines.subarray(at, at + 3 * TURN_SAMPLES);
          const tangents = turnTangents.subarray(at, at + 3 * TURN_SAMPLES);
          const a = 3 * (t.course * n + t.from * S);
          const b = 3 * (t.upper * n + t.to * S);
          const ends = { p0: P.subarray(a, a + 3), t0: T.subarray(a, a + 3), p3: P.subarray(b, b + 3), t3: T.subarray(b, b + 3) };
          writeTurn(line, tangents, ends, TURN_SAMPLES, t.rightward, 0.45 * loop.height, yarnInfo[t.yarn].yarn.coreDiameter);
          strands.push(turnStrand(t, line, tangents, TURN_SAMPLES));
        }
      }
      for (let c = ry.from; c < ry.to; c++) {
        for (const t of sidesAt.get(c) ?? []) {
          // the left side lies in the first wale region, the right side in the last
          if (t.from === 0 ? rx.from !== 0 : rx.to !== size.wales) continue;
          const k = turnSamples(t);
          const line = sideLines.subarray(3 * sideAt, 3 * (sideAt + k));
          const tangents = sideTangents.subarray(3 * sideAt, 3 * (sideAt + k));
          sideAt += k;
          const lo = sideEnd(t.course, t.from, ry.steps[0]);
          const hi = sideEnd(t.upper, t.to, ry.steps[0]);
          const ends = { p0: lo.p, t0: lo.t, p3: hi.p, t3: hi.t };
          // a yarn carried past other yarns' courses keeps to its own lane
          if (t.upper - t.course > 1) writeCarry(line, tangents, ends, k, t.rightward, carryLane(laneOf.get(t.yarn) ?? 0, laneOf.size, laneDiameter), t.from === 0 ? backLeft : backRight);
          else writeTurn(line, tangents, ends, k, t.rightward, SELVEDGE_REACH * loop.height, 0);
          // in the dump's order of the built grid (the instances add their steps)
          strands.push(turnStrand({ ...t, course: c, from: t.from === 0 ? 0 : size.wales }, line, tangents, k));
        }
      }
      patches.push({ strands, instances: instancesOf(ry.steps, rx.steps, loop, S) });
    }
  }

  /** A turn as a strand of its own (a piece of the dump that joins the courses it links). */
  function turnStrand(t: CarryTurn, line: Float64Array, tangents: Float64Array, count: number): Strand {
    const info = yarnInfo[t.yarn];
    return { yarn: t.yarn, positions: line, tangents, offset: 0, count, frames: { kind: info.frames, span: count - 1 }, repeatLength: info.repeat, uStart: 0, row: t.course, firstSample: t.from * S, carry: true };
  }

  // Centerline samples stay alive in the pieces; the rest is scratch for the sweep.
  return {
    role: 'course',
    patches,
    storage: [lines.positions, turnLines, sideLines],
    scratch: [lines.controlPoints, lines.tangents, arcs, turnTangents, sideTangents],
  };
}

/** Instance steps of a patch: every course step × every wale step (null for a patch drawn once where it is). */
/** A patch's copies, `courseSteps` × `waleSteps` loops away: a course step is a row of the dump, a wale S samples along it. */
function instancesOf(courseSteps: number[], waleSteps: number[], loop: { width: number; height: number }, S: number): PatchInstance[] | null {
  if (courseSteps.length === 1 && waleSteps.length === 1 && courseSteps[0] === 0 && waleSteps[0] === 0) return null;
  const out: PatchInstance[] = [];
  for (const dc of courseSteps) for (const dw of waleSteps) out.push({ row: dc, sample: dw * S, x: dw * loop.width, y: dc * loop.height });
  return out;
}
