/**
 * The clearance measure the clearance tests rely on (yarn-clearance.ts): round yarns by their
 * radii, flattened ones by their section ellipse — wide in the cloth's plane, thin across it.
 */
import { describe, expect, it } from 'vitest';
import { minClearance, type ClearanceLine } from './yarn-clearance';

/** A straight yarn along x through (0, y, z), 1 mm wide (radius 0.5), flatness f. */
function along(y: number, z: number, flatness?: number): ClearanceLine {
  const points = new Float64Array(3 * 41);
  for (let i = 0; i <= 40; i++) points.set([-2 + 0.1 * i, y, z], 3 * i);
  return { points, radius: 0.5, flatness, name: `y ${y} z ${z}` };
}

describe('minClearance', () => {
  it('round yarns: centre distance over the sum of the radii', () => {
    expect(minClearance([along(0, 0), along(0.9, 0)], 1).ratio).toBeCloseTo(0.9, 9);
    expect(minClearance([along(0, 0), along(0, 0.9)], 1).ratio).toBeCloseTo(0.9, 9);
  });

  it('flattened yarns (flatness 0.4, 1 mm wide, 0.4 mm thick): side by side by the width, stacked by the thickness', () => {
    expect(minClearance([along(0, 0, 0.4), along(0.9, 0, 0.4)], 1).ratio).toBeCloseTo(0.9, 9);
    expect(minClearance([along(0, 0, 0.4), along(0, 0.36, 0.4)], 1).ratio).toBeCloseTo(0.9, 9);
    // stacked 0.5 apart they are clear (0.4 mm of thickness between them), where round ones would overlap
    expect(minClearance([along(0, 0, 0.4), along(0, 0.5, 0.4)], 1).ratio).toBeGreaterThan(1.2);
    expect(minClearance([along(0, 0), along(0, 0.5)], 1).ratio).toBeCloseTo(0.5, 9);
  });

  it('a flattened yarn crossing another: clear 0.45 apart, overlapping 0.36 apart (the measure errs on the overlapping side)', () => {
    const across = (z: number): ClearanceLine => {
      const points = new Float64Array(3 * 41);
      for (let i = 0; i <= 40; i++) points.set([0, -2 + 0.1 * i, z], 3 * i);
      return { points, radius: 0.5, flatness: 0.4, name: 'along y' };
    };
    expect(minClearance([along(0, 0, 0.4), across(0.45)], 1).ratio).toBeGreaterThanOrEqual(1);
    // truly 0.9: pairs off the crossing point, in directions between the thin and the wide way, say a little less
    const overlapping = minClearance([along(0, 0, 0.4), across(0.36)], 1).ratio;
    expect(overlapping).toBeLessThanOrEqual(0.9 + 1e-9);
    expect(overlapping).toBeGreaterThan(0.8);
  });
});
