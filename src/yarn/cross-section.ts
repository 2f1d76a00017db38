/**
 * Yarn cross-sections (§4.1, Fig. 6 of the fuzzy-yarn paper), shared by tube.ts, ribbon.ts,
 * grooved-ribbon.ts and consumed by sweep.ts.
 *
 * Orientation rule every section obeys (sweep.ts relies on it for counter-clockwise winding):
 * points are ordered so that each normal lies on the LEFT of the direction of travel in the
 * (s, t) plane, i.e. the travel tangent (ds, dt) turned +90° to (−dt, ds).
 */

/** A yarn cross-section in frame coordinates: s along B (width direction), t along N (toward the viewer for ribbons). */
export interface CrossSection {
  /** (s,t) pairs in mm, count = pointCount */
  points: Float64Array;
  /** unit (s,t) normal per point */
  normals: Float64Array;
  /** texture v per point, 0..1 across the full texture width */
  v: Float64Array;
  pointCount: number;
  /** tube: true (last point repeats the first at another v: the uv seam); ribbons: false */
  closed: boolean;
}

/** Allocate an empty section of `pointCount` points. */
export function allocSection(pointCount: number, closed: boolean): CrossSection {
  return {
    points: new Float64Array(pointCount * 2),
    normals: new Float64Array(pointCount * 2),
    v: new Float64Array(pointCount),
    pointCount,
    closed,
  };
}

/** The seam of a closed section: its last point an exact copy of the first (point, normal and v). */
export function closeSeam(section: CrossSection): void {
  const n = section.pointCount - 1;
  section.points[2 * n] = section.points[0];
  section.points[2 * n + 1] = section.points[1];
  section.normals[2 * n] = section.normals[0];
  section.normals[2 * n + 1] = section.normals[1];
  section.v[n] = section.v[0];
}

/** Throw a one-sentence RangeError unless `value` is a finite number > 0. */
export function requirePositive(name: string, value: number): void {
  if (!(Number.isFinite(value) && value > 0)) {
    throw new RangeError(`${name} must be a positive number of millimetres, got ${String(value)}.`);
  }
}

/**
 * Fill `section.normals` from its polyline: each segment's left normal (−dt, ds)/len, averaged
 * (then renormalized) at interior vertices. Open ends take their single segment's normal; for a
 * closed section whose last point repeats the first, the seam averages the first and last segments.
 * Zero-length segments are skipped.
 */
export function setPolylineNormals(section: CrossSection): void {
  const n = section.pointCount;
  const p = section.points;
  const out = section.normals;
  out.fill(0);
  for (let i = 0; i + 1 < n; i++) {
    const ds = p[2 * i + 2] - p[2 * i];
    const dt = p[2 * i + 3] - p[2 * i + 1];
    const len = Math.hypot(ds, dt);
    if (len === 0) continue;
    const ns = -dt / len;
    const nt = ds / len;
    out[2 * i] += ns;
    out[2 * i + 1] += nt;
    out[2 * i + 2] += ns;
    out[2 * i + 3] += nt;
  }
  if (section.closed && n > 2) {
    const ss = out[0] + out[2 * n - 2];
    const st = out[1] + out[2 * n - 1];
    out[0] = out[2 * n - 2] = ss;
    out[1] = out[2 * n - 1] = st;
  }
  for (let i = 0; i < n; i++) {
    const len = Math.hypot(out[2 * i], out[2 * i + 1]);
    if (len > 0) {
      out[2 * i] /= len;
      out[2 * i + 1] /= len;
    } else {
      // Degenerate (all segments zero, or a 180° fold): face the viewer.
      out[2 * i] = 0;
      out[2 * i + 1] = 1;
    }
  }
}

/** Total polyline length of the section in mm. */
export function sectionLength(section: CrossSection): number {
  const p = section.points;
  let sum = 0;
  for (let i = 0; i + 1 < section.pointCount; i++) {
    sum += Math.hypot(p[2 * i + 2] - p[2 * i], p[2 * i + 3] - p[2 * i + 1]);
  }
  return sum;
}

export interface SectionBounds {
  minS: number;
  maxS: number;
  minT: number;
  maxT: number;
}

/** Axis-aligned (s, t) bounds of the section points. */
export function sectionBounds(section: CrossSection): SectionBounds {
  const p = section.points;
  let minS = Infinity;
  let maxS = -Infinity;
  let minT = Infinity;
  let maxT = -Infinity;
  for (let i = 0; i < section.pointCount; i++) {
    const s = p[2 * i];
    const t = p[2 * i + 1];
    if (s < minS) minS = s;
    if (s > maxS) maxS = s;
    if (t < minT) minT = t;
    if (t > maxT) maxT = t;
  }
  return { minS, maxS, minT, maxT };
}
