import { createUniformLoopSampler } from '../../loops/uniform-loop-sampler';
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

export function knitCenterlines(chart: ChartSpecValue, wales: number, courses: number, loop: WeftLoopParams, samplesPerLoop: number): KnitCenterlines {
  const topology = knitTopology(tiledChart(chartOf(chart), wales, courses, chart.cutCables ?? 'plain'));
  const sampler = createUniformLoopSampler({ samplesPerLoop });
  const pointsPerCourse = courseControlPointCount(wales);
  const samplesPerCourse = sampler.sampleCount(wales);
  // Pooled storage (see typed-array-pool.ts): every element is written below.
  const controlPoints = takeFloat64(pointsPerCourse * courses * 3);
  const positions = takeFloat64(samplesPerCourse * courses * 3);
  const tangents = takeFloat64(samplesPerCourse * courses * 3);
  for (let c = 0; c < courses; c++) {
    writeStitchCourse(controlPoints, c * pointsPerCourse, topology, c, loop);
    sampler.sample(controlPoints, null, wales, positions, tangents, c * pointsPerCourse, c * samplesPerCourse);
  }
  return { topology, controlPoints, positions, tangents, samplesPerCourse, pointsPerCourse };
}
