import { describe, expect, it } from 'vitest';
import { fabricAlignedFrames, FRAME_STRIDE, rotationMinimizingFrames } from '../../../src/loops/frames';
import { createUniformLoopSampler } from '../../../src/loops/uniform-loop-sampler';

interface Curve {
  positions: Float64Array;
  tangents: Float64Array;
  count: number;
}

/** Samples a parametric curve with analytic derivative on [t0, t1]. */
function sampleCurve(count: number, t0: number, t1: number, f: (t: number, out: number[]) => void, df: (t: number, out: number[]) => void): Curve {
  const positions = new Float64Array(3 * count);
  const tangents = new Float64Array(3 * count);
  const p = [0, 0, 0];
  const d = [0, 0, 0];
  for (let i = 0; i < count; i++) {
    const t = t0 + ((t1 - t0) * i) / (count - 1);
    f(t, p);
    df(t, d);
    const len = Math.hypot(d[0], d[1], d[2]);
    positions.set(p, 3 * i);
    tangents.set([d[0] / len, d[1] / len, d[2] / len], 3 * i);
  }
  return { positions, tangents, count };
}

const A = 2;
const Bh = 0.7;
function helix(count: number, turns = 1): Curve {
  return sampleCurve(
    count,
    0,
    2 * Math.PI * turns,
    (t, o) => {
      o[0] = A * Math.cos(t);
      o[1] = A * Math.sin(t);
      o[2] = Bh * t;
    },
    (t, o) => {
      o[0] = -A * Math.sin(t);
      o[1] = A * Math.cos(t);
      o[2] = Bh;
    },
  );
}

/** Trefoil knot. */
function trefoil(count: number): Curve {
  return sampleCurve(
    count,
    0,
    2 * Math.PI,
    (t, o) => {
      o[0] = Math.sin(t) + 2 * Math.sin(2 * t);
      o[1] = Math.cos(t) - 2 * Math.cos(2 * t);
      o[2] = -Math.sin(3 * t);
    },
    (t, o) => {
      o[0] = Math.cos(t) + 4 * Math.cos(2 * t);
      o[1] = -Math.sin(t) + 4 * Math.sin(2 * t);
      o[2] = -3 * Math.cos(3 * t);
    },
  );
}

/** A course of weft-loop-like NURBS loops through the batched sampler. */
function weftCourse(samplesPerLoop: number): Curve {
  const loops = 4;
  // P1..P8 of one loop, in loop units: legs rising, a head over the top, sinker dips in z.
  const shape = [
    [0, 0, 0],
    [0.2, 0.1, -0.15],
    [0.05, 0.7, 0.05],
    [0.1, 1.3, 0.25],
    [0.5, 1.55, 0.3],
    [0.9, 1.3, 0.25],
    [0.95, 0.7, 0.05],
    [0.8, -0.1, 0.15], // P9 − P8 = P2′ − P9: C¹ at the joins (§4.3)
  ];
  const points = new Float64Array(3 * (8 * loops + 1));
  for (let k = 0; k < loops; k++) {
    for (let j = 0; j < 8; j++) points.set([shape[j][0] + k, shape[j][1], shape[j][2]], 3 * (8 * k + j));
  }
  points.set([loops, 0, 0], 3 * 8 * loops);
  const sampler = createUniformLoopSampler({ samplesPerLoop });
  const count = sampler.sampleCount(loops);
  const positions = new Float64Array(3 * count);
  const tangents = new Float64Array(3 * count);
  sampler.sample(points, null, loops, positions, tangents);
  return { positions, tangents, count };
}

function dot(a: Float64Array, ai: number, b: Float64Array | number[], bi: number): number {
  return a[ai] * b[bi] + a[ai + 1] * b[bi + 1] + a[ai + 2] * b[bi + 2];
}

function expectOrthonormalRightHanded(frames: Float64Array, curve: Curve, offset = 0): void {
  for (let i = 0; i < curve.count; i++) {
    const f = FRAME_STRIDE * (offset + i);
    // T equals the input tangent.
    expect(Math.abs(dot(frames, f, curve.tangents, 3 * i) - 1)).toBeLessThan(1e-12);
    expect(Math.abs(dot(frames, f, frames, f) - 1)).toBeLessThan(1e-12);
    expect(Math.abs(dot(frames, f + 3, frames, f + 3) - 1)).toBeLessThan(1e-12);
    expect(Math.abs(dot(frames, f + 6, frames, f + 6) - 1)).toBeLessThan(1e-12);
    expect(Math.abs(dot(frames, f, frames, f + 3))).toBeLessThan(1e-12);
    expect(Math.abs(dot(frames, f, frames, f + 6))).toBeLessThan(1e-12);
    expect(Math.abs(dot(frames, f + 3, frames, f + 6))).toBeLessThan(1e-12);
    // B = T × N
    const [tx, ty, tz, nx, ny, nz] = frames.subarray(f, f + 6);
    expect(Math.abs(ty * nz - tz * ny - frames[f + 6])).toBeLessThan(1e-12);
    expect(Math.abs(tz * nx - tx * nz - frames[f + 7])).toBeLessThan(1e-12);
    expect(Math.abs(tx * ny - ty * nx - frames[f + 8])).toBeLessThan(1e-12);
  }
}

/** Smallest N·N' between consecutive samples. */
function minConsecutiveNormalDot(frames: Float64Array, count: number): number {
  let min = 1;
  for (let i = 1; i < count; i++) min = Math.min(min, dot(frames, FRAME_STRIDE * (i - 1) + 3, frames, FRAME_STRIDE * i + 3));
  return min;
}

const curves: Array<[string, () => Curve]> = [
  ['helix', () => helix(800, 2)],
  ['trefoil knot', () => trefoil(1200)],
  ['weft-loop course', () => weftCourse(128)],
];

describe('rotationMinimizingFrames (double reflection)', () => {
  for (const [name, make] of curves) {
    it(`is orthonormal, right-handed and flip-free on a ${name}`, () => {
      const curve = make();
      const frames = new Float64Array(FRAME_STRIDE * curve.count);
      rotationMinimizingFrames(curve.positions, curve.tangents, curve.count, frames);
      expectOrthonormalRightHanded(frames, curve);
      expect(minConsecutiveNormalDot(frames, curve.count)).toBeGreaterThan(0.9);
    });
  }

  it('starts from +z projected onto the plane ⟂ T0, or the given initial normal', () => {
    const curve = trefoil(200);
    const frames = new Float64Array(FRAME_STRIDE * curve.count);
    rotationMinimizingFrames(curve.positions, curve.tangents, curve.count, frames);
    const t = Array.from(frames.subarray(0, 3));
    const p = [-t[2] * t[0], -t[2] * t[1], 1 - t[2] * t[2]];
    const len = Math.hypot(p[0], p[1], p[2]);
    for (let c = 0; c < 3; c++) expect(frames[3 + c]).toBeCloseTo(p[c] / len, 12);
    rotationMinimizingFrames(curve.positions, curve.tangents, curve.count, frames, { initialNormal: [t[1], -t[0], 0] });
    const q = [t[1], -t[0], 0];
    const ql = Math.hypot(q[0], q[1], q[2]);
    for (let c = 0; c < 3; c++) expect(frames[3 + c]).toBeCloseTo(q[c] / ql, 12);
  });

  it('picks some perpendicular when T0 is parallel to +z', () => {
    const curve = sampleCurve(50, 0, 1, (t, o) => { o[0] = 0; o[1] = 0; o[2] = t; }, (_t, o) => { o[0] = 0; o[1] = 0; o[2] = 1; });
    const frames = new Float64Array(FRAME_STRIDE * curve.count);
    rotationMinimizingFrames(curve.positions, curve.tangents, curve.count, frames);
    expectOrthonormalRightHanded(frames, curve);
    // A straight line: the RMF does not rotate at all.
    for (let i = 1; i < curve.count; i++) expect(dot(frames, 3, frames, FRAME_STRIDE * i + 3)).toBeCloseTo(1, 12);
  });

  it('rotates relative to the Frenet frame of a helix by the torsion integral τ·L over one turn', () => {
    const count = 2000;
    const curve = helix(count, 1);
    const frames = new Float64Array(FRAME_STRIDE * count);
    rotationMinimizingFrames(curve.positions, curve.tangents, count, frames);
    // Frenet normal of the helix points to the axis: (−cos t, −sin t, 0).
    // Angle of the Frenet normal in the RMF's (N, B) plane; it grows at dθ/ds = τ.
    let prev = 0;
    let total = 0;
    for (let i = 0; i < count; i++) {
      const t = (2 * Math.PI * i) / (count - 1);
      const nf = [-Math.cos(t), -Math.sin(t), 0];
      const f = FRAME_STRIDE * i;
      const angle = Math.atan2(dot(frames, f + 6, nf, 0), dot(frames, f + 3, nf, 0));
      if (i > 0) {
        let d = angle - prev;
        d -= 2 * Math.PI * Math.round(d / (2 * Math.PI));
        total += d;
      }
      prev = angle;
    }
    const tau = Bh / (A * A + Bh * Bh);
    const length = 2 * Math.PI * Math.hypot(A, Bh);
    expect(Math.abs(total - tau * length)).toBeLessThan(1e-3);
    // And the analytic value is not trivially small, so the check has teeth.
    expect(tau * length).toBeGreaterThan(1);
  });

  it('applies offset to positions, tangents and frames', () => {
    const curve = trefoil(300);
    const n = 100;
    const offset = 37;
    const frames = new Float64Array(FRAME_STRIDE * curve.count).fill(5);
    rotationMinimizingFrames(curve.positions, curve.tangents, n, frames, { offset });
    const ref = new Float64Array(FRAME_STRIDE * n);
    rotationMinimizingFrames(
      curve.positions.slice(3 * offset, 3 * (offset + n)),
      curve.tangents.slice(3 * offset, 3 * (offset + n)),
      n,
      ref,
    );
    expect(Array.from(frames.subarray(FRAME_STRIDE * offset, FRAME_STRIDE * (offset + n)))).toEqual(Array.from(ref));
    expect(frames[FRAME_STRIDE * offset - 1]).toBe(5);
    expect(frames[FRAME_STRIDE * (offset + n)]).toBe(5);
  });
});

describe('fabricAlignedFrames', () => {
  function expectFacing(frames: Float64Array, curve: Curve, face = [0, 0, 1]): void {
    for (let i = 0; i < curve.count; i++) {
      const f = FRAME_STRIDE * i;
      expect(dot(frames, f + 3, face, 0)).toBeGreaterThanOrEqual(-1e-12);
      expect(Math.abs(dot(frames, f + 3, curve.tangents, 3 * i))).toBeLessThan(1e-12);
    }
  }

  for (const [name, make] of curves) {
    it(`is orthonormal, right-handed, facing +z and flip-free on a ${name}`, () => {
      const curve = make();
      const frames = new Float64Array(FRAME_STRIDE * curve.count);
      fabricAlignedFrames(curve.positions, curve.tangents, curve.count, frames);
      expectOrthonormalRightHanded(frames, curve);
      expectFacing(frames, curve);
      expect(minConsecutiveNormalDot(frames, curve.count)).toBeGreaterThan(0.9);
    });
  }

  it('is exactly the projection of +z where T is far from ±z', () => {
    const curve = weftCourse(24);
    const frames = new Float64Array(FRAME_STRIDE * curve.count);
    fabricAlignedFrames(curve.positions, curve.tangents, curve.count, frames);
    for (let i = 0; i < curve.count; i++) {
      const f = FRAME_STRIDE * i;
      const tz = frames[f + 2];
      const p = [-tz * frames[f], -tz * frames[f + 1], 1 - tz * tz];
      const len = Math.hypot(p[0], p[1], p[2]);
      for (let c = 0; c < 3; c++) expect(frames[f + 3 + c]).toBeCloseTo(p[c] / len, 12);
      // The ribbon's width direction B lies in the fabric plane.
      expect(Math.abs(frames[f + 8])).toBeLessThan(1e-12);
    }
  });

  // T sweeps through the pole along a great circle (exactly through ±z) or passes it at a
  // small distance (a near miss); the plain projection flips by 180° there.
  const poleCases: Array<[string, number, number]> = [
    ['through +z', 0, 1],
    ['through −z', 0, -1],
    ['near +z (miss 0.002)', 0.002, 1],
    ['near −z (miss 0.004)', 0.004, -1],
    ['near +z (miss 0.05)', 0.05, 1],
    ['through +z, asymmetric', 0, 1],
  ];
  for (const [name, miss, sign] of poleCases) {
    it(`stays continuous and facing while T passes ${name}`, () => {
      const asymmetric = name.includes('asymmetric');
      // Tangent angle φ from the pole in the xz-plane, tilted by `miss` toward y.
      const count = 400;
      const positions = new Float64Array(3 * count);
      const tangents = new Float64Array(3 * count);
      let x = 0, y = 0, z = 0;
      for (let i = 0; i < count; i++) {
        const s = i / (count - 1);
        const phi = asymmetric ? (s < 0.7 ? -1.2 + (1.2 * s) / 0.7 : (0.9 * (s - 0.7)) / 0.3) : -1.2 + 2.4 * s;
        const t = [Math.sin(phi), miss, sign * Math.cos(phi)];
        const len = Math.hypot(t[0], t[1], t[2]);
        tangents.set([t[0] / len, t[1] / len, t[2] / len], 3 * i);
        positions.set([x, y, z], 3 * i);
        x += (0.01 * t[0]) / len;
        y += (0.01 * t[1]) / len;
        z += (0.01 * t[2]) / len;
      }
      const curve = { positions, tangents, count };
      const frames = new Float64Array(FRAME_STRIDE * count);
      fabricAlignedFrames(positions, tangents, count, frames);
      expectOrthonormalRightHanded(frames, curve);
      expectFacing(frames, curve);
      expect(minConsecutiveNormalDot(frames, count)).toBeGreaterThan(0.9);
      // The naive projection does flip here, so the check above has teeth.
      let naiveMin = 1;
      for (let i = 1; i < count; i++) {
        const a = tangents.subarray(3 * (i - 1), 3 * i);
        const b = tangents.subarray(3 * i, 3 * i + 3);
        const pa = [-a[2] * a[0], -a[2] * a[1], 1 - a[2] * a[2]];
        const pb = [-b[2] * b[0], -b[2] * b[1], 1 - b[2] * b[2]];
        naiveMin = Math.min(naiveMin, (pa[0] * pb[0] + pa[1] * pb[1] + pa[2] * pb[2]) / (Math.hypot(pa[0], pa[1], pa[2]) * Math.hypot(pb[0], pb[1], pb[2])));
      }
      if (miss < 0.01) expect(naiveMin).toBeLessThan(0.5);
    });
  }

  it('honours faceNormal and offset', () => {
    const curve = trefoil(300);
    const n = 120;
    const offset = 50;
    const face: [number, number, number] = [0, 1, 0];
    const frames = new Float64Array(FRAME_STRIDE * curve.count).fill(3);
    fabricAlignedFrames(curve.positions, curve.tangents, n, frames, { faceNormal: face, offset });
    const ref = new Float64Array(FRAME_STRIDE * n);
    const sub = {
      positions: curve.positions.slice(3 * offset, 3 * (offset + n)),
      tangents: curve.tangents.slice(3 * offset, 3 * (offset + n)),
      count: n,
    };
    fabricAlignedFrames(sub.positions, sub.tangents, n, ref, { faceNormal: face });
    expect(Array.from(frames.subarray(FRAME_STRIDE * offset, FRAME_STRIDE * (offset + n)))).toEqual(Array.from(ref));
    expect(frames[FRAME_STRIDE * offset - 1]).toBe(3);
    expect(frames[FRAME_STRIDE * (offset + n)]).toBe(3);
    expectOrthonormalRightHanded(ref, sub);
    expectFacing(ref, sub, face);
  });
});
