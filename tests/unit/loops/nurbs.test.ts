import { describe, expect, it } from 'vitest';
import { createRng } from '../../../src/image/prng';
import type { Rng } from '../../../src/image/prng';
import {
  basisFunctionDerivatives,
  basisFunctions,
  clampedUniformKnots,
  evaluateNurbs,
  evaluateNurbsDerivative,
  findSpan,
  sampleNurbs,
} from '../../../src/loops/nurbs';
import type { NurbsCurve } from '../../../src/loops/nurbs';

/** Random clamped, non-uniform knots on [0, 1] (interior knots sorted, occasionally repeated). */
function randomClampedKnots(rng: Rng, count: number, degree: number): Float64Array {
  const interior: number[] = [];
  for (let i = 0; i < count - degree - 1; i++) interior.push(rng.range(0.02, 0.98));
  if (interior.length >= 2 && rng.next() < 0.3) interior[1] = interior[0]; // a double knot
  interior.sort((a, b) => a - b);
  return Float64Array.from([...new Array<number>(degree + 1).fill(0), ...interior, ...new Array<number>(degree + 1).fill(1)]);
}

function randomCurve(rng: Rng, count: number, degree: number, weighted: boolean): NurbsCurve {
  const points = new Float64Array(3 * count);
  for (let i = 0; i < points.length; i++) points[i] = rng.range(-5, 5);
  const weights = weighted ? Float64Array.from({ length: count }, () => rng.range(0.2, 3)) : null;
  return { degree, knots: randomClampedKnots(rng, count, degree), points, weights };
}

/** Independent reference: recursive Cox–de Boor with the 0/0 = 0 convention; right-closed last span. */
function coxDeBoor(i: number, p: number, u: number, U: Float64Array, n: number): number {
  if (p === 0) {
    if (U[i] <= u && u < U[i + 1]) return 1;
    // u at the domain end belongs to the last non-empty span.
    if (u === U[n + 1] && U[i] < U[i + 1] && U[i + 1] === U[n + 1]) return 1;
    return 0;
  }
  let value = 0;
  const a = U[i + p] - U[i];
  if (a > 0) value += ((u - U[i]) / a) * coxDeBoor(i, p - 1, u, U, n);
  const b = U[i + p + 1] - U[i + 1];
  if (b > 0) value += ((U[i + p + 1] - u) / b) * coxDeBoor(i + 1, p - 1, u, U, n);
  return value;
}

function referencePoint(curve: NurbsCurve, u: number): [number, number, number] {
  const n = curve.points.length / 3 - 1;
  let x = 0;
  let y = 0;
  let z = 0;
  let w = 0;
  for (let i = 0; i <= n; i++) {
    const bw = coxDeBoor(i, curve.degree, u, curve.knots, n) * (curve.weights ? curve.weights[i] : 1);
    x += bw * curve.points[3 * i];
    y += bw * curve.points[3 * i + 1];
    z += bw * curve.points[3 * i + 2];
    w += bw;
  }
  return [x / w, y / w, z / w];
}

function dist(a: ArrayLike<number>, b: ArrayLike<number>, ao = 0, bo = 0): number {
  return Math.hypot(a[ao] - b[bo], a[ao + 1] - b[bo + 1], a[ao + 2] - b[bo + 2]);
}

describe('clampedUniformKnots', () => {
  it('repeats degree+1 end knots and spaces the interior uniformly', () => {
    expect(Array.from(clampedUniformKnots(9, 3))).toEqual([0, 0, 0, 0, 1 / 6, 2 / 6, 3 / 6, 4 / 6, 5 / 6, 1, 1, 1, 1]);
    expect(Array.from(clampedUniformKnots(2, 1))).toEqual([0, 0, 1, 1]);
  });
  it('rejects too few control points', () => {
    expect(() => clampedUniformKnots(3, 3)).toThrow(/at least 4 control points/);
  });
});

describe('findSpan (A2.1)', () => {
  it('brackets u and maps u = 1 to the last non-empty span', () => {
    const rng = createRng(7);
    for (let degree = 1; degree <= 5; degree++) {
      const curve = randomCurve(rng, degree + 6, degree, false);
      const n = curve.points.length / 3 - 1;
      for (let t = 0; t < 100; t++) {
        const u = rng.next();
        const s = findSpan(curve, u);
        expect(curve.knots[s]).toBeLessThanOrEqual(u);
        expect(u).toBeLessThan(curve.knots[s + 1]);
      }
      expect(findSpan(curve, 1)).toBe(n);
      expect(findSpan(curve, 0)).toBe(degree);
    }
  });
});

describe('basis functions (A2.2, A2.3)', () => {
  it('form a partition of unity for random non-uniform knots, degrees 1–5', () => {
    const rng = createRng(11);
    for (let degree = 1; degree <= 5; degree++) {
      for (let trial = 0; trial < 10; trial++) {
        const curve = randomCurve(rng, degree + 1 + rng.int(8), degree, false);
        const out = new Float64Array(degree + 1);
        for (let t = 0; t < 50; t++) {
          const u = rng.next();
          basisFunctions(findSpan(curve, u), u, degree, curve.knots, out);
          let sum = 0;
          for (const v of out) {
            expect(v).toBeGreaterThanOrEqual(-1e-15);
            sum += v;
          }
          expect(sum).toBeCloseTo(1, 12);
        }
      }
    }
  });

  it('match the recursive Cox–de Boor definition, and derivatives sum to zero and match differences', () => {
    const rng = createRng(12);
    for (let degree = 1; degree <= 5; degree++) {
      const curve = randomCurve(rng, degree + 7, degree, false);
      const n = curve.points.length / 3 - 1;
      const nd = new Float64Array(2 * (degree + 1));
      const lo = new Float64Array(degree + 1);
      const hi = new Float64Array(degree + 1);
      for (let t = 0; t < 40; t++) {
        const u = rng.range(0.01, 0.99);
        const span = findSpan(curve, u);
        basisFunctionDerivatives(span, u, degree, curve.knots, nd);
        let dsum = 0;
        for (let j = 0; j <= degree; j++) {
          expect(nd[j]).toBeCloseTo(coxDeBoor(span - degree + j, degree, u, curve.knots, n), 12);
          dsum += nd[degree + 1 + j];
        }
        expect(Math.abs(dsum)).toBeLessThan(1e-9);
        // Central differences inside the span (the basis is polynomial there).
        const h = 1e-6 * (curve.knots[span + 1] - curve.knots[span]);
        const u0 = Math.max(curve.knots[span] + h, Math.min(curve.knots[span + 1] - h, u));
        basisFunctionDerivatives(span, u0, degree, curve.knots, nd);
        basisFunctions(span, u0 - h, degree, curve.knots, lo);
        basisFunctions(span, u0 + h, degree, curve.knots, hi);
        for (let j = 0; j <= degree; j++) {
          const fd = (hi[j] - lo[j]) / (2 * h);
          expect(Math.abs(nd[degree + 1 + j] - fd)).toBeLessThan(1e-5 * (1 + Math.abs(fd)));
        }
      }
    }
  });
});

describe('evaluateNurbs (Eq. 5)', () => {
  it('agrees with a Cox–de Boor reference at 200+ random parameters with random weights', () => {
    const rng = createRng(21);
    const out = new Float64Array(3);
    let checked = 0;
    for (let degree = 1; degree <= 5; degree++) {
      for (const weighted of [true, false]) {
        const curve = randomCurve(rng, degree + 2 + rng.int(8), degree, weighted);
        for (let t = 0; t < 30; t++) {
          const u = t === 0 ? 0 : t === 1 ? 1 : rng.next();
          evaluateNurbs(curve, u, out);
          expect(dist(out, referencePoint(curve, u))).toBeLessThan(1e-10);
          checked++;
        }
      }
    }
    expect(checked).toBeGreaterThanOrEqual(200);
  });

  it('interpolates the first and last control points (P1 and P9 of a 9-point loop)', () => {
    const rng = createRng(22);
    const curve = randomCurve(rng, 9, 3, true);
    curve.knots = clampedUniformKnots(9, 3);
    const out = new Float64Array(3);
    evaluateNurbs(curve, 0, out);
    expect(dist(out, curve.points, 0, 0)).toBeLessThan(1e-12);
    evaluateNurbs(curve, 1, out);
    expect(dist(out, curve.points, 0, 24)).toBeLessThan(1e-12);
    // Interior points are not interpolated in general.
    evaluateNurbs(curve, 0.5, out);
    expect(dist(out, curve.points, 0, 12)).toBeGreaterThan(1e-3);
  });

  it('writes at an offset', () => {
    const rng = createRng(23);
    const curve = randomCurve(rng, 6, 2, true);
    const a = new Float64Array(3);
    const b = new Float64Array(9).fill(-7);
    evaluateNurbs(curve, 0.3, a);
    evaluateNurbs(curve, 0.3, b, 3);
    expect(Array.from(b.subarray(3, 6))).toEqual(Array.from(a));
    expect(b[2]).toBe(-7);
    expect(b[6]).toBe(-7);
  });
});

describe('evaluateNurbsDerivative', () => {
  it('agrees with central differences of evaluateNurbs (weights and none, degrees 1–5)', () => {
    const rng = createRng(31);
    const d = new Float64Array(3);
    const lo = new Float64Array(3);
    const hi = new Float64Array(3);
    for (let degree = 1; degree <= 5; degree++) {
      for (const weighted of [true, false]) {
        const curve = randomCurve(rng, degree + 5, degree, weighted);
        for (let t = 0; t < 30; t++) {
          const u = rng.range(0.01, 0.99);
          const span = findSpan(curve, u);
          const h = 1e-6 * (curve.knots[span + 1] - curve.knots[span]);
          const u0 = Math.max(curve.knots[span] + h, Math.min(curve.knots[span + 1] - h, u));
          evaluateNurbsDerivative(curve, u0, d);
          evaluateNurbs(curve, u0 - h, lo);
          evaluateNurbs(curve, u0 + h, hi);
          const scale = 1 + Math.hypot(d[0], d[1], d[2]);
          for (let c = 0; c < 3; c++) expect(Math.abs(d[c] - (hi[c] - lo[c]) / (2 * h))).toBeLessThan(1e-4 * scale);
        }
      }
    }
  });

  it('is p/Δu·(P2−P1) at the clamped start of a polynomial loop', () => {
    const rng = createRng(32);
    const curve = randomCurve(rng, 9, 3, false);
    curve.knots = clampedUniformKnots(9, 3);
    const d = new Float64Array(3);
    evaluateNurbsDerivative(curve, 0, d);
    for (let c = 0; c < 3; c++) expect(d[c]).toBeCloseTo(18 * (curve.points[3 + c] - curve.points[c]), 9);
  });
});

describe('loop joins (§4.3: P9 of a loop is P1 of the next)', () => {
  const knots = clampedUniformKnots(9, 3);
  function join(collinear: boolean): { gap: number; tangentAngle: number } {
    const rng = createRng(41);
    const chain = new Float64Array(3 * 17);
    for (let i = 0; i < chain.length; i++) chain[i] = rng.range(-3, 3);
    // P2' = P9 + (P9 − P8): collinear and equally spaced about the join.
    for (let c = 0; c < 3; c++) chain[27 + c] = 2 * chain[24 + c] - chain[21 + c];
    if (!collinear) {
      // Same chain with P2' pushed off the line through P8 and P9.
      chain[27] += 0.3;
      chain[28] -= 0.2;
      chain[29] += 0.4;
    }
    const first: NurbsCurve = { degree: 3, knots, points: chain.slice(0, 27), weights: null };
    const second: NurbsCurve = { degree: 3, knots, points: chain.slice(24, 51), weights: null };
    const a = new Float64Array(3);
    const b = new Float64Array(3);
    evaluateNurbs(first, 1, a);
    evaluateNurbs(second, 0, b);
    const gap = dist(a, b);
    evaluateNurbsDerivative(first, 1, a);
    evaluateNurbsDerivative(second, 0, b);
    // Angle between the two end tangents (atan2 of |a×b| and a·b stays accurate near 0).
    const cross = Math.hypot(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
    const tangentAngle = Math.atan2(cross, a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
    // With equal spacing the derivatives themselves agree, not only their directions.
    expect(dist(a, b) / Math.hypot(a[0], a[1], a[2]) < 1e-12).toBe(collinear);
    return { gap, tangentAngle };
  }

  it('is C¹ when P8, P9, P2′ are collinear with P9 − P8 = P2′ − P9', () => {
    const { gap, tangentAngle } = join(true);
    expect(gap).toBeLessThan(1e-12);
    expect(tangentAngle).toBeLessThan(1e-9);
  });

  it('has a tangent kink when the collinearity is broken', () => {
    const { gap, tangentAngle } = join(false);
    expect(gap).toBeLessThan(1e-12);
    expect(tangentAngle).toBeGreaterThan(1e-2);
  });
});

describe('sampleNurbs', () => {
  it('samples uniform u over [0, 1], ends exact', () => {
    const rng = createRng(51);
    const curve = randomCurve(rng, 9, 3, true);
    const samples = sampleNurbs(curve, 11);
    expect(samples.length).toBe(33);
    const p = new Float64Array(3);
    for (let i = 0; i < 11; i++) {
      evaluateNurbs(curve, i / 10, p);
      expect(dist(samples, p, 3 * i)).toBeLessThan(1e-12);
    }
    expect(dist(samples, curve.points, 30, 24)).toBeLessThan(1e-12);
    const reuse = new Float64Array(33);
    expect(sampleNurbs(curve, 11, reuse)).toBe(reuse);
  });

  it('rejects an inconsistent knot vector with a clear message', () => {
    const curve: NurbsCurve = { degree: 3, knots: new Float64Array(5), points: new Float64Array(27), weights: null };
    expect(() => sampleNurbs(curve, 4)).toThrow(/must have 13 knots/);
  });
});
