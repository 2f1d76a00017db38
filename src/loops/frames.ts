/**
 * Moving frames along sampled centerlines, for sweeping yarn cross-sections (src/yarn/sweep.ts).
 *
 * Layout: FRAME_STRIDE = 9 numbers per sample, T(xyz) N(xyz) B(xyz); right-handed orthonormal
 * with B = T × N.
 */

export const FRAME_STRIDE = 9;

/**
 * Turns the N and B of the frame at `f` about its T by the angle whose cosine and sine are `c`
 * and `s`, N toward B (a twist of the section; T stays).
 */
export function turnAboutTangent(out: Float64Array, f: number, c: number, s: number): void {
  const nx = out[f + 3], ny = out[f + 4], nz = out[f + 5];
  const bx = out[f + 6], by = out[f + 7], bz = out[f + 8];
  out[f + 3] = c * nx + s * bx;
  out[f + 4] = c * ny + s * by;
  out[f + 5] = c * nz + s * bz;
  out[f + 6] = c * bx - s * nx;
  out[f + 7] = c * by - s * ny;
  out[f + 8] = c * bz - s * nz;
}

export interface RmfOptions {
  /** Normal at the first sample, projected onto the plane ⟂ T0. Default: +z projected (any perpendicular if T0 ∥ z). */
  initialNormal?: [number, number, number];
  /** In samples, applies to positions, tangents and out. */
  offset?: number;
}

export interface FabricFrameOptions {
  /** The fabric normal the ribbons face (default +z, toward the viewer). */
  faceNormal?: [number, number, number];
  /** In samples, applies to positions, tangents and out. */
  offset?: number;
}

/**
 * Below this |projection of the face normal onto the plane ⟂ T| (= sin of the angle between T and
 * the face normal, here ≈ 14.5°) the projection is ill-conditioned and fabricAlignedFrames
 * blends to a rotation-minimizing continuation.
 */
const POLE_BLEND = 0.25;

const FABRIC_NORMAL: readonly [number, number, number] = [0, 0, 1]; // the default initial normal (one array, not one a call)
// Module-level scratch: no allocation per sample (grown per call only when needed).
const vec = new Float64Array(3);
let gapU = new Float64Array(48);
let gapPsi = new Float64Array(16);
let gapW = new Float64Array(16);

function checkBounds(what: string, positions: Float64Array, tangents: Float64Array, out: Float64Array, offset: number, count: number): void {
  if (!Number.isInteger(count) || count < 0) throw new RangeError(`${what}: sample count must be a non-negative integer, got ${count}.`);
  const end = offset + count;
  if (3 * end > positions.length || 3 * end > tangents.length || FRAME_STRIDE * end > out.length) {
    throw new RangeError(`${what}: positions, tangents or frames hold fewer than ${end} samples.`);
  }
}

/** Unit tangents into the T slots of out; a zero tangent takes the chord of its neighbours (or the previous T). */
function writeUnitTangents(positions: Float64Array, tangents: Float64Array, off: number, count: number, out: Float64Array): void {
  for (let i = 0; i < count; i++) {
    const t = 3 * (off + i);
    const f = FRAME_STRIDE * (off + i);
    let x = tangents[t];
    let y = tangents[t + 1];
    let z = tangents[t + 2];
    let len = Math.sqrt(x * x + y * y + z * z);
    if (!(len > 1e-300)) {
      const a = 3 * (off + Math.max(0, i - 1));
      const b = 3 * (off + Math.min(count - 1, i + 1));
      x = positions[b] - positions[a];
      y = positions[b + 1] - positions[a + 1];
      z = positions[b + 2] - positions[a + 2];
      len = Math.sqrt(x * x + y * y + z * z);
      if (!(len > 1e-300)) {
        if (i > 0) {
          x = out[f - FRAME_STRIDE];
          y = out[f - FRAME_STRIDE + 1];
          z = out[f - FRAME_STRIDE + 2];
        } else {
          x = 1;
          y = 0;
          z = 0;
        }
        len = 1;
      }
    }
    out[f] = x / len;
    out[f + 1] = y / len;
    out[f + 2] = z / len;
  }
}

/** Unit vector ⟂ t (t unit) into vec: the cross product with the axis least aligned with t. */
function anyPerpendicular(tx: number, ty: number, tz: number): void {
  const ax = Math.abs(tx);
  const ay = Math.abs(ty);
  const az = Math.abs(tz);
  let x: number;
  let y: number;
  let z: number;
  if (ax <= ay && ax <= az) {
    // t × x̂
    x = 0;
    y = tz;
    z = -ty;
  } else if (ay <= az) {
    // t × ŷ
    x = -tz;
    y = 0;
    z = tx;
  } else {
    // t × ẑ
    x = ty;
    y = -tx;
    z = 0;
  }
  const len = Math.sqrt(x * x + y * y + z * z);
  vec[0] = x / len;
  vec[1] = y / len;
  vec[2] = z / len;
}

/** r projected onto the plane ⟂ t and normalized, into vec; any perpendicular if r ∥ t. */
function perpendicularPart(rx: number, ry: number, rz: number, tx: number, ty: number, tz: number): void {
  const d = rx * tx + ry * ty + rz * tz;
  const x = rx - d * tx;
  const y = ry - d * ty;
  const z = rz - d * tz;
  const len = Math.sqrt(x * x + y * y + z * z);
  if (len > 1e-9 * Math.sqrt(rx * rx + ry * ry + rz * rz)) {
    vec[0] = x / len;
    vec[1] = y / len;
    vec[2] = z / len;
  } else {
    anyPerpendicular(tx, ty, tz);
  }
}

/**
 * One double-reflection step (Wang, Jüttler, Zheng, Liu 2008, Algorithm "double reflection"):
 * reflect (r_a, t_a) in the bisector plane of x_a x_b, then in the plane that maps the reflected
 * tangent onto t_b. Two reflections make a rotation, and its error is O(h⁴) per unit length.
 * Result (unit, ⟂ t_b) in vec. d = x_b − x_a.
 */
function doubleReflection(
  dx: number, dy: number, dz: number,
  tax: number, tay: number, taz: number,
  rax: number, ray: number, raz: number,
  tbx: number, tby: number, tbz: number,
): void {
  let rx = rax;
  let ry = ray;
  let rz = raz;
  let tx = tax;
  let ty = tay;
  let tz = taz;
  const c1 = dx * dx + dy * dy + dz * dz;
  if (c1 > 1e-300) {
    const kr = (2 / c1) * (dx * rx + dy * ry + dz * rz);
    rx -= kr * dx;
    ry -= kr * dy;
    rz -= kr * dz;
    const kt = (2 / c1) * (dx * tx + dy * ty + dz * tz);
    tx -= kt * dx;
    ty -= kt * dy;
    tz -= kt * dz;
  }
  const vx = tbx - tx;
  const vy = tby - ty;
  const vz = tbz - tz;
  const c2 = vx * vx + vy * vy + vz * vz;
  if (c2 > 1e-300) {
    const k = (2 / c2) * (vx * rx + vy * ry + vz * rz);
    rx -= k * vx;
    ry -= k * vy;
    rz -= k * vz;
  }
  // Re-orthonormalize against t_b so round-off cannot accumulate along long curves.
  perpendicularPart(rx, ry, rz, tbx, tby, tbz);
}

/** RMF step from sample a to sample b (absolute sample indices), normal of a read from nArr at 3·na. Result in vec. */
function stepFrame(positions: Float64Array, out: Float64Array, a: number, b: number, nArr: Float64Array, na: number): void {
  const pa = 3 * a;
  const pb = 3 * b;
  const fa = FRAME_STRIDE * a;
  const fb = FRAME_STRIDE * b;
  doubleReflection(
    positions[pb] - positions[pa], positions[pb + 1] - positions[pa + 1], positions[pb + 2] - positions[pa + 2],
    out[fa], out[fa + 1], out[fa + 2],
    nArr[na], nArr[na + 1], nArr[na + 2],
    out[fb], out[fb + 1], out[fb + 2],
  );
}

/** Writes N (from vec-like components) and B = T × N into frame f. */
function writeNormal(out: Float64Array, f: number, nx: number, ny: number, nz: number): void {
  const tx = out[f];
  const ty = out[f + 1];
  const tz = out[f + 2];
  out[f + 3] = nx;
  out[f + 4] = ny;
  out[f + 5] = nz;
  out[f + 6] = ty * nz - tz * ny;
  out[f + 7] = tz * nx - tx * nz;
  out[f + 8] = tx * ny - ty * nx;
}

/** Rotation-minimizing frames by the double reflection method (Wang, Jüttler, Zheng, Liu 2008). For tubes. */
export function rotationMinimizingFrames(
  positions: Float64Array,
  tangents: Float64Array,
  count: number,
  out: Float64Array,
  options: RmfOptions = {},
): void {
  const off = options.offset ?? 0;
  checkBounds('rotationMinimizingFrames', positions, tangents, out, off, count);
  if (count === 0) return;
  writeUnitTangents(positions, tangents, off, count, out);
  const f0 = FRAME_STRIDE * off;
  const n0 = options.initialNormal ?? FABRIC_NORMAL;
  perpendicularPart(n0[0], n0[1], n0[2], out[f0], out[f0 + 1], out[f0 + 2]);
  writeNormal(out, f0, vec[0], vec[1], vec[2]);
  // The double-reflection step of doubleReflection(), inlined with the running frame kept in
  // locals: this loop runs once per sample of every yarn.
  let rx = vec[0];
  let ry = vec[1];
  let rz = vec[2];
  let tx = out[f0];
  let ty = out[f0 + 1];
  let tz = out[f0 + 2];
  let p = 3 * off;
  let xx = positions[p];
  let xy = positions[p + 1];
  let xz = positions[p + 2];
  for (let i = off + 1; i < off + count; i++) {
    p += 3;
    const f = FRAME_STRIDE * i;
    const nxx = positions[p];
    const nxy = positions[p + 1];
    const nxz = positions[p + 2];
    const dx = nxx - xx;
    const dy = nxy - xy;
    const dz = nxz - xz;
    const c1 = dx * dx + dy * dy + dz * dz;
    if (c1 > 1e-300) {
      // First reflection, in the plane bisecting x_i x_{i+1}.
      const kr = (2 / c1) * (dx * rx + dy * ry + dz * rz);
      rx -= kr * dx;
      ry -= kr * dy;
      rz -= kr * dz;
      const kt = (2 / c1) * (dx * tx + dy * ty + dz * tz);
      tx -= kt * dx;
      ty -= kt * dy;
      tz -= kt * dz;
    }
    const bx = out[f];
    const by = out[f + 1];
    const bz = out[f + 2];
    // Second reflection maps the reflected tangent onto t_{i+1}.
    const vx = bx - tx;
    const vy = by - ty;
    const vz = bz - tz;
    const c2 = vx * vx + vy * vy + vz * vz;
    if (c2 > 1e-300) {
      const k = (2 / c2) * (vx * rx + vy * ry + vz * rz);
      rx -= k * vx;
      ry -= k * vy;
      rz -= k * vz;
    }
    // Re-orthonormalize against t_{i+1} so round-off cannot accumulate.
    const d = rx * bx + ry * by + rz * bz;
    rx -= d * bx;
    ry -= d * by;
    rz -= d * bz;
    const len = Math.sqrt(rx * rx + ry * ry + rz * rz);
    if (len > 1e-9) {
      const inv = 1 / len;
      rx *= inv;
      ry *= inv;
      rz *= inv;
    } else {
      anyPerpendicular(bx, by, bz);
      rx = vec[0];
      ry = vec[1];
      rz = vec[2];
    }
    out[f + 3] = rx;
    out[f + 4] = ry;
    out[f + 5] = rz;
    out[f + 6] = by * rz - bz * ry;
    out[f + 7] = bz * rx - bx * rz;
    out[f + 8] = bx * ry - by * rx;
    tx = bx;
    ty = by;
    tz = bz;
    xx = nxx;
    xy = nxy;
    xz = nxz;
  }
}

/**
 * Fabric-aligned frames for ribbons: N is the projection of the fabric normal (default +z) onto
 * the plane ⟂ T, so the ribbon's width direction B lies in that plane and the ribbon faces the
 * viewer (Fig. 7 of the fuzzy-yarn paper).
 *
 * Where T comes within ~14.5° of ±faceNormal the projection is ill-conditioned (and flips by 180°
 * when T passes through the pole). There N is written as the projection p rotated about T by an
 * angle δ, |δ| ≤ β(w) ≤ 90° so N·faceNormal = w·cos δ ≥ 0 always, with β growing from 0 at the
 * blend limit to 90° at the pole. δ is chosen so that N, measured against a rotation-minimizing
 * frame through the pole region, follows a smooth target angle that reaches the midpoint of the
 * region's total turn at the closest approach to the pole. Away from the pole N is p exactly.
 */
export function fabricAlignedFrames(
  positions: Float64Array,
  tangents: Float64Array,
  count: number,
  out: Float64Array,
  options: FabricFrameOptions = {},
): void {
  const off = options.offset ?? 0;
  checkBounds('fabricAlignedFrames', positions, tangents, out, off, count);
  if (count === 0) return;
  const face = options.faceNormal ?? [0, 0, 1];
  const faceLen = Math.sqrt(face[0] * face[0] + face[1] * face[1] + face[2] * face[2]);
  if (!(faceLen > 0)) throw new RangeError('fabricAlignedFrames: faceNormal must be a nonzero vector.');
  const fx = face[0] / faceLen;
  const fy = face[1] / faceLen;
  const fz = face[2] / faceLen;
  writeUnitTangents(positions, tangents, off, count, out);

  // Pass 1: exact projection wherever it is well conditioned; remember where it is not.
  let firstGap = -1;
  for (let i = off; i < off + count; i++) {
    const f = FRAME_STRIDE * i;
    const d = fx * out[f] + fy * out[f + 1] + fz * out[f + 2];
    const px = fx - d * out[f];
    const py = fy - d * out[f + 1];
    const pz = fz - d * out[f + 2];
    // |p|² = 1 − (f·T)²; the same test classifies gaps in pass 2.
    if (1 - d * d >= POLE_BLEND * POLE_BLEND) {
      const w = Math.sqrt(px * px + py * py + pz * pz);
      writeNormal(out, f, px / w, py / w, pz / w);
    } else if (firstGap < 0) {
      firstGap = i;
    }
  }
  if (firstGap < 0) return;

  // Pass 2: each maximal run of ill-conditioned samples.
  const end = off + count;
  let i = firstGap;
  while (i < end) {
    const f = FRAME_STRIDE * i;
    const d = fx * out[f] + fy * out[f + 1] + fz * out[f + 2];
    if (1 - d * d >= POLE_BLEND * POLE_BLEND) {
      i++;
      continue;
    }
    let j = i;
    while (j + 1 < end) {
      const g = FRAME_STRIDE * (j + 1);
      const e = fx * out[g] + fy * out[g + 1] + fz * out[g + 2];
      if (1 - e * e >= POLE_BLEND * POLE_BLEND) break;
      j++;
    }
    fillPoleGap(positions, out, i, j, off, end, fx, fy, fz);
    i = j + 1;
  }
}

/** Fills frames g0..g1 (absolute sample indices, all with w < POLE_BLEND); see fabricAlignedFrames. */
function fillPoleGap(
  positions: Float64Array,
  out: Float64Array,
  g0: number,
  g1: number,
  start: number,
  end: number,
  fx: number,
  fy: number,
  fz: number,
): void {
  const hasA = g0 > start;
  const hasB = g1 + 1 < end;
  const lo = hasA ? g0 - 1 : g0;
  const hi = hasB ? g1 + 1 : g1;
  const m = hi - lo + 1;
  if (gapPsi.length < m) {
    gapU = new Float64Array(3 * m);
    gapPsi = new Float64Array(m);
    gapW = new Float64Array(m);
  }
  const U = gapU;
  const psi = gapPsi;
  const W = gapW;

  // Projections p (unnormalized) and their lengths w; p kept in the N slots for now.
  for (let k = 0; k < m; k++) {
    const fr = FRAME_STRIDE * (lo + k);
    const d = fx * out[fr] + fy * out[fr + 1] + fz * out[fr + 2];
    const px = fx - d * out[fr];
    const py = fy - d * out[fr + 1];
    const pz = fz - d * out[fr + 2];
    out[fr + 3] = px;
    out[fr + 4] = py;
    out[fr + 5] = pz;
    W[k] = Math.sqrt(px * px + py * py + pz * pz);
  }

  // Local rotation-minimizing frame through the gap, anchored on a well-conditioned neighbour
  // (u = p there, so its angle is 0). Traverse away from the anchor.
  const forward = hasA || !hasB;
  const anchor = forward ? 0 : m - 1;
  const step = forward ? 1 : -1;
  {
    const fr = FRAME_STRIDE * (lo + anchor);
    if (W[anchor] > 1e-12) {
      perpendicularPart(out[fr + 3], out[fr + 4], out[fr + 5], out[fr], out[fr + 1], out[fr + 2]);
    } else {
      anyPerpendicular(out[fr], out[fr + 1], out[fr + 2]);
    }
    U[3 * anchor] = vec[0];
    U[3 * anchor + 1] = vec[1];
    U[3 * anchor + 2] = vec[2];
  }
  for (let k = anchor + step; k >= 0 && k < m; k += step) {
    stepFrame(positions, out, lo + k - step, lo + k, U, 3 * (k - step));
    U[3 * k] = vec[0];
    U[3 * k + 1] = vec[1];
    U[3 * k + 2] = vec[2];
  }

  // Angle of p against (u, v = T × u), unwrapped along the traversal. NaN where p vanishes.
  let prev = 0;
  for (let k = anchor; k >= 0 && k < m; k += step) {
    if (!(W[k] > 1e-12)) {
      psi[k] = NaN;
      continue;
    }
    const fr = FRAME_STRIDE * (lo + k);
    const tx = out[fr], ty = out[fr + 1], tz = out[fr + 2];
    const px = out[fr + 3], py = out[fr + 4], pz = out[fr + 5];
    const ux = U[3 * k], uy = U[3 * k + 1], uz = U[3 * k + 2];
    const vx = ty * uz - tz * uy;
    const vy = tz * ux - tx * uz;
    const vz = tx * uy - ty * ux;
    const a = Math.atan2(px * vx + py * vy + pz * vz, px * ux + py * uy + pz * uz);
    let delta = a - prev;
    delta -= 2 * Math.PI * Math.round(delta / (2 * Math.PI));
    prev += delta;
    psi[k] = prev;
  }

  // Target angle: from the angle at one end, through the midpoint at the closest approach to the
  // pole, to the angle at the other end (constant when only one end exists).
  let kStar = hasA ? 1 : 0;
  for (let k = kStar; k < m - (hasB ? 1 : 0); k++) if (W[k] < W[kStar]) kStar = k;
  const psiA = hasA ? psi[0] : 0;
  const psiB = hasB ? psi[m - 1] : 0;
  const mid = 0.5 * (psiA + psiB);

  for (let k = hasA ? 1 : 0; k < m - (hasB ? 1 : 0); k++) {
    let target: number;
    if (hasA && hasB) {
      target = k <= kStar ? psiA + ((mid - psiA) * k) / kStar : mid + ((psiB - mid) * (k - kStar)) / (m - 1 - kStar);
    } else {
      target = hasA ? psiA : psiB;
    }
    const w = W[k];
    let angle: number;
    if (Number.isNaN(psi[k])) {
      angle = target;
    } else {
      const t = w / POLE_BLEND;
      const beta = 0.5 * Math.PI * (1 - t * t * (3 - 2 * t));
      const diff = target - psi[k];
      angle = psi[k] + (diff > beta ? beta : diff < -beta ? -beta : diff);
    }
    const fr = FRAME_STRIDE * (lo + k);
    const tx = out[fr], ty = out[fr + 1], tz = out[fr + 2];
    const ux = U[3 * k], uy = U[3 * k + 1], uz = U[3 * k + 2];
    const c = Math.cos(angle);
    const s = Math.sin(angle);
    writeNormal(out, fr, c * ux + s * (ty * uz - tz * uy), c * uy + s * (tz * ux - tx * uz), c * uz + s * (tx * uy - ty * ux));
  }
  // Anchors keep their exact projection (pass 1 wrote it; restore N since its slots held raw p).
  if (hasA) restoreProjection(out, FRAME_STRIDE * lo, W[0]);
  if (hasB) restoreProjection(out, FRAME_STRIDE * hi, W[m - 1]);
}

function restoreProjection(out: Float64Array, f: number, w: number): void {
  writeNormal(out, f, out[f + 3] / w, out[f + 4] / w, out[f + 5] / w);
}
