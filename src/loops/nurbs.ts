/**
 * NURBS curve evaluation (The NURBS Book, Piegl & Tiller, 2nd ed.).
 *
 * Loops of the fabric model are cubic NURBS over nine control points P1–P9 (§4.2–4.3 of the
 * fuzzy-yarn paper). This module is the general, reference evaluator (any degree, knots and
 * weights); `uniform-loop-sampler.ts` is the batched fast path for the shared loop knot vector.
 *
 * Parameters are raw knot values: the curve is defined on [knots[degree], knots[n+1]]
 * (n+1 control points), which is [0, 1] for `clampedUniformKnots`.
 */

export interface NurbsCurve {
  degree: number;
  knots: Float64Array;
  /** xyz triples, one per control point */
  points: Float64Array;
  /** one per control point; null = all 1 (plain B-spline) */
  weights: Float64Array | null;
}

/** Clamped (degree+1 repeated end knots) uniform knot vector on [0, 1]. */
export function clampedUniformKnots(controlPointCount: number, degree: number): Float64Array {
  if (!Number.isInteger(degree) || degree < 1) {
    throw new RangeError(`NURBS degree must be an integer ≥ 1, got ${degree}.`);
  }
  if (!Number.isInteger(controlPointCount) || controlPointCount < degree + 1) {
    throw new RangeError(`A degree-${degree} NURBS needs at least ${degree + 1} control points, got ${controlPointCount}.`);
  }
  const m = controlPointCount + degree + 1;
  const knots = new Float64Array(m);
  const spans = controlPointCount - degree;
  for (let i = degree + 1; i < controlPointCount; i++) knots[i] = (i - degree) / spans;
  for (let i = controlPointCount; i < m; i++) knots[i] = 1;
  return knots;
}

/**
 * A2.1: index of the knot span [knots[i], knots[i+1]) containing u, clamped to the curve's domain.
 * The domain end maps to the last non-empty span (so u = 1 evaluates the last control point).
 */
export function findSpan(curve: NurbsCurve, u: number): number {
  return findSpanIn(curve.points.length / 3 - 1, curve.degree, curve.knots, u);
}

/** A2.1 on raw arrays; n = number of control points − 1. */
export function findSpanIn(n: number, degree: number, knots: Float64Array, u: number): number {
  if (u >= knots[n + 1]) {
    // Skip empty spans at the end (repeated end knots beyond degree+1 multiplicity).
    let s = n;
    while (s > degree && knots[s] >= knots[s + 1]) s--;
    return s;
  }
  if (u <= knots[degree]) {
    let s = degree;
    while (s < n && knots[s] >= knots[s + 1]) s++;
    return s;
  }
  // Binary search for knots[low] <= u < knots[high].
  let low = degree;
  let high = n + 1;
  let mid = (low + high) >>> 1;
  while (u < knots[mid] || u >= knots[mid + 1]) {
    if (u < knots[mid]) high = mid;
    else low = mid;
    mid = (low + high) >>> 1;
  }
  return mid;
}

// Module-level scratch (grown on demand) so evaluation never allocates.
let scratchLeft = new Float64Array(8);
let scratchRight = new Float64Array(8);
let scratchBasis = new Float64Array(16);

function ensureScratch(degree: number): void {
  if (scratchLeft.length < degree + 1) {
    scratchLeft = new Float64Array(degree + 1);
    scratchRight = new Float64Array(degree + 1);
  }
  if (scratchBasis.length < 2 * (degree + 1)) scratchBasis = new Float64Array(2 * (degree + 1));
}

/**
 * A2.2 triangle recurrence. When `deriv` is given, also writes first derivatives N'_{span-p+j,p}
 * at deriv[derivOffset + j], using the degree-(p−1) row the recurrence passes through (the
 * first-derivative case of A2.3: N'_{i,p} = p·(N_{i,p−1}/(u_{i+p}−u_i) − N_{i+1,p−1}/(u_{i+p+1}−u_{i+1}))).
 */
function basisCore(
  span: number,
  u: number,
  degree: number,
  knots: Float64Array,
  out: Float64Array,
  deriv: Float64Array | null,
  derivOffset: number,
): void {
  ensureScratch(degree);
  const left = scratchLeft;
  const right = scratchRight;
  out[0] = 1;
  for (let j = 1; j <= degree; j++) {
    if (j === degree && deriv !== null) {
      // out[0..p-1] now holds the degree p−1 basis N_{span-p+1+r, p-1}.
      for (let r = 0; r <= degree; r++) {
        const i = span - degree + r;
        let d = 0;
        if (r >= 1) d += out[r - 1] / (knots[i + degree] - knots[i]);
        if (r <= degree - 1) d -= out[r] / (knots[i + degree + 1] - knots[i + 1]);
        deriv[derivOffset + r] = degree * d;
      }
    }
    left[j] = u - knots[span + 1 - j];
    right[j] = knots[span + j] - u;
    let saved = 0;
    for (let r = 0; r < j; r++) {
      const temp = out[r] / (right[r + 1] + left[j - r]);
      out[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    out[j] = saved;
  }
  if (degree === 0 && deriv !== null) deriv[derivOffset] = 0;
}

/** A2.2: the degree+1 nonzero basis values N_{span−degree..span, degree}(u), written to out[0..degree]. */
export function basisFunctions(span: number, u: number, degree: number, knots: Float64Array, out: Float64Array): void {
  basisCore(span, u, degree, knots, out, null, 0);
}

/** A2.3 limited to the first derivative: out[0..p] = values, out[p+1..2p+1] = first derivatives. */
export function basisFunctionDerivatives(span: number, u: number, degree: number, knots: Float64Array, out: Float64Array): void {
  basisCore(span, u, degree, knots, out, out, degree + 1);
}

/** Eq. 5 of the fuzzy-yarn paper: C(u) = Σ N_i,k w_i A_i / Σ N_i,k w_i (A4.1 in homogeneous form). */
export function evaluateNurbs(curve: NurbsCurve, u: number, out: Float64Array, offset = 0): void {
  const { degree, knots, points, weights } = curve;
  const span = findSpanIn(points.length / 3 - 1, degree, knots, u);
  ensureScratch(degree);
  const basis = scratchBasis;
  basisCore(span, u, degree, knots, basis, null, 0);
  const first = span - degree;
  let x = 0;
  let y = 0;
  let z = 0;
  if (weights === null) {
    // Partition of unity: no division needed.
    for (let j = 0; j <= degree; j++) {
      const b = basis[j];
      const p = 3 * (first + j);
      x += b * points[p];
      y += b * points[p + 1];
      z += b * points[p + 2];
    }
    out[offset] = x;
    out[offset + 1] = y;
    out[offset + 2] = z;
    return;
  }
  let w = 0;
  for (let j = 0; j <= degree; j++) {
    const bw = basis[j] * weights[first + j];
    const p = 3 * (first + j);
    x += bw * points[p];
    y += bw * points[p + 1];
    z += bw * points[p + 2];
    w += bw;
  }
  out[offset] = x / w;
  out[offset + 1] = y / w;
  out[offset + 2] = z / w;
}

/** C'(u) of the rational curve by the quotient rule: C' = (A' − W'·C) / W with A = Σ N w P, W = Σ N w. */
export function evaluateNurbsDerivative(curve: NurbsCurve, u: number, out: Float64Array, offset = 0): void {
  const { degree, knots, points, weights } = curve;
  const span = findSpanIn(points.length / 3 - 1, degree, knots, u);
  ensureScratch(degree);
  const nd = scratchBasis;
  basisCore(span, u, degree, knots, nd, nd, degree + 1);
  const first = span - degree;
  let ax = 0;
  let ay = 0;
  let az = 0;
  let dx = 0;
  let dy = 0;
  let dz = 0;
  if (weights === null) {
    for (let j = 0; j <= degree; j++) {
      const d = nd[degree + 1 + j];
      const p = 3 * (first + j);
      dx += d * points[p];
      dy += d * points[p + 1];
      dz += d * points[p + 2];
    }
    out[offset] = dx;
    out[offset + 1] = dy;
    out[offset + 2] = dz;
    return;
  }
  let w = 0;
  let dw = 0;
  for (let j = 0; j <= degree; j++) {
    const wi = weights[first + j];
    const bw = nd[j] * wi;
    const dbw = nd[degree + 1 + j] * wi;
    const p = 3 * (first + j);
    const px = points[p];
    const py = points[p + 1];
    const pz = points[p + 2];
    ax += bw * px;
    ay += bw * py;
    az += bw * pz;
    dx += dbw * px;
    dy += dbw * py;
    dz += dbw * pz;
    w += bw;
    dw += dbw;
  }
  const inv = 1 / w;
  out[offset] = (dx - dw * ax * inv) * inv;
  out[offset + 1] = (dy - dw * ay * inv) * inv;
  out[offset + 2] = (dz - dw * az * inv) * inv;
}

/** Throws a one-sentence error if the curve's arrays are inconsistent. */
export function validateNurbs(curve: NurbsCurve): void {
  const { degree, knots, points, weights } = curve;
  if (!Number.isInteger(degree) || degree < 1) throw new RangeError(`NURBS degree must be an integer ≥ 1, got ${degree}.`);
  if (points.length % 3 !== 0) throw new RangeError(`NURBS points must be xyz triples, got ${points.length} numbers.`);
  const count = points.length / 3;
  if (count < degree + 1) throw new RangeError(`A degree-${degree} NURBS needs at least ${degree + 1} control points, got ${count}.`);
  if (knots.length !== count + degree + 1) {
    throw new RangeError(`NURBS knot vector must have ${count + degree + 1} knots (points + degree + 1), got ${knots.length}.`);
  }
  for (let i = 1; i < knots.length; i++) {
    if (!(knots[i] >= knots[i - 1])) throw new RangeError(`NURBS knots must be non-decreasing (knot ${i} is ${knots[i]}).`);
  }
  if (!(knots[count] > knots[degree])) throw new RangeError('NURBS knot vector has an empty domain.');
  if (weights !== null) {
    if (weights.length !== count) throw new RangeError(`NURBS needs one weight per control point (${count}), got ${weights.length}.`);
    for (let i = 0; i < count; i++) {
      if (!(weights[i] > 0)) throw new RangeError(`NURBS weight ${i} must be positive, got ${weights[i]}.`);
    }
  }
}

/**
 * count samples at uniform parameters across the curve's domain ([0, 1] for clamped uniform
 * knots), xyz triples. The first and last samples are the domain ends.
 */
export function sampleNurbs(curve: NurbsCurve, count: number, out?: Float64Array): Float64Array {
  validateNurbs(curve);
  if (!Number.isInteger(count) || count < 1) throw new RangeError(`NURBS sample count must be an integer ≥ 1, got ${count}.`);
  const result = out ?? new Float64Array(3 * count);
  if (result.length < 3 * count) throw new RangeError(`NURBS sample buffer holds ${result.length / 3} samples, need ${count}.`);
  const n = curve.points.length / 3 - 1;
  const u0 = curve.knots[curve.degree];
  const u1 = curve.knots[n + 1];
  const step = count > 1 ? (u1 - u0) / (count - 1) : 0;
  for (let i = 0; i < count; i++) {
    // Hit the end exactly so the clamped end point is interpolated without rounding.
    const u = i === count - 1 && count > 1 ? u1 : u0 + i * step;
    evaluateNurbs(curve, u, result, 3 * i);
  }
  return result;
}
