/**
 * Charts of any width (issue 12, item 4): a chart wider than the fabric is cut at whole stitches,
 * and a cable the fabric's right edge would cut is knitted plain there — the default everywhere,
 * said in a short notice — or, with `chart.cutCables: "error"`, the old error. Before, picking
 * cable-6 (10 wide) on the default 16-wale fabric was refused.
 */
import { describe, expect, it } from 'vitest';
import { parseSpec } from '../../../src/fabric/spec';
import type { WeftKnitSpec } from '../../../src/fabric/spec-types';
import { chartOf } from '../../../src/fabric/weft-knit/chart/chart-spec';
import { parseChartRows } from '../../../src/fabric/weft-knit/chart/stitch-chart';
import { chartEdgeNotice, cutCablesOf, tiledChart } from '../../../src/fabric/weft-knit/chart/tiled-chart';
import { REGISTERED_APPEARANCES } from '../../../src/image/appearance-registry';
import { buildFabric, releaseFabric } from '../../../src/image/registered-build';
import { minClearance } from './yarn-clearance';
import { dumpCenterlines } from '../../../src/fabric/centerline-dump';

const knit = (extra: Record<string, unknown>) => parseSpec({ version: 1, kind: 'weft-knit', yarns: [{ id: 'a', model: 'tube', coreDiameter: 1 }], mesh: { samplesPerLoop: 24 }, ...extra }, REGISTERED_APPEARANCES) as WeftKnitSpec;

describe('a cable cut by the fabric\'s edge', () => {
  it('cable-6 on the default 16 wales: parsed, the second repeat\'s crosses knitted plain, and said so', () => {
    const spec = knit({ wales: 16, courses: 12, chart: { preset: 'cable-6' } });
    const chart = chartOf(spec.chart);
    expect(chart.width).toBe(10);
    const source = tiledChart(chart, 16, 12);
    for (let course = 0; course < chart.height; course++) {
      // every cross kept lies wholly inside the 16 wales; the cut ones (at wale 13) are gone
      for (const c of source.cablesAt(course)) expect(c.column + 2 * c.half).toBeLessThanOrEqual(16);
      expect(source.cablesAt(course).length).toBe(chart.cables[course].length);
    }
    const cut = cutCablesOf(chart, 16);
    expect(cut.length).toBeGreaterThan(0);
    expect(cut.every((c) => c.wale === 10 + c.column && c.wale + 2 * c.half > 16)).toBe(true);
    expect(chartEdgeNotice(chart, 16)).toMatch(/^(A cable cross|\d+ cable crosses) at wale 13–16 \(chart rows? [\d, ]+ from the bottom\) would run off the fabric's edge, so (it is|they are) knitted plain; make wales a multiple of the chart width 10 to keep (it|them)\.$/);
  });

  it('no notice where every cross fits (20 wales), nor for a chart without cables', () => {
    expect(chartEdgeNotice(chartOf(knit({ wales: 20, chart: { preset: 'cable-6' } }).chart), 20)).toBeNull();
    expect(chartEdgeNotice(parseChartRows(['kkpp'], 'chart.rows'), 7)).toBeNull();
  });

  it('a chart wider than the whole fabric is cut at whole stitches: a 10-wide cable chart on 5 wales', () => {
    const spec = knit({ wales: 5, courses: 8, chart: { preset: 'cable-6' } });
    const f = buildFabric(spec);
    expect(f.stats.loops).toBe(40);
    releaseFabric(f);
    expect(chartEdgeNotice(chartOf(spec.chart), 5)).toMatch(/^The chart is 10 stitches wide and the fabric 5 wales: only its first 5 stitches are knitted\. A cable cross at wale 3–5 \(chart row 4 from the bottom\) would run off/);
    expect(chartEdgeNotice(parseChartRows(['kkkkpppp'], 'chart.rows'), 6)).toBe('The chart is 8 stitches wide and the fabric 6 wales: only its first 6 stitches are knitted.');
  });

  it('"cutCables": "error" asks for the strict error, naming the chart row and columns', () => {
    expect(() => knit({ wales: 16, chart: { preset: 'cable-6', cutCables: 'error' } })).toThrow(/^chart\.rows\[\d+\] \(chart row \d+ from the bottom\), columns 3–8: the cable runs off the fabric's edge at wale 16; make wales a multiple of the chart width 10 or move the cable/);
    expect(knit({ wales: 20, chart: { preset: 'cable-6', cutCables: 'error' } }).chart.cutCables).toBe('error');
    expect(knit({ wales: 16, chart: { preset: 'cable-6', cutCables: 'plain' } }).chart.cutCables).toBeUndefined();
    expect(() => knit({ chart: { preset: 'cable-6', cutCables: 'cut' } })).toThrow(/^chart\.cutCables must be "plain" \(a cable the fabric's edge cuts is knitted plain\) or "error", got "cut"\.$/);
  });

  it('the plain stitches where the cross was cut keep clear of their neighbours (≥ 0.9 × (r1 + r2))', () => {
    for (const [preset, wales] of [['cable-6', 16], ['honeycomb', 12]] as const) {
      const spec = knit({ wales, courses: 12, chart: { preset }, replicate: 'never' });
      const f = buildFabric(spec);
      const dump = dumpCenterlines(f, () => [0.5, 0.5, 0.5]);
      releaseFabric(f);
      const lines = dump.yarns.map((y, i) => ({ points: Float64Array.from(y.points.flat()), radius: y.radius, flatness: y.flatness, name: `yarn ${i}` }));
      const c = minClearance(lines, 3 * spec.loop.width);
      expect(c.ratio, `${preset} on ${wales} wales: ${c.ratio.toFixed(3)} at ${c.where}`).toBeGreaterThanOrEqual(0.9);
    }
  });
});
