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

  it('rejects bad input naming it', () => {
    expect(() => sectionForModel({ ...base, coreDiameter: 0 })).toThrow(/coreDiameter/);
    expect(() => sectionForModel({ ...base, fuzzWidth: -1 })).toThrow(/fuzzWidth/);
    expect(() => sectionForModel({ ...base, model: 'rope' as unknown as 'tube' })).toThrow(/rope/);
  });
});
