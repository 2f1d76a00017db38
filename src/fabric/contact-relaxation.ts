import { cardinalMatrix } from '../loops/cardinal';
import { PairList } from './pair-list';
import { SpatialHash } from './spatial-hash';

/**
 * Contact relaxation of Cardinal-spline yarns: where two yarns' centerlines come closer than the
 * sum of their radii, their control points are pushed apart until they clear. The layout puts
 * each yarn on its layer (warp-knit paper, Eq. 1–3 and Table I) with the right interlacing, but
 * the spline bulges between control points and yarns of different bars cross on the way from one
 * layer to another; real yarns push each other aside there ("the loop line segments must be
 * modified based on non-rigid features", §3-D loop modeling). The pushes are small and local, so
 * which yarn lies over which — the interlacing the layout made — is kept.
 *
 * Method (position-based, Jacobi): each iteration samples every segment at a few u, finds close
 * pairs of samples of different yarns (or of one yarn far apart along it) with a spatial hash,
 * and moves each sample of a pair half the overlap apart; a sample's move is spread over the four
 * control points it depends on in proportion to their basis weights (the least-squares split), and
 * the moves a point gets in one pass are averaged.
 */
export interface ContactStrand {
  /** control points, xyz; moved in place. */
  points: Float64Array;
  /** one per segment (Eq. 4's t). */
  tensions: Float64Array;
  radius: number;
}

export interface ContactOptions {
  iterations: number;
  /** contacts are checked at samples this many yarn diameters apart along the control polygon (at least 2 a segment). */
  sampleSpacing: number;
  /** pushed apart until the centerlines are clearance·(r1 + r2) apart. */
  clearance: number;
  /** each pass moves a point this many times its averaged push (over-relaxation above 1). */
  step: number;
  /**
   * samples of one yarn closer than this along its control polygon, in (r1 + r2), are neighbours
   * along it, never a contact (a yarn cannot fold back onto itself within a few diameters).
   */
  neighbourAlong: number;
}

export const CONTACT_DEFAULTS: ContactOptions = { iterations: 100, sampleSpacing: 0.4, step: 2, clearance: 1.06, neighbourAlong: 2.5 };

/**
 * Relax the strands in place; returns the smallest distance / (r1 + r2) among the candidate pairs
 * of the last pass, measured before its moves (Infinity when none was closer than the target).
 * `tied[p]` (points numbered strand after strand) names the class of point p: the points of one
 * class pool their moves and move alike — copies of one point in the repeats of a periodic
 * structure, so the relaxed cell stays periodic.
 */
export function relaxContacts(strands: readonly ContactStrand[], options: ContactOptions = CONTACT_DEFAULTS, tied?: Int32Array): number {
  const samples = sampleTable(strands, options.sampleSpacing);
  const n = samples.strand.length;
  if (n === 0) return Infinity;
  let rmax = 0;
  for (const s of strands) rmax = Math.max(rmax, s.radius);
  const cell = 2 * rmax * options.clearance;
  const pos = new Float64Array(3 * n);
  const hash = new SpatialHash(n);
  const offsets = new Uint32Array(strands.length + 1);
  strands.forEach((s, i) => (offsets[i + 1] = offsets[i] + s.points.length / 3));
  const totalPoints = offsets[strands.length];
  const acc = new Float64Array(3 * totalPoints);
  const hits = new Float64Array(totalPoints);
  let worst = Infinity;
  let pairs: Uint32Array = new Uint32Array(0);
  let recheck = false;
  for (let it = 0; it < options.iterations; it++) {
    evaluate(strands, samples, pos);
    // candidate pairs within REACH·target, found again every REFRESH passes (moves per pass are small)
    const fresh = it % REFRESH === 0 || recheck;
    if (fresh) pairs = nearPairs(strands, samples, pos, hash, cell * REACH, options.neighbourAlong);
    recheck = false;
    acc.fill(0);
    hits.fill(0);
    worst = Infinity;
    for (let e = 0; e < pairs.length; e += 2) {
      const i = pairs[e];
      const j = pairs[e + 1];
      const dx = pos[3 * i] - pos[3 * j];
      const dy = pos[3 * i + 1] - pos[3 * j + 1];
      const dz = pos[3 * i + 2] - pos[3 * j + 2];
      const sum = strands[samples.strand[i]].radius + strands[samples.strand[j]].radius;
      const target = sum * options.clearance;
      const d2 = dx * dx + dy * dy + dz * dz;
      if (d2 >= target * target) continue;
      const d = Math.sqrt(d2);
      worst = Math.min(worst, d / sum);
      if (d < 1e-12) continue; // coincident: no direction to push in (never met in practice)
      const push = (0.5 * (target - d)) / d;
      spread(samples, i, offsets, push * dx, push * dy, push * dz, acc, hits);
      spread(samples, j, offsets, -push * dx, -push * dy, -push * dz, acc, hits);
    }
    if (worst >= 1) {
      // every listed contact cleared (the margin above 1 is only there to get here); done once a
      // fresh search of pairs agrees — moves since the last one may have made new contacts
      if (fresh) break;
      recheck = true;
      continue;
    }
    if (tied) pool(tied, acc, hits);
    strands.forEach((s, k) => {
      const base = offsets[k];
      for (let p = 0; p < s.points.length / 3; p++) {
        const h = hits[base + p];
        if (h === 0) continue;
        for (let x = 0; x < 3; x++) s.points[3 * p + x] += (options.step * acc[3 * (base + p) + x]) / h;
      }
    });
  }
  return worst;
}

/** How often the candidate pairs are found again, in passes, and how far out they are looked for (× the push distance). */
const REFRESH = 16;
const REACH = 1.5;

/** Pairs of samples within `reach` of each other that may touch: of different yarns, or of one yarn far apart along it. */
function nearPairs(strands: readonly ContactStrand[], samples: SampleTable, pos: Float64Array, hash: SpatialHash, reach: number, neighbourAlong: number): Uint32Array {
  hash.build(pos, reach);
  const out = new PairList(1 << 11);
  const r2 = reach * reach;
  const n = samples.strand.length;
  const keys = new Int32Array(27);
  const { start, entries } = hash;
  for (let i = 0; i < n; i++) {
    const si = samples.strand[i];
    const alongI = samples.along[i];
    const near = neighbourAlong * 2 * strands[si].radius;
    const x = pos[3 * i];
    const y = pos[3 * i + 1];
    const z = pos[3 * i + 2];
    const count = hash.nearKeys(x, y, z, reach, keys);
    for (let c = 0; c < count; c++) {
      const k = keys[c];
      for (let e = start[k]; e < start[k + 1]; e++) {
        const j = entries[e];
        if (j <= i) continue;
        if (si === samples.strand[j] && Math.abs(alongI - samples.along[j]) <= near) continue;
        const dx = x - pos[3 * j];
        const dy = y - pos[3 * j + 1];
        const dz = z - pos[3 * j + 2];
        if (dx * dx + dy * dy + dz * dz >= r2) continue;
        out.push(i, j);
      }
    }
  }
  return out.view();
}

/** Give every point of a class the sum of its class's moves and hits. */
function pool(tied: Int32Array, acc: Float64Array, hits: Float64Array): void {
  let classes = 0;
  for (let p = 0; p < tied.length; p++) classes = Math.max(classes, tied[p] + 1);
  const sum = new Float64Array(3 * classes);
  const count = new Float64Array(classes);
  for (let p = 0; p < tied.length; p++) {
    const c = tied[p];
    for (let x = 0; x < 3; x++) sum[3 * c + x] += acc[3 * p + x];
    count[c] += hits[p];
  }
  for (let p = 0; p < tied.length; p++) {
    const c = tied[p];
    for (let x = 0; x < 3; x++) acc[3 * p + x] = sum[3 * c + x];
    hits[p] = count[c];
  }
}

/** Per sample: its strand, how far along it, and the four (point, weight) pairs it is made of (end phantoms folded in). */
interface SampleTable {
  strand: Uint32Array;
  /** how far along its strand's control polygon the sample lies, mm. */
  along: Float64Array;
  point: Int32Array;
  weight: Float64Array;
}

/** Samples of segment `seg`: its chord over the spacing, 2 to 64. */
function segmentSamples(s: ContactStrand, seg: number, spacing: number): number {
  const p = s.points;
  const i = 3 * seg;
  const chord = Math.hypot(p[i + 3] - p[i], p[i + 4] - p[i + 1], p[i + 5] - p[i + 2]);
  return Math.min(64, Math.max(2, Math.ceil(chord / (2 * s.radius * spacing))));
}

function sampleTable(strands: readonly ContactStrand[], spacing: number): SampleTable {
  let n = 0;
  for (const s of strands) for (let seg = 0; seg < s.points.length / 3 - 1; seg++) n += segmentSamples(s, seg, spacing);
  const table: SampleTable = { strand: new Uint32Array(n), along: new Float64Array(n), point: new Int32Array(4 * n), weight: new Float64Array(4 * n) };
  const m = new Float64Array(16);
  let i = 0;
  strands.forEach((s, k) => {
    const count = s.points.length / 3;
    let along = 0;
    for (let seg = 0; seg < count - 1; seg++) {
      const p = s.points;
      const chord = Math.hypot(p[3 * seg + 3] - p[3 * seg], p[3 * seg + 4] - p[3 * seg + 1], p[3 * seg + 5] - p[3 * seg + 2]);
      cardinalMatrix(s.tensions[seg], m);
      const perSegment = segmentSamples(s, seg, spacing);
      for (let q = 0; q < perSegment; q++) {
        const u = (q + 0.5) / perSegment;
        const basis = [u * u * u, u * u, u, 1];
        const w = [0, 0, 0, 0];
        for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) w[c] += basis[r] * m[4 * r + c];
        // 'reflect' ends (cardinal.ts): p(−1) = 2p(0) − p(1), p(n) = 2p(n−1) − p(n−2)
        const idx = [seg - 1, seg, seg + 1, seg + 2];
        if (idx[0] < 0) {
          w[1] += 2 * w[0];
          w[2] -= w[0];
          w[0] = 0;
          idx[0] = seg;
        }
        if (idx[3] > count - 1) {
          w[2] += 2 * w[3];
          w[1] -= w[3];
          w[3] = 0;
          idx[3] = seg + 1;
        }
        table.strand[i] = k;
        table.along[i] = along + u * chord;
        for (let c = 0; c < 4; c++) {
          table.point[4 * i + c] = idx[c];
          table.weight[4 * i + c] = w[c];
        }
        i++;
      }
      along += chord;
    }
  });
  return table;
}

function evaluate(strands: readonly ContactStrand[], t: SampleTable, out: Float64Array): void {
  for (let i = 0; i < t.strand.length; i++) {
    const pts = strands[t.strand[i]].points;
    let x = 0;
    let y = 0;
    let z = 0;
    for (let c = 0; c < 4; c++) {
      const p = 3 * t.point[4 * i + c];
      const w = t.weight[4 * i + c];
      x += w * pts[p];
      y += w * pts[p + 1];
      z += w * pts[p + 2];
    }
    out[3 * i] = x;
    out[3 * i + 1] = y;
    out[3 * i + 2] = z;
  }
}

/** Spread a sample's move over its control points: point c moves w_c / Σw² of it (least squares). */
function spread(t: SampleTable, i: number, offsets: Uint32Array, dx: number, dy: number, dz: number, acc: Float64Array, hits: Float64Array): void {
  let norm = 0;
  for (let c = 0; c < 4; c++) norm += t.weight[4 * i + c] ** 2;
  const base = offsets[t.strand[i]];
  for (let c = 0; c < 4; c++) {
    const w = t.weight[4 * i + c];
    if (w === 0) continue;
    const p = base + t.point[4 * i + c];
    const f = w / norm;
    acc[3 * p] += f * dx;
    acc[3 * p + 1] += f * dy;
    acc[3 * p + 2] += f * dz;
    hits[p]++;
  }
}
