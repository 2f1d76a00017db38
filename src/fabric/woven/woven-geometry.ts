import type { WovenSpec } from '../spec-types';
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
 * Default spacing, centre to centre, over the sum of the two diameters: the smallest at which a
 * Hermite crimp wave (level on the thread it crosses, key points one spacing apart) clears the
 * threads it passes between (tests/unit/fabric/woven/woven-clearance.test.ts).
 */
export const SPACING_OVER_DIAMETERS = 1.25;

/** The tangent of a crossing next to a turn back, relative to the plain one. */
const CURL = 0.3;

export interface WovenDims {
  /** end and pick spacing, mm. */
  sx: number;
  sy: number;
  /** the thickest warp and weft radii, mm. */
  rWarp: number;
  rWeft: number;
  /** per end of the warp order and per weft class, the yarn's radius (a crossing's crimp is its two yarns'). */
  warpRadius: number[];
  classRadius: number[];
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

/** Diameters of the thickest warp and weft yarns a spec uses. */
export function threadDiameters(spec: Pick<WovenSpec, 'yarns' | 'warp' | 'weft' | 'regions'>): { warp: number; weft: number } {
  const d = (ids: string[]): number => Math.max(...ids.map((id) => spec.yarns.find((y) => y.id === id)?.coreDiameter ?? 0));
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
export function defaultSpacing(warp: number, weft: number, regions: boolean): { warp: number; weft: number } {
  const wave = SPACING_OVER_DIAMETERS * (warp + weft);
  const round = (x: number): number => Math.round(x * 1000) / 1000;
  return { warp: round(regions ? Math.max(wave, REGION_TURN_ROOM * (warp + 2 * weft)) : wave), weft: round(wave) };
}

export function wovenDims(spec: WovenSpec, classYarn: readonly number[]): WovenDims {
  const d = threadDiameters(spec);
  const rWarp = d.warp / 2;
  const rWeft = d.weft / 2;
  const { hWarp, hWeft } = crimp(rWarp, rWeft);
  // behind the lowest warp (z = −h_warp − r_warp) and the lowest weft (−h_weft − r_weft), by a weft radius and 5%
  const zBack = -1.05 * (Math.max(hWarp + rWarp, hWeft + rWeft) + rWeft);
  const radius = (id: string): number => spec.yarns.find((y) => y.id === id)!.coreDiameter / 2;
  return {
    sx: spec.warp.spacing,
    sy: spec.weft.spacing,
    rWarp,
    rWeft,
    warpRadius: spec.warp.yarns.map(radius),
    classRadius: classYarn.map((y) => spec.yarns[y].coreDiameter / 2),
    zBack,
    zBackStep: 2.1 * rWeft,
    turnOut: (rWarp + rWeft) / spec.warp.spacing,
    selvedgeStep: (2.1 * rWeft) / spec.warp.spacing,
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
      tangents[o] = k.dir * Math.min(len, dims.sx) * (back ? CURL : 1);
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
    tangents[3 * i + 1] = dims.sy;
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
