import { Document, WebIO, type Material } from '@gltf-transform/core';
import { srgbToLinear } from '../math/srgb';
import type { BuiltFabric, BuiltYarn } from './built-fabric';
import { tintedHex } from './centerline-dump';
import { SPEC_LIMITS } from './spec-limits';

/** A fabric too large to export; the CLI prints it as one `error:` line (exit 2). */
export class ExportLimitError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'ExportLimitError';
  }
}

/**
 * Binary glTF 2.0 of a built fabric: one mesh per built yarn (POSITION, NORMAL, TEXCOORD_0,
 * uint32 indices), one material per spec yarn (named by its id), and one node per drawn copy:
 * a replicated mesh is stored once and shared by one node per instance, which every glTF
 * viewer supports (EXT_mesh_gpu_instancing is optional in many). glTF is in metres: positions
 * stay in mm and the single root node scales the scene by 0.001.
 * Refused past SPEC_LIMITS.maxVertices vertices once instances are expanded, as viewers expand them.
 */
export async function glbBytes(fabric: BuiltFabric, meanColorOf: (appearanceId: string) => [number, number, number]): Promise<Uint8Array> {
  const limit = SPEC_LIMITS.maxVertices;
  if (fabric.stats.vertices > limit) {
    throw new ExportLimitError(`the fabric has ${fabric.stats.vertices.toLocaleString('en-US')} vertices once its instances are expanded, over the ${limit.toLocaleString('en-US')} a GLB export writes; lower wales or courses.`);
  }
  const doc = new Document();
  doc.getRoot().getAsset().generator = 'Yarnlab';
  const buffer = doc.createBuffer();
  const { spec } = fabric;
  const root = doc.createNode(`${spec.kind} ${spec.wales}x${spec.courses}`).setScale([0.001, 0.001, 0.001]); // mm → m
  doc.createScene('fabric').addChild(root);
  doc.getRoot().setDefaultScene(doc.getRoot().listScenes()[0]);
  const materials = new Map<string, Material>();
  const materialOf = (y: BuiltYarn): Material => {
    let m = materials.get(y.yarn.id);
    if (m === undefined) {
      const hex = tintedHex(meanColorOf(y.yarn.appearance), y.yarn.color);
      m = doc.createMaterial(y.yarn.id)
        .setBaseColorFactor([...[1, 3, 5].map((i) => srgbToLinear(parseInt(hex.slice(i, i + 2), 16) / 255)), 1] as [number, number, number, number])
        .setMetallicFactor(0)
        .setRoughnessFactor(0.8)
        // open sections (ribbons) are seen from both sides, as in render/yarn-material.ts
        .setDoubleSided(y.yarn.model !== 'tube' && y.yarn.model !== 'plied');
      materials.set(y.yarn.id, m);
    }
    return m;
  };
  fabric.yarns.forEach((y, k) => {
    if (y.mesh.positions.length === 0) return; // glTF accessors may not be empty
    const accessor = (type: 'VEC2' | 'VEC3' | 'SCALAR', array: Float32Array | Uint32Array) => doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
    const primitive = doc.createPrimitive()
      .setAttribute('POSITION', accessor('VEC3', y.mesh.positions))
      .setAttribute('NORMAL', accessor('VEC3', y.mesh.normals))
      // uv as the renderer uses them: its DataTextures are not flipped, so v = 0 is the image's first row, as in glTF
      .setAttribute('TEXCOORD_0', accessor('VEC2', y.mesh.uvs))
      .setIndices(accessor('SCALAR', y.mesh.indices))
      .setMaterial(materialOf(y));
    const mesh = doc.createMesh(`${y.yarn.id}#${k}`).addPrimitive(primitive);
    const extras = { role: y.role, yarn: y.yarn.id, model: y.yarn.model, coreDiameter: y.yarn.coreDiameter };
    const count = y.instances?.count ?? 1;
    for (let i = 0; i < count; i++) {
      const node = doc.createNode(count > 1 ? `${y.yarn.id}#${k}.${i}` : `${y.yarn.id}#${k}`).setMesh(mesh).setExtras({ ...extras });
      // double-precision offsets (the Float32 ones are for the GPU)
      if (y.instances) node.setTranslation([y.instances.offsetsMm[3 * i], y.instances.offsetsMm[3 * i + 1], y.instances.offsetsMm[3 * i + 2]]);
      root.addChild(node);
    }
  });
  return new WebIO().writeBinary(doc); // WebIO: no file system needed, so fabric/ stays platform-neutral
}
