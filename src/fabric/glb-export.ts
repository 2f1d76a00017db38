import { Document, TextureInfo, WebIO, type Material, type Texture } from '@gltf-transform/core';
import { EXTMeshGPUInstancing } from '@gltf-transform/extensions';
import { hexToLinear } from '../math/srgb';
import type { RgbaImage, YarnAppearance } from '../yarn/appearance';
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

export interface GlbOptions {
  /** the appearance a spec yarn names (its maps become the material's textures; its mean colour the flat fallback). */
  appearanceOf(id: string): YarnAppearance;
  /** PNG bytes of an image (pngjs in Node, a canvas in the browser, which answers later); without it the materials are flat colours. */
  encodePng?: (image: RgbaImage) => Uint8Array | Promise<Uint8Array>;
  /**
   * "gpu" (default): a replicated yarn is one node whose copies are EXT_mesh_gpu_instancing
   * translations (three.js, Blender and <model-viewer> draw them; the file stays small). "nodes":
   * one node per copy sharing the mesh, for viewers without the extension.
   */
  instancing?: 'gpu' | 'nodes';
}

/** Opacity below this is background in the exported material (alphaMode MASK: viewers have no hair shading). */
export const GLB_ALPHA_CUTOFF = 0.5;

/** The vertices a GLB export stores: each replicated mesh once with GPU instancing, every copy with nodes. */
export function glbVertices(fabric: BuiltFabric, instancing: 'gpu' | 'nodes' = 'gpu'): number {
  return instancing === 'gpu' ? fabric.stats.storedVertices : fabric.stats.vertices;
}

/**
 * Binary glTF 2.0 of a built fabric: one mesh per built yarn (POSITION, NORMAL, TEXCOORD_0,
 * uint32 indices), one PBR material per spec yarn (named by its id) with the appearance's maps
 * embedded as PNG (base colour with the opacity as alpha, alphaMode MASK; the tangent-space normal
 * map; occlusion, roughness and metalness packed in one texture as glTF reads them: R, G, B), the
 * yarn's colour as the base colour factor, as in render/yarn-material.ts. u repeats along the yarn,
 * v is clamped across it (render/textures.ts). A replicated mesh is stored once (see
 * GlbOptions.instancing). glTF is in metres: positions stay in mm and the root node scales by 0.001.
 * Refused past SPEC_LIMITS.maxVertices stored vertices (glbVertices).
 */
export async function glbBytes(fabric: BuiltFabric, options: GlbOptions): Promise<Uint8Array> {
  const instancing = options.instancing ?? 'gpu';
  const limit = SPEC_LIMITS.maxVertices;
  const stored = glbVertices(fabric, instancing);
  if (stored > limit) {
    const what = instancing === 'gpu' ? 'vertices' : 'vertices once its instances are expanded';
    throw new ExportLimitError(`the fabric has ${stored.toLocaleString('en-US')} ${what}, over the ${limit.toLocaleString('en-US')} a GLB export writes; lower wales or courses.`);
  }
  const doc = new Document();
  doc.getRoot().getAsset().generator = 'Yarnlab';
  const buffer = doc.createBuffer();
  const { spec } = fabric;
  const root = doc.createNode(`${spec.kind} ${spec.wales}x${spec.courses}`).setScale([0.001, 0.001, 0.001]); // mm → m
  doc.createScene('fabric').addChild(root);
  doc.getRoot().setDefaultScene(doc.getRoot().listScenes()[0]);
  const gpu = instancing === 'gpu' && fabric.yarns.some((y) => (y.instances?.count ?? 1) > 1) ? doc.createExtension(EXTMeshGPUInstancing) : null;
  const textures = new Map<string, { color: Texture; normal: Texture; orm: Texture }>();
  const encoding: Promise<void>[] = [];
  const texturesOf = (appearance: YarnAppearance, encode: (image: RgbaImage) => Uint8Array | Promise<Uint8Array>) => {
    let t = textures.get(appearance.id);
    if (t === undefined) {
      const m = appearance.maps;
      const png = (name: string, image: RgbaImage): Texture => {
        const texture = doc.createTexture(`${appearance.id}:${name}`).setMimeType('image/png');
        encoding.push(Promise.resolve(encode(image)).then((bytes) => void texture.setImage(bytes)));
        return texture;
      };
      t = {
        color: png('baseColor', packChannels(m.albedo, [[m.albedo, 0], [m.albedo, 1], [m.albedo, 2], [m.opacity, 0]])),
        normal: png('normal', m.normal),
        orm: png('occlusionRoughnessMetalness', packChannels(m.ao, [[m.ao, 0], [m.roughness, 1], [m.metalness, 2], null])),
      };
      textures.set(appearance.id, t);
    }
    return t;
  };
  const materials = new Map<string, Material>();
  const materialOf = (y: BuiltYarn): Material => {
    let m = materials.get(y.yarn.id);
    if (m === undefined) {
      const appearance = options.appearanceOf(y.yarn.appearance);
      // open sections (ribbons) are seen from both sides, as in render/yarn-material.ts
      m = doc.createMaterial(y.yarn.id).setMetallicFactor(1).setRoughnessFactor(1).setDoubleSided(y.yarn.model !== 'tube' && y.yarn.model !== 'plied');
      if (options.encodePng) {
        const t = texturesOf(appearance, options.encodePng);
        m.setBaseColorFactor([...hexToLinear(y.yarn.color), 1] as [number, number, number, number])
          .setBaseColorTexture(t.color)
          .setAlphaMode('MASK')
          .setAlphaCutoff(GLB_ALPHA_CUTOFF)
          .setNormalTexture(t.normal)
          .setOcclusionTexture(t.orm)
          .setMetallicRoughnessTexture(t.orm);
        for (const info of [m.getBaseColorTextureInfo(), m.getNormalTextureInfo(), m.getOcclusionTextureInfo(), m.getMetallicRoughnessTextureInfo()]) {
          info!.setWrapS(TextureInfo.WrapMode.REPEAT).setWrapT(TextureInfo.WrapMode.CLAMP_TO_EDGE).setMagFilter(TextureInfo.MagFilter.LINEAR).setMinFilter(TextureInfo.MinFilter.LINEAR_MIPMAP_LINEAR);
        }
      } else {
        const hex = tintedHex(appearance.meanColor, y.yarn.color);
        m.setBaseColorFactor([...hexToLinear(hex), 1] as [number, number, number, number]).setMetallicFactor(0).setRoughnessFactor(0.8);
      }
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
    if (gpu && y.instances && count > 1) {
      const translations = Float32Array.from(y.instances.offsetsMm.subarray(0, 3 * count));
      const batch = gpu.createInstancedMesh().setAttribute('TRANSLATION', accessor('VEC3', translations));
      root.addChild(doc.createNode(`${y.yarn.id}#${k}`).setMesh(mesh).setExtension('EXT_mesh_gpu_instancing', batch).setExtras({ ...extras, instances: count }));
      return;
    }
    for (let i = 0; i < count; i++) {
      const node = doc.createNode(count > 1 ? `${y.yarn.id}#${k}.${i}` : `${y.yarn.id}#${k}`).setMesh(mesh).setExtras({ ...extras });
      // double-precision offsets (the Float32 ones are for the GPU)
      if (y.instances) node.setTranslation([y.instances.offsetsMm[3 * i], y.instances.offsetsMm[3 * i + 1], y.instances.offsetsMm[3 * i + 2]]);
      root.addChild(node);
    }
  });
  await Promise.all(encoding);
  return new WebIO().registerExtensions([EXTMeshGPUInstancing]).writeBinary(doc); // WebIO: no file system needed, so fabric/ stays platform-neutral
}

/** One RGBA image of the size of `like` whose channel c is channel `from[c][1]` of image `from[c][0]` (null: 255). */
function packChannels(like: RgbaImage, from: ReadonlyArray<readonly [RgbaImage, number] | null>): RgbaImage {
  const { width, height } = like;
  const data = new Uint8ClampedArray(width * height * 4);
  for (let c = 0; c < 4; c++) {
    const src = from[c];
    if (src && (src[0].width !== width || src[0].height !== height)) throw new Error(`the yarn maps differ in size (${src[0].width} × ${src[0].height} and ${width} × ${height}).`);
    for (let i = 0; i < width * height; i++) data[4 * i + c] = src ? src[0].data[4 * i + src[1]] : 255;
  }
  return { width, height, data };
}
