import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { NodeIO, type Document } from '@gltf-transform/core';
import { describe, expect, it } from 'vitest';
import { buildFabric } from '../../../src/image/registered-build';
import type { BuiltFabric } from '../../../src/fabric/built-fabric';
import { TURN_SAMPLES } from '../../../src/fabric/weft-knit/knit-strands';
import { dumpCenterlines } from '../../../src/fabric/centerline-dump';
import { CENTERLINE_CSV_HEADER, centerlineCsvChunks } from '../../../src/fabric/centerline-csv';
import { ExportLimitError, glbBytes } from '../../../src/fabric/glb-export';
import { parseSpec } from '../../../src/fabric/spec';
import { appearanceById, REGISTERED_APPEARANCES } from '../../../src/image/appearance-registry';
import { yarnlabProcess } from '../cli/run-yarnlab';

/** GLB and centerline-CSV exports (src/fabric/glb-export.ts, centerline-csv.ts) and `build --out`. */
const meanColorOf = (id: string) => appearanceById(id).meanColor;

function specOf(size: number, replicate: 'never' | 'always') {
  return parseSpec({
    version: 1,
    kind: 'weft-knit',
    wales: size,
    courses: size,
    yarns: [
      { id: 'a', model: 'tube', coreDiameter: 1 },
      { id: 'b', model: 'grooved-ribbon', coreDiameter: 0.8, appearance: 'builtin:red', color: '#80c0ff' },
    ],
    stripes: ['a', 'a', 'b'],
    mesh: { samplesPerLoop: 12, radialSegments: 6 },
    replicate,
  }, REGISTERED_APPEARANCES);
}

const FABRICS: Array<[string, BuiltFabric]> = [
  ['plain 6 × 5', buildFabric(specOf(6, 'never'))],
  ['replicated 40 × 40', buildFabric(specOf(40, 'always'))],
];

/** Every mesh node's world-space vertex count and bounds (nodes carry translation only; the root scales). */
function expand(doc: Document): { vertices: number; min: number[]; max: number[]; nodes: number } {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  let vertices = 0;
  let nodes = 0;
  for (const node of doc.getRoot().listNodes()) {
    const mesh = node.getMesh();
    if (!mesh) continue;
    nodes++;
    const m = node.getWorldMatrix();
    for (const prim of mesh.listPrimitives()) {
      const pos = prim.getAttribute('POSITION')!;
      vertices += pos.getCount();
      const lo = pos.getMin([]);
      const hi = pos.getMax([]);
      for (let a = 0; a < 3; a++) {
        // world = scale·p + translation (no rotation): m[0], m[5], m[10] are the scales
        const s = m[5 * a];
        min[a] = Math.min(min[a], s * lo[a] + m[12 + a]);
        max[a] = Math.max(max[a], s * hi[a] + m[12 + a]);
      }
    }
  }
  return { vertices, min, max, nodes };
}

describe.each(FABRICS)('GLB export: %s', (_name, fabric) => {
  it('reads back with the fabric\'s vertices, bounds in metres, materials and extras', async () => {
    const bytes = await glbBytes(fabric, meanColorOf);
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    expect(new TextDecoder().decode(bytes.subarray(0, 4))).toBe('glTF');
    expect(view.getUint32(4, true)).toBe(2);
    expect(view.getUint32(8, true)).toBe(bytes.byteLength);

    const doc = await new NodeIO().readBinary(bytes);
    const got = expand(doc);
    expect(got.vertices).toBe(fabric.stats.vertices);
    expect(got.nodes).toBe(fabric.yarns.reduce((n, y) => n + (y.instances?.count ?? 1), 0));
    for (let a = 0; a < 3; a++) {
      expect(Math.abs(got.min[a] - fabric.bounds.min[a] * 0.001)).toBeLessThan(1e-4 * 0.001);
      expect(Math.abs(got.max[a] - fabric.bounds.max[a] * 0.001)).toBeLessThan(1e-4 * 0.001);
    }
    const materials = doc.getRoot().listMaterials();
    expect(materials.map((m) => m.getName()).sort()).toEqual(['a', 'b']);
    const b = materials.find((m) => m.getName() === 'b')!;
    expect(b.getMetallicFactor()).toBe(0);
    expect(b.getDoubleSided()).toBe(true); // open ribbon section
    const prim = doc.getRoot().listMeshes()[0].listPrimitives()[0];
    expect(prim.listSemantics().sort()).toEqual(['NORMAL', 'POSITION', 'TEXCOORD_0']);
    expect(prim.getIndices()!.getArray()).toBeInstanceOf(Uint32Array);
    const extras = doc.getRoot().listNodes().filter((n) => n.getMesh()).map((n) => n.getExtras());
    expect(extras).toContainEqual({ role: 'course', yarn: 'b', model: 'grooved-ribbon', coreDiameter: 0.8 });
    expect(doc.getRoot().listScenes()[0].listChildren()[0].getScale()).toEqual([0.001, 0.001, 0.001]);
  });
});

describe('GLB export', () => {
  it('shares one stored mesh among the nodes of its instances', async () => {
    const fabric = FABRICS[1][1];
    expect(fabric.stats.replicated).toBe(true);
    const doc = await new NodeIO().readBinary(await glbBytes(fabric, meanColorOf));
    expect(doc.getRoot().listMeshes()).toHaveLength(fabric.yarns.filter((y) => y.mesh.positions.length > 0).length);
    expect(doc.getRoot().listNodes().length - 1).toBeGreaterThan(doc.getRoot().listMeshes().length);
  });

  it('loads with three\'s GLTFLoader in Node', async () => {
    const { GLTFLoader } = await import('three/examples/jsm/loaders/GLTFLoader.js');
    const { Box3, Mesh } = await import('three');
    const fabric = FABRICS[0][1];
    const bytes = await glbBytes(fabric, meanColorOf);
    const gltf = await new GLTFLoader().parseAsync(bytes.slice().buffer, '');
    let meshes = 0;
    gltf.scene.traverse((o) => void (o instanceof Mesh && meshes++));
    expect(meshes).toBe(fabric.yarns.length);
    const box = new Box3().setFromObject(gltf.scene);
    expect(box.min.x).toBeCloseTo(fabric.bounds.min[0] * 0.001, 6);
    expect(box.max.y).toBeCloseTo(fabric.bounds.max[1] * 0.001, 6);
  });

  it('refuses past SPEC_LIMITS.maxVertices expanded vertices', async () => {
    const fabric = FABRICS[0][1];
    const huge = { ...fabric, stats: { ...fabric.stats, vertices: 20_000_001 } };
    await expect(glbBytes(huge, meanColorOf)).rejects.toThrow(ExportLimitError);
  });
});

describe.each(FABRICS)('centerline CSV: %s', (_name, fabric) => {
  it('has a row per dump point, the dump\'s points and the core radius', () => {
    const chunks = [...centerlineCsvChunks(fabric, meanColorOf, 4096)];
    expect(chunks.length).toBeGreaterThan(1); // streamed, not one string
    const lines = chunks.join('').split('\n');
    expect(lines.pop()).toBe('');
    expect(lines[0]).toBe(CENTERLINE_CSV_HEADER);
    expect(lines[0]).toBe('yarn,id,role,color,point,x,y,z,radius');
    const dump = dumpCenterlines(fabric, meanColorOf).yarns;
    const rows = lines.slice(1).map((l) => l.split(','));
    expect(rows).toHaveLength(dump.reduce((n, y) => n + y.points.length, 0));
    expect(rows[0].slice(5, 8).map(Number)).toEqual(dump[0].points[0]);
    expect(rows[0].slice(0, 5)).toEqual(['0', dump[0].id, dump[0].role, dump[0].color, '0']);
    const last = rows[rows.length - 1];
    expect(last.slice(5, 8).map(Number)).toEqual(dump[dump.length - 1].points.at(-1));
    const core = new Map(fabric.spec.yarns.map((y) => [y.id, y.coreDiameter / 2]));
    for (const r of rows) expect(Number(r[8])).toBe(core.get(r[1]));
  });
});

describe('yarnlab build --out', () => {
  const dir = mkdtempSync(join(tmpdir(), 'yarnlab-exports-'));
  const spec = join(dir, 'spec.json');
  writeFileSync(spec, JSON.stringify({ version: 1, kind: 'weft-knit', wales: 4, courses: 3, yarns: [{ id: 'a', model: 'tube', coreDiameter: 1 }], mesh: { samplesPerLoop: 12, radialSegments: 6 } }));

  it.concurrent('writes a GLB', async () => {
    const out = join(dir, 'x.glb');
    const r = await yarnlabProcess(['build', spec, '--out', out]);
    expect(r.code).toBe(0);
    const doc = await new NodeIO().readBinary(readFileSync(out));
    expect(doc.getRoot().listMaterials().map((m) => m.getName())).toEqual(['a']);
  });

  it.concurrent('writes a centerline CSV', async () => {
    const out = join(dir, 'x.csv');
    const r = await yarnlabProcess(['build', spec, '--out', out]);
    expect(r.code).toBe(0);
    const lines = readFileSync(out, 'utf8').trimEnd().split('\n');
    expect(lines[0]).toBe(CENTERLINE_CSV_HEADER);
    // one yarn: 3 courses of 4 loops and the 2 selvedge turns between them (their ends shared)
    expect(lines).toHaveLength(1 + 3 * (4 * 12 + 1) + 2 * (TURN_SAMPLES - 2));
  });

  it.concurrent('refuses an unknown extension with one error line, exit 2', async () => {
    const r = await yarnlabProcess(['build', spec, '--out', join(dir, 'x.stl')]);
    expect(r.code).toBe(2);
    expect(r.stderr).toMatch(/^error: --out .*x\.stl: unknown file type; use \.obj .*\.glb .*\.csv .*\n$/);
    expect(r.stderr.split('\n')).toHaveLength(2);
    expect(r.stdout).toBe('');
  });
});
