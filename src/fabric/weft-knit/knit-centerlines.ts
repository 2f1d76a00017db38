import { createUniformLoopSampler, type UniformLoopSampler } from '../../loops/uniform-loop-sampler';
import { courseControlPointCount, type WeftLoopParams } from './weft-loop';
import { takeFloat64 } from '../../yarn/typed-array-pool';
import { chartOf } from './chart/chart-spec';
import { tiledChart } from './chart/tiled-chart';
import type { ChartSpecValue } from '../spec-types';
import { knitTopology, type KnitTopology } from './knit-topology';
import { writeStitchCourse } from './stitch-loops';

/**
 * Centerlines of a weft-knitted fabric from its stitch chart: one course per row, each a chain of
 * 9-point NURBS loops (§4.3 of the fuzzy-yarn paper). Course i sits at y = i·h; loop k of every
 * course at x = k·w.
 */
export interface KnitCenterlines {
  topology: KnitTopology;
  /** control points of every course, xyz, course after course (8W+1 per course). */
  controlPoints: Float64Array;
  /** samples of every course, xyz, course after course (samplesPerLoop·W + 1 per course). */
  positions: Float64Array;
  /** unit tangents at the samples, same layout. */
  tangents: Float64Array;
  samplesPerCourse: number;
  pointsPerCourse: number;
}

/**
 * The cast-on (a finished bottom edge, `edges: "selvedge"`): the first course has no loops
 * below for its sinker loops to wrap round, so instead of a straight bar behind the fabric each
 * sinker is drawn down and toward the fabric's middle into a rounded bump, the row of small
 * loops a cast-on leaves along the bottom. Each sinker point moves with its two neighbours (P8,
 * P9 = P1′, P2′) by one offset, so the joins stay C¹; nothing else lies below the first course.
 */
export const CAST_ON = {
  /** how far the sinker bumps hang below the course baseline, course heights. */
  drop: 0.3,
  /** share of the sinker's depth taken back toward the fabric's middle plane. */
  flatten: 0.6,
} as const;

function castOnFirstCourse(points: Float64Array, wales: number, loop: WeftLoopParams): void {
  for (let k = 0; k <= wales; k++) {
    const sinker = 8 * k;
    const dz = -CAST_ON.flatten * points[3 * sinker + 2];
    for (const i of [sinker - 1, sinker, sinker + 1]) {
      if (i < 0 || i > 8 * wales) continue;
      points[3 * i + 1] -= CAST_ON.drop * loop.height;
      points[3 * i + 2] += dz;
    }
  }
}

/** One sampler per sample count, kept: its basis tables are read-only, and a kept closure stays optimized across builds. */
const samplers = new Map<number, UniformLoopSampler>();

function samplerFor(samplesPerLoop: number): UniformLoopSampler {
  let s = samplers.get(samplesPerLoop);
  if (!s) samplers.set(samplesPerLoop, (s = createUniformLoopSampler({ samplesPerLoop })));
  return s;
}

export function knitCenterlines(chart: ChartSpecValue, wales: number, courses: number, loop: WeftLoopParams, samplesPerLoop: number, castOn = false): KnitCenterlines {
  const topology = knitTopology(tiledChart(chartOf(chart), wales, courses, chart.cutCables ?? 'plain'));
  const sampler = samplerFor(samplesPerLoop);
  const pointsPerCourse = courseControlPointCount(wales);
  const samplesPerCourse = sampler.sampleCount(wales);
  // Pooled storage (see typed-array-pool.ts): every element is written below.
  const controlPoints = takeFloat64(pointsPerCourse * courses * 3);
  const positions = takeFloat64(samplesPerCourse * courses * 3);
  const tangents = takeFloat64(samplesPerCourse * courses * 3);
  // Every course's control points, then every course sampled: two tight loops run about twice as
  // fast as one that alternates (measured, 100 × 100), and a course's samples read its points alone.
  for (let c = 0; c < courses; c++) writeStitchCourse(controlPoints, c * pointsPerCourse, topology, c, loop);
  if (castOn) castOnFirstCourse(controlPoints, wales, loop);
  for (let c = 0; c < courses; c++) sampler.sample(controlPoints, null, wales, positions, tangents, c * pointsPerCourse, c * samplesPerCourse);
  return { topology, controlPoints, positions, tangents, samplesPerCourse, pointsPerCourse };
}
