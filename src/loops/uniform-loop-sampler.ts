/**
 * Batched sampler for chains of weft loops.
 *
 * §4.3 of the fuzzy-yarn paper: each loop is a cubic NURBS over nine control points P1–P9 and
 * P9 of one loop is P1 of the next, so a course of W loops is a chain of 8W+1 points. Every loop
 * uses the same clamped uniform knot vector, so the four nonzero basis values (A2.2) and their
 * derivatives (A2.3) at each sample parameter are computed once here and reused for every loop;
 * per sample only a 4-term (rational) sum remains.
 */
import { basisFunctionDerivatives, clampedUniformKnots, findSpanIn } from './nurbs';

export interface LoopSamplerOptions {
  samplesPerLoop: number;
}

export const LOOP_SAMPLER_DEFAULTS: LoopSamplerOptions = { samplesPerLoop: 24 };

export interface UniformLoopSampler {
  readonly samplesPerLoop: number;
  /** samples written for loopCount loops: samplesPerLoop*loopCount + 1 (loop joins shared) */
  sampleCount(loopCount: number): number;
  /**
   * Evaluate every loop of the chain. points: xyz of 8*loopCount+1 control points (read from
   * pointOffset, in triples); weights: one per control point or null (indexed like points, i.e.
   * from pointOffset). Writes positions (xyz) and unit tangents (xyz) from outOffset (in samples).
   * Sample s of loop k is at local parameter u = s/samplesPerLoop (s = 0..samplesPerLoop-1); the
   * last sample is P9 of the last loop (u = 1).
   */
  sample(
    points: Float64Array,
    weights: Float64Array | null,
    loopCount: number,
    positions: Float64Array,
    tangents: Float64Array | null,
    pointOffset?: number,
    outOffset?: number,
  ): void;
}

const DEGREE = 3;
const LOOP_POINTS = 9;
const LOOP_STRIDE = LOOP_POINTS - 1;

export function createUniformLoopSampler(options: Partial<LoopSamplerOptions> = {}): UniformLoopSampler {
  const samplesPerLoop = options.samplesPerLoop ?? LOOP_SAMPLER_DEFAULTS.samplesPerLoop;
  if (!Number.isInteger(samplesPerLoop) || samplesPerLoop < 1) {
    throw new RangeError(`samplesPerLoop must be an integer ≥ 1, got ${samplesPerLoop}.`);
  }
  const S = samplesPerLoop;
  const knots = clampedUniformKnots(LOOP_POINTS, DEGREE);
  // Slot s (0..S) holds the basis at u = s/S; slot S (u = 1) is used only for the chain's end.
  const slots = S + 1;
  const basis = new Float64Array(4 * slots);
  const dbasis = new Float64Array(4 * slots);
  const firstPoint = new Int32Array(slots);
  const nd = new Float64Array(2 * (DEGREE + 1));
  for (let s = 0; s < slots; s++) {
    const u = s === S ? 1 : s / S;
    const span = findSpanIn(LOOP_POINTS - 1, DEGREE, knots, u);
    basisFunctionDerivatives(span, u, DEGREE, knots, nd);
    for (let j = 0; j < 4; j++) {
      basis[4 * s + j] = nd[j];
      dbasis[4 * s + j] = nd[4 + j];
    }
    firstPoint[s] = span - DEGREE;
  }

  const sampleCount = (loopCount: number): number => S * loopCount + 1;

  function sample(
    points: Float64Array,
    weights: Float64Array | null,
    loopCount: number,
    positions: Float64Array,
    tangents: Float64Array | null,
    pointOffset = 0,
    outOffset = 0,
  ): void {
    if (!Number.isInteger(loopCount) || loopCount < 1) throw new RangeError(`Loop chain needs an integer loop count ≥ 1, got ${loopCount}.`);
    const pointCount = LOOP_STRIDE * loopCount + 1;
    if (3 * (pointOffset + pointCount) > points.length) {
      throw new RangeError(`Loop chain of ${loopCount} loops needs ${pointCount} control points from ${pointOffset}, but the array holds ${points.length / 3}.`);
    }
    if (weights !== null && pointOffset + pointCount > weights.length) {
      throw new RangeError(`Loop chain needs ${pointCount} weights from ${pointOffset}, but the array holds ${weights.length}.`);
    }
    const total = S * loopCount + 1;
    if (3 * (outOffset + total) > positions.length || (tangents !== null && 3 * (outOffset + total) > tangents.length)) {
      throw new RangeError(`Loop sample buffers need room for ${total} samples from ${outOffset}.`);
    }

    let degenerate = 0;
    let o = 3 * outOffset;
    for (let k = 0; k < loopCount; k++) {
      const loopBase = pointOffset + LOOP_STRIDE * k;
      const last = k === loopCount - 1 ? S : S - 1;
      for (let s = 0; s <= last; s++, o += 3) {
        const bi = 4 * s;
        const b0 = basis[bi];
        const b1 = basis[bi + 1];
        const b2 = basis[bi + 2];
        const b3 = basis[bi + 3];
        const i0 = loopBase + firstPoint[s];
        const p = 3 * i0;
        const x0 = points[p], y0 = points[p + 1], z0 = points[p + 2];
        const x1 = points[p + 3], y1 = points[p + 4], z1 = points[p + 5];
        const x2 = points[p + 6], y2 = points[p + 7], z2 = points[p + 8];
        const x3 = points[p + 9], y3 = points[p + 10], z3 = points[p + 11];
        let dx: number;
        let dy: number;
        let dz: number;
        if (weights === null) {
          // Fast path: polynomial B-spline, the basis sums to one.
          positions[o] = b0 * x0 + b1 * x1 + b2 * x2 + b3 * x3;
          positions[o + 1] = b0 * y0 + b1 * y1 + b2 * y2 + b3 * y3;
          positions[o + 2] = b0 * z0 + b1 * z1 + b2 * z2 + b3 * z3;
          if (tangents === null) continue;
          const d0 = dbasis[bi], d1 = dbasis[bi + 1], d2 = dbasis[bi + 2], d3 = dbasis[bi + 3];
          dx = d0 * x0 + d1 * x1 + d2 * x2 + d3 * x3;
          dy = d0 * y0 + d1 * y1 + d2 * y2 + d3 * y3;
          dz = d0 * z0 + d1 * z1 + d2 * z2 + d3 * z3;
        } else {
          // Eq. 5 of the fuzzy-yarn paper in homogeneous form; C' = (A' − W'C)/W (quotient rule).
          const c0 = b0 * weights[i0], c1 = b1 * weights[i0 + 1], c2 = b2 * weights[i0 + 2], c3 = b3 * weights[i0 + 3];
          const invW = 1 / (c0 + c1 + c2 + c3);
          const x = (c0 * x0 + c1 * x1 + c2 * x2 + c3 * x3) * invW;
          const y = (c0 * y0 + c1 * y1 + c2 * y2 + c3 * y3) * invW;
          const z = (c0 * z0 + c1 * z1 + c2 * z2 + c3 * z3) * invW;
          positions[o] = x;
          positions[o + 1] = y;
          positions[o + 2] = z;
          if (tangents === null) continue;
          const e0 = dbasis[bi] * weights[i0], e1 = dbasis[bi + 1] * weights[i0 + 1];
          const e2 = dbasis[bi + 2] * weights[i0 + 2], e3 = dbasis[bi + 3] * weights[i0 + 3];
          const dw = e0 + e1 + e2 + e3;
          dx = e0 * x0 + e1 * x1 + e2 * x2 + e3 * x3 - dw * x;
          dy = e0 * y0 + e1 * y1 + e2 * y2 + e3 * y3 - dw * y;
          dz = e0 * z0 + e1 * z1 + e2 * z2 + e3 * z3 - dw * z;
          // The positive factor 1/W does not change the direction.
        }
        const len = Math.sqrt(dx * dx + dy * dy + dz * dz);
        if (len > 1e-12) {
          const inv = 1 / len;
          tangents[o] = dx * inv;
          tangents[o + 1] = dy * inv;
          tangents[o + 2] = dz * inv;
        } else {
          // Coincident control points: fixed below from neighbouring positions.
          tangents[o] = 0;
          tangents[o + 1] = 0;
          tangents[o + 2] = 0;
          degenerate++;
        }
      }
    }
    if (tangents !== null && degenerate > 0) fixDegenerateTangents(positions, tangents, outOffset, total);
  }

  return { samplesPerLoop, sampleCount, sample };
}

/** Vanishing derivative: use the chord between the nearest distinct neighbouring samples. */
function fixDegenerateTangents(positions: Float64Array, tangents: Float64Array, start: number, count: number): void {
  const end = start + count - 1;
  for (let i = start; i <= end; i++) {
    const o = 3 * i;
    if (tangents[o] !== 0 || tangents[o + 1] !== 0 || tangents[o + 2] !== 0) continue;
    let done = false;
    for (let reach = 1; reach < count && !done; reach++) {
      const a = 3 * Math.max(start, i - reach);
      const b = 3 * Math.min(end, i + reach);
      const dx = positions[b] - positions[a];
      const dy = positions[b + 1] - positions[a + 1];
      const dz = positions[b + 2] - positions[a + 2];
      const len = Math.sqrt(dx * dx + dy * dy + dz * dz);
      if (len > 1e-12) {
        tangents[o] = dx / len;
        tangents[o + 1] = dy / len;
        tangents[o + 2] = dz / len;
        done = true;
      }
    }
    if (!done) {
      // Every sample coincides: any unit direction will do; +x is the course direction.
      tangents[o] = 1;
      tangents[o + 1] = 0;
      tangents[o + 2] = 0;
    }
  }
}
