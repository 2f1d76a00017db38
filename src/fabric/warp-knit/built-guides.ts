import type { GuideBar } from './guide-bar';
import type { LappingAnalysis } from './lapping';
import { overlappedNeedles } from './needle-space';
import { isThreaded } from './threading';

/**
 * Which guides of a fabric `guides` wide carry a yarn that is built: every threaded guide of a
 * stitching bar, and a threaded inlay guide whose laps all lie between needles of the ground (the
 * needles the stitching bars' guides lap) — at the fabric's edge an inlay laid beyond the last
 * wale would hang free, so it is not threaded there, as a knitter leaves it out.
 */
export function builtGuides(bars: readonly GuideBar[], lapping: LappingAnalysis, guides: number): (bar: number, guide: number) => boolean {
  let low = Infinity;
  let high = -Infinity;
  bars.forEach((bar, k) => {
    if (lapping.bars[k].role !== 'stitching') return;
    for (let g = 0; g < guides; g++) {
      if (!isThreaded(bar.threading, g)) continue;
      for (const m of bar.movements) {
        for (const n of overlappedNeedles(m, g)) {
          low = Math.min(low, n);
          high = Math.max(high, n);
        }
      }
    }
  });
  return (k, g) => {
    const bar = bars[k];
    if (!isThreaded(bar.threading, g)) return false;
    if (lapping.bars[k].role === 'stitching') return true;
    // needle space s lies between needles s and s + 1 (needle-space.ts)
    // and its arc turns half a pitch beyond its space (Table II): a needle more on either side
    return bar.movements.every(([a, b]) => Math.min(a, b) + g >= low + 1 && Math.max(a, b) + g + 2 <= high);
  };
}

/** How many guides sideways a guide's yarn reaches: its longest shog, overlap or underlap, and an inlay arc one more. */
export function guideReach(lapping: LappingAnalysis): number {
  let reach = 1;
  for (const bar of lapping.bars) for (const c of bar.courses) reach = Math.max(reach, Math.abs(c.overlap[0] - c.overlap[1]), Math.abs(c.underlap[0] - c.underlap[1]));
  return reach + 1;
}
