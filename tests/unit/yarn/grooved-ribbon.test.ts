import { describe, expect, it } from 'vitest';
import { groovedRibbonSection } from '../../../src/yarn/grooved-ribbon';
import { sectionBounds, sectionLength } from '../../../src/yarn/cross-section';
import type { CrossSection } from '../../../src/yarn/cross-section';

const r = 0.5;
const EPS = 1e-12;

function coreIndex(sec: CrossSection): number {
  for (let i = 0; i + 1 < sec.pointCount; i++) {
    if (
      Math.abs(sec.points[2 * i] + r) < EPS &&
      Math.abs(sec.points[2 * i + 1]) < EPS &&
      Math.abs(sec.points[2 * i + 2] - r) < EPS &&
      Math.abs(sec.points[2 * i + 3]) < EPS
    ) {
      return i;
    }
  }
  return -1;
}

function segAngleDeg(sec: CrossSection, i: number): number {
  return (Math.atan2(sec.points[2 * i + 3] - sec.points[2 * i + 1], sec.points[2 * i + 2] - sec.points[2 * i]) * 180) / Math.PI;
}

/** Interior angle at vertex i between segments (i−1,i) and (i,i+1), degrees. */
function cornerDeg(sec: CrossSection, i: number): number {
  const p = sec.points;
  const ax = p[2 * i - 2] - p[2 * i];
  const ay = p[2 * i - 1] - p[2 * i + 1];
  const bx = p[2 * i + 2] - p[2 * i];
  const by = p[2 * i + 3] - p[2 * i + 1];
  return (Math.acos((ax * bx + ay * by) / (Math.hypot(ax, ay) * Math.hypot(bx, by))) * 180) / Math.PI;
}

// fuzz lengths f in units of r: < 2r, = 2r, between 2r and 4r, = 4r, beyond 4r, = 5r (full)
const FUZZ = [0.3, 1, 1.7, 2, 2.9, 4, 4.6, 5];

describe('groovedRibbonSection', () => {
  for (const fr of FUZZ) {
    const f = fr * r;
    const H = 2 * r + 2 * f;
    describe(`f = ${fr}r`, () => {
      const sec = groovedRibbonSection(r, H);

      it('is open and its polyline length is exactly H', () => {
        expect(sec.closed).toBe(false);
        expect(sectionLength(sec)).toBeCloseTo(H, 12);
      });

      it('has the core edge of length 2r on t = 0', () => {
        const c = coreIndex(sec);
        expect(c).toBeGreaterThan(0);
        expect(sec.points[2 * c + 2] - sec.points[2 * c]).toBe(2 * r);
      });

      it('inclines the adjacent edges 60° toward +t (120° interior angle)', () => {
        const c = coreIndex(sec);
        expect(segAngleDeg(sec, c + 1)).toBeCloseTo(60, 10);
        expect(segAngleDeg(sec, c - 1)).toBeCloseTo(-60, 10);
        expect(cornerDeg(sec, c)).toBeCloseTo(120, 10);
        expect(cornerDeg(sec, c + 1)).toBeCloseTo(120, 10);
        // further hexagon corners are 120° as well
        for (let i = 1; i + 1 < sec.pointCount; i++) expect(cornerDeg(sec, i)).toBeCloseTo(120, 10);
      });

      it('has every point on the hexagon of side 2r and opens toward +t', () => {
        for (let i = 0; i < sec.pointCount; i++) {
          const s = sec.points[2 * i];
          const t = sec.points[2 * i + 1];
          expect(t).toBeGreaterThanOrEqual(0);
          expect(t).toBeLessThanOrEqual(2 * Math.sqrt(3) * r + EPS);
          expect(Math.abs(s)).toBeLessThanOrEqual(2 * r + EPS);
        }
        const c = coreIndex(sec);
        // normals of the core and 60° edges face +t
        for (let i = Math.max(0, c - 1); i <= Math.min(sec.pointCount - 1, c + 2); i++) {
          if (sec.points[2 * i + 1] <= Math.sqrt(3) * r * (1 - 1e-9)) expect(sec.normals[2 * i + 1]).toBeGreaterThan(0);
        }
        // the fuzz ends lie above the core
        expect(sec.points[1]).toBeGreaterThan(0);
      });

      it('is symmetric in s', () => {
        const n = sec.pointCount;
        for (let i = 0; i < n; i++) {
          const j = n - 1 - i;
          expect(sec.points[2 * i]).toBeCloseTo(-sec.points[2 * j], 13);
          expect(sec.points[2 * i + 1]).toBeCloseTo(sec.points[2 * j + 1], 13);
          expect(sec.normals[2 * i]).toBeCloseTo(-sec.normals[2 * j], 13);
          expect(sec.normals[2 * i + 1]).toBeCloseTo(sec.normals[2 * j + 1], 13);
          expect(sec.v[i]).toBeCloseTo(1 - sec.v[j], 13);
        }
      });

      it('maps v = arc length / H, so the core band lands on the core edge', () => {
        expect(sec.v[0]).toBe(0);
        expect(sec.v[sec.pointCount - 1]).toBeCloseTo(1, 14);
        let arc = 0;
        for (let i = 1; i < sec.pointCount; i++) {
          arc += Math.hypot(sec.points[2 * i] - sec.points[2 * i - 2], sec.points[2 * i + 1] - sec.points[2 * i - 1]);
          expect(sec.v[i]).toBeCloseTo(arc / H, 12);
        }
        const k = (2 * r) / H;
        const c = coreIndex(sec);
        expect(sec.v[c]).toBeCloseTo((1 - k) / 2, 14);
        expect(sec.v[c + 1]).toBeCloseTo((1 + k) / 2, 14);
      });

      it('has unit normals on the left of travel (interior side), averaged at corners', () => {
        const p = sec.points;
        for (let i = 0; i < sec.pointCount; i++) {
          const ns = sec.normals[2 * i];
          const nt = sec.normals[2 * i + 1];
          expect(Math.hypot(ns, nt)).toBeCloseTo(1, 14);
          for (const seg of [i - 1, i]) {
            if (seg < 0 || seg + 1 >= sec.pointCount) continue;
            const ds = p[2 * seg + 2] - p[2 * seg];
            const dt = p[2 * seg + 3] - p[2 * seg + 1];
            expect((-dt * ns + ds * nt) / Math.hypot(ds, dt)).toBeGreaterThan(0.49);
          }
        }
      });

      it('has no duplicate consecutive points', () => {
        for (let i = 1; i < sec.pointCount; i++) {
          const d = Math.hypot(sec.points[2 * i] - sec.points[2 * i - 2], sec.points[2 * i + 1] - sec.points[2 * i - 1]);
          expect(d).toBeGreaterThan(1e-6);
        }
      });
    });
  }

  it('Fig. 6d–f: same r, longer fuzz → wider in s, never beyond the hexagon width 4r', () => {
    let prev = 2 * r;
    for (const fr of FUZZ) {
      const b = sectionBounds(groovedRibbonSection(r, 2 * r + 2 * fr * r));
      const width = b.maxS - b.minS;
      expect(width).toBeLessThanOrEqual(4 * r + EPS);
      if (fr <= 2) {
        expect(width).toBeGreaterThan(prev);
        expect(width).toBeCloseTo(2 * r + fr * r, 12); // 2r + 2·f·cos 60°
      } else {
        expect(width).toBeCloseTo(4 * r, 12);
      }
      prev = width;
    }
  });

  it('is much narrower than the smooth ribbon of the same H (fuzz leans forward, Fig. 7f)', () => {
    const H = 2 * r + 2 * 1.5 * r;
    const b = sectionBounds(groovedRibbonSection(r, H));
    expect(b.maxS - b.minS).toBeLessThan(H);
  });

  it('clamps fuzz longer than 5r where the ends meet at the top centre, keeping v 1:1', () => {
    const f = 7 * r;
    const H = 2 * r + 2 * f;
    const sec = groovedRibbonSection(r, H);
    const n = sec.pointCount;
    expect(sectionLength(sec)).toBeCloseTo(12 * r, 12); // the whole hexagon perimeter
    expect(Math.abs(sec.points[0])).toBeLessThan(EPS);
    expect(sec.points[1]).toBeCloseTo(2 * Math.sqrt(3) * r, 12);
    expect(Math.abs(sec.points[2 * n - 2])).toBeLessThan(EPS);
    // the core band still lands exactly on the core edge
    const c = coreIndex(sec);
    const k = (2 * r) / H;
    expect(sec.v[c]).toBeCloseTo((1 - k) / 2, 14);
    expect(sec.v[c + 1]).toBeCloseTo((1 + k) / 2, 14);
    expect(sec.v[0]).toBeCloseTo((f - 5 * r) / H, 14);
    expect(sec.v[n - 1]).toBeCloseTo(1 - (f - 5 * r) / H, 14);
    for (let i = 0; i < n; i++) expect(sec.points[2 * i + 1]).toBeGreaterThanOrEqual(0);
  });

  it('is just the core edge when H ≤ 2r', () => {
    for (const H of [2 * r, 1.5 * r]) {
      const sec = groovedRibbonSection(r, H);
      expect(sec.pointCount).toBe(2);
      expect(Array.from(sec.points)).toEqual([-r, 0, r, 0]);
      expect(Array.from(sec.normals)).toEqual([0, 1, 0, 1]);
      expect(Array.from(sec.v)).toEqual([0, 1]);
    }
  });

  it('rejects bad input', () => {
    expect(() => groovedRibbonSection(0, 1)).toThrow(/radius/);
    expect(() => groovedRibbonSection(1, Number.NaN)).toThrow(/width/);
  });
});
