/**
 * Issue 9 item 6: the plied section (warp-knit paper Eq. 15) — n circles round the axis. Every
 * point lies on its ply's circle, no ply crosses the yarn radius or another ply, the normals are
 * the plies' outward normals, and the outline winds clockwise like the tube's (so the sweep's
 * faces point outward).
 */
import { describe, expect, it } from 'vitest';
import { pliedPointCount, pliedSection } from '../../../src/yarn/plied';

describe.each([2, 3, 5, 8])('plied section of %i plies', (n) => {
  const R = 0.5;
  const sec = pliedSection(R, n, 12, 0.8);

  it('has its points on the plies, inside the yarn radius, touching it', () => {
    expect(sec.pointCount).toBe(pliedPointCount(n, 12));
    let outer = 0;
    for (let i = 0; i < sec.pointCount; i++) {
      const s = sec.points[2 * i];
      const t = sec.points[2 * i + 1];
      outer = Math.max(outer, Math.hypot(s, t));
      // the ply centre is the point minus rp along its normal: at a = R − rp from the axis
      const rp = (R * Math.sin(Math.PI / n)) / (1 + Math.sin(Math.PI / n));
      const cs = s - rp * sec.normals[2 * i];
      const ct = t - rp * sec.normals[2 * i + 1];
      expect(Math.hypot(cs, ct)).toBeCloseTo(R - rp, 12);
      expect(Math.hypot(sec.normals[2 * i], sec.normals[2 * i + 1])).toBeCloseTo(1, 12);
    }
    expect(outer).toBeLessThanOrEqual(R + 1e-12);
    expect(outer).toBeGreaterThan(R * 0.999);
  });

  it('outlines only what no other ply covers: every point lies on or outside every ply', () => {
    const rp = (R * Math.sin(Math.PI / n)) / (1 + Math.sin(Math.PI / n));
    const a = R - rp;
    for (let i = 0; i < sec.pointCount; i++) {
      for (let k = 0; k < n; k++) {
        const alpha = Math.PI - (2 * Math.PI * k) / n;
        const d = Math.hypot(sec.points[2 * i] - a * Math.cos(alpha), sec.points[2 * i + 1] - a * Math.sin(alpha));
        expect(d).toBeGreaterThanOrEqual(rp * (1 - 1e-9));
      }
    }
  });

  it('winds clockwise and closes on its first point', () => {
    let area = 0;
    for (let i = 0; i + 1 < sec.pointCount; i++) area += sec.points[2 * i] * sec.points[2 * i + 3] - sec.points[2 * i + 2] * sec.points[2 * i + 1];
    expect(area).toBeLessThan(0); // clockwise in (s, t), as the tube
    expect([sec.points[2 * (sec.pointCount - 1)], sec.points[2 * sec.pointCount - 1]]).toEqual([sec.points[0], sec.points[1]]);
    expect(sec.closed).toBe(true);
  });
});
