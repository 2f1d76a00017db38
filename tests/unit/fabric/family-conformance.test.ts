/**
 * One conformance suite over every family's presets (issue 9, Part 1): whatever family built it,
 * a fabric has indices in range, unit normals and finite positions; building the same spec twice
 * gives the same bytes; and where the family replicates, the replicated build's dump is the
 * loop-by-loop build's (the same entries and points, to the dump's 1e-4 mm rounding: a point
 * computed in the proxy may round one step away). C¹ is each family's own claim, tested with
 * its curves (weft-loop.test.ts: C¹ between loops; cardinal.test.ts: C¹ where the tensions of
 * two segments agree — Table I's straight roots make warp loops turn at p2 and p7 by design).
 */
import { describe, expect, it } from 'vitest';
import { buildFabric, releaseFabric } from '../../../src/image/registered-build';
import type { BuiltFabric } from '../../../src/fabric/built-fabric';
import { dumpCenterlines } from '../../../src/fabric/centerline-dump';
import { parseSpec } from '../../../src/fabric/spec';
import { WARP_KNIT_PRESETS } from '../../../src/fabric/warp-knit/presets';
import { CHART_PRESET_NAMES } from '../../../src/fabric/weft-knit/chart/chart-presets';
import { WOVEN_WEAVE_PRESETS } from '../../../src/fabric/woven/presets';
import { REGISTERED_APPEARANCES, appearanceById } from '../../../src/image/appearance-registry';

const yarns = [
  { id: 'a', model: 'tube', coreDiameter: 1, appearance: 'builtin:smooth' },
  { id: 'b', model: 'grooved-ribbon', coreDiameter: 0.9, appearance: 'builtin:fuzzy' },
  { id: 'c', model: 'ribbon', coreDiameter: 0.8, appearance: 'builtin:red' },
  { id: 'd', model: 'tube', coreDiameter: 0.6, appearance: 'builtin:red' },
];
const mesh = { samplesPerLoop: 16, radialSegments: 6 };

const PRESETS: Array<[string, Record<string, unknown>]> = [
  ...CHART_PRESET_NAMES.map((name): [string, Record<string, unknown>] => [`weft-knit ${name}`, { version: 1, kind: 'weft-knit', wales: name === 'honeycomb' ? 32 : 30, courses: 30, chart: { preset: name }, yarns: yarns.slice(0, 2), mesh }]),
  ...Object.entries(WARP_KNIT_PRESETS).map(([name, p]): [string, Record<string, unknown>] => [
    `warp-knit ${name}`,
    // 15 guides: whole tiles of guides and a remainder; 20 courses: several tiles of courses
    { version: 1, kind: 'warp-knit', wales: 15, courses: 20, yarns, bars: p.bars.map((b, i) => ({ ...b, yarn: yarns[i % yarns.length].id, twist: i === 1 ? 1.5 : 0 })), beds: 'beds' in p ? p.beds : 1, mesh },
  ]),
  // the elastane's deformation moves every repeat alike (elastane.ts): still exact replication
  ['warp-knit powernet drawn 0.3', { version: 1, kind: 'warp-knit', wales: 15, courses: 20, yarns, bars: WARP_KNIT_PRESETS.powernet.bars.map((b, i) => ({ ...b, yarn: i >= 2 ? 'd' : 'a', draw: i >= 2 ? 0.3 : 0 })), mesh }],
  // woven: every built-in weave at 30 × 30 (warp a tube, weft a grooved ribbon: one shuttle turning at the selvedges)
  ...WOVEN_WEAVE_PRESETS.map((weave): [string, Record<string, unknown>] => [`woven ${weave}`, { version: 1, kind: 'woven', ends: 30, picks: 30, yarns, weave, warp: { yarns: ['a'] }, weft: { yarns: ['b'] }, mesh }]),
  // two weft yarns in stripes: two shuttles turning at the selvedges (stripes of 1 and 2 picks: the odd one
  // comes back the other way after one order, so the period doubles), or every pick cut at both
  ['woven stripes, selvedge turn', { version: 1, kind: 'woven', ends: 30, picks: 30, yarns, weave: 'twill 2/2', warp: { yarns: ['a'] }, weft: { yarns: ['b', 'c', 'c'], selvedge: 'turn' }, mesh }],
  ['woven stripes, selvedge cut', { version: 1, kind: 'woven', ends: 30, picks: 30, yarns, weave: 'twill 2/2', warp: { yarns: ['a'] }, weft: { yarns: ['b', 'b', 'c', 'c'], selvedge: 'cut' }, mesh }],
  // a warp order of three yarns (three models, three diameters): the period is lcm(weave, order) ends
  ['woven warp order of 3', { version: 1, kind: 'woven', ends: 30, picks: 30, yarns, weave: 'plain', warp: { yarns: ['a', 'd', 'c'] }, weft: { yarns: ['d'] }, mesh }],
];

function dumpOf(f: BuiltFabric): string {
  return JSON.stringify(dumpCenterlines(f, (id) => appearanceById(id).meanColor));
}

describe.each(PRESETS)('%s', (_name, doc) => {
  const spec = parseSpec(doc, REGISTERED_APPEARANCES);

  it('has indices in range, unit normals and finite positions', () => {
    const f = buildFabric(spec);
    for (const y of f.yarns) {
      const vertices = y.mesh.positions.length / 3;
      let maxIndex = 0;
      for (const i of y.mesh.indices) maxIndex = Math.max(maxIndex, i);
      expect(maxIndex).toBeLessThan(vertices);
      for (let i = 0; i < y.mesh.normals.length; i += 3) {
        const n = Math.hypot(y.mesh.normals[i], y.mesh.normals[i + 1], y.mesh.normals[i + 2]);
        if (Math.abs(n - 1) > 1e-4) expect.unreachable(`normal ${i / 3} of ${y.yarn.id} has length ${n}`);
      }
      for (const v of y.mesh.positions) if (!Number.isFinite(v)) expect.unreachable(`a position of ${y.yarn.id} is ${v}`);
    }
    releaseFabric(f);
  });

  it('builds the same bytes twice (same spec, same seed)', () => {
    const a = buildFabric(spec);
    const b = buildFabric(spec);
    expect(a.yarns.length).toBe(b.yarns.length);
    a.yarns.forEach((y, i) => {
      expect(Buffer.from(y.mesh.positions.buffer, y.mesh.positions.byteOffset, y.mesh.positions.byteLength).equals(Buffer.from(b.yarns[i].mesh.positions.buffer, b.yarns[i].mesh.positions.byteOffset, b.yarns[i].mesh.positions.byteLength))).toBe(true);
    });
    expect(dumpOf(a)).toBe(dumpOf(b));
  });

  it('dumps the same centerlines replicated or loop by loop', () => {
    const never = buildFabric(parseSpec({ ...doc, replicate: 'never' }, REGISTERED_APPEARANCES));
    const auto = buildFabric(parseSpec({ ...doc, replicate: 'always' }, REGISTERED_APPEARANCES));
    expect(auto.stats.replicated, 'the preset replicates').toBe(true);
    expect(auto.stats.instances, 'more than one tile is drawn').toBeGreaterThan(1);
    const a = dumpCenterlines(auto, (id) => appearanceById(id).meanColor).yarns;
    const b = dumpCenterlines(never, (id) => appearanceById(id).meanColor).yarns;
    expect(a.map((y) => [y.id, y.role, y.color, y.radius, y.points.length])).toEqual(b.map((y) => [y.id, y.role, y.color, y.radius, y.points.length]));
    let worst = 0;
    a.forEach((y, i) => y.points.forEach((p, j) => p.forEach((v, k) => (worst = Math.max(worst, Math.abs(v - b[i].points[j][k]))))));
    expect(worst).toBeLessThanOrEqual(1.0001e-4);
  });
});
