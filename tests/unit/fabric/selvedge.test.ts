/**
 * Finished edges of weft knits (issue 12, item 3): with `edges: "selvedge"` (the default) each
 * course's yarn turns into its next course at the fabric's side (layout/selvedge-turns.ts), a
 * stripe's yarn is carried up the side past the other yarns' courses, so a one-yarn fabric is one
 * continuous yarn — one `--dump centerlines` entry — and the first course is a cast-on; with
 * `edges: "cut"` every course ends in a cut, as before.
 */
import { describe, expect, it } from 'vitest';
import { parseSpec } from '../../../src/fabric/spec';
import type { WeftKnitSpec } from '../../../src/fabric/spec-types';
import type { BuiltFabric } from '../../../src/fabric/built-fabric';
import { dumpCenterlines } from '../../../src/fabric/centerline-dump';
import { selvedgeTurns } from '../../../src/fabric/weft-knit/layout/selvedge-turns';
import { yarnAssignment } from '../../../src/fabric/weft-knit/layout/yarn-layout';
import { CHART_PRESET_NAMES } from '../../../src/fabric/weft-knit/chart/chart-presets';
import { CAST_ON } from '../../../src/fabric/weft-knit/knit-centerlines';
import { REGISTERED_APPEARANCES } from '../../../src/image/appearance-registry';
import { buildFabric, releaseFabric } from '../../../src/image/registered-build';
import { turnClearance } from './selvedge-clearance';

const grey = (): [number, number, number] => [0.5, 0.5, 0.5];

function knit(extra: Record<string, unknown>): WeftKnitSpec {
  return parseSpec(
    { version: 1, kind: 'weft-knit', wales: 10, courses: 8, yarns: [{ id: 'a', model: 'tube' }, { id: 'b', model: 'tube' }], mesh: { samplesPerLoop: 12, radialSegments: 6 }, replicate: 'never', ...extra },
    REGISTERED_APPEARANCES,
  ) as WeftKnitSpec;
}

function withFabric<T>(spec: WeftKnitSpec, f: (fabric: BuiltFabric) => T): T {
  const fabric = buildFabric(spec);
  try {
    return f(fabric);
  } finally {
    releaseFabric(fabric);
  }
}

describe('selvedgeTurns', () => {
  it('one yarn: every course turns into the next, at the right after courses 0, 2 … and at the left after 1, 3 …', () => {
    const s = knit({ yarns: [{ id: 'a' }] });
    const turns = selvedgeTurns(yarnAssignment(s), 5, 10, false);
    expect(turns.map((t) => [t.course, t.upper, t.from, t.rightward])).toEqual([
      [0, 1, 10, true],
      [1, 2, 0, false],
      [2, 3, 10, true],
      [3, 4, 0, false],
    ]);
  });

  it('stripes a a a b: a turns at the sides, then is carried up past b; b is carried up three courses', () => {
    const s = knit({ stripes: ['a', 'a', 'a', 'b'] });
    // a: courses 0 1 2 4 5 6, b: 3 7
    const turns = selvedgeTurns(yarnAssignment(s), 8, 10, false);
    // (in the order of the upper courses)
    expect(turns.map((t) => [s.yarns[t.yarn].id, t.course, t.upper, t.rightward])).toEqual([
      ['a', 0, 1, true],
      ['a', 1, 2, false],
      ['a', 2, 4, true],
      ['a', 4, 5, false],
      ['a', 5, 6, true],
      ['b', 3, 7, true],
    ]);
    // each carry starts and ends at one side: the yarn always starts a course where it left the last
    for (const t of turns) expect(t.from).toBe(t.to);
  });

  it('blocks: the edge block turns up where the block above it at that side has its yarn', () => {
    const s = knit({ blocks: { rows: ['aabb', 'bbaa'], key: { a: 'a', b: 'b' } } });
    // 8 wales: courses "bbaabbaa", "aabbaabb", …: the right edge is a, b, a, …; the left b, a, b, …
    const turns = selvedgeTurns(yarnAssignment(s), 4, 8, true);
    expect(turns).toEqual([]);
    const same = knit({ blocks: { rows: ['ab', 'ab'], key: { a: 'a', b: 'b' } } });
    expect(selvedgeTurns(yarnAssignment(same), 3, 4, true).map((t) => [same.yarns[t.yarn].id, t.course, t.from])).toEqual([
      ['b', 0, 4],
      ['a', 1, 0],
    ]);
  });
});

describe('knitted flat with selvedges', () => {
  it.each(CHART_PRESET_NAMES.map((preset) => [preset]))('%s of one yarn is one continuous yarn, without jumps, from a cast-on course', (preset) => {
    const spec = knit({ chart: { preset }, yarns: [{ id: 'a', model: 'tube' }], wales: preset === 'cable-6' ? 20 : 16, courses: 8 });
    withFabric(spec, (fabric) => {
      const dump = dumpCenterlines(fabric, grey).yarns;
      expect(dump).toHaveLength(1);
      expect(fabric.stats.yarns).toBe(1);
      const p = dump[0].points;
      // no jump: a cut between two pieces would be a loop width or more (cable crossings
      // stretch a sample step to just over one)
      const step = 1.5 * Math.max(spec.loop.width, spec.loop.height);
      for (let i = 1; i < p.length; i++) expect(Math.hypot(p[i][0] - p[i - 1][0], p[i][1] - p[i - 1][1], p[i][2] - p[i - 1][2])).toBeLessThan(step);
      // the cast-on: the first course's sinkers hang CAST_ON.drop course heights lower than cut
      const cut = withFabric({ ...spec, edges: 'cut' }, (f) => dumpCenterlines(f, grey).yarns);
      expect(p[0][1]).toBeCloseTo(cut[0].points[0][1] - CAST_ON.drop * spec.loop.height, 4);
      // it ends where the top course starts when cut: 8 courses, the last knitted right to left
      expect(p[p.length - 1]).toEqual(cut[7].points[0]);
    });
  });

  it('cut edges: a course per entry, from the straight first course of before', () => {
    const spec = knit({ yarns: [{ id: 'a', model: 'tube' }], edges: 'cut' });
    withFabric(spec, (fabric) => {
      const dump = dumpCenterlines(fabric, grey).yarns;
      expect(dump).toHaveLength(8);
      expect(dump[0].points[0]).toEqual([0, 0, -1]);
      expect(fabric.yarns.flatMap((y) => y.pieces).some((q) => q.carry)).toBe(false);
    });
  });

  it('a single carried yarn keeps to the lane next to the edge (2.5 D out)', () => {
    // stripes a b b over 4 courses: a (courses 0 and 3) is carried up three courses, b only turns
    withFabric(knit({ stripes: ['a', 'b', 'b'], courses: 4 }), (fabric) => {
      const a = dumpCenterlines(fabric, grey).yarns[0].points;
      const xs = a.map((q) => q[0]);
      expect(Math.max(...xs)).toBeCloseTo(10 * 4 + 2.5, 1);
      const worst = turnClearance(fabric, 2);
      expect(worst.ratio, worst.where).toBeGreaterThanOrEqual(0.9);
    });
  });

  it('stripes: each yarn is one continuous yarn, carried up the side', () => {
    withFabric(knit({ stripes: ['a', 'a', 'b'] }), (fabric) => {
      const dump = dumpCenterlines(fabric, grey).yarns;
      expect(dump.map((y) => y.id)).toEqual(['a', 'b']);
      // b knits courses 2 and 5: carried up three courses at the right side, outside the fabric
      const b = dump[1].points;
      const xs = b.map((q) => q[0]);
      expect(Math.max(...xs)).toBeGreaterThan(10 * 4);
    });
  });

  it.each(CHART_PRESET_NAMES.map((preset) => [preset]))('%s: a selvedge turn keeps clear of every other stretch of yarn (≥ 0.9 × (r1 + r2))', (preset) => {
    const spec = knit({ chart: { preset }, yarns: [{ id: 'a', model: 'tube' }], wales: preset === 'cable-6' ? 20 : 16, courses: 8 });
    withFabric(spec, (fabric) => {
      const worst = turnClearance(fabric, 2 * spec.yarns[0].coreDiameter);
      expect(worst.ratio, worst.where).toBeGreaterThanOrEqual(0.9);
    });
  });

  // Two yarns carried up one side over interleaved courses must cross there (a's carry from
  // course 2 to 4 passes where b leaves course 3): each carry runs in its own lane round the
  // edge (knit-strands.ts writeCarry), round the deepest course end of the side; on garter and seed
  // the courses end at alternating depths.
  it.each([
    ['stripes a b', ['a', 'b'], 2],
    ['stripes a a a b', ['a', 'a', 'a', 'b'], 2],
    ['stripes a b c', ['a', 'b', 'c'], 3],
    ['stripes a b b c a c', ['a', 'b', 'b', 'c', 'a', 'c'], 3],
    ['stripes a b c d', ['a', 'b', 'c', 'd'], 4],
    ['stripes a a b c c d b', ['a', 'a', 'b', 'c', 'c', 'd', 'b'], 4],
  ] as const)('%s: yarns carried up past each other keep clear (≥ 0.9 × (r1 + r2))', (_, stripes, n) => {
    const yarns = [...'abcd'].slice(0, n).map((id) => ({ id, model: 'tube' }));
    for (const preset of ['jersey', 'rib-1x1', 'rib-2x2', 'garter', 'seed']) {
      const spec = knit({ stripes, yarns, courses: 12, chart: { preset } });
      withFabric(spec, (fabric) => {
        expect(dumpCenterlines(fabric, grey).yarns).toHaveLength(n);
        const worst = turnClearance(fabric, 2 * spec.yarns[0].coreDiameter);
        expect(worst.ratio, `${preset}: ${worst.where}`).toBeGreaterThanOrEqual(0.9);
      });
    }
  });
});
