import type { WovenSpec, YarnSpec } from '../spec-types';
import type { KeyPoint } from './segment-filling';

/**
 * Where a woven fabric's key points lie (segment-filling paper, Methods and Table 1): end e at
 * x = e·s_warp, pick p at y = p·s_weft, and at every crossing the weft and the warp pressed
 * against each other on opposite sides of the cloth's mid-plane — weft at z = Y·h_weft, warp at
 * −Y·h_warp (Y = 1 weft over, −1 under), h_weft + h_warp = r_warp + r_weft so they touch.
 * The paper keeps its warps straight and lists that as a shortcoming; here the crimp is shared,
 * the warp taking WARP_CRIMP of it (it is held under tension on the loom and bends less).
 */
export const WARP_CRIMP = 0.4;

/**
 * Default spacing of round yarns, centre to centre, over the sum of the two diameters: the
 * smallest at which a Hermite crimp wave (level on the thread it crosses, key points one spacing
 * apart) clears the threads it passes between (tests/unit/fabric/woven/woven-clearance.test.ts).
 */
export const SPACING_OVER_DIAMETERS = 1.25;

/**
 * Flattened yarns (flatness f, thickness over width) lie closer: a thread passing over a flat one
 * of half-width a and half-thickness b must clear it expanded by its own half-thickness, and two
 * such neighbours, alternately up and down, leave the wave a gap once the spacing passes about
 * (1 + f)·a·2 (the common tangent of the two). The crimp wave follows the flat top further by
 * crossing tangents `wrap` times longer (below), and the spacing over the mean width is
 * (1 + f)(1 + ¼f⁴): 2.5 for round yarns (the rule above), 1.41 at f = 0.4.
 */
export function spacingOverWidth(f: number): number {
  return (1 + f) * (1 + 0.25 * f ** 4);
}

/** A crossing's tangent over the spacing for yarns of flatness f: 1 for round, up to WRAP_MAX (beyond 3 a Hermite segment runs backwards). */
const WRAP_PER_FLATNESS = 3.5;
const WRAP_MAX = 2.8;
export function crossingWrap(f: number): number {
  return Math.min(WRAP_MAX, 1 + WRAP_PER_FLATNESS * (1 - f));
}

/** The tangent of a crossing next to a turn back, relative to the plain one. */
const CURL = 0.3;

export interface WovenDims {
  /** end and pick spacing, mm. */
  sx: number;
  sy: number;
  /** the thickest warp and weft half-thicknesses, mm (a flattened yarn's, across the cloth: the crimp's). */
  rWarp: number;
  rWeft: number;
  /** per end of the warp order and per weft class, the yarn's half-thickness (a crossing's crimp is its two yarns'). */
  warpRadius: number[];
  classRadius: number[];
  /**
   * per end of the warp order and per weft class, the yarn's half-width, in the cloth's plane (the
   * radius of a round yarn): what lies beside it keeps this far off (turns, float levels, relaxation).
   */
  warpHalfWidth: number[];
  classHalfWidth: number[];
  /** crossing tangents over the spacing (crossingWrap): longer for flattened yarns, whose wave follows the flat top further. */
  wrap: number;
  /** the plane floats run in, behind every thread of the cloth, mm (negative). */
  zBack: number;
  /** how much further back each next float level lies (float-levels.ts: a float passing behind another), mm. */
  zBackStep: number;
  /** how far outside the edge end a return turns, in ends (clear of the edge warp). */
  turnOut: number;
  /** beyond the selvedge, how much further out each next weft turns, in ends. */
  selvedgeStep: number;
}

/** The crimp heights at a crossing of a warp of radius rw and a weft of radius rf: they touch, the warp taking WARP_CRIMP. */
export function crimp(rw: number, rf: number): { hWarp: number; hWeft: number } {
  const R = rw + rf;
  return { hWarp: WARP_CRIMP * R, hWeft: (1 - WARP_CRIMP) * R };
}

/** A yarn's thickness across the cloth, mm: its diameter, or its width × flatness when pressed flat. */
export function yarnThickness(y: Pick<YarnSpec, 'coreDiameter' | 'flatness'>): number {
  return y.coreDiameter * (y.flatness ?? 1);
}

/** The roundest flatness among the warp and weft yarns a spec uses (1: a round one among them): its crimp wave and spacing rule hold for all. */
export function threadFlatness(yarns: readonly YarnSpec[], threadIds: readonly string[]): number {
  return Math.max(...threadIds.map((id) => yarns.find((y) => y.id === id)?.flatness ?? 1));
}

/** Widths (diameters of round yarns), or with `thickness` the thicknesses, of the widest warp and weft yarns a spec uses. */
export function threadDiameters(spec: Pick<WovenSpec, 'yarns' | 'warp' | 'weft' | 'regions'>, thickness = false): { warp: number; weft: number } {
  const size = (y: YarnSpec | undefined): number => (y === undefined ? 0 : thickness ? yarnThickness(y) : y.coreDiameter);
  const d = (ids: string[]): number => Math.max(...ids.map((id) => size(spec.yarns.find((y) => y.id === id))));
  const weftIds = spec.regions ? Object.values(spec.regions.key).map((k) => k.yarn) : spec.weft.yarns;
  return { warp: d(spec.warp.yarns), weft: d(weftIds) };
}

/**
 * Default spacings (mm). A segment filling fabric's neighbouring regions turn back around
 * neighbouring ends, their two wefts side by side in one gap: the ends then sit at least a warp
 * and two weft diameters apart, with REGION_TURN_ROOM to spare (a one-end region between two
 * others needs it: tests/unit/fabric/woven/woven-clearance.test.ts).
 */
export const REGION_TURN_ROOM = 1.25;
export function defaultSpacing(warp: number, weft: number, regions: boolean, flatness = 1): { warp: number; weft: number } {
  const wave = flatness === 1 ? SPACING_OVER_DIAMETERS * (warp + weft) : (spacingOverWidth(flatness) * (warp + weft)) / 2;
  const round = (x: number): number => Math.round(x * 1000) / 1000;
  return { warp: round(regions ? Math.max(wave, REGION_TURN_ROOM * (warp + 2 * weft)) : wave), weft: round(wave) };
}

export function wovenDims(spec: WovenSpec, classYarn: readonly number[]): WovenDims {
  const t = threadDiameters(spec, true);
  const w = threadDiameters(spec);
  const rWarp = t.warp / 2;
  const rWeft = t.weft / 2;
  const { hWarp, hWeft } = crimp(rWarp, rWeft);
  // behind the lowest warp (z = −h_warp − r_warp) and the lowest weft (−h_weft − r_weft), by a
  // weft's half-width and 5% (float levels and relaxation keep floats a half-width apart every way)
  const zBack = -1.05 * (Math.max(hWarp + rWarp, hWeft + rWeft) + w.weft / 2);
  const byId = (id: string): YarnSpec => spec.yarns.find((y) => y.id === id)!;
  return {
    sx: spec.warp.spacing,
    sy: spec.weft.spacing,
    rWarp,
    rWeft,
    warpRadius: spec.warp.yarns.map((id) => yarnThickness(byId(id)) / 2),
    classRadius: classYarn.map((y) => yarnThickness(spec.yarns[y]) / 2),
    warpHalfWidth: spec.warp.yarns.map((id) => byId(id).coreDiameter / 2),
    classHalfWidth: classYarn.map((y) => spec.yarns[y].coreDiameter / 2),
    wrap: crossingWrap(threadFlatness(spec.yarns, [...spec.warp.yarns, ...spec.weft.yarns])),
    zBack,
    zBackStep: 1.05 * w.weft,
    turnOut: (w.warp + w.weft) / 2 / spec.warp.spacing,
    selvedgeStep: (1.05 * w.weft) / spec.warp.spacing,
  };
}

/**
 * A weft's key points in mm with their Hermite tangents (`cls`: its class, for its radius); a key
 * off the cloth lies |z| − 1 float levels beyond zBack. Crossings lie level on the end they
 * cross (tangent along x); auxiliary points (returns, floats) take the direction from the point
 * before to the point after. Tangent lengths are the shorter neighbouring chord, so short
 * segments next to long floats do not overshoot.
 */
export function weftKeyArrays(keys: readonly KeyPoint[], dims: WovenDims, cls = 0, from = 0, to = keys.length): { points: Float64Array; tangents: Float64Array } {
  const rf = dims.classRadius[cls];
  // a crossing lies on its end's warp; an auxiliary point between the ends, at the thickest warp's crimp
  const hWeft = (k: KeyPoint): number => crimp(k.kind === 'crossing' ? dims.warpRadius[k.x % dims.warpRadius.length] : dims.rWarp, rf).hWeft;
  const n = to - from;
  const points = new Float64Array(3 * n);
  const tangents = new Float64Array(3 * n);
  const at = (i: number, out: Float64Array, o: number): void => {
    const k = keys[i];
    out[o] = k.x * dims.sx;
    out[o + 1] = k.y * dims.sy;
    out[o + 2] = k.back ? Math.sign(k.z) * (-dims.zBack + (Math.abs(k.z) - 1) * dims.zBackStep) : k.z * hWeft(k);
  };
  const prev = new Float64Array(3);
  const next = new Float64Array(3);
  for (let i = 0; i < n; i++) {
    const g = from + i;
    at(g, points, 3 * i);
  }
  for (let i = 0; i < n; i++) {
    const g = from + i;
    const o = 3 * i;
    const hasPrev = g > 0;
    const hasNext = g < keys.length - 1;
    if (hasPrev) at(g - 1, prev, 0);
    if (hasNext) at(g + 1, next, 0);
    const lp = hasPrev ? Math.hypot(points[o] - prev[0], points[o + 1] - prev[1], points[o + 2] - prev[2]) : Infinity;
    const ln = hasNext ? Math.hypot(next[0] - points[o], next[1] - points[o + 1], next[2] - points[o + 2]) : Infinity;
    const nearest = Math.min(lp, ln);
    const len = Number.isFinite(nearest) ? nearest : dims.sx;
    const k = keys[g];
    if (k.kind === 'crossing') {
      // a weft that turns back right after (or right before) this crossing curls round its end:
      // a short tangent keeps the curl tight against the end instead of sweeping through it
      const back = (hasNext && keys[g + 1].kind !== 'crossing' && Math.sign(next[0] - points[o]) === -k.dir) || (hasPrev && keys[g - 1].kind !== 'crossing' && Math.sign(points[o] - prev[0]) === -k.dir);
      tangents[o] = k.dir * Math.min(len, dims.sx) * (back ? CURL : 1) * dims.wrap;
      continue;
    }
    const a = hasPrev ? prev : points.subarray(o, o + 3);
    const b = hasNext ? next : points.subarray(o, o + 3);
    const dx = b[0] - a[0];
    const dy = b[1] - a[1];
    const dz = b[2] - a[2];
    const l = Math.hypot(dx, dy, dz) || 1;
    tangents[o] = (dx / l) * len;
    tangents[o + 1] = (dy / l) * len;
    // a float passes under the end beside its crossing level with the cloth, and dives or rises
    // in the gap: tilted there, it would cut through what lies on that end's back
    const besideCrossing = k.back && ((hasPrev && keys[g - 1].kind === 'crossing') || (hasNext && keys[g + 1].kind === 'crossing'));
    tangents[o + 2] = besideCrossing ? 0 : (dz / l) * len;
  }
  return { points, tangents };
}

/** End e's key points over picks [from, to): at every pick, on the other side of the weft there (classOf: which weft). */
export function warpKeyArrays(interlacement: Int8Array, classOf: Uint8Array, ends: number, e: number, from: number, to: number, dims: WovenDims): { points: Float64Array; tangents: Float64Array } {
  const rw = dims.warpRadius[e % dims.warpRadius.length];
  const n = to - from;
  const points = new Float64Array(3 * n);
  const tangents = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) {
    const p = from + i;
    points[3 * i] = e * dims.sx;
    points[3 * i + 1] = p * dims.sy;
    points[3 * i + 2] = -interlacement[p * ends + e] * crimp(rw, dims.classRadius[classOf[p * ends + e]]).hWarp;
    tangents[3 * i + 1] = dims.sy * dims.wrap;
  }
  return { points, tangents };
}

/**
 * A line of one key point (a region of one cell, a cloth one pick long or one end wide) as half a
 * thread's length of yarn centred on it, along its tangent: a single point cannot be swept.
 */
export function singleKeyStub(point: Float64Array, tangent: Float64Array): [Float64Array, Float64Array] {
  const l = Math.hypot(tangent[0], tangent[1], tangent[2]) || 1;
  const half = 0.25 * l;
  const points = new Float64Array(6);
  for (let c = 0; c < 3; c++) {
    points[c] = point[c] - (half * tangent[c]) / l;
    points[3 + c] = point[c] + (half * tangent[c]) / l;
  }
  const scaled = Float64Array.from(tangent, (t) => (t / l) * 2 * half);
  return [points, Float64Array.of(...scaled, ...scaled)];
}
