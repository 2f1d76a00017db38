/**
 * The GPU sweep's data (issue 14 item 2): a build with `sweep: "gpu"` uploads samples, frames and
 * the section instead of the mesh; the vertex stream the shader makes from them (gpuSweepVertex
 * mirrors sweep-shader.ts step for step) is the CPU mesh's triangles, corner for corner, for
 * every yarn model and family, and the strand ends draw nothing. Bounds and stats agree, and the
 * upload is a small share of the mesh's bytes.
 */
import { describe, expect, it } from 'vitest';
import { MODEL_YARNS as yarns } from './model-yarns';
import { buildFabric, releaseFabric } from '../../../src/image/registered-build';
import { parseSpec } from '../../../src/fabric/spec';
import { REGISTERED_APPEARANCES } from '../../../src/image/appearance-registry';
import { WARP_KNIT_PRESETS } from '../../../src/fabric/warp-knit/presets';
import { gpuQuadCount, gpuSweepVertex } from '../../../src/yarn/gpu-sweep';
import type { BuiltYarn } from '../../../src/fabric/built-fabric';

const mesh = { samplesPerLoop: 12, radialSegments: 6 };
const CASES: Array<[string, Record<string, unknown>]> = [
  ...yarns.map((y): [string, Record<string, unknown>] => [`jersey, ${y.model}`, { version: 1, kind: 'weft-knit', wales: 8, courses: 6, yarns: [y], mesh, replicate: 'never' }]),
  ['cable-6 in stripes, selvedge turns', { version: 1, kind: 'weft-knit', wales: 12, courses: 10, yarns: yarns.slice(0, 2), chart: { preset: 'cable-6' }, stripes: ['a', 'b'], mesh }],
  ['replicated seed', { version: 1, kind: 'weft-knit', wales: 30, courses: 30, yarns: [yarns[1]], chart: { preset: 'seed' }, mesh, replicate: 'always' }],
  ['warp-knit powernet', { version: 1, kind: 'warp-knit', wales: 8, courses: 8, yarns, bars: WARP_KNIT_PRESETS.powernet.bars.map((b, i) => ({ ...b, yarn: yarns[i % 4].id, twist: i === 1 ? 1.5 : 0 })), mesh }],
  ['woven twill, weft turning', { version: 1, kind: 'woven', ends: 10, picks: 10, yarns, weave: 'twill 2/2', warp: { yarns: ['a', 'd'] }, weft: { yarns: ['b', 'c'], selvedge: 'turn' }, mesh }],
];

/** Each corner of the GPU stream against the CPU triangle it stands for: the worst relative errors of position, normal and u, corners off in v or liveness, triangles drawn. */
function compareStream(cpu: BuiltYarn, gpu: BuiltYarn): { position: number; normal: number; u: number; off: number; drawn: number } {
  const g = gpu.gpu!;
  const P = g.pointCount;
  const { positions, normals, uvs, indices } = cpu.mesh;
  const out = new Float64Array(8);
  const r = { position: 0, normal: 0, u: 0, off: 0, drawn: 0 };
  let t = 0; // the CPU triangle: a quad's two follow each other in the index buffer
  for (let quad = 0; quad < gpuQuadCount(g.sampleCount, P); quad++) {
    const live = gpuSweepVertex(g, 6 * quad, out);
    for (let c = 1; c < 6; c++) if (gpuSweepVertex(g, 6 * quad + c, out) !== live) r.off++;
    if (!live) continue;
    for (let c = 0; c < 6; c++) {
      gpuSweepVertex(g, 6 * quad + c, out);
      const v = indices[3 * t + c];
      for (let a = 0; a < 3; a++) {
        r.position = Math.max(r.position, Math.abs(out[a] - positions[3 * v + a]) / Math.max(1, Math.abs(positions[3 * v + a])));
        r.normal = Math.max(r.normal, Math.abs(out[3 + a] - normals[3 * v + a]));
      }
      r.u = Math.max(r.u, Math.abs(out[6] - uvs[2 * v]) / Math.max(1, Math.abs(uvs[2 * v])));
      if (Math.fround(out[7]) !== uvs[2 * v + 1]) r.off++;
    }
    t += 2;
    r.drawn += 2;
  }
  if (t !== indices.length / 3) r.off++;
  return r;
}

describe('the GPU sweep makes the CPU mesh', () => {
  it.each(CASES)('%s', (_name, doc) => {
    const spec = parseSpec(doc, REGISTERED_APPEARANCES);
    const cpu = buildFabric(spec, { sweep: 'cpu' });
    const gpu = buildFabric(spec, { sweep: 'gpu' });
    expect(gpu.yarns.length).toBe(cpu.yarns.length);
    expect(gpu.bounds).toEqual(cpu.bounds);
    for (const key of ['vertices', 'triangles', 'storedVertices', 'loops', 'controlPoints', 'instances'] as const) expect(gpu.stats[key], key).toBe(cpu.stats[key]);
    gpu.yarns.forEach((y, i) => {
      expect(y.mesh.positions.length).toBe(0);
      expect(y.meshBounds).toEqual(cpu.yarns[i].meshBounds);
      const r = compareStream(cpu.yarns[i], y);
      expect(r.position).toBeLessThan(1e-6); // float32 rounding of c + s·B + t·N, relative
      expect(r.normal).toBeLessThan(1e-6);
      expect(r.u).toBeLessThan(1e-6);
      expect(r.off).toBe(0);
      expect(r.drawn).toBe(cpu.yarns[i].mesh.indices.length / 3);
    });
    // what the GPU path uploads: 48 bytes a sample, against 32 a vertex of its ring and 24 a quad's indices
    expect(gpu.stats.geometryBytes).toBeLessThan(cpu.stats.geometryBytes);
    releaseFabric(cpu);
    releaseFabric(gpu);
  });

  it('a 100 × 100 tube jersey uploads a tenth of its mesh (issue 14: ≤ 12 MB)', () => {
    const spec = parseSpec({ version: 1, kind: 'weft-knit', wales: 100, courses: 100, yarns: [yarns[0]], mesh: { samplesPerLoop: 24, radialSegments: 8 }, replicate: 'never', edges: 'cut' }, REGISTERED_APPEARANCES);
    const gpu = buildFabric(spec, { sweep: 'gpu' });
    expect(gpu.stats.vertices).toBe(2_160_900);
    expect(gpu.stats.geometryBytes).toBeLessThanOrEqual(12e6);
    expect(gpu.stats.geometryBytes).toBeGreaterThan(11e6); // 48 B × 240,100 samples, and row padding
    releaseFabric(gpu);
  });

  it('the comparison can fail: a moved sample is seen', () => {
    const spec = parseSpec(CASES[0][1], REGISTERED_APPEARANCES);
    const cpu = buildFabric(spec, { sweep: 'cpu' });
    const gpu = buildFabric(spec, { sweep: 'gpu' });
    gpu.yarns[0].gpu!.samples[12 * 5] += 0.01;
    expect(compareStream(cpu.yarns[0], gpu.yarns[0]).position).toBeGreaterThan(1e-3);
    gpu.yarns[0].gpu!.samples[12 * 5 + 7] = 1; // a strand end where there is none
    expect(compareStream(cpu.yarns[0], gpu.yarns[0]).off).toBeGreaterThan(0);
  });
});
