import { describe, expect, it } from 'vitest';
import { createRng } from '../../../src/image/prng';
import { clampedUniformKnots, evaluateNurbs, evaluateNurbsDerivative } from '../../../src/loops/nurbs';
import type { NurbsCurve } from '../../../src/loops/nurbs';
import { createUniformLoopSampler, LOOP_SAMPLER_DEFAULTS } from '../../../src/loops/uniform-loop-sampler';

const LOOPS = 5;
const knots = clampedUniformKnots(9, 3);

function randomChain(seed: number, loops: number): { points: Float64Array; weights: Float64Array } {
  const rng = createRng(seed);
  const points = new Float64Array(3 * (8 * loops + 1));
  for (let i = 0; i < points.length / 3; i++) {
    points[3 * i] = i * 0.4 + rng.range(-0.3, 0.3);
    points[3 * i + 1] = rng.range(-2, 2);
    points[3 * i + 2] = rng.range(-0.5, 0.5);
  }
  const weights = Float64Array.from({ length: points.length / 3 }, () => rng.range(0.3, 2.5));
  return { points, weights };
}

function loopCurve(points: Float64Array, weights: Float64Array | null, k: number, pointOffset = 0): NurbsCurve {
  const first = pointOffset + 8 * k;
  return {
    degree: 3,
    knots,
    points: points.slice(3 * first, 3 * (first + 9)),
    weights: weights ? weights.slice(first, first + 9) : null,
  };
}

describe('createUniformLoopSampler', () => {
  it('uses the documented defaults and sample count (joins shared)', () => {
    const sampler = createUniformLoopSampler();
    expect(sampler.samplesPerLoop).toBe(LOOP_SAMPLER_DEFAULTS.samplesPerLoop);
    expect(LOOP_SAMPLER_DEFAULTS.samplesPerLoop).toBe(24);
    expect(sampler.sampleCount(1)).toBe(25);
    expect(sampler.sampleCount(100)).toBe(2401);
    expect(createUniformLoopSampler({ samplesPerLoop: 7 }).sampleCount(3)).toBe(22);
    expect(() => createUniformLoopSampler({ samplesPerLoop: 0 })).toThrow(/samplesPerLoop/);
  });

  for (const weighted of [true, false]) {
    it(`agrees with evaluateNurbs at every sample of a random 5-loop chain (${weighted ? 'weights' : 'no weights'})`, () => {
      const { points, weights } = randomChain(weighted ? 1 : 2, LOOPS);
      const w = weighted ? weights : null;
      const sampler = createUniformLoopSampler({ samplesPerLoop: 13 });
      const count = sampler.sampleCount(LOOPS);
      const positions = new Float64Array(3 * count);
      const tangents = new Float64Array(3 * count);
      sampler.sample(points, w, LOOPS, positions, tangents);
      const p = new Float64Array(3);
      const d = new Float64Array(3);
      for (let i = 0; i < count; i++) {
        const k = Math.min(LOOPS - 1, Math.floor(i / 13));
        const u = i === count - 1 ? 1 : (i - 13 * k) / 13;
        const curve = loopCurve(points, w, k);
        evaluateNurbs(curve, u, p);
        evaluateNurbsDerivative(curve, u, d);
        const len = Math.hypot(d[0], d[1], d[2]);
        for (let c = 0; c < 3; c++) {
          expect(Math.abs(positions[3 * i + c] - p[c])).toBeLessThan(1e-12);
          expect(Math.abs(tangents[3 * i + c] - d[c] / len)).toBeLessThan(1e-10);
        }
        expect(Math.hypot(tangents[3 * i], tangents[3 * i + 1], tangents[3 * i + 2])).toBeCloseTo(1, 12);
      }
      // Joins and ends are control points (clamped knots).
      for (let k = 0; k <= LOOPS; k++) {
        const s = 13 * k;
        for (let c = 0; c < 3; c++) expect(positions[3 * s + c]).toBeCloseTo(points[3 * 8 * k + c], 12);
      }
    });
  }

  it('reads from pointOffset (points and weights) and writes from outOffset', () => {
    const { points, weights } = randomChain(3, 2 * LOOPS + 1);
    const sampler = createUniformLoopSampler({ samplesPerLoop: 6 });
    const count = sampler.sampleCount(LOOPS);
    const pointOffset = 8 * 3 + 5; // not loop aligned
    const outOffset = 17;
    const positions = new Float64Array(3 * (outOffset + count + 4)).fill(99);
    const tangents = new Float64Array(3 * (outOffset + count + 4)).fill(99);
    sampler.sample(points, weights, LOOPS, positions, tangents, pointOffset, outOffset);
    const refPos = new Float64Array(3 * count);
    const refTan = new Float64Array(3 * count);
    sampler.sample(points.slice(3 * pointOffset), weights.slice(pointOffset), LOOPS, refPos, refTan);
    expect(Array.from(positions.subarray(3 * outOffset, 3 * (outOffset + count)))).toEqual(Array.from(refPos));
    expect(Array.from(tangents.subarray(3 * outOffset, 3 * (outOffset + count)))).toEqual(Array.from(refTan));
    expect(positions[3 * outOffset - 1]).toBe(99);
    expect(positions[3 * (outOffset + count)]).toBe(99);
    expect(tangents[3 * outOffset - 1]).toBe(99);
    // Spot check against the reference evaluator at loop 2.
    const p = new Float64Array(3);
    evaluateNurbs(loopCurve(points, weights, 2, pointOffset), 0.5, p);
    const i = outOffset + 2 * 6 + 3;
    for (let c = 0; c < 3; c++) expect(positions[3 * i + c]).toBeCloseTo(p[c], 12);
  });

  it('writes positions only when tangents is null', () => {
    const { points } = randomChain(4, LOOPS);
    const sampler = createUniformLoopSampler();
    const a = new Float64Array(3 * sampler.sampleCount(LOOPS));
    const b = new Float64Array(a.length);
    sampler.sample(points, null, LOOPS, a, null);
    sampler.sample(points, null, LOOPS, b, new Float64Array(a.length));
    expect(Array.from(a)).toEqual(Array.from(b));
  });

  it('falls back to the chord direction where the derivative vanishes (coincident control points)', () => {
    const { points } = randomChain(5, 1);
    // P1 = P2 makes C'(0) = 18·(P2 − P1) = 0.
    points.set(points.subarray(0, 3), 3);
    const sampler = createUniformLoopSampler({ samplesPerLoop: 24 });
    const positions = new Float64Array(3 * 25);
    const tangents = new Float64Array(3 * 25);
    sampler.sample(points, null, 1, positions, tangents);
    const chord = [positions[3] - positions[0], positions[4] - positions[1], positions[5] - positions[2]];
    const len = Math.hypot(chord[0], chord[1], chord[2]);
    for (let c = 0; c < 3; c++) expect(tangents[c]).toBeCloseTo(chord[c] / len, 12);
    for (let i = 0; i < 25; i++) expect(Math.hypot(tangents[3 * i], tangents[3 * i + 1], tangents[3 * i + 2])).toBeCloseTo(1, 12);
  });

  it('rejects too few control points with a clear message', () => {
    const sampler = createUniformLoopSampler();
    expect(() => sampler.sample(new Float64Array(3 * 16), null, 2, new Float64Array(3 * 49), null)).toThrow(/needs 17 control points/);
  });
});
