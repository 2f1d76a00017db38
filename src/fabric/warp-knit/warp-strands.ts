import { cardinalSampleCount, sampleCardinal } from '../../loops/cardinal';
import { takeFloat64 } from '../../yarn/typed-array-pool';
import type { AppearanceInfo, FamilyGeometry, Patch, PatchInstance, Strand } from '../family';
import type { AxisSplit } from '../period/tile-plan';
import type { WarpKnitSpec, YarnSpec } from '../spec-types';
import { baseRepeatLength } from '../sweep-strands';
import { needleSpaceX } from './needle-space';
import { warpLayout } from './warp-control-points';
import { warpPolygons } from './warp-polygons';
import type { WarpPlan } from './warp-plan';

/** Apart in the dump's sample order: guide g's samples are numbered from g × this. */
const GUIDE_SAMPLES = 1_000_000;

/**
 * A warp knit's strands (the warp-knit paper): every threaded guide of every bar carries one yarn
 * the length of the fabric, a Cardinal spline (Eq. 4) through its control polygon
 * (warp-polygons.ts), tension 1 on the roots and 0 elsewhere, framed course by course by the
 * recursive rotation frame with the bar's twist (Eq. 8–14).
 *
 * Replicated (plan.replicated): the structure repeats every period.wales guides and
 * period.courses courses and contacts are relaxed periodically, so a proxy fabric — border, one
 * tile and border on each axis, as the weft knit's (period/tile-plan.ts) — holds every piece: its
 * nine parts are drawn at the tile's repeats and the borders where they lie. Pieces meet on a
 * shared sample, so the dump joins them into each guide's yarn as the whole build gives it.
 */
export function warpStrands(spec: WarpKnitSpec, plan: WarpPlan, appearanceOf: (yarn: YarnSpec) => AppearanceInfo, onProgress?: (fraction: number) => void): FamilyGeometry {
  const S = Math.max(2, Math.round(spec.mesh.samplesPerLoop / 8));
  const yarnIndex = spec.bars.map((b) => spec.yarns.findIndex((y) => y.id === b.yarn));
  const repeats = spec.bars.map((_, k) => baseRepeatLength(spec.yarns[yarnIndex[k]], appearanceOf(spec.yarns[yarnIndex[k]])));
  const tiles = plan.replicated ? plan.tiles : null;
  const guides = tiles ? tiles.wales.low + tiles.wales.tile + tiles.wales.high : spec.wales;
  const courses = tiles ? tiles.courses.low + tiles.courses.tile + tiles.courses.high : spec.courses;
  const layout = warpLayout(spec, plan);
  const polygons = warpPolygons(spec, plan, layout, { guides, courses });
  const storage: Float64Array[] = [];
  const scratch: Float64Array[] = [];
  const sampled = polygons.map((poly, i) => {
    const count = cardinalSampleCount(poly.points.length / 3, S);
    const positions = takeFloat64(3 * count);
    const tangents = takeFloat64(3 * count);
    sampleCardinal(poly.points, poly.tensions, S, positions, tangents);
    storage.push(positions);
    scratch.push(tangents);
    if ((i & 63) === 63) onProgress?.((0.25 * (i + 1)) / polygons.length);
    return { poly, positions, tangents, count };
  });
  // the piece of a guide's yarn over courses [from, to): samples S·courseStarts[from] to S·courseStarts[to] (shared with the next piece)
  const piece = (s: (typeof sampled)[number], from: number, to: number): Strand => {
    const starts = s.poly.courseStarts;
    const first = S * starts[from];
    const last = to < starts.length ? S * starts[to] : s.count - 1;
    const spans = new Uint32Array(Math.max(0, to - from - 1));
    for (let c = from + 1; c < to; c++) spans[c - from - 1] = S * starts[c] - first;
    const k = s.poly.bar;
    return {
      yarn: yarnIndex[k],
      positions: s.positions,
      tangents: s.tangents,
      offset: first,
      count: last - first + 1,
      frames: { kind: 'recursive', twistPerMm: spec.bars[k].twist, starts: spans },
      repeatLength: repeats[k],
      uStart: 0,
      row: k,
      firstSample: s.poly.guide * GUIDE_SAMPLES + first, // the dump's order: by bar, then by guide, then along it
    };
  };
  const patches: Patch[] = [];
  if (!tiles) {
    patches.push({ strands: sampled.map((s) => piece(s, 0, courses)), instances: null });
  } else {
    const { low, tile } = tiles.courses;
    // samples a tile of courses spans along a yarn (the same for every guide of a bar: the structure repeats)
    const tileSamples = (s: (typeof sampled)[number]): number => S * (s.poly.courseStarts[low + tile] - s.poly.courseStarts[low]);
    for (const cb of bands(tiles.courses)) {
      for (const gb of bands(tiles.wales)) {
        const mine = sampled.filter((s) => s.poly.guide >= gb.from && s.poly.guide < gb.to);
        // a tile of courses moves each bar's yarn by its own number of samples: a patch per bar
        for (const bar of new Set(mine.map((s) => s.poly.bar))) {
          const strands = mine.filter((s) => s.poly.bar === bar);
          const perTile = tileSamples(strands[0]);
          const instances: PatchInstance[] = [];
          for (const dg of gb.steps) {
            // guide g + dg is guide g moved dg needles on (needle-space.ts), drawn in by the elastane alike
            for (const dc of cb.steps) instances.push({ row: 0, sample: dg * GUIDE_SAMPLES + (dc / tile) * perTile, x: needleSpaceX(dg) * layout.stepX, y: dc * layout.stepY });
          }
          patches.push({ strands: strands.map((s) => piece(s, cb.from, cb.to)), instances });
        }
      }
    }
  }
  return { role: 'bar', patches, storage, scratch };
}

/**
 * An axis of a replicated build in three bands of the proxy: the low border drawn once, the tile
 * drawn at every repeat, the high border drawn once after the last repeat (steps in grid units).
 */
function bands(axis: AxisSplit): Array<{ from: number; to: number; steps: number[] }> {
  const tileEnd = axis.low + axis.tile;
  return [
    { from: 0, to: axis.low, steps: [0] },
    { from: axis.low, to: tileEnd, steps: Array.from({ length: axis.repeats }, (_, j) => j * axis.tile) },
    { from: tileEnd, to: tileEnd + axis.high, steps: [(axis.repeats - 1) * axis.tile] },
  ].filter((b) => b.to > b.from);
}
