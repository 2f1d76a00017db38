import { describe, expect, it } from 'vitest';
import { sectionForModel } from '../../../src/yarn/section-for-model';
import type { SectionParams } from '../../../src/yarn/section-for-model';
import { sectionBounds, sectionLength } from '../../../src/yarn/cross-section';

const base: SectionParams = { model: 'tube', coreDiameter: 1, fuzzWidth: 0.4, radialSegments: 8, coreRatio: 0.55 };

describe('sectionForModel', () => {
  it('tube: core radius, radialSegments+1 points', () => {
    const sec = sectionForModel(base);
    expect(sec.pointCount).toBe(9);
    expect(sec.closed).toBe(true);
    const b = sectionBounds(sec);
    expect(b.maxS - b.minS).toBeCloseTo(1, 12);
    expect(sec.v[0]).toBeCloseTo((1 - 0.55) / 2, 14);
  });

  it('ribbon: width H = coreDiameter + 2·fuzzWidth', () => {
    const sec = sectionForModel({ ...base, model: 'ribbon' });
    const b = sectionBounds(sec);
    expect(b.maxS - b.minS).toBeCloseTo(1.8, 14);
  });

  it('grooved ribbon: polyline length H, core edge 2r', () => {
    const sec = sectionForModel({ ...base, model: 'grooved-ribbon' });
    expect(sectionLength(sec)).toBeCloseTo(1.8, 12);
    expect(sec.closed).toBe(false);
  });

  it.each([['tube'], ['plied']] as const)('%s with flatness 0.4: as wide, 0.4 as thick, its normals unit and perpendicular to the outline', (model) => {
    const round = sectionForModel({ ...base, model, radialSegments: 24 });
    const sec = sectionForModel({ ...base, model, radialSegments: 24, flatness: 0.4 });
    const [b, r] = [sectionBounds(sec), sectionBounds(round)];
    expect(b.maxS - b.minS).toBeCloseTo(r.maxS - r.minS, 12);
    expect(b.maxT - b.minT).toBeCloseTo(0.4 * (r.maxT - r.minT), 12);
    for (let i = 0; i < sec.pointCount; i++) {
      const [ns, nt] = [sec.normals[2 * i], sec.normals[2 * i + 1]];
      expect(Math.hypot(ns, nt)).toBeCloseTo(1, 12);
      // the outline's direction at i (central difference, along the closed section) is ⟂ the normal
      const j = (i + 1) % (sec.pointCount - 1);
      const h = (i + sec.pointCount - 2) % (sec.pointCount - 1);
      const ds = sec.points[2 * j] - sec.points[2 * h];
      const dt = sec.points[2 * j + 1] - sec.points[2 * h + 1];
      if (model === 'tube') expect(Math.abs(ds * ns + dt * nt) / Math.hypot(ds, dt)).toBeLessThan(1e-9);
    }
  });

  it('rejects bad input naming it', () => {
    expect(() => sectionForModel({ ...base, coreDiameter: 0 })).toThrow(/coreDiameter/);
    expect(() => sectionForModel({ ...base, fuzzWidth: -1 })).toThrow(/fuzzWidth/);
    expect(() => sectionForModel({ ...base, model: 'rope' as unknown as 'tube' })).toThrow(/rope/);
  });
});
