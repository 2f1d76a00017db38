import { describe, expect, it } from 'vitest';
import { ribbonSection } from '../../../src/yarn/ribbon';
import { sectionLength } from '../../../src/yarn/cross-section';

describe('ribbonSection', () => {
  it('is a centred straight segment of width exactly H at t = 0 with v 0..1', () => {
    for (const H of [0.7, 1, 3.3]) {
      for (const seg of [1, 4]) {
        const sec = ribbonSection(H, seg);
        expect(sec.pointCount).toBe(seg + 1);
        expect(sec.closed).toBe(false);
        const last = sec.pointCount - 1;
        expect(sec.points[2 * last] - sec.points[0]).toBe(H);
        expect(sec.points[0]).toBe(-H / 2);
        expect(sectionLength(sec)).toBeCloseTo(H, 14);
        expect(sec.v[0]).toBe(0);
        expect(sec.v[last]).toBe(1);
        for (let i = 0; i < sec.pointCount; i++) {
          expect(sec.points[2 * i + 1]).toBe(0);
          expect(sec.normals[2 * i]).toBe(0);
          expect(sec.normals[2 * i + 1]).toBe(1);
          // v is arc length / H
          expect(sec.v[i]).toBeCloseTo((sec.points[2 * i] + H / 2) / H, 14);
          if (i > 0) expect(sec.points[2 * i]).toBeGreaterThan(sec.points[2 * i - 2]);
        }
      }
    }
  });

  it('defaults to one segment', () => {
    expect(ribbonSection(2).pointCount).toBe(2);
  });

  it('rejects bad input', () => {
    expect(() => ribbonSection(-1)).toThrow(/width/);
    expect(() => ribbonSection(1, 0)).toThrow(/segments/);
  });
});
