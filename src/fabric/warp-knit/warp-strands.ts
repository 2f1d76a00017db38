import { cardinalSampleCount, sampleCardinal } from '../../loops/cardinal';
import { takeFloat64 } from '../../yarn/typed-array-pool';
import type { AppearanceInfo, FamilyGeometry, Patch, PatchInstance, Strand } from '../family';
import { axisBands as bands } from '../period/tile-plan';
import type { WarpKnitSpec, YarnSpec } from '../spec-types';
import { baseRepeatLength } from '../sweep-strands';
import { needleSpaceX } from './needle-space';
import { warpLayout } from './warp-control-points';
import { warpPolygons } from './warp-polygons';
import type { WarpPlan } from './warp-plan';

/** Apart in the dump's sample order: guide g's samples are numbered from g × this (or more: see guideStride). */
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
    return { poly, positions, tangents, count, arc: arcLengths(positions, count) };
  });
  // each guide's samples in the whole fabric, so that guides never interleave in the dump's order
  const longest = sampled.reduce((m, s) => Math.max(m, s.count + (tiles ? (tiles.courses.repeats - 1) * S * (s.poly.courseStarts[tiles.courses.low + tiles.courses.tile] - s.poly.courseStarts[tiles.courses.low]) : 0)), 0);
  const stride = Math.max(GUIDE_SAMPLES, longest + 1);
  // Frames close (end on their canonical frame) and the texture holds whole repeats at the tile
  // boundaries of the courses, the same courses whether built whole or replicated (plan.tiles is
  // planned either way): a tile's yarn is then framed and textured as in the whole build, and a
  // twist is kept to within half a turn per tile rather than per course.
  const split = plan.tiles?.courses ?? null;
  const closures: number[] = [];
  if (split && tiles) closures.push(split.low, split.low + split.tile);
  else if (split) for (let j = 0; j <= split.repeats; j++) closures.push(split.low + j * split.tile);
  // the piece of a guide's yarn over courses [from, to): samples S·courseStarts[from] to S·courseStarts[to] (shared with the next piece)
  const piece = (s: (typeof sampled)[number], from: number, to: number): Strand => {
    const starts = s.poly.courseStarts;
    const first = S * starts[from];
    const last = to < starts.length ? S * starts[to] : s.count - 1;
    const spans = Uint32Array.from(closures.filter((c) => c > from && c < to), (c) => S * starts[c] - first);
    const k = s.poly.bar;
    // the yarn's texture repeat, stretched so that a tile of courses holds a whole number of them
    let repeat = repeats[k];
    if (split) {
      const tileArc = s.arc[S * starts[split.low + split.tile]] - s.arc[S * starts[split.low]];
      repeat = tileArc / Math.max(1, Math.round(tileArc / repeat));
    }
    return {
      yarn: yarnIndex[k],
      positions: s.positions,
      tangents: s.tangents,
      offset: first,
      count: last - first + 1,
      frames: { kind: 'recursive', twistPerMm: spec.bars[k].twist, starts: spans },
      repeatLength: repeat,
      uStart: s.arc[first] / repeat,
      row: k,
      firstSample: s.poly.guide * stride + first, // the dump's order: by bar, then by guide, then along it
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
        // a tile of courses moves a yarn by its own number of samples (per bar, and per guide where
        // the elastane deforms guides of one repeat differently): a patch per bar and that number
        for (const key of new Set(mine.map((s) => `${s.poly.bar} ${tileSamples(s)}`))) {
          const strands = mine.filter((s) => `${s.poly.bar} ${tileSamples(s)}` === key);
          const perTile = tileSamples(strands[0]);
          const instances: PatchInstance[] = [];
          for (const dg of gb.steps) {
            // guide g + dg is guide g moved dg needles on (needle-space.ts), drawn in by the elastane alike
            for (const dc of cb.steps) instances.push({ row: 0, sample: dg * stride + (dc / tile) * perTile, x: needleSpaceX(dg) * layout.stepX, y: dc * layout.stepY });
          }
          patches.push({ strands: strands.map((s) => piece(s, cb.from, cb.to)), instances });
        }
      }
    }
  }
  return { role: 'bar', patches, storage, scratch };
}

/** Arc length along the sampled centerline at each sample, mm. */
function arcLengths(p: Float64Array, count: number): Float64Array {
  const arc = new Float64Array(count);
  for (let i = 1; i < count; i++) arc[i] = arc[i - 1] + Math.hypot(p[3 * i] - p[3 * i - 3], p[3 * i + 1] - p[3 * i - 2], p[3 * i + 2] - p[3 * i - 1]);
  return arc;
}
