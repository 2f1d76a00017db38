import { describe, expect, it } from 'vitest';
import { tubeSection } from '../../../src/yarn/tube';

describe('tubeSection', () => {
  it('has radialSegments+1 points on the circle of radius r, seam duplicated, closed', () => {
    const r = 0.37;
    const sec = tubeSection(r, 8, 0.5);
    expect(sec.pointCount).toBe(9);
    expect(sec.closed).toBe(true);
    expect(sec.points.length).toBe(18);
    for (let i = 0; i < sec.pointCount; i++) {
      expect(Math.hypot(sec.points[2 * i], sec.points[2 * i + 1])).toBeCloseTo(r, 14);
    }
    expect(sec.points[16]).toBe(sec.points[0]);
    expect(sec.points[17]).toBe(sec.points[1]);
  });

  it('has unit radial normals', () => {
    const sec = tubeSection(2, 7, 0.4);
    for (let i = 0; i < sec.pointCount; i++) {
      const ns = sec.normals[2 * i];
      const nt = sec.normals[2 * i + 1];
      expect(Math.hypot(ns, nt)).toBeCloseTo(1, 14);
      expect(ns).toBeCloseTo(sec.points[2 * i] / 2, 14);
      expect(nt).toBeCloseTo(sec.points[2 * i + 1] / 2, 14);
    }
  });

  it('runs clockwise in (s,t) so the outward normal is left of travel', () => {
    const sec = tubeSection(1, 12, 0.5);
    for (let i = 0; i + 1 < sec.pointCount; i++) {
      const ds = sec.points[2 * i + 2] - sec.points[2 * i];
      const dt = sec.points[2 * i + 3] - sec.points[2 * i + 1];
      // left normal (−dt, ds) of the chord vs the midpoint's outward direction
      const ms = (sec.points[2 * i + 2] + sec.points[2 * i]) / 2;
      const mt = (sec.points[2 * i + 3] + sec.points[2 * i + 1]) / 2;
      expect(-dt * ms + ds * mt).toBeGreaterThan(0);
    }
    // front half first: point 1 has t > 0
    expect(sec.points[3]).toBeGreaterThan(0);
  });

  it('maps only the core band, mirrored front/back, with no seam jump', () => {
    for (const n of [8, 9]) {
      const k = 0.3;
      const c0 = (1 - k) / 2;
      const c1 = (1 + k) / 2;
      const sec = tubeSection(1, n, k);
      let min = Infinity;
      let max = -Infinity;
      for (let i = 0; i < sec.pointCount; i++) {
        const v = sec.v[i];
        min = Math.min(min, v);
        max = Math.max(max, v);
        // linear in s (front projection): mirrored points at equal s get equal v
        expect(v).toBeCloseTo(c0 + (k * (sec.points[2 * i] + 1)) / 2, 12);
      }
      expect(min).toBeCloseTo(c0, 14);
      if (n % 2 === 0) expect(max).toBeCloseTo(c1, 14);
      expect(max).toBeLessThanOrEqual(c1 + 1e-15);
      expect(sec.v[0]).toBe(c0);
      expect(sec.v[n]).toBe(sec.v[0]);
      // symmetric: point i and n−i have the same v (front and back halves mirror)
      for (let i = 0; i <= n; i++) expect(sec.v[i]).toBeCloseTo(sec.v[n - i], 14);
    }
  });

  it('rejects bad input with a clear message', () => {
    expect(() => tubeSection(0, 8, 0.5)).toThrow(/radius/);
    expect(() => tubeSection(1, 2, 0.5)).toThrow(/radialSegments/);
    expect(() => tubeSection(1, 8, 0)).toThrow(/coreRatio/);
  });
});
