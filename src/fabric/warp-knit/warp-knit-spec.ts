import { quoteUserText } from '../../math/user-text';
import { SpecError, describeValue } from '../spec-error';
import { SPEC_LIMITS, sectionPoints, vertexLimit, vertexLimitWords } from '../spec-limits';
import { join, readNumber, readObject, type JsonObject } from '../spec-reader';
import type { CommonSpec, WarpBarSpec, WarpKnitSpec } from '../spec-types';
import { barError, barRef } from './bar-ref';
import { formatChain } from './chain-notation';
import { readGuideBar } from './guide-bar';
import { analyseLapping } from './lapping';
import { loopPitch } from './warp-control-points';
import { formatThreading, threadingRepeat } from './threading';
import { cellSize } from './cell-size';
import { warpPlan, type WarpPlan } from './warp-plan';
import { underlapInsertCount } from '../../loops/cardinal';
import { proxySize } from '../period/tile-plan';

/** The warp-knit keys of a spec, beside the common ones. */
export const WARP_KNIT_KEYS = ['bars', 'loop', 'beds', 'spacer', 'spline'] as const;
const SPLINE_KEYS = ['rootTension', 'underlapPoints'] as const;
const BAR_KEYS = ['name', 'chain', 'threading', 'yarn', 'twist', 'draw'] as const;
/**
 * The largest elastane draw, a fraction of the laid underlap: past it the drawn-in loops press
 * into each other further than the contact relaxation can part them (powernet at 0.4 keeps only
 * 0.66 × (r1 + r2) between its yarns; at 0.3, 0.96).
 */
export const MAX_DRAW = 0.3;
const LOOP_KEYS = ['width', 'height'] as const;
/** Guide bars a warp knit may have (the paper's structures use two to four). */
export const MAX_BARS = 8;
/** Twist of a bar's yarn, rad/mm (a turn per 0.3 mm at the top). */
const MAX_TWIST = 20;

/** The warp-knit section (bars, loop) on top of the common keys; throws SpecError naming the bar. */
export function readWarpKnitSection(top: JsonObject, common: CommonSpec): WarpKnitSpec {
  const raw = top.bars;
  if (!Array.isArray(raw) || raw.length === 0 || raw.length > MAX_BARS) {
    throw new SpecError('bars', `bars must be an array of 1–${MAX_BARS} guide bars (front bar first), e.g. [{ "name": "GB1", "chain": "1-0/1-2//" }], got ${describeValue(raw)}${Array.isArray(raw) ? ` of ${raw.length}` : ''}.`);
  }
  const beds = readBeds(top);
  const ids = common.yarns.map((y) => y.id);
  const names = new Set<string>();
  const bars: WarpBarSpec[] = [];
  const guideBars = raw.map((item, i) => {
    const path = join('bars', i);
    const o = readObject(item, path, BAR_KEYS);
    const name = o.name === undefined ? `GB${i + 1}` : o.name;
    if (typeof name !== 'string' || !/^[A-Za-z0-9_-]{1,16}$/.test(name)) {
      throw new SpecError(join(path, 'name'), `${join(path, 'name')} must be a bar name of 1–16 letters, digits, "-" or "_" (like "GB1"), got ${describeValue(name)}.`);
    }
    if (names.has(name)) throw new SpecError(join(path, 'name'), `${join(path, 'name')} ${quoteUserText(name)} is used by an earlier bar; bar names must be unique.`);
    names.add(name);
    const bar = readGuideBar(i, name, o.chain, o.threading, 'bars', { cycles: beds });
    const yarn = o.yarn === undefined ? ids[i % ids.length] : o.yarn;
    if (typeof yarn !== 'string' || !ids.includes(yarn)) {
      throw barError(barRef(i, name), 'yarn', null, `${describeValue(yarn)} is not a yarn id; the spec's yarns are ${ids.map((id) => `"${id}"`).join(', ')}.`);
    }
    const twist = readNumber(o, 'twist', path, -MAX_TWIST, MAX_TWIST, 0);
    const draw = readNumber(o, 'draw', path, 0, MAX_DRAW, 0);
    if (draw > 0 && beds === 2) throw new SpecError(join(path, 'draw'), `${join(path, 'draw')}: an elastane draw is modelled on one needle bed only; set it to 0 on a double-bed fabric.`);
    bars.push({ name, chain: formatChain(bar.movements, beds), threading: formatThreading(bar.threading), yarn, twist, draw });
    return bar;
  });
  const lapping = analyseLapping(guideBars, 'bars', beds); // no stitching bar, an inlay in front of every stitching bar, an empty bed, repeats too long
  const guideRepeat = threadingRepeat(guideBars.map((b) => b.threading)); // at most MAX_THREADING_LCM
  checkCell(guideBars.length, cellSize(guideRepeat, lapping));
  const diameters = bars.map((b) => common.yarns.find((y) => y.id === b.yarn)!.coreDiameter);
  const stitched = diameters.reduce((sum, d, k) => sum + (lapping.bars[k].role === 'stitching' ? d : 0), 0);
  const loop = readLoop(top, loopPitch(stitched, Math.max(...diameters)), 4 * Math.max(...diameters));
  const spec: WarpKnitSpec = { ...common, kind: 'warp-knit', bars, loop, beds, spline: readSpline(top) };
  if (beds === 2) spec.spacer = readNumber(top, 'spacer', '', SPEC_LIMITS.loopSize.min, SPEC_LIMITS.loopSize.max, 6 * Math.max(...diameters));
  else if (top.spacer !== undefined) throw new SpecError('spacer', 'spacer is the gap between two needle beds; it needs "beds": 2.');
  const plan = warpPlan(spec); // the build's plan, once: its tiles and lapping decide both checks
  checkSize(spec, plan);
  checkReplicate(spec, plan);
  return spec;
}

function readSpline(top: JsonObject): WarpKnitSpec['spline'] {
  if (top.spline === undefined) return { rootTension: 1, underlapPoints: true };
  const o = readObject(top.spline, 'spline', SPLINE_KEYS);
  const points = o.underlapPoints ?? true;
  if (typeof points !== 'boolean') throw new SpecError('spline.underlapPoints', `spline.underlapPoints must be true or false, got ${describeValue(points)}.`);
  return { rootTension: readNumber(o, 'rootTension', 'spline', 0, 1, 1), underlapPoints: points };
}

function readBeds(top: JsonObject): 1 | 2 {
  if (top.beds === undefined) return 1;
  if (top.beds !== 1 && top.beds !== 2) throw new SpecError('beds', `beds must be 1 or 2 (needle beds), got ${describeValue(top.beds)}.`);
  return top.beds;
}

function readLoop(top: JsonObject, pitch: number, courseHeight: number): WarpKnitSpec['loop'] {
  // by default the needle pitch the loops of all bars need side by side (Table I spacing) and a
  // course of 4 of the thickest yarn's diameters (room for the necks of Table I: inlets 2.5·dmax below a loop's centre)
  const defaults = { width: pitch, height: courseHeight };
  if (top.loop === undefined) return defaults;
  const o = readObject(top.loop, 'loop', LOOP_KEYS);
  const { min, max } = SPEC_LIMITS.loopSize;
  return { width: readNumber(o, 'width', 'loop', min, max, defaults.width), height: readNumber(o, 'height', 'loop', min, max, defaults.height) };
}

/**
 * The contact relaxation and the elastane run on one periodic cell of the structure (lapping repeat
 * × threading repeat, with margins): its yarns must stay few enough to relax in a moment.
 */
function checkCell(bars: number, cell: { guides: number; courses: number }): void {
  const loops = bars * cell.guides * cell.courses;
  if (loops > MAX_CELL_LOOPS) {
    throw new SpecError('bars', `bars: the lapping and threading repeat only every ${cell.courses - 2} courses × ${cell.guides} guides with their margins, ${loops.toLocaleString('en-US')} loops of ${bars} bars, over the ${MAX_CELL_LOOPS.toLocaleString('en-US')} one repeat may hold; use shorter chains or threadings with common factors.`);
  }
}

/** The most loops (bars × guides × courses) the periodic cell may hold: about two seconds to relax on this 2-core machine. */
export const MAX_CELL_LOOPS = 1000;

/** `replicate: "always"` needs a tile between the borders, as for a weft knit. */
function checkReplicate(spec: WarpKnitSpec, plan: WarpPlan): void {
  if (spec.replicate !== 'always') return;
  if (plan.replicated) return;
  const p = plan.period!;
  throw new SpecError('replicate', `replicate "always" cannot tile a ${spec.wales} × ${spec.courses} warp knit: its laps repeat every ${p.wales} guides × ${p.courses} courses, and a tile needs border strips beside it; make it larger or use "auto".`);
}

/** Every threaded guide's yarn is one strand over all courses: it must fit a browser tab. */
function checkSize(spec: WarpKnitSpec, plan: WarpPlan): void {
  const ring = Math.max(...spec.yarns.map((y) => sectionPoints(y.model, spec.mesh.radialSegments, y.plies)));
  const S = Math.max(2, Math.round(spec.mesh.samplesPerLoop / 8));
  // at most per knitting cycle: Table I's 8 points and Eq. 5's on the longest underlap (a shog of
  // n needles is at most n pitches wide and a course high)
  let shog = 0;
  for (const bar of plan.lapping.bars) for (const c of bar.courses) shog = Math.max(shog, Math.abs(c.underlap[1] - c.underlap[0]));
  const perCycle = (8 + underlapInsertCount(Math.hypot(shog * spec.loop.width, spec.loop.height) + spec.loop.height, spec.loop.height)) * S;
  // a replicated build stores only its proxy (border + tile + border on each axis)
  const built = plan.replicated && plan.tiles ? proxySize(plan.tiles) : { wales: spec.wales, courses: spec.courses };
  const vertices = spec.bars.length * built.wales * built.courses * spec.beds * perCycle * ring;
  if (vertices > vertexLimit(spec.mesh.sweep)) {
    throw new SpecError('wales', `${spec.bars.length} bars × ${built.wales} needles × ${built.courses} courses${plan.replicated ? ' (the replicated proxy)' : ''} would need up to ${vertices.toLocaleString('en-US')} vertices, over the limit of ${vertexLimitWords(spec.mesh.sweep)}; lower wales, courses or mesh.samplesPerLoop${plan.tiles ? '' : ', or make the structure periodic so it replicates'}.`);
  }
}


