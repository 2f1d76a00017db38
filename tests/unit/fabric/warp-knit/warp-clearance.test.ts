/**
 * Issue 9 item 10: no interpenetration of yarns beyond 10 % of a diameter. Every preset is built
 * whole (edges included) with two yarn sizes, sampled finely (16 samples a Cardinal segment,
 * about 0.25 mm), and the clearance of every pair of centerline
 * samples of different yarns — or of one yarn more than 3 mm apart along it — must be at least
 * 0.9 × (r1 + r2). Without the contact relaxation (CONTACT_DEFAULTS.iterations = 0) several
 * presets fall well below it (tests/README.md's mutation table).
 */
import { describe, expect, it } from 'vitest';
import { buildFabric, releaseFabric } from '../../../../src/image/registered-build';
import { parseSpec } from '../../../../src/fabric/spec';
import { WARP_KNIT_PRESETS } from '../../../../src/fabric/warp-knit/presets';
import { REGISTERED_APPEARANCES } from '../../../../src/image/appearance-registry';
import { minClearance } from '../yarn-clearance';

const yarns = [
  { id: 'a', model: 'tube', coreDiameter: 1, appearance: 'builtin:smooth' },
  { id: 'b', model: 'tube', coreDiameter: 0.6, appearance: 'builtin:smooth' },
];

const CASES: Array<[string, { bars: readonly object[]; beds?: number }, number]> = [
  ...Object.entries(WARP_KNIT_PRESETS).map(([name, p]): [string, { bars: readonly object[]; beds?: number }, number] => [name, p, 0]),
  ['powernet, elastane drawn 0.3 (the most)', WARP_KNIT_PRESETS.powernet, 0.3],
];

describe.each(CASES)('warp-knit %s', (_name, preset, draw) => {
  it('keeps every two yarns at least 0.9 × (r1 + r2) apart', () => {
    const bars = preset.bars.map((b, i) => ({ ...b, yarn: i >= 2 ? 'b' : 'a', ...(draw > 0 && i >= 2 ? { draw } : {}) }));
    const spec = parseSpec({ version: 1, kind: 'warp-knit', wales: 10, courses: 8, yarns, bars, beds: preset.beds ?? 1, mesh: { samplesPerLoop: 128, radialSegments: 3 } }, REGISTERED_APPEARANCES);
    const fabric = buildFabric(spec);
    const lines = fabric.yarns.flatMap((y) => y.pieces.map((p) => ({ points: p.centerline, radius: y.radius, name: `bar ${p.course + 1} guide ${Math.floor(p.firstSample / 1e6)}` })));
    const worst = minClearance(lines, 3);
    expect(worst.ratio, worst.where).toBeGreaterThanOrEqual(0.9);
    releaseFabric(fabric);
  });
});
