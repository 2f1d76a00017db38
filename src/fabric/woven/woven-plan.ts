import type { FamilyPlan } from '../family';
import { lcm, type Period } from '../period/minimal-period';
import { planTiles } from '../period/tile-plan';
import type { WovenSpec } from '../spec-types';
import { dodgeTurns, flipFloatEnd, isFloatEnd } from './float-ends';
import { assignFloatLevels } from './float-levels';
import { relaxAuxiliaryPoints, type RelaxedContact } from './float-relaxation';
import { weftTrajectories, type WeftTrajectory } from './segment-filling';
import { specWeave, wovenCells, type WovenCells } from './woven-cells';
import { wovenDims, type WovenDims } from './woven-geometry';

/** Above this many crossings `replicate: "auto"` replicates (a 23 × 23 cloth), as the knits do above 500 loops. */
export const AUTO_REPLICATE_CROSSINGS = 500;

/**
 * How the wefts run: "trajectories", each class's weft turning from row to row (segment filling,
 * or one shuttle per weft yarn turning at the selvedges); "cut", each pick its own length of weft
 * from selvedge to selvedge (a shuttleless loom, Fig. 1b).
 */
export type WeftMode = 'trajectories' | 'cut';

export interface WovenPlan extends FamilyPlan {
  cells: WovenCells;
  dims: WovenDims;
  mode: WeftMode;
  /** the whole fabric's weft trajectories (segment filling only: it is never replicated). */
  trajectories: WeftTrajectory[] | null;
}

/** `relax`: whether a pattern's wefts are laid out in full (float ends, levels, relaxation: laidOutPattern); the spec's checks need only the counts. */
export function wovenPlan(spec: WovenSpec, relax = true): WovenPlan {
  const cells = wovenCells(spec);
  const dims = wovenDims(spec, cells.classYarn);
  const mode: WeftMode = spec.regions || spec.weft.selvedge === 'turn' ? 'trajectories' : 'cut';
  const crossings = spec.ends * spec.picks;
  const grid = { wales: spec.ends, courses: spec.picks };
  if (spec.regions) {
    // a pattern's wefts wander over the whole cloth: nothing repeats, it is built whole
    const trajectories = relax ? laidOutPattern(spec, cells, dims) : weftTrajectories(cells, dims);
    const keys = trajectories.reduce((n, t) => n + t.keys.length, 0);
    return { cells, dims, mode, trajectories, period: null, tiles: null, replicated: false, loops: crossings, controlPoints: keys + crossings, yarnPieces: trajectories.length + spec.ends, grid };
  }
  const period = wovenPeriod(spec, mode);
  // A weft crossing's tangent looks one end on each side, and a piece ends on the first crossing of
  // the next band: two border ends each side keep that crossing's neighbours the whole cloth's
  // (not the selvedge return's). Picks are cut one by one, so one border pick does.
  const tiles = planTiles(spec.ends, spec.picks, period, { wales: 2, courses: 1 });
  const wanted = spec.replicate === 'always' || (spec.replicate === 'auto' && crossings > AUTO_REPLICATE_CROSSINGS);
  // a weft of trajectories has one return between consecutive picks of its yarn
  const returns = mode === 'cut' ? 0 : spec.picks - cells.classes;
  const wefts = mode === 'cut' ? spec.picks : cells.classes;
  return { cells, dims, mode, trajectories: null, period, tiles, replicated: wanted && tiles !== null, loops: crossings, controlPoints: 2 * crossings + returns, yarnPieces: wefts + spec.ends, grid };
}

/**
 * A pattern's wefts laid out (segment-filling.ts), their float ends moved clear of other wefts'
 * turns (float-ends.ts), floats put on levels (float-levels.ts) and contacts relaxed
 * (float-relaxation.ts: half a second or so for a 200 × 200 pattern), laid out again where two
 * wefts are left too close (repairedLayout). The last layout is kept: a
 * rebuild that changes nothing it depends on — colours, appearance, fuzz, the mesh — reuses it.
 */
let lastLayout: { key: string; trajectories: WeftTrajectory[] } | null = null;

function laidOutPattern(spec: WovenSpec, cells: WovenCells, dims: WovenDims): WeftTrajectory[] {
  const { ends, picks, weave, warp, weft, regions } = spec;
  const diameters = spec.yarns.map((y) => [y.id, y.coreDiameter, y.flatness ?? 1]);
  const key = JSON.stringify({ ends, picks, weave, warp, weft, regions, diameters });
  if (lastLayout?.key === key) return lastLayout.trajectories;
  const laidOut = weftTrajectories(cells, dims);
  dodgeTurns(laidOut);
  const trajectories = repairedLayout(laidOut, cells, dims);
  lastLayout = { key, trajectories };
  return trajectories;
}

/** Below this × (r1 + r2) after the relaxation, the wefts there are laid out again another way. */
const REPAIR_BELOW = 0.92;
/**
 * At most this many layouts tried in all, up to REPAIR_FULL_CELLS cells; fewer above (each is a
 * float-level pass and a relaxation of the whole cloth: a 200 × 200 pattern tries at most 3, about
 * a second more).
 */
const REPAIR_TRIALS = 12;
const REPAIR_FULL_CELLS = 10_000;

/**
 * Levels and relaxation (float-levels.ts, float-relaxation.ts); where two wefts are still left
 * closer than REPAIR_BELOW, which no level or push parts (two floats interlocked like chain links,
 * each one's dive under the other's run), a float end next to that contact goes to the other side
 * of its pick and the cloth is laid out again, keeping the best layout — a round at a time, a
 * float end flipped a round, until it clears or no flip helps (REPAIR_TRIALS in all, fewer on a big cloth).
 */
function repairedLayout(dodged: readonly WeftTrajectory[], cells: WovenCells, dims: WovenDims): WeftTrajectory[] {
  const trial = (flips: ReadonlyArray<{ weft: number; key: number }>): { trajectories: WeftTrajectory[]; contact: RelaxedContact } => {
    const trajectories = dodged.map((t) => ({ cls: t.cls, keys: t.keys.map((k) => ({ ...k })) }));
    for (const f of flips) flipFloatEnd(trajectories[f.weft].keys, f.key);
    assignFloatLevels(trajectories, dims);
    return { trajectories, contact: relaxAuxiliaryPoints(trajectories, cells, dims) };
  };
  const maxTrials = Math.max(2, Math.round(REPAIR_TRIALS * Math.min(1, REPAIR_FULL_CELLS / (cells.ends * cells.picks))));
  let flips: Array<{ weft: number; key: number }> = [];
  let best = trial(flips);
  let trials = 1;
  while (best.contact.ratio < REPAIR_BELOW && trials < maxTrials) {
    // the float ends on or next to the closest contact's segments, of both wefts
    const candidates: Array<{ weft: number; key: number }> = [];
    for (const { weft, key } of best.contact.keys) {
      const keys = dodged[weft].keys;
      for (let k = key - 2; k <= key + 3; k++) {
        if (k > 0 && k < keys.length - 1 && isFloatEnd(keys, k) && !flips.some((f) => f.weft === weft && f.key === k)) candidates.push({ weft, key: k });
      }
    }
    let round: typeof best | null = null;
    let roundFlips = flips;
    for (const c of candidates) {
      if (trials >= maxTrials) break;
      const t = trial([...flips, c]);
      trials++;
      if (t.contact.ratio > (round ?? best).contact.ratio + 0.005) [round, roundFlips] = [t, [...flips, c]];
    }
    if (round === null) break;
    [best, flips] = [round, roundFlips];
  }
  return best.trajectories;
}

/**
 * The ordinary cloth repeats with its weave, its warp and weft yarn orders, and — when a shuttle
 * turns at the selvedges — the direction of its picks: a weft yarn with an odd number of picks in
 * the weft order comes back the other way round after one order, so then it takes two.
 */
function wovenPeriod(spec: WovenSpec, mode: WeftMode): Period {
  const weave = specWeave(spec.weave.rows);
  const order = spec.weft.yarns;
  let weftOrder = order.length;
  if (mode === 'trajectories') {
    const counts = new Map<string, number>();
    for (const id of order) counts.set(id, (counts.get(id) ?? 0) + 1);
    if ([...counts.values()].some((c) => c % 2 === 1)) weftOrder *= 2;
  }
  return { wales: lcm(weave.ends, spec.warp.yarns.length), courses: lcm(weave.picks, weftOrder) };
}
