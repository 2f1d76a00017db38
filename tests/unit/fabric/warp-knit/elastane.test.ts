/**
 * Issue 9 item 7: elastane draw. The powernet's elastane inlay bars drawn by 0–0.3: no draw, no
 * deformation; a draw pulls the wales together, more draw more, without collapsing the ground;
 * the loops shift within a repeat; and the drawn fabric still keeps its yarns apart and
 * replicates exactly (warp-clearance.test.ts and family-conformance.test.ts build it too).
 */
import { describe, expect, it } from 'vitest';
import { parseSpec } from '../../../../src/fabric/spec';
import type { WarpKnitSpec } from '../../../../src/fabric/spec-types';
import { WARP_KNIT_PRESETS } from '../../../../src/fabric/warp-knit/presets';
import { warpLayout } from '../../../../src/fabric/warp-knit/warp-control-points';
import { warpPlan } from '../../../../src/fabric/warp-knit/warp-plan';
import { REGISTERED_APPEARANCES } from '../../../../src/image/appearance-registry';

function powernet(draw: number): WarpKnitSpec {
  const bars = WARP_KNIT_PRESETS.powernet.bars.map((b, i) => ({ ...b, yarn: i >= 2 ? 'e' : 'n', ...(i >= 2 ? { draw } : {}) }));
  const yarns = [
    { id: 'n', model: 'tube', coreDiameter: 1, appearance: 'builtin:smooth' },
    { id: 'e', model: 'tube', coreDiameter: 0.6, appearance: 'builtin:red' },
  ];
  return parseSpec({ version: 1, kind: 'warp-knit', wales: 12, courses: 12, yarns, bars }, REGISTERED_APPEARANCES) as WarpKnitSpec;
}

const layoutOf = (spec: WarpKnitSpec) => warpLayout(spec, warpPlan(spec));

describe('elastane draw', () => {
  it('deforms nothing without a draw', () => {
    const layout = layoutOf(powernet(0));
    expect(layout.deform).toBeNull();
    expect(layout.stepX).toBe(layout.pitch);
  });

  it('draws the wales together, the more the larger the draw', () => {
    const sx = [0.1, 0.2, 0.3].map((d) => layoutOf(powernet(d)).deform!.sx);
    for (let i = 1; i < sx.length; i++) expect(sx[i]).toBeLessThan(sx[i - 1]);
    expect(sx[0]).toBeLessThan(1);
    expect(sx[2]).toBeGreaterThan(0.7); // the ground resists: no collapse
  });

  it('moves the loops of one repeat, alike in every repeat, and the replication step with them', () => {
    const layout = layoutOf(powernet(0.3));
    const d = layout.deform!;
    expect([d.needles, d.courses]).toEqual([2, 4]); // half-set threading × the four-course chains
    expect(Math.max(...Array.from(d.moves, Math.abs))).toBeGreaterThan(0.1); // the loops shift, not only scale
    expect(layout.stepX).toBeCloseTo(d.sx * layout.pitch, 12);
  });

  it('rejects a draw past 0.3 with its path', () => {
    expect(() => powernet(0.4)).toThrow(/^bars\[2\]\.draw must be a number 0–0\.3, got 0\.4\.$/);
  });
});
