import { chartOf } from './chart/chart-spec';
import { yarnAssignment, yarnAt, type YarnAssignment } from './layout/yarn-layout';
import type { FamilyPlan } from '../family';
import { planTiles } from '../period/tile-plan';
import { carryTurns, courseRuns } from './layout/yarn-runs';
import { selvedgeTurns } from './layout/selvedge-turns';
import { contextMargins } from './context-margins';
import { knitPeriod } from './knit-period';
import type { WeftKnitSpec } from '../spec-types';
import type { StitchChart } from './chart/stitch-chart';

/** The paper's threshold: "when the number of yarn loops … exceeds 500" replication takes over (§5.3). */
export const AUTO_REPLICATE_LOOPS = 500;

/** The family plan (period of chart × yarns, tiles, whole-fabric figures) with the chart and yarn layout it came from. */
export interface KnitPlan extends FamilyPlan {
  chart: StitchChart;
  assignment: YarnAssignment;
}

export function knitPlan(spec: WeftKnitSpec): KnitPlan {
  const chart = chartOf(spec.chart);
  const assignment = yarnAssignment(spec);
  const found = knitPeriod(chart, assignment);
  // Knitted flat, a yarn turns at alternate ends (yarn-runs.ts, selvedge-turns.ts): a tile must
  // span a whole number of those back-and-forth cycles to repeat the turns.
  const period = found && !turnsRepeat(spec, assignment, found.courses) ? { ...found, courses: 2 * found.courses } : found;
  const tiles = planTiles(spec.wales, spec.courses, period, contextMargins(chart));
  const wanted = spec.replicate === 'always' || (spec.replicate === 'auto' && spec.wales * spec.courses > AUTO_REPLICATE_LOOPS);
  return {
    chart,
    assignment,
    period,
    tiles,
    replicated: wanted && tiles !== null,
    loops: spec.wales * spec.courses,
    // the whole fabric's, 8W + 1 per course (Table 1), however many are computed
    controlPoints: (8 * spec.wales + 1) * spec.courses,
    yarnPieces: yarnPieceCount(spec, assignment),
    grid: { wales: spec.wales, courses: spec.courses },
  };
}

/**
 * Whether `courses` courses (a multiple of the layout's height) bring every turn back to the
 * same side: blocks turn by the course's parity, so an even count; whole courses with
 * selvedges turn by each yarn's own count of courses, so an even count of each yarn's.
 */
function turnsRepeat(spec: WeftKnitSpec, a: YarnAssignment, courses: number): boolean {
  if (spec.blocks) return courses % 2 === 0;
  if (spec.edges !== 'selvedge') return true;
  const counts = new Map<number, number>();
  for (let c = 0; c < courses; c++) counts.set(yarnAt(a, c, 0), (counts.get(yarnAt(a, c, 0)) ?? 0) + 1);
  return [...counts.values()].every((k) => k % 2 === 0);
}

/**
 * Continuous yarns of the whole fabric (the dump's entries), counted from the layout rather than
 * the built patches: per course one per run of stitches of one yarn (from the layout's period),
 * less one for every turn, each of which joins the run it leaves to the one it enters: the blocks'
 * turns inside the fabric (repeating every lcm(layout height, 2) courses) and the selvedges.
 */
function yarnPieceCount(spec: WeftKnitSpec, a: YarnAssignment): number {
  const { wales, courses } = spec;
  const blocks = spec.blocks !== undefined;
  const cycle = blocks ? (a.height % 2 === 0 ? a.height : 2 * a.height) : a.height;
  const runs = Array.from({ length: cycle + 1 }, (_, r) => courseRuns(a, r, 0, wales));
  const turns = runs.slice(0, cycle).map((lower, r) => (blocks ? carryTurns(lower, runs[r + 1], r, wales).length : 0));
  let total = 0;
  for (let c = 0; c < courses; c++) total += runs[c % cycle].length - (c + 1 < courses ? turns[c % cycle] : 0);
  if (spec.edges === 'selvedge') total -= selvedgeTurns(a, courses, wales, blocks).length;
  return total;
}
