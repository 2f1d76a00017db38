/**
 * Woven geometry invariants (src/fabric/woven/woven-geometry.ts, woven-strands.ts), checked on the
 * built fabric's own samples (the pieces' Float64 centerlines, reassembled into each yarn's line):
 * the cubic Hermite paths pass through their key points; at every crossing the weft and the warp
 * lie on opposite sides, touching (their centres r_warp + r_weft apart); the swept frames are
 * orthonormal and square to the path; the paths are C¹ at every key point, level on the thread
 * they cross; and the warps bend (the paper keeps them straight and calls that a shortcoming).
 *
 * Tangents are read from the samples themselves: a Hermite segment is one cubic in u, so the four
 * samples u = 0, 1/S, 2/S, 3/S (or the last four) determine its derivative exactly.
 */
import { describe, expect, it } from 'vitest';
import type { BuiltFabric } from '../../../../src/fabric/built-fabric';
import { parseSpec } from '../../../../src/fabric/spec';
import type { WovenSpec } from '../../../../src/fabric/spec-types';
import { presetsDoc } from './woven-docs';
import { weftTrajectories, type WeftTrajectory } from '../../../../src/fabric/woven/segment-filling';
import { weftKeyArrays } from '../../../../src/fabric/woven/woven-geometry';
import { wovenPlan, type WovenPlan } from '../../../../src/fabric/woven/woven-plan';
import { samplesPerCrossing } from '../../../../src/fabric/woven/woven-strands';
import { segmentFillingDocument } from '../../../../src/fabric/woven/presets';
import { REGISTERED_APPEARANCES } from '../../../../src/image/appearance-registry';
import { buildFabric, releaseFabric } from '../../../../src/image/registered-build';

const RADIAL = 8;
const mesh = { samplesPerLoop: 24, radialSegments: RADIAL };

interface Built {
  name: string;
  spec: WovenSpec;
  plan: WovenPlan;
  fabric: BuiltFabric;
  trajectories: WeftTrajectory[];
  S: number;
}

function build(name: string, doc: Record<string, unknown>): Built {
  const spec = parseSpec({ ...doc, mesh, replicate: 'never' }, REGISTERED_APPEARANCES) as WovenSpec;
  const plan = wovenPlan(spec);
  expect(plan.mode, `${name} turns at the selvedges`).toBe('trajectories');
  const trajectories = plan.trajectories ?? weftTrajectories(plan.cells, plan.dims);
  return { name, spec, plan, fabric: buildFabric(spec), trajectories, S: samplesPerCrossing(spec) };
}

/** A yarn's whole line (row `row` of role `role`) from its pieces; pieces that share a sample agree on it exactly. */
function lineOf(f: BuiltFabric, role: 'warp' | 'weft', row: number): { points: Float64Array; radius: number } {
  const parts = f.yarns.flatMap((y) => (y.role === role ? y.pieces.filter((p) => p.course === row).map((p) => ({ p, radius: y.radius })) : []));
  expect(parts.length, `${role} row ${row} has pieces`).toBeGreaterThan(0);
  const count = Math.max(...parts.map(({ p }) => p.firstSample + p.sampleCount));
  const points = new Float64Array(3 * count).fill(Number.NaN);
  for (const { p } of parts) {
    for (let i = 0; i < p.sampleCount * 3; i++) {
      const o = 3 * p.firstSample + i;
      if (!Number.isNaN(points[o])) expect(p.centerline[i], `${role} ${row}: pieces disagree at sample ${Math.floor(o / 3)}`).toBe(points[o]);
      points[o] = p.centerline[i];
    }
  }
  expect(points.some(Number.isNaN), `${role} ${row} has a gap`).toBe(false);
  return { points, radius: parts[0].radius };
}

const at = (pts: Float64Array, i: number): [number, number, number] => [pts[3 * i], pts[3 * i + 1], pts[3 * i + 2]];

/** d/du at sample `i` of the cubic through samples n0..n0+3 (u step 1/S), exactly for a cubic. */
function cubicDerivative(pts: Float64Array, n0: number, i: number, S: number): [number, number, number] {
  const t = i - n0;
  // derivative of the Lagrange basis on nodes 0, 1, 2, 3 at t (per sample), times S (per unit u)
  const nodes = [0, 1, 2, 3];
  const w = nodes.map((j) => {
    let sum = 0;
    for (const m of nodes) {
      if (m === j) continue;
      let prod = 1 / (j - m);
      for (const l of nodes) if (l !== j && l !== m) prod *= (t - l) / (j - l);
      sum += prod;
    }
    return sum * S;
  });
  const out: [number, number, number] = [0, 0, 0];
  for (let c = 0; c < 3; c++) for (let j = 0; j < 4; j++) out[c] += w[j] * pts[3 * (n0 + j) + c];
  return out;
}

/** The one-sided derivatives at key sample k·S: from the segment before and from the one after. */
function sidedDerivatives(pts: Float64Array, k: number, S: number): { before: [number, number, number] | null; after: [number, number, number] | null } {
  const count = pts.length / 3;
  const i = k * S;
  return { before: i >= S ? cubicDerivative(pts, i - 3, i, S) : null, after: i + S < count ? cubicDerivative(pts, i, i, S) : null };
}

const norm = (v: readonly number[]): number => Math.hypot(...v);
const sub = (a: readonly number[], b: readonly number[]): number[] => a.map((x, i) => x - b[i]);
const dot = (a: readonly number[], b: readonly number[]): number => a.reduce((s, x, i) => s + x * b[i], 0);

const CASES: Array<[string, Record<string, unknown>]> = [
  // one shuttle turning at the selvedges; a thin warp and a thick weft
  ['twill 2/1, warp 0.6 mm, weft 1.0 mm', presetsDoc('twill 2/1', 12, 10, 0.6, 1.0)],
  ['satin 5, warp 1.0 mm, weft 0.6 mm', presetsDoc('satin 5', 10, 10, 1.0, 0.6)],
  ['the segment filling preset', segmentFillingDocument()],
];

describe.each(CASES)('%s', (name, doc) => {
  const b = build(name, doc);
  const { spec, plan, fabric, trajectories, S } = b;
  const wefts = trajectories.length;
  const weft = trajectories.map((_, w) => lineOf(fabric, 'weft', w));
  const warp = Array.from({ length: spec.ends }, (_, e) => lineOf(fabric, 'warp', wefts + e));
  const yarnRadius = (id: string): number => spec.yarns.find((y) => y.id === id)!.coreDiameter / 2;

  it('each weft passes exactly through its key points (every S-th sample is one)', () => {
    trajectories.forEach((t, w) => {
      expect(weft[w].points.length / 3).toBe((t.keys.length - 1) * S + 1);
      const { points } = weftKeyArrays(t.keys, plan.dims, t.cls);
      t.keys.forEach((k, i) => {
        const got = at(weft[w].points, i * S);
        const want = at(points, i);
        expect(norm(sub(got, want)), `weft ${w} key ${i} (${k.kind})`).toBeLessThanOrEqual(1e-12);
        // a crossing's key point is its end and pick on the thread spacing
        if (k.kind === 'crossing') {
          expect(got[0]).toBeCloseTo(k.x * spec.warp.spacing, 12);
          expect(got[1]).toBeCloseTo(k.y * spec.weft.spacing, 12);
        }
      });
    });
  });

  it('at every crossing the weft and the warp are on opposite sides, their centres r_warp + r_weft apart', () => {
    let checked = 0;
    trajectories.forEach((t, w) => {
      t.keys.forEach((k, i) => {
        if (k.kind !== 'crossing') return;
        const wp = at(weft[w].points, i * S);
        const e = k.x;
        const p = k.y;
        const ep = at(warp[e].points, p * S);
        expect(ep[0]).toBeCloseTo(wp[0], 12);
        expect(ep[1]).toBeCloseTo(wp[1], 12);
        const warpId = spec.warp.yarns[e % spec.warp.yarns.length];
        const weftId = spec.yarns[plan.cells.classYarn[t.cls]].id;
        const touching = yarnRadius(warpId) + yarnRadius(weftId);
        // k.z = 1: the weft over (in front, +z), the warp behind it
        expect(Math.sign(wp[2]), `weft at end ${e} pick ${p}`).toBe(k.z);
        expect(Math.sign(ep[2]), `warp at end ${e} pick ${p}`).toBe(-k.z);
        expect(Math.abs(wp[2] - ep[2] - k.z * touching), `z gap at end ${e} pick ${p}`).toBeLessThanOrEqual(1e-9);
        checked++;
      });
    });
    expect(checked).toBe(spec.ends * spec.picks);
  });

  it('is C¹ at every key point: the derivative from the segment before equals the one after', () => {
    const lines = [...weft.map((l, w) => ({ name: `weft ${w}`, points: l.points })), ...warp.map((l, e) => ({ name: `warp ${e}`, points: l.points }))];
    let joins = 0;
    for (const { name: n, points } of lines) {
      const keys = (points.length / 3 - 1) / S;
      for (let k = 1; k < keys; k++) {
        const { before, after } = sidedDerivatives(points, k, S);
        const d = norm(after!);
        expect(d, `${n} key ${k} has a tangent`).toBeGreaterThan(1e-6);
        expect(norm(sub(before!, after!)) / d, `${n} key ${k}`).toBeLessThanOrEqual(1e-9);
        joins++;
      }
    }
    expect(joins).toBeGreaterThan(spec.ends * spec.picks);
  });

  it('lies level on the thread it crosses: wefts along x at their crossings, warps along y at every pick', () => {
    trajectories.forEach((t, w) => {
      t.keys.forEach((k, i) => {
        if (k.kind !== 'crossing') return;
        const { before, after } = sidedDerivatives(weft[w].points, i, S);
        const d = (after ?? before)!;
        expect(Math.sign(d[0]), `weft ${w} key ${i} travels its way`).toBe(k.dir);
        expect(Math.hypot(d[1], d[2]) / norm(d), `weft ${w} key ${i}`).toBeLessThanOrEqual(1e-9);
      });
    });
    warp.forEach((l, e) => {
      for (let p = 0; p < spec.picks; p++) {
        const { before, after } = sidedDerivatives(l.points, p, S);
        const d = (after ?? before)!;
        expect(d[1]).toBeGreaterThan(0);
        expect(Math.hypot(d[0], d[2]) / norm(d), `warp ${e} pick ${p}`).toBeLessThanOrEqual(1e-9);
      }
    });
  });

  it('the warps bend: every end rises and falls over the picks it crosses', () => {
    warp.forEach((l, e) => {
      const zs = Array.from({ length: spec.picks }, (_, p) => l.points[3 * p * S + 2]);
      const R = yarnRadius(spec.warp.yarns[e % spec.warp.yarns.length]) + Math.min(...spec.yarns.map((y) => y.coreDiameter / 2));
      expect(Math.max(...zs) - Math.min(...zs), `end ${e}`).toBeGreaterThan(0.2 * R);
      // and not in x: an end stays on its own line
      for (let i = 0; i < l.points.length / 3; i++) expect(l.points[3 * i]).toBeCloseTo(e * spec.warp.spacing, 12);
    });
  });

  it('sweeps orthonormal frames square to the path (tube rings of radius r, normals outward)', () => {
    const P = RADIAL + 1;
    let rings = 0;
    for (const y of fabric.yarns) {
      const r = y.radius;
      for (const piece of y.pieces) {
        const c = piece.centerline;
        const n = piece.sampleCount;
        for (let j = 0; j < n; j++) {
          // the tangent from the cubic of the segment the sample lies in (pieces start at key points)
          const seg = Math.min(Math.floor(j / S), Math.floor((n - 1) / S) - 1);
          const d = cubicDerivative(c, seg * S + (j - seg * S > 3 ? 1 : 0), j, S);
          const t = d.map((v) => v / norm(d));
          const centre = at(c, j);
          const base = piece.firstVertex + j * P;
          const vert = (k: number): number[] => sub(Array.from(y.mesh.positions.subarray(3 * (base + k), 3 * (base + k) + 3)), centre);
          const e1 = vert(0).map((v) => v / r);
          const e2 = vert(2).map((v) => v / r); // a quarter turn on (8 segments)
          const where = `${y.role} ${y.yarn.id} sample ${piece.firstSample + j}`;
          expect(Math.abs(norm(e1) - 1), where).toBeLessThanOrEqual(1e-4);
          expect(Math.abs(norm(e2) - 1), where).toBeLessThanOrEqual(1e-4);
          expect(Math.abs(dot(e1, e2)), where).toBeLessThanOrEqual(1e-4);
          expect(Math.abs(dot(e1, t)), where).toBeLessThanOrEqual(1e-4);
          expect(Math.abs(dot(e2, t)), where).toBeLessThanOrEqual(1e-4);
          for (let k = 0; k < P; k++) {
            const v = vert(k);
            const normal = Array.from(y.mesh.normals.subarray(3 * (base + k), 3 * (base + k) + 3));
            expect(norm(sub(normal, v.map((x) => x / r))), `${where} vertex ${k}`).toBeLessThanOrEqual(1e-4);
          }
          rings++;
        }
      }
    }
    expect(rings).toBeGreaterThan(0);
  });

  it('releases', () => {
    releaseFabric(fabric);
  });
});

describe('two weft yarns of different diameters', () => {
  it('each weft touches the warp at its crossings (centres r_warp + r_weft apart), the thin one too', () => {
    const doc = {
      ...presetsDoc('plain', 6, 6, 0.6, 1.0),
      yarns: [{ id: 'a', model: 'tube', coreDiameter: 0.6 }, { id: 'b', model: 'tube', coreDiameter: 1.0 }, { id: 'c', model: 'tube', coreDiameter: 0.4 }],
      weft: { yarns: ['b', 'c'], selvedge: 'cut' },
    };
    const spec = parseSpec({ ...doc, mesh, replicate: 'never' }, REGISTERED_APPEARANCES) as WovenSpec;
    const f = buildFabric(spec);
    const S = samplesPerCrossing(spec);
    const cells = wovenPlan(spec).cells;
    const gaps: string[] = [];
    for (let p = 0; p < spec.picks; p++) {
      // cut: pick p is weft row p, from end 0 rightward; the warps follow the picks
      const wl = lineOf(f, 'weft', p);
      for (let e = 0; e < spec.ends; e++) {
        const z = cells.interlacement[p * spec.ends + e];
        const el = lineOf(f, 'warp', spec.picks + e);
        const gap = (wl.points[3 * e * S + 2] - el.points[3 * p * S + 2]) * z;
        const touching = wl.radius + el.radius;
        if (Math.abs(gap - touching) > 1e-9) gaps.push(`pick ${p} (${spec.weft.yarns[p % 2]}) end ${e}: ${gap.toFixed(3)} mm, touching ${touching.toFixed(3)}`);
      }
    }
    releaseFabric(f);
    expect(gaps.slice(0, 3), `${gaps.length} of ${spec.ends * spec.picks} crossings`).toEqual([]);
  });
});

describe('the smallest cloths build', () => {
  // a warp over a single pick, or a cut weft across a single end, is a line of one key point: still a yarn
  it.each([
    ['one pick', presetsDoc('plain', 5, 1, 0.5, 0.5)],
    ['one end, two weft yarns cut at the selvedges', { ...presetsDoc('plain', 1, 4, 0.5, 0.5), weft: { yarns: ['a', 'b'], selvedge: 'cut' } }],
  ])('%s', (_name, doc) => {
    const spec = parseSpec(doc, REGISTERED_APPEARANCES) as WovenSpec;
    const f = buildFabric(spec);
    const roles = f.yarns.flatMap((y) => y.pieces.map(() => y.role));
    releaseFabric(f);
    expect(roles.filter((r) => r === 'warp').length).toBeGreaterThanOrEqual(spec.ends);
    expect(roles.filter((r) => r === 'weft').length).toBeGreaterThan(0);
  });
});
