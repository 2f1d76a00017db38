import type { FamilyPlan } from '../family';
import type { WarpKnitSpec } from '../spec-types';
import { readGuideBar, type GuideBar } from './guide-bar';
import { analyseLapping, type LappingAnalysis } from './lapping';
import { builtGuides, guideReach } from './built-guides';
import { lcm } from '../period/minimal-period';
import { planTiles } from '../period/tile-plan';

/** Above this many loops `replicate: "auto"` replicates, as the weft knit does (fuzzy-yarn paper §5.3). */
export const AUTO_REPLICATE_LOOPS = 500;

/** The warp-knit plan: the bars as parsed, their lapping analysis, and the whole fabric's figures. */
export interface WarpPlan extends FamilyPlan {
  bars: GuideBar[];
  lapping: LappingAnalysis;
}

/** Control points of a course (Table I: 8 for a stitched loop, Table II: 3 for an inlay). */
export const STITCHED_POINTS = 8;
export const INLAY_POINTS = 3;

export function warpPlan(spec: WarpKnitSpec): WarpPlan {
  const bars = spec.bars.map((b, i) => readGuideBar(i, b.name, b.chain, b.threading, 'bars', { cycles: spec.beds }));
  const lapping = analyseLapping(bars, 'bars', spec.beds);
  let loops = 0;
  let controlPoints = 0;
  let strands = 0;
  const built = builtGuides(bars, lapping, spec.wales);
  bars.forEach((_, k) => {
    const cycles = lapping.bars[k].courses;
    let stitched = 0;
    let laid = 0;
    for (let c = 0; c < spec.courses * lapping.cycles; c++) {
      const cycle = cycles[c % cycles.length];
      if (cycle.idle) continue;
      if (cycle.stitched) stitched++;
      else laid++;
    }
    for (let g = 0; g < spec.wales; g++) {
      if (!built(k, g)) continue;
      strands++;
      loops += stitched;
      controlPoints += stitched * STITCHED_POINTS + laid * INLAY_POINTS;
    }
  });
  // The structure repeats every lapping repeat of courses and every lcm of the threadings of
  // guides. The first and the last course need a border strip (no underlap comes into the first,
  // none leaves the last), and so do the guides as far as a yarn reaches sideways (an edge inlay
  // is left out: built-guides.ts).
  const period = { wales: bars.reduce((r, b) => lcm(r, b.threading.pattern.length), 1), courses: lapping.courses / lapping.cycles };
  const tiles = planTiles(spec.wales, spec.courses, period, { wales: guideReach(lapping), courses: 1 });
  const wanted = spec.replicate === 'always' || (spec.replicate === 'auto' && loops > AUTO_REPLICATE_LOOPS);
  return { bars, lapping, period, tiles, replicated: wanted && tiles !== null, loops, controlPoints, yarnPieces: strands, grid: { wales: spec.wales, courses: spec.courses } };
}
