import type { WeftKnitSpec } from '../../../src/fabric/spec-types';
import { describe, expect, it } from 'vitest';
import { buildFabric, releaseFabric } from '../../../src/image/registered-build';
import type { BuiltFabric, BuiltYarn } from '../../../src/fabric/built-fabric';
import { dumpCenterlines } from '../../../src/fabric/centerline-dump';
import { CHART_PRESET_NAMES } from '../../../src/fabric/weft-knit/chart/chart-presets';
import { parseSpec } from '../../../src/fabric/spec';
import { TURN_SAMPLES } from '../../../src/fabric/weft-knit/knit-strands';
import { REGISTERED_APPEARANCES } from '../../../src/image/appearance-registry';

/**
 * Issue 4, item 5: the replicated build (a proxy fabric cut into tile, edge strips and corners,
 * drawn by instances) and the loop-by-loop build of the same 30 × 30 fabric give the same vertex
 * positions within 1e-4 mm, sampled over instances, and the same centerline dump.
 */
const grey = (): [number, number, number] => [0.5, 0.5, 0.5];

function spec30(extra: Record<string, unknown>, replicate: 'never' | 'always', model = 'tube') {
  return parseSpec({
    version: 1,
    kind: 'weft-knit',
    wales: 30,
    courses: 30,
    yarns: [
      { id: 'a', model, coreDiameter: 1 },
      { id: 'b', model: model === 'tube' ? 'grooved-ribbon' : 'tube', coreDiameter: 1, appearance: 'builtin:red' },
    ],
    mesh: { samplesPerLoop: 12, radialSegments: 6 },
    replicate,
    ...extra,
  }, REGISTERED_APPEARANCES);
}

/** The piece of `fabric` (loop by loop, not a block turn) holding sample `s` of course `c` in yarn `id`. */
function locate(fabric: BuiltFabric, id: string, c: number, s: number): { y: BuiltYarn; vertex: number; ring: number } | null {
  for (const y of fabric.yarns) {
    if (y.yarn.id !== id) continue;
    const ring = y.mesh.positions.length / 3 / y.pieces.reduce((n, p) => n + p.sampleCount, 0);
    for (const p of y.pieces) {
      if (!p.carry && p.course === c && s >= p.firstSample && s < p.firstSample + p.sampleCount) return { y, vertex: p.firstVertex + (s - p.firstSample) * ring, ring };
    }
  }
  return null;
}

/** Sample `s` of the block turn leaving course `c` at sample `first`. */
function locateTurn(fabric: BuiltFabric, id: string, c: number, first: number, s: number): { y: BuiltYarn; vertex: number; ring: number } | null {
  for (const y of fabric.yarns) {
    if (y.yarn.id !== id) continue;
    const ring = y.mesh.positions.length / 3 / y.pieces.reduce((n, p) => n + p.sampleCount, 0);
    const p = y.pieces.find((q) => q.carry && q.course === c && q.firstSample === first);
    if (p) return { y, vertex: p.firstVertex + s * ring, ring };
  }
  return null;
}

interface Comparison {
  compared: number;
  position: number;
  normal: number;
  u: number;
  v: number;
}

/** Every vertex of every piece, for every `stride`-th instance of each replicated mesh. */
function compare(rep: BuiltFabric, lbl: BuiltFabric, stride: number): Comparison {
  const out: Comparison = { compared: 0, position: 0, normal: 0, u: 0, v: 0 };
  for (const y of rep.yarns) {
    const count = y.instances?.count ?? 1;
    for (let i = 0; i < count; i += i + stride < count ? stride : Math.max(1, count - 1 - i)) {
      const dc = y.instances ? y.instances.steps[2 * i] : 0;
      const dw = y.instances ? y.instances.steps[2 * i + 1] : 0;
      const ox = y.instances ? y.instances.offsets[3 * i] : 0;
      const oy = y.instances ? y.instances.offsets[3 * i + 1] : 0;
      for (const p of y.pieces) {
        const ring = y.mesh.positions.length / 3 / y.pieces.reduce((n, q) => n + q.sampleCount, 0);
        for (let s = 0; s < p.sampleCount; s++) {
          const at = p.carry ? locateTurn(lbl, y.yarn.id, p.course + dc, p.firstSample + dw, s) : locate(lbl, y.yarn.id, p.course + dc, p.firstSample + dw + s);
          expect(at, `course ${p.course + dc} sample ${p.firstSample + dw + s} of yarn ${y.yarn.id}`).not.toBeNull();
          expect(at!.ring).toBe(ring);
          for (let r = 0; r < ring; r++) {
            const a = p.firstVertex + s * ring + r;
            const b = at!.vertex + r;
            const P = y.mesh.positions;
            const Q = at!.y.mesh.positions;
            out.position = Math.max(out.position, Math.abs(P[3 * a] + ox - Q[3 * b]), Math.abs(P[3 * a + 1] + oy - Q[3 * b + 1]), Math.abs(P[3 * a + 2] - Q[3 * b + 2]));
            for (let k = 0; k < 3; k++) out.normal = Math.max(out.normal, Math.abs(y.mesh.normals[3 * a + k] - at!.y.mesh.normals[3 * b + k]));
            // u runs on along the course: an instance's u differs by a whole number of repeats.
            const du = y.mesh.uvs[2 * a] - at!.y.mesh.uvs[2 * b];
            out.u = Math.max(out.u, Math.abs(du - Math.round(du)));
            out.v = Math.max(out.v, Math.abs(y.mesh.uvs[2 * a + 1] - at!.y.mesh.uvs[2 * b + 1]));
            out.compared++;
          }
        }
      }
    }
  }
  return out;
}

function maxDumpDifference(a: BuiltFabric, b: BuiltFabric): number {
  const da = dumpCenterlines(a, grey).yarns;
  const db = dumpCenterlines(b, grey).yarns;
  expect(db.map((y) => [y.id, y.points.length])).toEqual(da.map((y) => [y.id, y.points.length]));
  let worst = 0;
  da.forEach((y, i) => y.points.forEach((p, j) => p.forEach((x, k) => (worst = Math.max(worst, Math.abs(x - db[i].points[j][k]))))));
  return worst;
}

/** The dump rounds to 1e-4 mm: two equal points may differ by one rounding step. */
const DUMP_STEP = 1e-4 + 1e-9;

const CASES: Array<[string, Record<string, unknown>]> = [
  // (the honeycomb's 8-wide chart whole at 32 wales)
  ...CHART_PRESET_NAMES.map((preset): [string, Record<string, unknown>] => [preset, { chart: { preset }, ...(preset === 'honeycomb' ? { wales: 32 } : {}) }]),
  // cables the fabric's right edge cuts, knitted plain there (issue 12, item 4)
  ['honeycomb cut by the edge (30 wales)', { chart: { preset: 'honeycomb' } }],
  ['cable-6 cut by the edge (26 wales)', { chart: { preset: 'cable-6' }, wales: 26 }],
  ['tuck and miss', { chart: { rows: ['kkkk', 'ktks', 'kkkk', 'kskt'] } }],
  ['stripes a a b', { stripes: ['a', 'a', 'b'] }],
  // selvedges: each yarn carried up the side over the other's courses (issue 12, item 3)
  ['stripes a b (each yarn carried up past the other)', { stripes: ['a', 'b'] }],
  ['stripes a a a a b (b carried up five courses)', { stripes: ['a', 'a', 'a', 'a', 'b'] }],
  ['cut edges', { edges: 'cut' }],
  ['colour blocks', { chart: { preset: 'rib-2x2' }, blocks: { rows: ['aabb', 'abba', 'bbaa'], key: { a: 'a', b: 'b' } } }],
];

describe('minimal-period replication equals the loop-by-loop build (30 × 30)', () => {
  it.each(CASES)('%s', (_name, extra) => {
    const rep = buildFabric(spec30(extra, 'always'));
    const lbl = buildFabric(spec30(extra, 'never'));
    expect(rep.stats.replicated).toBe(true);
    expect(lbl.stats.replicated).toBe(false);
    expect(rep.yarns.some((y) => (y.instances?.count ?? 0) > 1)).toBe(true);
    const diff = compare(rep, lbl, 1);
    expect(diff.compared).toBeGreaterThanOrEqual(lbl.stats.storedVertices);
    expect(diff.position).toBeLessThan(1e-4);
    expect(diff.normal).toBeLessThan(1e-4);
    expect(diff.u).toBeLessThan(1e-3);
    expect(diff.v).toBe(0);
    expect(maxDumpDifference(rep, lbl)).toBeLessThanOrEqual(DUMP_STEP);
    // the same loops, yarn pieces and control points whichever way it was built
    for (const key of ['loops', 'yarns', 'controlPoints', 'triangles'] as const) expect(rep.stats[key]).toBe(lbl.stats[key]);
    expect(rep.bounds.min.map((x, i) => Math.abs(x - lbl.bounds.min[i]))).toEqual([0, 0, 0].map(() => expect.closeTo(0, 4)));
    expect(rep.bounds.max.map((x, i) => Math.abs(x - lbl.bounds.max[i]))).toEqual([0, 0, 0].map(() => expect.closeTo(0, 4)));
    releaseFabric(rep);
    releaseFabric(lbl);
  });

  it('holds for ribbons too (fabric-aligned frames) and for sizes that leave uneven borders', () => {
    for (const [w, c] of [[31, 29], [45, 37]]) {
      const make = (replicate: 'never' | 'always') => buildFabric(parseSpec({ version: 1, kind: 'weft-knit', wales: w, courses: c, chart: { preset: 'seed' }, yarns: [{ id: 'a', model: 'grooved-ribbon' }], mesh: { samplesPerLoop: 12 }, replicate }, REGISTERED_APPEARANCES));
      const rep = make('always');
      const lbl = make('never');
      const diff = compare(rep, lbl, 3);
      expect(diff.position).toBeLessThan(1e-4);
      expect(diff.normal).toBeLessThan(1e-4);
      expect(maxDumpDifference(rep, lbl)).toBeLessThanOrEqual(DUMP_STEP);
    }
  });
});

describe('replicated fabrics at scale', () => {
  const jersey = (n: number, replicate: string, extra: Record<string, unknown> = {}) =>
    parseSpec({ version: 1, kind: 'weft-knit', wales: n, courses: n, yarns: [{ id: 'a', model: 'tube' }], replicate, ...extra }, REGISTERED_APPEARANCES);

  it('store O(tile) geometry: 1000 × 1000 holds no more vertices than 100 × 100', () => {
    const small = buildFabric(jersey(100, 'auto'));
    const large = buildFabric(jersey(1000, 'auto'));
    expect(small.stats.replicated).toBe(true);
    expect(large.stats.replicated).toBe(true);
    expect(large.stats.loops).toBe(1_000_000);
    expect(large.stats.controlPoints).toBe(8_001_000);
    expect(large.stats.storedVertices).toBeLessThanOrEqual(small.stats.storedVertices);
    // drawn: the whole fabric (seam rings of the patches counted twice)
    const loopByLoop = 1000 * (24 * 1000 + 1) * 9;
    expect(large.stats.vertices).toBeGreaterThanOrEqual(loopByLoop);
    expect(large.stats.vertices).toBeLessThan(loopByLoop * 1.02);
    // geometry bytes: the stored meshes and 64 bytes per instance, a tiny share of the whole
    expect(large.stats.geometryBytes).toBeLessThan(8e6);
    expect(large.stats.instances).toBeGreaterThan(1000);
    const [w, h] = [(large.spec as WeftKnitSpec).loop.width, (large.spec as WeftKnitSpec).loop.height];
    expect(large.bounds.max[0] - large.bounds.min[0]).toBeGreaterThan(999 * w);
    expect(large.bounds.max[1] - large.bounds.min[1]).toBeGreaterThan(999 * h);
  });

  it('auto replicates above 500 loops (the paper’s threshold), never and always force a mode', () => {
    expect(buildFabric(jersey(22, 'auto')).stats.replicated).toBe(false); // 484 loops
    expect(buildFabric(jersey(23, 'auto')).stats.replicated).toBe(true); // 529 loops
    expect(buildFabric(jersey(23, 'never')).stats.replicated).toBe(false);
    expect(buildFabric(jersey(12, 'always')).stats.replicated).toBe(true);
  });

  it('the dump of a replicated fabric with selvedges is one yarn through every course, back and forth', () => {
    const f = buildFabric(jersey(40, 'always'));
    const { width: w, height: h } = (f.spec as WeftKnitSpec).loop;
    const dump = dumpCenterlines(f, grey);
    expect(dump.yarns).toHaveLength(1);
    expect(f.stats.yarns).toBe(1);
    const points = dump.yarns[0].points;
    // every course whole (40 loops of 24 samples), and a selvedge turn between two courses
    expect(points).toHaveLength(40 * (40 * 24 + 1) + 39 * (TURN_SAMPLES - 2));
    expect(points[0][0]).toBeCloseTo(0, 4);
    const end = points[points.length - 1];
    // 40 courses: the last (course 39, knitted right to left) ends at the left side
    expect(end[0]).toBeCloseTo(0, 4);
    expect(end[1]).toBeCloseTo(39 * h, 4);
    // course 1 starts at the right side, where course 0 ended
    const c1 = 40 * 24 + (TURN_SAMPLES - 1);
    expect(points[c1][0]).toBeCloseTo(40 * w, 4);
    expect(points[c1][1]).toBeCloseTo(h, 4);
    // no two successive points further apart than a loop's sample step allows (no jumps)
    for (let i = 1; i < points.length; i++) expect(Math.hypot(...[0, 1, 2].map((k) => points[i][k] - points[i - 1][k]))).toBeLessThan(1.5);
  });

  it('the dump of a replicated fabric with cut edges lists every course once, whole', () => {
    const f = buildFabric(jersey(40, 'always', { edges: 'cut' }));
    const dump = dumpCenterlines(f, grey);
    expect(dump.yarns).toHaveLength(40);
    for (const [c, y] of dump.yarns.entries()) {
      expect(y.points).toHaveLength(40 * 24 + 1);
      expect(y.points[0][0]).toBeCloseTo(0, 4);
      expect(y.points[0][1]).toBeCloseTo(c * (f.spec as WeftKnitSpec).loop.height, 4);
      expect(y.points[y.points.length - 1][0]).toBeCloseTo(40 * (f.spec as WeftKnitSpec).loop.width, 4);
    }
  });
});
