import { SpecError } from '../spec-error';
import { SPEC_LIMITS, sectionPoints, vertexLimit, vertexLimitWords } from '../spec-limits';
import { readEnum, readObject, readNumber, type JsonObject } from '../spec-reader';
import type { CommonSpec, LoopSpec, WeftKnitSpec } from '../spec-types';
import { proxySize } from '../period/tile-plan';
import { chartOf, readChartSpec } from './chart/chart-spec';
import { tiledChart } from './chart/tiled-chart';
import { knitPlan, type KnitPlan } from './knit-plan';
import { readBlocks, readStripes } from './layout/yarn-layout';
import { defaultWeftLoop } from './weft-loop';

/** The weft-knit keys of a spec, beside the common ones. */
export const WEFT_KNIT_KEYS = ['chart', 'stripes', 'blocks', 'loop', 'edges'] as const;
const LOOP_KEYS = ['width', 'height', 'depth'] as const;

/** The weft-knit section (chart, stripes or blocks, loop) on top of the common keys; throws SpecError. */
export function readWeftKnitSection(top: JsonObject, common: CommonSpec): WeftKnitSpec {
  const { yarns, wales, courses } = common;
  const chart = readChartSpec(top.chart);
  const stripes = readStripes(top.stripes, yarns);
  const blocks = readBlocks(top.blocks, yarns);
  if (stripes && blocks) throw new SpecError('blocks', 'blocks and stripes cannot both be given: stripes give a yarn per course, blocks one per stitch.');
  const maxCore = Math.max(...yarns.map((y) => y.coreDiameter));
  const loop = readLoop(top, maxCore);
  const edges = readEnum(top, 'edges', '', ['selvedge', 'cut'] as const, 'selvedge');
  const spec: WeftKnitSpec = { ...common, kind: 'weft-knit', chart, ...(stripes ? { stripes } : {}), ...(blocks ? { blocks } : {}), loop, edges };
  tiledChart(chartOf(chart), wales, courses, chart.cutCables ?? 'plain'); // with "cutCables": "error", a cable cut by the fabric's edge is an error
  checkSize(spec, knitPlan(spec));
  return spec;
}

function readLoop(top: JsonObject, coreDiameter: number): LoopSpec {
  const defaults = defaultWeftLoop(coreDiameter);
  if (top.loop === undefined) return defaults;
  const o = readObject(top.loop, 'loop', LOOP_KEYS);
  const { min, max } = SPEC_LIMITS.loopSize;
  return {
    width: readNumber(o, 'width', 'loop', min, max, defaults.width),
    height: readNumber(o, 'height', 'loop', min, max, defaults.height),
    depth: readNumber(o, 'depth', 'loop', 0, max, defaults.depth),
  };
}


/**
 * `replicate: "always"` needs a tile between the borders; a loop-by-loop build (never, or a fabric
 * without a period) must fit a browser tab. A replicated build stores only its proxy fabric.
 */
function checkSize(spec: WeftKnitSpec, plan: KnitPlan): void {
  if (spec.replicate === 'always' && !plan.replicated) {
    const why = plan.tiles
      ? ''
      : plan.period
        ? `: the stitch chart × yarn layout repeats every ${plan.period.wales} wales × ${plan.period.courses} courses, and a tile needs border strips beside it`
        : ': the stitch chart × yarn layout has no period (a column never knits, or the repeat is larger than any fabric)';
    throw new SpecError('replicate', `replicate "always" cannot tile a ${spec.wales} × ${spec.courses} fabric${why}; make it larger or use "auto".`);
  }
  const ring = Math.max(...spec.yarns.map((y) => sectionPoints(y.model, spec.mesh.radialSegments, y.plies)));
  const built = plan.replicated && plan.tiles ? proxySize(plan.tiles) : { wales: spec.wales, courses: spec.courses };
  const vertices = built.courses * (built.wales * spec.mesh.samplesPerLoop + 1) * ring;
  if (vertices > vertexLimit(spec.mesh.sweep)) {
    throw new SpecError(
      'wales',
      `wales × courses = ${spec.wales} × ${spec.courses} would need ${vertices.toLocaleString('en-US')} vertices, over the limit of ${vertexLimitWords(spec.mesh.sweep)} in a loop-by-loop build; lower wales, courses or mesh.samplesPerLoop${spec.replicate === 'never' ? ', or let it replicate ("replicate": "auto")' : ''}.`,
    );
  }
}

