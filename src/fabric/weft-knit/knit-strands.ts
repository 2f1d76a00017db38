import { takeFloat64 } from '../../yarn/typed-array-pool';
import type { AppearanceInfo, FamilyGeometry, Patch, PatchInstance, Strand } from '../family';
import { proxySize, type AxisSplit } from '../period/tile-plan';
import type { WeftKnitSpec, YarnSpec } from '../spec-types';
import { baseRepeatLength } from '../sweep-strands';
import { knitCenterlines, type KnitCenterlines } from './knit-centerlines';
import type { KnitPlan } from './knit-plan';
import { carryTurns, courseRuns, type CarryTurn, type YarnRun } from './layout/yarn-runs';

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

/** Samples of a block turn. */
export const TURN_SAMPLES = 9;

/**
 * A block's yarn carried up to the next course (a turn of layout/yarn-runs.ts): a cubic Bézier
 * leaving course c at the wale boundary the way the yarn was going, and entering course c + 1
 * the way that course is knitted (back the other way), bowed behind the fabric by a core
 * diameter so it passes behind the loops' sinkers instead of through them.
 */
function writeTurn(out: Float64Array, tangents: Float64Array, lines: KnitCenterlines, n: number, S: number, t: CarryTurn, h: number, D: number): void {
  const P = lines.positions;
  const T = lines.tangents;
  const a = 3 * (t.course * n + t.from * S);
  const b = 3 * ((t.course + 1) * n + t.to * S);
  const sign = t.course % 2 === 0 ? 1 : -1; // leaving rightward after an even course
  const reach = 0.45 * h;
  const unit = (q: number, k: number): number => T[q + k] / Math.hypot(T[q], T[q + 1], T[q + 2]);
  const c0 = [0, 1, 2].map((k) => P[a + k]);
  const c3 = [0, 1, 2].map((k) => P[b + k]);
  const c1 = [0, 1, 2].map((k) => c0[k] + sign * unit(a, k) * reach + (k === 2 ? -D : 0));
  const c2 = [0, 1, 2].map((k) => c3[k] + sign * unit(b, k) * reach + (k === 2 ? -D : 0));
  for (let i = 0; i < TURN_SAMPLES; i++) {
    const u = i / (TURN_SAMPLES - 1);
    const v = 1 - u;
    for (let k = 0; k < 3; k++) {
      out[3 * i + k] = v * v * v * c0[k] + 3 * v * v * u * c1[k] + 3 * v * u * u * c2[k] + u * u * u * c3[k];
      tangents[3 * i + k] = 3 * (v * v * (c1[k] - c0[k]) + 2 * v * u * (c2[k] - c1[k]) + u * u * (c3[k] - c2[k]));
    }
  }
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
  const lines = knitCenterlines(spec.chart, size.wales, size.courses, loop, S);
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
          writeTurn(line, tangents, lines, n, S, t, loop.height, yarnInfo[t.yarn].yarn.coreDiameter);
          strands.push({ yarn: t.yarn, positions: line, tangents, offset: 0, count: TURN_SAMPLES, frames: { kind: yarnInfo[t.yarn].frames, span: TURN_SAMPLES - 1 }, repeatLength: yarnInfo[t.yarn].repeat, uStart: 0, row: t.course, firstSample: t.from * S, carry: true });
        }
      }
      patches.push({ strands, instances: instancesOf(ry.steps, rx.steps, loop, S) });
    }
  }
  // Centerline samples stay alive in the pieces; the rest is scratch for the sweep.
  return {
    role: 'course',
    patches,
    storage: [lines.positions, turnLines],
    scratch: [lines.controlPoints, lines.tangents, arcs, turnTangents],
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
