import type { BarLapping } from './lapping';
import type { BarLayers } from './lapping-layers';
import { needleSpaceX, overlappedNeedles } from './needle-space';
import type { WarpKnitSpec } from '../spec-types';
import type { WarpPlan } from './warp-plan';
import { deformPoint, elastaneDeformation, type Deformation } from './elastane';

/**
 * The control points of one guide's yarn (warp-knit paper, Table I and Table II), course by
 * course: Table I's eight for a stitched loop — roots p1p2 and p7p8, arms p2p3p4 and p7p6p5,
 * overlap p4p5 — or Table II's three for an inlay, each at the depth of its layer (Eq. 1–3,
 * layer 1 on the technical back, −z). The underlap joins p8 to the next course's p1.
 */
export interface WarpLayout {
  /** Table I's roots' Cardinal tension (spec.spline.rootTension: 1 straight, as the paper). */
  rootTension: number;
  /** needle pitch and course height, mm. */
  pitch: number;
  courseHeight: number;
  /** Table I's h: the overlap's height above the loop's centre (p4, p5). */
  loopHeight: number;
  /** largest yarn diameter (Table I's dmax). */
  dmax: number;
  /** per bar: the yarn's diameter, its roots' distance from the loop's centre and its overlap's width w. */
  diameters: readonly number[];
  roots: readonly number[];
  widths: readonly number[];
  /** the arms' (p3, p6) distance from the loop's centre, every bar alike. */
  arms: number;
  /** per bar: how far below the loop's centre the underlap leaves it (p7, p8). */
  outlets: readonly number[];
  /** z of a yarn of diameter d on a layer (Table I's z column). */
  depthOf: (layer: number, d: number, bed: 0 | 1) => number;
  /** knitting cycles per course: 1, or 2 on two needle beds (front, then back). */
  cycles: 1 | 2;
  /** x of needle space n, mm, and the (fractional) needle at x: needle n lies at xOf(n − 0.5). */
  xOf: (space: number) => number;
  needleAt: (x: number) => number;
  /** the elastane's deformation of the loops (elastane.ts), null when no bar draws. */
  deform: Deformation | null;
  /** how far one needle and one course are apart once deformed (replication steps). */
  stepX: number;
  stepY: number;
}

export interface GuideControlPoints {
  points: number[];
  /** one per segment: 1 on the roots (straight), 0 elsewhere (Fig. 8). */
  tensions: number[];
  /** the segments that are underlaps (Eq. 5 adds points on the long ones). */
  underlaps: number[];
  /** index of each course's first point. */
  courseStarts: number[];
  /** x of each course's loop (Table I) or inlay arc (Table II) centre, before any deformation. */
  centres: number[];
  /** per point, what it is ("c3 p4", "c3 inlay p2"), when asked for: for diagnostics and tests. */
  labels: string[];
}

/**
 * The needle pitch at which neighbouring wales' loops clear each other: the overlap's centre lies
 * (Σ d + dmax) from the loop's centre (see warpLayout), its outside half a diameter further, plus
 * half a diameter between wales. `stitchedDiameters` is Σ d over the stitching bars.
 */
export function loopPitch(stitchedDiameters: number, dmax: number): number {
  return 2 * stitchedDiameters + 3.5 * dmax;
}

/** The layout of a spec's loops (Table I's quantities). */
export function warpLayout(spec: WarpKnitSpec, plan: WarpPlan): WarpLayout {
  const P = spec.loop.width;
  const diameters = spec.bars.map((b) => spec.yarns.find((y) => y.id === b.yarn)!.coreDiameter);
  let maxSpace = 0;
  for (const bar of plan.bars) for (const [a, b] of bar.movements) maxSpace = Math.max(maxSpace, a, b);
  // Table I nests bar i's legs at c·Σ_{t ≤ i} d_t, front bar innermost. We keep that order at the
  // roots (p1 p2, p7 p8), where the loop's neck passes through the loop below it, but widen every
  // bar's arms (p3, p6) to just outside the outermost root and its overlap half a diameter beyond:
  // the loop below must wrap the whole neck above it, or a new leg crosses an old arm (issue 9
  // item 10). t runs over the stitching bars: an inlay forms no loop.
  const dmax = Math.max(...diameters);
  const roots: number[] = [];
  let sum = 0;
  plan.lapping.bars.forEach((bar, k) => {
    const d = diameters[k];
    roots.push(bar.role === 'stitching' ? sum + d / 2 : 0);
    if (bar.role === 'stitching') sum += d;
  });
  // a pitch narrower than the loops need (loopPitch) narrows every loop alike
  const fit = Math.min(1, P / loopPitch(sum, dmax));
  const arms = fit * (sum + dmax / 2);
  const widths = diameters.map(() => 2 * arms + fit * dmax);
  // Table I puts every outlet 1.5·dmax below the centre; a back bar's underlap leaving there
  // crosses the front bar's outlet as it dives to its own underlap layer, so the back bars' outlets
  // step up to 0.5·dmax (the inlets stay at 2.5·dmax: Fig. 5 rule i)
  const S = plan.lapping.stitchingBars;
  let rank = 0;
  const outlets = plan.lapping.bars.map((bar) => (bar.role === 'stitching' ? (1.5 - (S > 1 ? rank++ / (S - 1) : 0)) * dmax : 1.5 * dmax));
  for (let k = 0; k < roots.length; k++) roots[k] *= fit;
  const x0 = spec.wales + maxSpace;
  const layout: WarpLayout = {
    rootTension: spec.spline.rootTension,
    pitch: P,
    courseHeight: spec.loop.height,
    loopHeight: spec.loop.height,
    dmax,
    diameters,
    roots,
    arms,
    outlets,
    widths,
    depthOf: bedDepths(spec, plan, diameters),
    cycles: plan.lapping.cycles,
    // x of needle space n: the fabric's first needle near x = 0
    xOf: (space) => (needleSpaceX(space) + x0) * P,
    needleAt: (x) => needleSpaceX(x / P - x0) + 0.5,
    deform: null,
    stepX: P,
    stepY: spec.loop.height,
  };
  // the elastane's pull (Fig. 6), from where each drawing guide's loops lie undeformed
  const anchors = (k: number, g: number, courses: number): number[] => guideControlPoints(layout, plan.lapping.bars[k], k, g, courses).centres.map(layout.needleAt);
  layout.deform = elastaneDeformation(spec, plan, P, spec.loop.height, anchors);
  if (layout.deform) {
    layout.stepX = layout.deform.sx * P;
    layout.stepY = layout.deform.sy * spec.loop.height;
  }
  return layout;
}

/** How far an outlet (p8) gives way toward its underlap (Fig. 5b), in its yarn's diameters. */
const OUTLET_GIVE = 0.5;

/** Control points of guide `g` of bar `k` over `courses` courses. */
export function guideControlPoints(layout: WarpLayout, lap: BarLapping, k: number, g: number, courses: number, withLabels = false): GuideControlPoints {
  const { courseHeight: H, loopHeight: h, dmax } = layout;
  const d = layout.diameters[k];
  const root = layout.roots[k];
  const outlet = layout.outlets[k];
  const arm = layout.arms;
  const w = layout.widths[k];
  const out: GuideControlPoints = { points: [], tensions: [], underlaps: [], courseStarts: [], centres: [], labels: [] };
  const { points, tensions, labels } = out;
  const outlets: number[] = [];
  const n = lap.courses.length;
  const cycles = layout.cycles;
  // a knitting cycle at a time: a course, or on two needle beds its front and its back cycle
  for (let cycle = 0; cycle < courses * cycles; cycle++) {
    const c = Math.floor(cycle / cycles);
    if (cycle % cycles === 0) out.courseStarts.push(points.length / 3);
    const course = lap.courses[cycle % n];
    if (course.idle) continue; // the guide only swings past this bed
    const [a] = course.overlap;
    const Y = c * H;
    if (points.length > 0) {
      out.underlaps.push(tensions.length);
      tensions.push(0); // the underlap from the last cycle
    }
    const depthOf = (layer: number, dd: number): number => layout.depthOf(layer, dd, course.bed);
    const zu = depthOf(course.layers.underlap, d);
    if (course.stitched && course.layers.overlap !== null && course.layers.arm !== null && course.c !== null) {
      const needles = overlappedNeedles(course.overlap, g);
      const X = needles.reduce((sum, needle) => sum + layout.xOf(needle - 0.5), 0) / needles.length;
      const cw = course.c;
      out.centres.push(X);
      const zo = depthOf(course.layers.overlap, d);
      const za = depthOf(course.layers.arm, d);
      points.push(
        X + cw * root, Y - 2.5 * dmax, zu, // p1 underlap inlet
        X + cw * root, Y - 2.5 * dmax, zo, // p2 root
        X + cw * arm, Y, za, // p3 arm
        X + (cw * w) / 2, Y + h, zo, // p4 overlap
        X - (cw * w) / 2, Y + h, zo, // p5
        X - cw * arm, Y, za, // p6 arm
        X - cw * root, Y - outlet, zo, // p7 root
        X - cw * root, Y - outlet, zu, // p8 underlap outlet
      );
      outlets.push(points.length / 3 - 1);
      const t = layout.rootTension;
      tensions.push(t, 0, 0, 0, 0, 0, t); // Fig. 8: straight roots (t = 1), smooth elsewhere
      if (withLabels) for (let p = 1; p <= 8; p++) labels.push(`c${c + 1} p${p}`);
    } else {
      // Table II: the inlay arc bulges away from where the yarn comes from and goes to (c')
      const here = layout.xOf(a + g);
      const next = layout.xOf(lap.courses[(cycle + 1) % n].overlap[0] + g);
      const prev = layout.xOf(lap.courses[(cycle - 1 + n) % n].overlap[1] + g);
      const away = Math.sign(here - next) || Math.sign(here - prev);
      const X = here + (away * layout.pitch) / 2;
      out.centres.push(X);
      points.push(X + (away * w) / 5, Y - 0.4 * H, zu, X + (away * w) / 2, Y, zu, X + (away * w) / 5, Y + 0.4 * H, zu);
      tensions.push(0, 0);
      if (withLabels) for (let p = 1; p <= 3; p++) labels.push(`c${c + 1} inlay p${p}`);
    }
  }
  // Fig. 5 rule i: pulled by its underlap, an outlet gives way toward where the underlap goes,
  // while the inlets stay where Table I puts them (rule ii holds as placed: for c = 1 the inlet,
  // p1 at +c·root, is on the right)
  for (const i of outlets) {
    if (3 * (i + 1) < points.length) points[3 * i] += Math.sign(points[3 * (i + 1)] - points[3 * i]) * OUTLET_GIVE * d;
  }
  if (layout.deform) deformPoints(layout, out.points);
  return out;
}

/** Move every point (xyz) by the elastane's deformation, taken at its place in the undeformed fabric. */
function deformPoints(layout: WarpLayout, points: number[]): void {
  const d = layout.deform!;
  const xy = new Float64Array(2);
  for (let i = 0; i < points.length; i += 3) {
    deformPoint(d, layout.needleAt(points[i]), points[i + 1] / layout.courseHeight, points[i], points[i + 1], xy, 0);
    points[i] = xy[0];
    points[i + 1] = xy[1];
  }
}

/**
 * z of a layer's yarn centre on each needle bed. One bed: layerDepths. Two beds (Fig. 14): each
 * bed's own stack, the front bed's technical back and the back bed's technical back facing each
 * other across the spacer gap — the back bed is the front bed mirrored through z = 0.
 */
function bedDepths(spec: WarpKnitSpec, plan: WarpPlan, diameters: readonly number[]): WarpLayout['depthOf'] {
  const beds = plan.lapping.cycles;
  const stacks = Array.from({ length: beds }, (_, bed) => {
    const present = plan.lapping.bars.map((b) => b.layersByBed[bed]);
    const layers = present.filter((l): l is BarLayers => l !== null);
    const ds = diameters.filter((_, k) => present[k] !== null);
    return { depth: layerDepths(layers, ds), thickness: stackThickness(layers, ds) };
  });
  if (beds === 1) return (layer, d) => stacks[0].depth(layer, d);
  const gap = spec.spacer ?? 0;
  return (layer, d, bed) => {
    const s = stacks[bed];
    const z = s.depth(layer, d) + gap / 2 + s.thickness / 2;
    return bed === 0 ? z : -z;
  };
}

/** The thickness of a bed's layer stack (Table I: each layer as thick as its bar's yarn). */
function stackThickness(layers: readonly BarLayers[], diameters: readonly number[]): number {
  const thickness = new Map<number, number>();
  layers.forEach((l, k) => {
    for (const layer of [l.underlap, l.overlap, l.arm]) if (layer !== null) thickness.set(layer, diameters[k]);
  });
  let sum = 0;
  for (const t of thickness.values()) sum += t;
  return sum;
}

/**
 * z of each layer's yarn centre: layers stack from the technical back (layer 1, −z) to the face
 * (+z), each as thick as the yarn of the bar that lies on it (Table I: z = d_i/2 + Σ_{l < L} d_t(l),
 * measured from the back), centred on z = 0.
 */
export function layerDepths(layers: readonly BarLayers[], diameters: readonly number[]): (layer: number, d: number) => number {
  const thickness = new Map<number, number>();
  layers.forEach((l, k) => {
    for (const layer of [l.underlap, l.overlap, l.arm]) if (layer !== null) thickness.set(layer, diameters[k]);
  });
  const count = Math.max(...thickness.keys());
  const below = new Float64Array(count + 2);
  for (let l = 1; l <= count; l++) below[l + 1] = below[l] + (thickness.get(l) ?? 0);
  const total = below[count + 1];
  return (layer, d) => below[layer] + d / 2 - total / 2;
}

