/**
 * Cubic Hermite splines through key points with given tangents — how the segment-filling paper
 * joins a woven yarn's key points ("connecting the key points with Cubic Hermite spline"). Segment
 * k runs from point k to point k+1 at u ∈ [0, 1]:
 *   P(u) = h00 p_k + h10 m_k + h01 p_{k+1} + h11 m_{k+1},
 * h00 = 2u³ − 3u² + 1, h10 = u³ − 2u² + u, h01 = −2u³ + 3u², h11 = u³ − u²; the curve passes through
 * every key point with the tangent given there, so a yarn can lie level on the yarn it crosses.
 */

/** Samples of an open spline of n key points at S samples per segment: (n − 1)·S + 1. */
export function hermiteSampleCount(pointCount: number, samplesPerSegment: number): number {
  return pointCount < 2 ? 0 : (pointCount - 1) * samplesPerSegment + 1;
}

/** The point at u of segment a → a + 1 of the spline through `points` with `tangents`, into out[o…o+2]. */
export function hermitePoint(points: Float64Array, tangents: Float64Array, a: number, u: number, out: Float64Array, o = 0): void {
  const b = Math.min(a + 1, points.length / 3 - 1);
  const u2 = u * u;
  const u3 = u2 * u;
  const h00 = 2 * u3 - 3 * u2 + 1;
  const h10 = u3 - 2 * u2 + u;
  const h01 = -2 * u3 + 3 * u2;
  const h11 = u3 - u2;
  for (let c = 0; c < 3; c++) out[o + c] = h00 * points[3 * a + c] + h10 * tangents[3 * a + c] + h01 * points[3 * b + c] + h11 * tangents[3 * b + c];
}

/**
 * Samples the spline through `points` (xyz triples) with `tangents` (xyz per point, per unit of
 * u) into outPositions/outTangents from sample `offset`: S samples per segment at u = j/S, the
 * join shared, plus the last point. Samples at key points are the key points exactly.
 */
export function sampleHermite(points: Float64Array, tangents: Float64Array, samplesPerSegment: number, outPositions: Float64Array, outTangents: Float64Array, offset = 0): number {
  const n = points.length / 3;
  const S = samplesPerSegment;
  if (!Number.isInteger(n) || n < 2 || tangents.length !== points.length) throw new RangeError(`sampleHermite: needs xyz key points (at least 2) and one tangent per point, got ${points.length} and ${tangents.length} numbers.`);
  if (!Number.isInteger(S) || S < 1) throw new RangeError(`sampleHermite: samplesPerSegment must be an integer ≥ 1, got ${S}.`);
  let o = 3 * offset;
  for (let k = 0; k < n - 1; k++) {
    const a = 3 * k;
    const b = a + 3;
    for (let j = 0; j < S; j++, o += 3) {
      const u = j / S;
      const u2 = u * u;
      const u3 = u2 * u;
      const h00 = 2 * u3 - 3 * u2 + 1;
      const h10 = u3 - 2 * u2 + u;
      const h01 = -2 * u3 + 3 * u2;
      const h11 = u3 - u2;
      // derivatives of the basis
      const d00 = 6 * u2 - 6 * u;
      const d10 = 3 * u2 - 4 * u + 1;
      const d01 = -6 * u2 + 6 * u;
      const d11 = 3 * u2 - 2 * u;
      for (let c = 0; c < 3; c++) {
        outPositions[o + c] = h00 * points[a + c] + h10 * tangents[a + c] + h01 * points[b + c] + h11 * tangents[b + c];
        outTangents[o + c] = d00 * points[a + c] + d10 * tangents[a + c] + d01 * points[b + c] + d11 * tangents[b + c];
      }
    }
  }
  const last = 3 * (n - 1);
  for (let c = 0; c < 3; c++) {
    outPositions[o + c] = points[last + c];
    outTangents[o + c] = tangents[last + c];
  }
  return (n - 1) * S + 1;
}
