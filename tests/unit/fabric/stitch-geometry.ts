/**
 * Geometry checks of weft-knit stitch charts shared by stitch-clearance.test.ts and
 * scripts/relax-cable-offsets.ts: centerline clearance (segment to segment), the interlacing of
 * every loop with the loop it is drawn through, the cable groups' front/back order, floats.
 */
import '../../../src/fabric/weft-knit/cable-table-data';
import { CHART_PRESETS } from '../../../src/fabric/weft-knit/chart/chart-presets';
import { parseChartRows } from '../../../src/fabric/weft-knit/chart/stitch-chart';
import { tiledChart } from '../../../src/fabric/weft-knit/chart/tiled-chart';
import { knitCenterlines } from '../../../src/fabric/weft-knit/knit-centerlines';
import { knitTopology, type KnitTopology } from '../../../src/fabric/weft-knit/knit-topology';
import type { WeftLoopParams } from '../../../src/fabric/weft-knit/weft-loop';

export const SAMPLES = 48;
export const STITCH = { knit: 0, purl: 1, tuck: 2, miss: 3 } as const;

export interface Fabric {
  topo: KnitTopology;
  wales: number;
  courses: number;
  /** control points, 8W+1 per course */
  points: Float64Array;
  /** samples, SAMPLES·W+1 per course */
  positions: Float64Array;
  perCourse: number;
  pointsPerCourse: number;
}

/** A lone n/n cross (`R` right, `L` left) between purl borders every 8 rows: cable-6's frame. */
export function crossFrame(n: number, cross: 'R' | 'L' = 'R'): string[] {
  const frame = (mid: string): string => `pp${mid}pp`;
  const rows = Array.from({ length: 7 }, () => frame('k'.repeat(2 * n)));
  rows.splice(3, 0, frame(cross.repeat(2 * n)));
  return rows;
}

/** One n/n cable between purl borders, crossed right every `every` rows (a rope). */
export function cableEvery(n: number, every: number): string[] {
  const rows = Array.from({ length: every - 1 }, () => `pp${'k'.repeat(2 * n)}pp`);
  rows.splice(Math.floor(every / 2) - 1, 0, `pp${'R'.repeat(2 * n)}pp`);
  return rows;
}

/**
 * n/n crosses side by side (a lattice; honeycomb is 2/2's, crossed every 4 rows): a left and a
 * right cross that touch, crossed again `every` rows later half a repeat over, so each group of 2n
 * wales is crossed left and right in turn and meets a cross beside it, not a purl border.
 */
export function crossLattice(n: number, every: number): string[] {
  const plain = 'k'.repeat(4 * n);
  const [left, right] = ['L'.repeat(2 * n), 'R'.repeat(2 * n)];
  const rows: string[] = [];
  for (const cross of [left + right, right + left]) rows.push(...Array.from({ length: every - 1 }, () => plain), cross);
  return rows;
}

export function fabric(rows: readonly string[], loop: WeftLoopParams, minWales = 8, minCourses = 8): Fabric {
  const chart = parseChartRows([...rows], 'rows');
  const wales = Math.max(minWales, 2 * chart.width);
  const courses = Math.max(minCourses, 2 * chart.height);
  const lines = knitCenterlines({ preset: null, rows: [...rows] }, wales, courses, loop, SAMPLES);
  return {
    topo: knitTopology(tiledChart(chart, wales, courses)),
    wales,
    courses,
    points: lines.controlPoints.slice(0, lines.pointsPerCourse * courses * 3),
    positions: lines.positions.slice(0, lines.samplesPerCourse * courses * 3),
    perCourse: lines.samplesPerCourse,
    pointsPerCourse: lines.pointsPerCourse,
  };
}

/** Squared distance between segments [i, i+1] and [j, j+1] of the polyline P (Ericson 5.1.9). */
function segmentDistance2(P: Float64Array, i: number, j: number): number {
  const ax = P[i], ay = P[i + 1], az = P[i + 2];
  const ux = P[i + 3] - ax, uy = P[i + 4] - ay, uz = P[i + 5] - az;
  const bx = P[j], by = P[j + 1], bz = P[j + 2];
  const vx = P[j + 3] - bx, vy = P[j + 4] - by, vz = P[j + 5] - bz;
  const rx = ax - bx, ry = ay - by, rz = az - bz;
  const a = ux * ux + uy * uy + uz * uz, e = vx * vx + vy * vy + vz * vz, f = vx * rx + vy * ry + vz * rz;
  const c = ux * rx + uy * ry + uz * rz, b = ux * vx + uy * vy + uz * vz, den = a * e - b * b;
  let s = den > 1e-14 ? Math.min(1, Math.max(0, (b * f - c * e) / den)) : 0;
  let t = (b * s + f) / e;
  if (t < 0) {
    t = 0;
    s = Math.min(1, Math.max(0, -c / a));
  } else if (t > 1) {
    t = 1;
    s = Math.min(1, Math.max(0, (b - c) / a));
  }
  const dx = rx + ux * s - vx * t, dy = ry + uy * s - vy * t, dz = rz + uz * s - vz * t;
  return dx * dx + dy * dy + dz * dz;
}

/**
 * Minimum distance between the sampled centerlines (as polylines: segment to segment), over
 * pairs on different courses and pairs on one course more than `gap` apart along the yarn.
 * Distances above `cap` are not looked for (a uniform grid of cell `cap`).
 */
export function clearance(f: Fabric, gap: number, cap: number): { min: number; where: string } {
  const P = f.positions;
  const n = f.perCourse;
  const N = n * f.courses;
  const arc = new Float64Array(N);
  for (let c = 0; c < f.courses; c++)
    for (let i = 1; i < n; i++) {
      const a = 3 * (c * n + i);
      arc[c * n + i] = arc[c * n + i - 1] + Math.hypot(P[a] - P[a - 3], P[a + 1] - P[a - 2], P[a + 2] - P[a - 1]);
    }
  let longest = 0;
  for (let i = 0; i + 1 < N; i++) if ((i + 1) % n !== 0) longest = Math.max(longest, arc[i + 1] - arc[i]);
  const cell = cap + longest;
  const grid = new Map<number, number[]>();
  const key = (x: number, y: number, z: number): number => x + 2048 * (y + 2048 * z);
  const cellOf = new Int32Array(3 * N);
  for (let i = 0; i + 1 < N; i++) {
    if ((i + 1) % n === 0) continue;
    for (let a = 0; a < 3; a++) cellOf[3 * i + a] = Math.floor((P[3 * i + a] + P[3 * i + a + 3]) / 2 / cell) + 1024;
    const k = key(cellOf[3 * i], cellOf[3 * i + 1], cellOf[3 * i + 2]);
    const list = grid.get(k);
    if (list) list.push(i);
    else grid.set(k, [i]);
  }
  let best = cap * cap;
  let where = '';
  for (let i = 0; i + 1 < N; i++) {
    if ((i + 1) % n === 0) continue;
    const ci = Math.floor(i / n);
    for (let dx = -1; dx <= 1; dx++)
      for (let dy = -1; dy <= 1; dy++)
        for (let dz = -1; dz <= 1; dz++) {
          const list = grid.get(key(cellOf[3 * i] + dx, cellOf[3 * i + 1] + dy, cellOf[3 * i + 2] + dz));
          if (!list) continue;
          for (const j of list) {
            if (j <= i) continue;
            if (Math.floor(j / n) === ci && arc[j] - arc[i + 1] < gap) continue;
            const d2 = segmentDistance2(P, 3 * i, 3 * j);
            if (d2 < best) {
              best = d2;
              where = `course ${ci} sample ${i % n} / course ${Math.floor(j / n)} sample ${j % n}`;
            }
          }
        }
  }
  return { min: Math.sqrt(best), where };
}

export interface Crossing {
  /** parameter along the first polyline, 0..1 */
  ua: number;
  ub: number;
  za: number;
  zb: number;
}

/** Crossings of two polylines in the xy projection (the view along −z), with both z there. */
export function crossings(A: Float64Array, B: Float64Array): Crossing[] {
  const out: Crossing[] = [];
  const na = A.length / 3 - 1;
  const nb = B.length / 3 - 1;
  for (let i = 0; i < na; i++) {
    const ax = A[3 * i], ay = A[3 * i + 1], ex = A[3 * i + 3] - ax, ey = A[3 * i + 4] - ay;
    for (let j = 0; j < nb; j++) {
      const cx = B[3 * j], cy = B[3 * j + 1], gx = B[3 * j + 3] - cx, gy = B[3 * j + 4] - cy;
      const den = ex * gy - ey * gx;
      if (Math.abs(den) < 1e-12) continue;
      const t = ((cx - ax) * gy - (cy - ay) * gx) / den;
      const s = ((cx - ax) * ey - (cy - ay) * ex) / den;
      if (t < 0 || t >= 1 || s < 0 || s >= 1) continue;
      out.push({ ua: (i + t) / na, ub: (j + s) / nb, za: A[3 * i + 2] + t * (A[3 * i + 5] - A[3 * i + 2]), zb: B[3 * j + 2] + s * (B[3 * j + 5] - B[3 * j + 2]) });
    }
  }
  return out;
}

/** Samples of loop k of course c (SAMPLES + 1 points, shared ends). */
export function loopSamples(f: Fabric, c: number, k: number, from = 0, to = 1): Float64Array {
  const s0 = Math.max(0, Math.round((k + from) * SAMPLES));
  const s1 = Math.min(f.wales * SAMPLES, Math.round((k + to) * SAMPLES));
  return f.positions.subarray(3 * (c * f.perCourse + s0), 3 * (c * f.perCourse + s1 + 1));
}

const sideOf = (stitch: number): number => (stitch === STITCH.purl ? -1 : 1);

/**
 * Interlacing of every loop X with the loop B it is drawn through (tucks included: they are
 * caught like the held loop). Along the course yarn around X (X and half of each neighbour), the
 * xy crossings with B, collapsed into runs of one sign, must read behind B, in front of B's head,
 * behind B — measured toward X's own front (+z for a knit, −z for a purl: a purl is drawn
 * through from the back) — and the in-front crossings are exactly X's two legs. In a cable a
 * neighbour may pass in front of B's stack (the other group, or a slanted neighbour column of
 * its own); the group order is checked by cableOrderErrors, not here.
 */
export function interlaceErrors(f: Fabric): string[] {
  const { topo, wales } = f;
  const errors: string[] = [];
  for (let b = 0; b < topo.stitch.length; b++) {
    const x = topo.drawnBy[b];
    if (x < 0 || topo.stitch[x] > STITCH.purl || topo.stitch[b] > STITCH.tuck) continue;
    const sx = sideOf(topo.stitch[x]);
    const cx = Math.floor(x / wales), kx = x % wales;
    const cb = Math.floor(b / wales), kb = b % wales;
    const u0 = kx > 0 ? -0.5 : 0, u1 = kx + 1 < wales ? 1.5 : 1;
    const yarn = loopSamples(f, cx, kx, u0, u1);
    const own = (q: Crossing): number => u0 + q.ua * (u1 - u0);
    const otherGroup = (u: number): boolean => (u < 0 || u > 1 ? topo.crossLayer[x] !== 0 || topo.crossLayer[x + (u < 0 ? -1 : 1)] !== topo.crossLayer[x] : false);
    const cross = crossings(yarn, loopSamples(f, cb, kb))
      .sort((p, q) => p.ua - q.ua)
      .filter((q) => !(otherGroup(own(q)) && Math.sign(q.za - q.zb) === sx));
    const signs = cross.map((q) => Math.sign(q.za - q.zb) * sx);
    const runs = signs.filter((v, i) => i === 0 || v !== signs[i - 1]);
    const front = cross.filter((_, i) => signs[i] > 0);
    if (runs.join() !== '-1,1,-1' || front.length !== 2 || !front.every((q) => own(q) > 0 && own(q) < 1)) {
      errors.push(`course ${cx} wale ${kx} through course ${cb}: ${signs.join(' ')}`);
    }
  }
  return errors;
}

/**
 * Cable groups: wherever a front-group loop and a back-group loop of crosses in one course cross
 * in xy, the front one is in front. (Crosses of different courses, a few rows apart in one cable,
 * have no order between their groups: the next cross's back group may lie over this one's front.)
 */
export function cableOrderErrors(f: Fabric): { errors: string[]; crossings: number } {
  const { topo, wales } = f;
  const errors: string[] = [];
  let count = 0;
  // Next to a loop of the other group the yarn changes sides: its shared sinker is in neither.
  const mixed = (cell: number, u: number): boolean => {
    if (Math.abs(u - 0.5) < 0.4) return false;
    const k = cell % wales, kk = u < 0.5 ? k - 1 : k + 1;
    return kk >= 0 && kk < wales && topo.crossLayer[cell - k + kk] !== topo.crossLayer[cell];
  };
  for (let a = 0; a < topo.stitch.length; a++) {
    if (topo.crossLayer[a] <= 0) continue;
    for (let b = 0; b < topo.stitch.length; b++) {
      if (topo.crossLayer[b] >= 0 || topo.crossCourse[b] !== topo.crossCourse[a]) continue;
      const ca = Math.floor(a / wales), cb = Math.floor(b / wales);
      if (Math.abs(ca - cb) > 1 || Math.abs((a % wales) - (b % wales)) > 8) continue;
      for (const q of crossings(loopSamples(f, ca, a % wales), loopSamples(f, cb, b % wales))) {
        if (mixed(a, q.ua) || mixed(b, q.ub)) continue;
        count++;
        if (q.za <= q.zb) errors.push(`front course ${ca} wale ${a % wales} behind back course ${cb} wale ${b % wales}`);
      }
    }
  }
  return { errors, crossings: count };
}

/** Floats: a miss runs behind the loop its needle holds. */
export function floatErrors(f: Fabric): { errors: string[]; floats: number } {
  const { topo, wales } = f;
  const errors: string[] = [];
  let floats = 0;
  for (let m = wales; m < topo.stitch.length; m++) {
    if (topo.stitch[m] !== STITCH.miss) continue;
    let held = m - wales;
    while (held >= 0 && topo.stitch[held] === STITCH.miss) held -= wales;
    if (held < 0 || topo.stitch[held] > STITCH.purl) continue;
    floats++;
    const cross = crossings(loopSamples(f, Math.floor(m / wales), m % wales), loopSamples(f, Math.floor(held / wales), held % wales));
    if (cross.length === 0 || cross.some((q) => q.za >= q.zb)) errors.push(`float at course ${Math.floor(m / wales)} wale ${m % wales}`);
  }
  return { errors, floats };
}

/**
 * The widest step between neighbouring shared sinkers (P1 of each loop) along any course, in wale
 * spacings: 1 in plain knitting; a course stretched past a cable's edge leaves a hole of (step − 1)
 * stitches there.
 */
export function widestSinkerStep(f: Fabric, waleSpacing: number): { step: number; where: string } {
  let step = 0;
  let where = '';
  const P = f.points;
  for (let c = 0; c < f.courses; c++)
    for (let k = 0; k < f.wales; k++) {
      const a = 3 * (c * f.pointsPerCourse + 8 * k);
      const s = Math.abs(P[a + 24] - P[a]) / waleSpacing;
      if (s > step) [step, where] = [s, `course ${c} wale ${k}`];
    }
  return { step, where };
}

/**
 * The narrowest opening, in degrees, between the two legs of a cable stack loop (the control
 * polygon's P2→P4 and P8→P6, the sinker ends to the shoulders): about 44° in jersey; a loop
 * sheared across the other group until its legs run side by side reads as two flat strands, not
 * as a V.
 */
export function narrowestCrossingV(f: Fabric): { degrees: number; where: string } {
  let degrees = 180;
  let where = '';
  const P = f.points;
  for (let c = 0; c < f.courses; c++)
    for (let k = 0; k < f.wales; k++) {
      if (f.topo.crossCourse[c * f.wales + k] < 0) continue;
      const angle = legOpening(P, 3 * (c * f.pointsPerCourse + 8 * k));
      if (angle < degrees) [degrees, where] = [angle, `course ${c} wale ${k}`];
    }
  return { degrees, where };
}

/** The opening, in degrees, between the legs P2→P4 and P8→P6 (in xy) of the loop whose P1's x is P[a]. */
export function legOpening(P: Float64Array, a: number): number {
  const lx = P[a + 9] - P[a + 3], ly = P[a + 10] - P[a + 4];
  const rx = P[a + 15] - P[a + 21], ry = P[a + 16] - P[a + 22];
  return (Math.abs(Math.atan2(lx * ry - ly * rx, lx * rx + ly * ry)) * 180) / Math.PI;
}

/**
 * The charts an n/n cross is tuned on (scripts/search-cable-warp.ts, scripts/relax-cable-offsets.ts):
 * a lone right and a lone left cross, and the presets using the size (honeycomb `honeycomb` times,
 * so its contacts can weigh more than a lone cross's; cable-6 once).
 */
export function crossTrainingCharts(n: number, honeycomb = 1): { name: string; rows: string[] }[] {
  const charts = [{ name: 'R', rows: crossFrame(n, 'R') }, { name: 'L', rows: crossFrame(n, 'L') }];
  if (n === 2) for (let i = 0; i < honeycomb; i++) charts.push({ name: 'honeycomb', rows: [...CHART_PRESETS.honeycomb] });
  if (n === 3) charts.push({ name: 'cable-6', rows: [...CHART_PRESETS['cable-6']] });
  return charts;
}

/**
 * What a cross is tuned for, on one fabric (the test's measures): the least clearance and where,
 * the loops drawn through the wrong way plus the group-order errors, the narrowest crossing V
 * (degrees) and the widest sinker step (wales).
 */
export function crossMeasures(f: Fabric, waleSpacing: number): { clearance: number; where: string; errors: number; v: number; step: number } {
  const c = clearance(f, 2.2, 1.5);
  return {
    clearance: c.min,
    where: c.where,
    errors: interlaceErrors(f).length + cableOrderErrors(f).errors.length,
    v: narrowestCrossingV(f).degrees,
    step: widestSinkerStep(f, waleSpacing).step,
  };
}
