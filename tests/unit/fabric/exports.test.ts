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
import { ExportLimitError, GLB_ALPHA_CUTOFF, glbBytes } from '../../../src/fabric/glb-export';
import { encodePng } from '../../../src/cli/png-encode';
import { EXTMeshGPUInstancing, type InstancedMesh } from '@gltf-transform/extensions';
import { PNG } from 'pngjs';
import { parseSpec } from '../../../src/fabric/spec';
import { appearanceById, REGISTERED_APPEARANCES } from '../../../src/image/appearance-registry';
import { yarnlabProcess } from '../cli/run-yarnlab';

/** GLB and centerline-CSV exports (src/fabric/glb-export.ts, centerline-csv.ts) and `build --out`. */
const meanColorOf = (id: string) => appearanceById(id).meanColor;
/** As the CLI writes it (pngjs), one node per copy: every copy is a node the checks below can see. */
const NODES = { appearanceOf: appearanceById, encodePng, instancing: 'nodes' } as const;
const GPU = { appearanceOf: appearanceById, encodePng } as const;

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
    const bytes = await glbBytes(fabric, NODES);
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
    expect(b.getDoubleSided()).toBe(true); // open ribbon section
    expect(b.getAlphaMode()).toBe('MASK');
    expect(b.getAlphaCutoff()).toBe(GLB_ALPHA_CUTOFF);
    const prim = doc.getRoot().listMeshes()[0].listPrimitives()[0];
    expect(prim.listSemantics().sort()).toEqual(['NORMAL', 'POSITION', 'TEXCOORD_0']);
    expect(prim.getIndices()!.getArray()).toBeInstanceOf(Uint32Array);
    const extras = doc.getRoot().listNodes().filter((n) => n.getMesh()).map((n) => n.getExtras());
    expect(extras).toContainEqual({ role: 'course', yarn: 'b', model: 'grooved-ribbon', coreDiameter: 0.8 });
    expect(doc.getRoot().listScenes()[0].listChildren()[0].getScale()).toEqual([0.001, 0.001, 0.001]);
  });
});

describe('GLB export', () => {
  const readGlb = (bytes: Uint8Array) => new NodeIO().registerExtensions([EXTMeshGPUInstancing]).readBinary(bytes);

  it('shares one stored mesh among the nodes of its instances', async () => {
    const fabric = FABRICS[1][1];
    expect(fabric.stats.replicated).toBe(true);
    const doc = await readGlb(await glbBytes(fabric, NODES));
    expect(doc.getRoot().listMeshes()).toHaveLength(fabric.yarns.filter((y) => y.mesh.positions.length > 0).length);
    expect(doc.getRoot().listNodes().length - 1).toBeGreaterThan(doc.getRoot().listMeshes().length);
  });

  it('a replicated fabric: each tile mesh once, its copies EXT_mesh_gpu_instancing translations (double-checked against the build)', async () => {
    const fabric = FABRICS[1][1];
    const [gpu, nodes] = [await glbBytes(fabric, GPU), await glbBytes(fabric, NODES)];
    const doc = await readGlb(gpu);
    expect(doc.getRoot().listExtensionsUsed().map((e) => e.extensionName)).toEqual(['EXT_mesh_gpu_instancing']);
    const meshNodes = doc.getRoot().listNodes().filter((n) => n.getMesh());
    expect(meshNodes).toHaveLength(fabric.yarns.filter((y) => y.mesh.positions.length > 0).length);
    let drawn = 0;
    for (const node of meshNodes) {
      const k = Number(node.getName().split('#')[1]);
      const y = fabric.yarns[k];
      const vertices = node.getMesh()!.listPrimitives()[0].getAttribute('POSITION')!.getCount();
      const batch = node.getExtension<InstancedMesh>('EXT_mesh_gpu_instancing');
      const count = y.instances?.count ?? 1;
      if (count > 1) {
        const t = batch!.getAttribute('TRANSLATION')!.getArray()!;
        expect(t.length).toBe(3 * count);
        for (let i = 0; i < 3 * count; i++) expect(t[i]).toBeCloseTo(y.instances!.offsetsMm[i], 3);
      } else expect(batch).toBeNull();
      drawn += vertices * count;
    }
    expect(drawn).toBe(fabric.stats.vertices);
    expect(gpu.byteLength).toBeLessThan(nodes.byteLength);
  });

  it('embeds the appearance maps as PNG textures: base colour with the opacity as alpha, normal, occlusion-roughness-metalness', async () => {
    const fabric = FABRICS[0][1];
    const doc = await readGlb(await glbBytes(fabric, GPU));
    const b = doc.getRoot().listMaterials().find((m) => m.getName() === 'b')!;
    const maps = appearanceById('builtin:red').maps;
    const decode = (t: ReturnType<typeof b.getBaseColorTexture>) => PNG.sync.read(Buffer.from(t!.getImage()!));
    const color = decode(b.getBaseColorTexture());
    expect([color.width, color.height]).toEqual([maps.albedo.width, maps.albedo.height]);
    const i = 4 * (maps.albedo.width * Math.floor(maps.albedo.height / 2) + 3);
    expect([...color.data.subarray(i, i + 4)]).toEqual([maps.albedo.data[i], maps.albedo.data[i + 1], maps.albedo.data[i + 2], maps.opacity.data[i]]);
    const orm = decode(b.getOcclusionTexture());
    expect([...orm.data.subarray(i, i + 3)]).toEqual([maps.ao.data[i], maps.roughness.data[i + 1], maps.metalness.data[i + 2]]);
    expect(b.getMetallicRoughnessTexture()).toBe(b.getOcclusionTexture());
    expect(decode(b.getNormalTexture()).data.subarray(i, i + 3)).toEqual(Buffer.from(maps.normal.data.subarray(i, i + 3)));
    expect(b.getBaseColorTextureInfo()!.getWrapS()).toBe(10497); // REPEAT along the yarn
    expect(b.getBaseColorTextureInfo()!.getWrapT()).toBe(33071); // CLAMP_TO_EDGE across it
    // the yarn's colour tints the map, as in the renderer (#80c0ff, linear)
    expect(b.getBaseColorFactor().slice(0, 3).map((v) => Math.round(v * 1000) / 1000)).toEqual([0.216, 0.527, 1]);
    // textures are shared by the yarns of one appearance: a and b differ, so two sets of three
    expect(doc.getRoot().listTextures()).toHaveLength(6);
  });

  it.each([['plain', 0], ['replicated', 1]] as const)('%s: loads back in three\'s GLTFLoader with the same vertices and materials', async (_name, which) => {
    const { GLTFLoader } = await import('three/examples/jsm/loaders/GLTFLoader.js');
    const { Box3, InstancedMesh: ThreeInstancedMesh, Mesh, Texture } = await import('three');
    const fabric = FABRICS[which][1];
    const bytes = await glbBytes(fabric, GPU);
    const loader = new GLTFLoader();
    // Node has no image decoder: textures load as placeholders (their bytes are checked above)
    loader.register(() => ({ name: 'placeholder-textures', loadTexture: () => Promise.resolve(new Texture()) }) as never);
    const gltf = await loader.parseAsync(bytes.slice().buffer, '');
    let vertices = 0;
    const materials = new Set<string>();
    gltf.scene.updateMatrixWorld(true);
    gltf.scene.traverse((o) => {
      if (!(o instanceof Mesh)) return;
      vertices += o.geometry.getAttribute('position').count * (o instanceof ThreeInstancedMesh ? o.count : 1);
      const m = o.material as { name: string; map: unknown; normalMap: unknown; alphaTest: number };
      materials.add(m.name);
      expect(m.map).toBeInstanceOf(Texture);
      expect(m.normalMap).toBeInstanceOf(Texture);
      expect(m.alphaTest).toBe(GLB_ALPHA_CUTOFF);
    });
    expect(vertices).toBe(fabric.stats.vertices);
    expect([...materials].sort()).toEqual(['a', 'b']);
    if (which === 0) {
      const box = new Box3().setFromObject(gltf.scene);
      expect(box.min.x).toBeCloseTo(fabric.bounds.min[0] * 0.001, 6);
      expect(box.max.y).toBeCloseTo(fabric.bounds.max[1] * 0.001, 6);
    }
  });

  it('without a PNG encoder (flat colours) and refusing past SPEC_LIMITS.maxVertices stored vertices', async () => {
    const fabric = FABRICS[0][1];
    const flat = await readGlb(await glbBytes(fabric, { appearanceOf: appearanceById }));
    expect(flat.getRoot().listTextures()).toHaveLength(0);
    expect(flat.getRoot().listMaterials()[0].getMetallicFactor()).toBe(0);
    const huge = { ...fabric, stats: { ...fabric.stats, vertices: 20_000_001, storedVertices: 20_000_001 } };
    await expect(glbBytes(huge, GPU)).rejects.toThrow(ExportLimitError);
    // with GPU instancing only the stored vertices count
    const wide = { ...fabric, stats: { ...fabric.stats, vertices: 20_000_001 } };
    await expect(glbBytes(wide, GPU)).resolves.toBeInstanceOf(Uint8Array);
    await expect(glbBytes(wide, NODES)).rejects.toThrow(ExportLimitError);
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
