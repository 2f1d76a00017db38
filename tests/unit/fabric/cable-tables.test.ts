import { describe, expect, it, vi } from 'vitest';
import { CHART_PRESETS } from '../../../src/fabric/weft-knit/chart/chart-presets';
import { needsCableTables } from '../../../src/fabric/weft-knit/cable-tables';
import { knitCenterlines as centerlinesInstalled } from '../../../src/fabric/weft-knit/knit-centerlines';
import { defaultWeftLoop } from '../../../src/fabric/weft-knit/weft-loop';
import { crossFrame, crossLattice, fabric } from './stitch-geometry';

/**
 * The cross tables load apart from the code (cable-tables.ts): the page fetches them for a chart
 * with a cross. A cross built before they are in must fail loudly, not come out uncorrected.
 */
describe('cable tables', () => {
  it('are needed by a weft knit whose chart has a cross, and by nothing else', () => {
    expect(needsCableTables({ kind: 'weft-knit', chart: { rows: [...CHART_PRESETS['cable-6']] } })).toBe(true);
    expect(needsCableTables({ kind: 'weft-knit', chart: { rows: [...CHART_PRESETS.honeycomb] } })).toBe(true);
    expect(needsCableTables({ kind: 'weft-knit', chart: { rows: ['k'] } })).toBe(false);
    expect(needsCableTables({ kind: 'weft-knit', chart: { rows: ['kp', 'pk'] } })).toBe(false);
    expect(needsCableTables({ kind: 'warp-knit' })).toBe(false);
  });

  it('a cross built before they load is an error; after loadCableTables it is the cross the Node entries build', async () => {
    const installed = centerlinesInstalled({ preset: null, rows: crossFrame(3) }, 14, 16, defaultWeftLoop(1), 48).controlPoints;
    vi.resetModules(); // a module graph without the tests' setup: as the page starts
    const tables = await import('../../../src/fabric/weft-knit/cable-tables');
    const { knitCenterlines } = await import('../../../src/fabric/weft-knit/knit-centerlines');
    expect(tables.cableTablesInstalled()).toBe(false);
    const build = (rows: string[]): Float64Array => knitCenterlines({ preset: null, rows }, 14, 16, defaultWeftLoop(1), 48).controlPoints;
    expect(() => build(crossFrame(3))).toThrow(/cable tables are not loaded/);
    expect(build(['k']).length).toBeGreaterThan(0); // a chart without a cross needs none
    await tables.loadCableTables();
    expect(tables.cableTablesInstalled()).toBe(true);
    expect(build(crossFrame(3))).toEqual(installed);
    vi.resetModules();
  });
});

describe('KnitTopology.crossLattice', () => {
  const lattices = (rows: readonly string[]): { stack: number; lattice: number } => {
    const { topo } = fabric(rows, defaultWeftLoop(1));
    let stack = 0;
    let lattice = 0;
    for (let cell = 0; cell < topo.crossHalf.length; cell++) {
      if (topo.crossCourse[cell] < 0) continue;
      stack++;
      lattice += topo.crossLattice[cell];
    }
    return { stack, lattice };
  };
  it('marks every stack loop of crosses side by side (honeycomb, a 3/3 lattice), none of a lone cable', () => {
    for (const rows of [CHART_PRESETS.honeycomb, crossLattice(3, 8)]) {
      const m = lattices(rows);
      expect(m.stack).toBeGreaterThan(0);
      expect(m.lattice).toBe(m.stack);
    }
    const lone = lattices(CHART_PRESETS['cable-6']);
    expect(lone.stack).toBeGreaterThan(0);
    expect(lone.lattice).toBe(0);
  });
  it('marks the crosses that touch another, not one a stitch away', () => {
    const apart = lattices(['kkkkkkkkkk', 'kkkkkkkkkk', 'kkkkkkkkkk', 'kLLLLkRRRR']);
    expect(apart.stack).toBeGreaterThan(0);
    expect(apart.lattice).toBe(0);
  });
});
