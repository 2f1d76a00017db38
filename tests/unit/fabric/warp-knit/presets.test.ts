/**
 * Warp-knit presets: every preset reads and analyses; the lapping of each makes a fabric — every
 * needle is lapped in every course (by two yarns in the full-set two-bar structures, by one ground
 * yarn in the half-set nets) and the wales are joined into one piece. This checks the property we
 * built the reconstructed presets to (presets.ts), not a textbook.
 */
import { describe, expect, it } from 'vitest';
import { readGuideBar, type GuideBar } from '../../../../src/fabric/warp-knit/guide-bar';
import { analyseLapping, lappingRepeat } from '../../../../src/fabric/warp-knit/lapping';
import { overlappedNeedles } from '../../../../src/fabric/warp-knit/needle-space';
import { WARP_KNIT_PRESETS, WARP_KNIT_PRESET_NAMES } from '../../../../src/fabric/warp-knit/presets';
import { isThreaded, threadingRepeat } from '../../../../src/fabric/warp-knit/threading';

const bedsOf = (name: keyof typeof WARP_KNIT_PRESETS): 1 | 2 => ('beds' in WARP_KNIT_PRESETS[name] ? (WARP_KNIT_PRESETS[name] as { beds: 1 | 2 }).beds : 1);
const read = (name: keyof typeof WARP_KNIT_PRESETS): GuideBar[] =>
  WARP_KNIT_PRESETS[name].bars.map((b, k) => readGuideBar(k, b.name, b.chain, b.threading, 'bars', { cycles: bedsOf(name) }));

const NEEDLES = { from: 10, to: 30 }; // a window well inside the guides laid out below
const GUIDES = { from: -10, to: 50 };

/**
 * Yarns lapping each needle of the window in each course of the repeat, and the pieces the wales
 * form when each yarn joins the wales it passes between.
 */
function lapLoads(bars: GuideBar[]): { loads: number[][]; pieces: number } {
  const courses = lappingRepeat(bars);
  const loads = Array.from({ length: courses }, () => new Array<number>(NEEDLES.to + 1).fill(0));
  const parent = new Map<number, number>();
  const find = (n: number): number => {
    while ((parent.get(n) ?? n) !== n) n = parent.get(n) ?? n;
    return n;
  };
  const join = (a: number, b: number) => parent.set(find(a), find(b));
  for (const bar of bars) {
    for (let g = GUIDES.from; g <= GUIDES.to; g++) {
      if (!isThreaded(bar.threading, g)) continue;
      let last: number | null = null;
      for (let k = 0; k < 2 * courses; k++) {
        for (const n of overlappedNeedles(bar.movements[k % bar.movements.length], g)) {
          if (k < courses && n >= NEEDLES.from && n <= NEEDLES.to) loads[k][n]++;
          // an underlap from wale p to wale q floats across the wales between and is trapped there
          if (last !== null) for (let m = Math.min(last, n); m < Math.max(last, n); m++) join(m, m + 1);
          last = n;
        }
      }
    }
  }
  const roots = new Set<number>();
  for (let n = NEEDLES.from; n <= NEEDLES.to; n++) roots.add(find(n));
  return { loads: loads.map((row) => row.slice(NEEDLES.from)), pieces: roots.size };
}

describe('warp-knit presets', () => {
  it.each(WARP_KNIT_PRESET_NAMES)('%s reads, analyses, and lists bars front to back', (name) => {
    const bars = read(name);
    const a = analyseLapping(bars, 'bars', bedsOf(name));
    expect(a.bars.map((b) => b.name)).toEqual(bars.map((b) => b.name));
    expect(a.courses).toBeGreaterThan(0);
    expect(threadingRepeat(bars.map((b) => b.threading))).toBeLessThanOrEqual(2);
  });

  it.each(['tricot', 'locknit', 'sharkskin', 'queenscord'] as const)('%s: two yarns lap every needle every course, one piece', (name) => {
    const { loads, pieces } = lapLoads(read(name));
    expect(loads.flat().every((n) => n === 2)).toBe(true);
    expect(pieces).toBe(1);
  });

  it.each(['net-1x1', 'hexnet', 'powernet'] as const)('%s: one ground yarn laps every needle every course, one piece', (name) => {
    const bars = read(name).filter((b) => b.movements.some(([a, c]) => a !== c)); // ground (stitching) bars
    const { loads, pieces } = lapLoads(bars);
    expect(loads.flat().every((n) => n === 1)).toBe(true);
    expect(pieces).toBe(1);
  });

  it('the check is not vacuous: hexnet with both bars threaded alike laps some needles twice and others not at all', () => {
    const [gb1, gb2] = read('hexnet');
    const { loads } = lapLoads([gb1, { ...gb2, threading: gb1.threading }]);
    expect(loads.flat()).toContain(0);
    expect(loads.flat()).toContain(2);
  });

  it('powernet: two ground bars in front, two elastane inlay bars behind (Spencer ch. 28)', () => {
    const a = analyseLapping(read('powernet'));
    expect(a.bars.map((b) => b.role)).toEqual(['stitching', 'stitching', 'inlay', 'inlay']);
    expect(a.layerCount).toBe(8);
  });

  it('spacer: on each bed two yarns lap every needle every course (its ground and the pile), and the pile joins the beds', () => {
    const bars = read('spacer');
    const a = analyseLapping(bars, 'bars', 2);
    for (const bed of [0, 1]) {
      const cycles = bars.map((b) => ({ ...b, movements: b.movements.filter((_, i) => i % 2 === bed) }));
      const { loads } = lapLoads(cycles.filter((b) => b.movements.some(([x, y]) => x !== y)));
      expect(loads.flat().every((n) => n === 2), `bed ${bed}`).toBe(true);
    }
    // GB1 knits only on the front bed, GB3 only on the back, GB2 (the pile) on both
    expect(a.bars.map((b) => b.layersByBed.map((l) => l !== null))).toEqual([[true, false], [true, true], [false, true]]);
    // each bed counts its layers from the bar nearest it: GB1 on the front, GB3 on the back
    expect(a.bars[0].layersByBed[0]).toEqual({ underlap: 1, overlap: 4, arm: 6 });
    expect(a.bars[2].layersByBed[1]).toEqual({ underlap: 1, overlap: 4, arm: 6 });
    expect(a.bars[1].layersByBed[1]).toEqual({ underlap: 2, overlap: 3, arm: 5 });
  });

  it('hexnet: each ground yarn stays on one wale for three courses, then moves one wale', () => {
    const [gb1] = read('hexnet');
    const needles = gb1.movements.map((m) => overlappedNeedles(m, 0)[0]);
    expect(needles).toEqual([1, 1, 1, 2, 2, 2]);
  });
});
