import type { WeftKnitSpec } from '../../../src/fabric/spec-types';
import { describe, expect, it } from 'vitest';
import { buildFabric } from '../../../src/image/registered-build';
import { parseSpec } from '../../../src/fabric/spec';
import { FRAME_STRIDE } from '../../../src/loops/frames';
import { TURN_SAMPLES } from '../../../src/fabric/weft-knit/knit-strands';
import { REGISTERED_APPEARANCES } from '../../../src/image/appearance-registry';

function jersey(n: number, model = 'tube', extra: Record<string, unknown> = {}) {
  return parseSpec({ version: 1, kind: 'weft-knit', wales: n, courses: n, yarns: [{ id: 'a', model, coreDiameter: 1 }], mesh: { samplesPerLoop: 24, radialSegments: 8 }, seed: 1, ...extra }, REGISTERED_APPEARANCES);
}

describe('buildFabric (weft knit, loop by loop)', () => {
  it.each([
    [20, 3220],
    [50, 20050],
    [100, 80100],
  ])('a %i-square jersey has 8N² + N = %i control points (Table 1)', (n, expected) => {
    const stats = buildFabric(jersey(n, 'tube', { replicate: 'never' })).stats;
    expect(stats.controlPoints).toBe(expected);
    expect(stats.loops).toBe(n * n);
    // the courses, and the n − 1 selvedge turns joining them (TURN_SAMPLES each, no NURBS points)
    expect(stats.vertices).toBe(n * (24 * n + 1) * 9 + (n - 1) * TURN_SAMPLES * 9);
    expect(stats.triangles).toBe(n * 24 * n * 8 * 2 + (n - 1) * (TURN_SAMPLES - 1) * 8 * 2);
    expect(stats.yarns).toBe(1);
    expect(stats.replicated).toBe(false);
    // cut edges: the courses alone
    const cut = buildFabric(jersey(n, 'tube', { replicate: 'never', edges: 'cut' })).stats;
    expect(cut.controlPoints).toBe(expected);
    expect(cut.vertices).toBe(n * (24 * n + 1) * 9);
    expect(cut.triangles).toBe(n * 24 * n * 8 * 2);
    expect(cut.yarns).toBe(n);
  });

  it('produces meshes with indices in range, unit normals and finite uvs for every model', () => {
    for (const model of ['tube', 'ribbon', 'grooved-ribbon']) {
      const fabric = buildFabric(jersey(4, model));
      for (const y of fabric.yarns) {
        const { positions, normals, uvs, indices } = y.mesh;
        const nv = positions.length / 3;
        let maxIndex = 0;
        for (const i of indices) maxIndex = Math.max(maxIndex, i);
        expect(maxIndex).toBeLessThan(nv);
        for (let i = 0; i < nv; i++) {
          expect(Math.hypot(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2])).toBeCloseTo(1, 5);
        }
        expect(uvs.every(Number.isFinite)).toBe(true);
      }
    }
  });

  it('keeps the centerline through the sweep: tube vertices are exactly r from their sample', () => {
    const fabric = buildFabric(jersey(3));
    const y = fabric.yarns[0];
    const line = y.centerlines[0];
    const ring = 9;
    for (let s = 0; s < line.length / 3; s++) {
      for (let k = 0; k < ring; k++) {
        const v = (s * ring + k) * 3;
        const d = Math.hypot(y.mesh.positions[v] - line[3 * s], y.mesh.positions[v + 1] - line[3 * s + 1], y.mesh.positions[v + 2] - line[3 * s + 2]);
        expect(d).toBeCloseTo(0.5, 4);
      }
    }
  });

  it('stripes courses through the yarns in turn and sizes bounds to the fabric', () => {
    const spec = parseSpec({ version: 1, kind: 'weft-knit', wales: 5, courses: 7, yarns: [{ id: 'a' }, { id: 'b', model: 'tube' }] }, REGISTERED_APPEARANCES);
    const fabric = buildFabric(spec);
    // a knits courses 0, 2, 4, 6 and is carried up the side between them (3 carries), b 1, 3, 5
    expect(fabric.yarns.map((y) => [y.yarn.id, y.centerlines.length])).toEqual([
      ['a', 4 + 3],
      ['b', 3 + 2],
    ]);
    // one continuous yarn each
    expect(fabric.stats.yarns).toBe(2);
    expect(fabric.bounds.min[0]).toBeLessThan(0);
    expect(fabric.bounds.max[0]).toBeGreaterThan(5 * (spec as WeftKnitSpec).loop.width);
    expect(fabric.bounds.max[1]).toBeGreaterThan(6 * (spec as WeftKnitSpec).loop.height);
  });

  it('is deterministic', () => {
    const a = buildFabric(jersey(5, 'grooved-ribbon'));
    const b = buildFabric(jersey(5, 'grooved-ribbon'));
    expect(Buffer.from(a.yarns[0].mesh.positions.buffer).equals(Buffer.from(b.yarns[0].mesh.positions.buffer))).toBe(true);
  });

  it('exposes frames of 9 numbers per sample', () => {
    expect(FRAME_STRIDE).toBe(9);
  });
});
