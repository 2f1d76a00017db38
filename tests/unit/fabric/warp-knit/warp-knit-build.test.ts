/**
 * The warp-knit family on the shared seam (issue 9): a spec with guide bars parses (errors name
 * the bar), builds into one swept yarn per threaded guide with role "bar", and each yarn visits
 * exactly the needles its chain notation laps — in Table I's points and, within a quarter pitch,
 * after the contacts are relaxed.
 */
import { describe, expect, it } from 'vitest';
import { buildFabric } from '../../../../src/image/registered-build';
import { SpecError, parseSpec } from '../../../../src/fabric/spec';
import type { WarpKnitSpec } from '../../../../src/fabric/spec-types';
import { overlappedNeedles } from '../../../../src/fabric/warp-knit/needle-space';
import { guideControlPoints, warpLayout } from '../../../../src/fabric/warp-knit/warp-control-points';
import { warpPlan } from '../../../../src/fabric/warp-knit/warp-plan';
import { warpPolygons } from '../../../../src/fabric/warp-knit/warp-polygons';
import { warpKnit } from '../../../../src/fabric/warp-knit/warp-knit-family';
import type { Strand } from '../../../../src/fabric/family';

/** Arc length of a strand's samples from its first to sample `to` (in its arrays). */
function arcTo(s: Strand, to: number): number {
  let arc = 0;
  const p = s.positions;
  for (let i = s.offset + 1; i <= to; i++) arc += Math.hypot(p[3 * i] - p[3 * i - 3], p[3 * i + 1] - p[3 * i - 2], p[3 * i + 2] - p[3 * i - 1]);
  return arc;
}
import { isThreaded } from '../../../../src/fabric/warp-knit/threading';
import { REGISTERED_APPEARANCES } from '../../../../src/image/appearance-registry';

const yarns = [
  { id: 'a', model: 'tube', coreDiameter: 1, appearance: 'builtin:smooth' },
  { id: 'b', model: 'tube', coreDiameter: 0.8, appearance: 'builtin:red' },
];
const TRICOT = { version: 1, kind: 'warp-knit', wales: 6, courses: 5, yarns, bars: [{ chain: '1-0/1-2//', yarn: 'a' }, { chain: '1-2/1-0//', yarn: 'b' }], mesh: { samplesPerLoop: 16, radialSegments: 6 } };

const parse = (doc: unknown): WarpKnitSpec => parseSpec(doc, REGISTERED_APPEARANCES) as WarpKnitSpec;
function specError(doc: unknown): string {
  try {
    parse(doc);
  } catch (e) {
    expect(e).toBeInstanceOf(SpecError);
    return (e as Error).message;
  }
  throw new Error('the spec was accepted');
}

describe('warp-knit spec', () => {
  it('reads two needle beds: chains a-b-c-d, a spacer gap; bad beds input is one sentence naming the bar or key', () => {
    const spacer = { ...TRICOT, beds: 2, bars: [{ chain: '1-0-0-0/1-2-2-2//', yarn: 'a' }, { chain: '1-0-0-1', yarn: 'b' }, { chain: '1-1-1-0/1-1-1-2', yarn: 'a' }] };
    const spec = parse(spacer);
    expect([spec.beds, spec.spacer, spec.bars[1].chain]).toEqual([2, 6, '1-0-0-1//']);
    expect(parse(JSON.parse(JSON.stringify(spec)))).toEqual(spec);
    expect(parse(TRICOT).beds).toBe(1);
    expect(specError({ ...TRICOT, bars: [{ chain: '1-0-0-1/1-2//', yarn: 'a' }] })).toMatch(/^bars\[0\]\.chain \(GB1\), character 4: .*set "beds": 2/);
    expect(specError({ ...spacer, bars: [{ chain: '1-0/1-2//', yarn: 'a' }] })).toMatch(/^bars\[0\]\.chain \(GB1\), character 4: expected "-" and the back bed's lapping/);
    expect(specError({ ...spacer, bars: [{ chain: '1-0-0-0/1-2-2-2//', yarn: 'a' }] })).toBe('bars: no bar overlaps on the back needle bed (every course\'s c-d has c = d), so the fabric has one bed; set "beds": 1, or give a bar a back-bed overlap such as "1-0-0-1".');
    expect(specError({ ...TRICOT, beds: 3 })).toBe('beds must be 1 or 2 (needle beds), got 3.');
    expect(specError({ ...TRICOT, spacer: 4 })).toBe('spacer is the gap between two needle beds; it needs "beds": 2.');
    expect(specError({ ...spacer, bars: spacer.bars.map((b, i) => (i === 1 ? { ...b, draw: 0.2 } : b)) })).toMatch(/^bars\[1\]\.draw: an elastane draw is modelled on one needle bed only/);
  });

  it('refuses what it cannot build in a moment, in one sentence: no tile for "always", a periodic cell too large, an empty front bed', () => {
    expect(specError({ ...TRICOT, replicate: 'always' })).toBe('replicate "always" cannot tile a 6 × 5 warp knit: its laps repeat every 1 guides × 2 courses, and a tile needs border strips beside it; make it larger or use "auto".');
    const long = Array(100).fill('1-0/1-2').join('/');
    expect(specError({ ...TRICOT, bars: [{ chain: long, yarn: 'a' }, { chain: '1-2/1-0', yarn: 'b' }] })).toMatch(/^bars: the lapping and threading repeat only every 200 courses × 5 guides with their margins, 2,020 loops of 2 bars, over the 1,000 one repeat may hold; /);
    expect(specError({ ...TRICOT, bars: [{ chain: '1-0', threading: '|' + '.'.repeat(96), yarn: 'a' }, { chain: '1-0', threading: '|' + '.'.repeat(98), yarn: 'b' }] })).toMatch(/^bars: the bars' threadings repeat together only every 9603 guides/);
    expect(specError({ ...TRICOT, beds: 2, bars: [{ chain: '0-0-1-0/0-0-1-2', yarn: 'a' }] })).toMatch(/^bars: no bar overlaps on the front needle bed/);
  });

  it('frames and textures a replicated tile as the whole build does: closed at tile boundaries, whole texture repeats a tile', () => {
    const doc = { ...TRICOT, wales: 12, courses: 30, bars: TRICOT.bars.map((b) => ({ ...b, twist: 0.3 })) };
    const whole = warpKnit.strands(parse({ ...doc, replicate: 'never' }), warpPlan(parse({ ...doc, replicate: 'never' })), () => ({ aspect: 1, coreRatio: 0.8 }));
    const spec = parse({ ...doc, replicate: 'always' });
    const plan = warpPlan(spec);
    const split = plan.tiles!.courses;
    const tiled = warpKnit.strands(spec, plan, () => ({ aspect: 1, coreRatio: 0.8 }));
    const w = whole.patches[0].strands[0];
    // the whole build closes its frames only where tiles begin and end, not every course: a twist of 0.3 rad/mm survives
    expect(w.frames.kind === 'recursive' && w.frames.starts.length).toBe(split.repeats + 1);
    for (const patch of tiled.patches) {
      for (const t of patch.strands) {
        const same = whole.patches[0].strands.find((x) => x.row === t.row && Math.floor(x.firstSample / 1e6) === Math.floor(t.firstSample / 1e6))!;
        expect(t.repeatLength).toBeCloseTo(same.repeatLength, 9);
        // the whole strand's u at this piece's first sample, less whole repeats, is the piece's u
        const uWhole = same.uStart + (0 + arcTo(same, t.offset)) / same.repeatLength;
        const frac = (u: number): number => u - Math.floor(u + 1e-9);
        expect(frac(t.uStart)).toBeCloseTo(frac(uWhole), 6);
      }
    }
  });

  it('normalizes bars: names GB1…, full threading, the chain as the parser prints it', () => {
    const spec = parse({ ...TRICOT, bars: [{ chain: '1-0,1-2', yarn: 'a' }, { chain: '1-2 / 1-0 //', yarn: 'b', threading: '1 in 1 out' }] });
    expect(spec.bars.map((b) => [b.name, b.chain, b.yarn, b.twist])).toEqual([
      ['GB1', '1-0/1-2//', 'a', 0],
      ['GB2', '1-2/1-0//', 'b', 0],
    ]);
    expect(parse(JSON.parse(JSON.stringify(spec)))).toEqual(spec); // a normalized spec parses to itself
  });

  it('names the bar and the position of a bad chain, an unknown yarn and an unknown key', () => {
    expect(specError({ ...TRICOT, bars: [{ chain: '1-0/1-x//', yarn: 'a' }] })).toMatch(/^bars\[0\]\.chain \(GB1\), character 7: /);
    expect(specError({ ...TRICOT, bars: [{ chain: '1-0/1-2//', yarn: 'zz' }] })).toMatch(/^bars\[0\]\.yarn \(GB1\)[^\n]*"zz" is not a yarn id/);
    expect(specError({ ...TRICOT, chart: { preset: 'jersey' } })).toMatch(/^chart is not a known key \(known: version, kind, wales, courses, yarns, mesh, replicate, seed, render, bars, loop, beds, spacer, spline\)\.$/);
    expect(specError({ ...TRICOT, bars: [] })).toMatch(/^bars must be an array of 1–8 guide bars/);
    expect(specError({ ...TRICOT, bars: [{ chain: '0-0/1-1//' }] })).toMatch(/no bar overlaps a needle/);
  });
});

describe('warp-knit build', () => {
  const spec = parse(TRICOT);
  const fabric = buildFabric(spec);

  it('sweeps one yarn per threaded guide of every bar, role "bar", with valid meshes', () => {
    expect(fabric.stats).toMatchObject({ kind: 'warp-knit', loops: 2 * 6 * 5, controlPoints: 2 * 6 * 5 * 8, yarns: 12, replicated: false });
    const pieces = fabric.yarns.flatMap((y) => y.pieces);
    expect(pieces).toHaveLength(12);
    for (const y of fabric.yarns) {
      expect(y.role).toBe('bar');
      const vertices = y.mesh.positions.length / 3;
      expect(Math.max(...y.mesh.indices)).toBeLessThan(vertices);
      for (let i = 0; i < y.mesh.normals.length; i += 3) expect(Math.hypot(y.mesh.normals[i], y.mesh.normals[i + 1], y.mesh.normals[i + 2])).toBeCloseTo(1, 5);
      for (const v of y.mesh.positions) expect(Number.isFinite(v)).toBe(true);
    }
  });

  it('visits exactly the needles the chain notation laps, course by course (Table I points and the relaxed yarn)', () => {
    const plan = warpPlan(spec);
    const layout = warpLayout(spec, plan);
    const relaxed = warpPolygons(spec, plan, layout);
    const P = layout.pitch;
    plan.bars.forEach((bar, k) => {
      for (let g = 0; g < spec.wales; g++) {
        if (!isThreaded(bar.threading, g)) continue;
        const cp = guideControlPoints(layout, plan.lapping.bars[k], k, g, spec.courses);
        const poly = relaxed.find((p) => p.bar === k && p.guide === g)!;
        for (let c = 0; c < spec.courses; c++) {
          // the overlap p4 p5 is symmetric about the loop's needle (Table I); relaxed, it stays within a quarter pitch of it
          const at = (points: ArrayLike<number>, i: number): number => (points[3 * (i + 3)] + points[3 * (i + 4)]) / 2;
          const needles = overlappedNeedles(bar.movements[c % bar.movements.length], g);
          const expected = needles.reduce((s, n) => s + layout.xOf(n - 0.5), 0) / needles.length;
          expect(at(cp.points, cp.courseStarts[c]), `bar ${bar.name} guide ${g} course ${c + 1}`).toBeCloseTo(expected, 9);
          expect(Math.abs(at(poly.points, poly.courseStarts[c]) - expected), `relaxed: bar ${bar.name} guide ${g} course ${c + 1}`).toBeLessThan(P / 4);
        }
      }
    });
  });

  it('is deterministic and follows the threading', () => {
    const again = buildFabric(spec);
    expect(again.yarns.map((y) => Array.from(y.mesh.positions.subarray(0, 60)))).toEqual(fabric.yarns.map((y) => Array.from(y.mesh.positions.subarray(0, 60))));
    const half = buildFabric(parse({ ...TRICOT, bars: [{ chain: '1-0/1-2//', yarn: 'a', threading: '1 in 1 out' }, { chain: '1-2/1-0//', yarn: 'b' }] }));
    expect(half.stats.yarns).toBe(3 + 6);
  });
});
