/**
 * The three.js objects of one BuiltFabric: one mesh per built yarn, wrapping its MeshData
 * typed arrays in BufferAttributes without copying. Rebuilding replaces (and disposes) the
 * geometries; textures are cached per appearance id and materials per
 * (appearance, model, tint, lit/unlit), so dragging a slider only re-uploads vertex data.
 *
 * Minimal-period replication (Table 1 of the fuzzy-yarn paper): a built yarn with `instances`
 * holds one tile patch, drawn as an InstancedMesh — one draw call for every copy, each copy a
 * translation matrix. The materials are the ordinary ones: three.js compiles them with
 * USE_INSTANCING for an InstancedMesh, and every vertex shader we use (physical, basic, depth,
 * distance) applies `instanceMatrix` in its project_vertex / worldpos_vertex chunks, which our
 * onBeforeCompile patches leave alone (they edit fragment shaders only). The shadow pass draws
 * the same InstancedMesh with the custom depth material, so shadows are cast by every copy.
 */
import { Box3, BufferGeometry, Group, InstancedBufferAttribute, InstancedMesh, Mesh, Sphere, Vector3 } from 'three';
import type { Frustum } from 'three';
import { releaseFabric, yarnTriangleCount } from '../fabric/build';
import type { BuiltFabric, BuiltYarn, YarnInstances } from '../fabric/built-fabric';
import type { FuzzRendering } from '../fabric/spec-types';
import type { MeshData } from '../yarn/mesh-data';
import type { YarnAppearance } from '../yarn/appearance';
import { chunkGeometries } from './chunk-geometry';
import { geometryFromMesh, meshBox } from './mesh-geometry';
import { drawnTriangles, sweepTextureSize } from './swept-geometry';
import { SweptYarns } from './swept-yarns';
import { periodFrame, type ImpostorFrame } from './stand-in-frame';
import { TextureCache } from './textures';
import { YARN_MATERIAL_DEFAULTS, createYarnMaterial, disposeYarnMaterial } from './yarn-material';
import type { YarnMaterialSet } from './yarn-material';
import type { Material } from 'three';

export type AppearanceResolver = (id: string) => YarnAppearance;

/** scratch for cullInstances. */
const cullSphere = new Sphere();
const cullBox = new Box3();

/** materials kept beyond the ones in use, so toggling a preset back does not recompile. */
const MATERIAL_CACHE_LIMIT = 24;

/**
 * Column-major 4×4 translation matrices, one per instance (three.js `instanceMatrix` layout:
 * the translation sits in elements 12–14).
 */
export function instanceMatrices(instances: YarnInstances): Float32Array {
  const { count, offsets } = instances;
  const m = new Float32Array(count * 16);
  for (let i = 0; i < count; i++) {
    const o = 16 * i;
    m[o] = 1;
    m[o + 5] = 1;
    m[o + 10] = 1;
    m[o + 12] = offsets[3 * i];
    m[o + 13] = offsets[3 * i + 1];
    m[o + 14] = offsets[3 * i + 2];
    m[o + 15] = 1;
  }
  return m;
}

/** What the fabric holds for the GPU (uploaded on the first frame that draws it). */
export interface FabricGeometryInfo {
  /** plain meshes (one draw each). */
  meshes: number;
  /** instanced meshes (one instanced draw each). */
  instancedMeshes: number;
  /** soft fuzz: meshes of the blended fuzz pass (one more draw each, sharing the yarn's geometry and copies). */
  fuzzMeshes: number;
  /** copies drawn by the instanced meshes, all together. */
  instances: number;
  /** distinct BufferGeometries (a MeshData shared by several built yarns is uploaded once). */
  geometries: number;
  /** bytes of vertex attributes (position, normal, uv). */
  vertexBytes: number;
  /** bytes of index buffers. */
  indexBytes: number;
  /** bytes of the GPU sweep's textures (centerline samples, frames and sections; mesh.sweep "gpu"). */
  sweepBytes: number;
  /** bytes of instance matrices. */
  instanceBytes: number;
  /** all of the above. */
  bytes: number;
}

/** A drawn yarn: the built yarn it shows (for material swaps), its mesh and its fuzz-pass mesh. */
interface DrawnYarn {
  yarn: BuiltYarn;
  mesh: Mesh | InstancedMesh;
  /** soft fuzz: the same geometry (and instances) drawn again with the blended fuzz material. */
  fuzz: Mesh | InstancedMesh | null;
  /** a replicated patch: every copy's matrix (the instance buffer holds the ones in view, cullInstances). */
  copies?: Float32Array;
  /** the copies in the instance buffer now, by index (-1 past the count). */
  inView?: Int32Array;
}

/** How the yarns are drawn: Fig. 9a unlit or lit, and how the fuzz is drawn. */
export interface YarnLook {
  unlit: boolean;
  fuzz: FuzzRendering;
}

/** material keys start with the appearance id (ids never contain '|'). */
function appearanceOfKey(key: string): string {
  return key.slice(0, key.indexOf('|'));
}

export type { ImpostorFrame } from './stand-in-frame';

export class FabricScene {
  readonly group = new Group();
  private readonly textures = new TextureCache();
  private readonly materials = new Map<string, YarnMaterialSet>();
  private drawn: DrawnYarn[] = [];
  /** one geometry per distinct MeshData of the current fabric. */
  private geometries = new Map<MeshData, BufferGeometry>();
  /** the stand-in frame of the meshes drawn now (undefined: not worked out yet). */
  private frame: ImpostorFrame | null | undefined = undefined;
  /** pieces of big loop-by-loop geometries (chunkGeometries), sharing their vertex buffers. */
  private chunks: BufferGeometry[] = [];
  /** the GPU-swept yarns' textures, geometries and materials (mesh.sweep "gpu"). */
  private readonly swept = new SweptYarns();
  private look: YarnLook = { unlit: false, fuzz: 'soft' };
  private fabric: BuiltFabric | null = null;

  constructor(private readonly resolveAppearance: AppearanceResolver) {
    this.group.name = 'fabric';
  }

  get current(): BuiltFabric | null {
    return this.fabric;
  }

  /** The meshes on screen, in the order of the fabric's yarns (empty and zero-instance ones skipped). */
  get meshes(): readonly (Mesh | InstancedMesh)[] {
    return this.drawn.map((d) => d.mesh);
  }

  /** The fuzz-pass meshes (soft fuzz), in the same order; a yarn without a fuzz band has none. */
  get fuzzMeshes(): readonly (Mesh | InstancedMesh)[] {
    return this.drawn.flatMap((d) => (d.fuzz ? [d.fuzz] : []));
  }

  /** The GPU's largest texture side (renderer.capabilities.maxTextureSize): a GPU-swept yarn's samples must fit one texture. */
  maxTextureSize = Infinity;

  /** Replaces the meshes with those of `fabric`, drawn with `look`; throws one sentence, keeping the fabric on screen, when this GPU cannot hold it. */
  setFabric(fabric: BuiltFabric, look: YarnLook): void {
    for (const y of fabric.yarns) {
      if (!y.gpu) continue;
      const [w, h] = sweepTextureSize(y.gpu);
      if (w > this.maxTextureSize || h > this.maxTextureSize) throw new Error(`The yarn "${y.yarn.id}" needs a ${w} × ${h} texture of samples, over this GPU's limit of ${this.maxTextureSize}; lower wales, courses or samples per loop, or draw it as a CPU mesh ("mesh": { "sweep": "cpu" }).`);
    }
    const previous = this.fabric;
    this.clearMeshes();
    // The old geometry is disposed: its typed arrays go back to the pool for the next rebuild
    // (fresh memory is what makes a live slider rebuild slow, see typed-array-pool.ts).
    if (previous && previous !== fabric) releaseFabric(previous);
    this.fabric = fabric;
    this.look = { ...look };
    const box = new Box3(new Vector3(...fabric.bounds.min), new Vector3(...fabric.bounds.max));
    const sphere = box.getBoundingSphere(new Sphere());
    const used = new Set<string>();
    for (const y of fabric.yarns) {
      if (yarnTriangleCount(y) === 0) continue;
      if (y.instances && y.instances.count <= 0) continue;
      const { key, set } = this.materialsOf(y, look);
      used.add(key);
      let mesh: Mesh | InstancedMesh;
      let fuzz: Mesh | InstancedMesh | null = null;
      let copies: Float32Array | undefined;
      if (y.instances) {
        // a tile patch: its own bounds (raycasts test each copy against them); the copies
        // together span the fabric, and culling (camera and shadow frustum) uses that box.
        const geometry = y.gpu ? this.swept.geometries(y.gpu, meshBox(y), false)[0] : this.geometryFor(y.mesh, null);
        copies = instanceMatrices(y.instances);
        const matrices = new InstancedBufferAttribute(copies.slice(), 16);
        const instanced = (material: Material): InstancedMesh => {
          const im = new InstancedMesh(geometry, material, 0);
          im.instanceMatrix = matrices; // the fuzz pass shares the copies' matrices
          im.count = y.instances!.count;
          im.boundingBox = box.clone();
          im.boundingSphere = sphere.clone();
          return im;
        };
        mesh = instanced(set.material);
        if (set.fuzz) fuzz = instanced(set.fuzz);
      } else {
        const chunks = y.gpu ? this.swept.geometries(y.gpu, box, true) : chunkGeometries(this.geometryFor(y.mesh, box), y.mesh);
        const geometry = chunks[0];
        if (chunks.length > 1) {
          // a big loop-by-loop mesh in pieces along the yarn, so a close view culls what it does not see
          if (!y.gpu) this.chunks.push(...chunks);
          for (const [i, g] of chunks.entries()) this.addDrawn(y, new Mesh(g, set.material), set.fuzz ? new Mesh(g, set.fuzz) : null, set, `${i}`);
          continue;
        }
        mesh = new Mesh(geometry, set.material);
        if (set.fuzz) fuzz = new Mesh(geometry, set.fuzz);
      }
      this.addDrawn(y, mesh, fuzz, set, '', copies);
    }
    this.pruneMaterials(used);
  }

  private addDrawn(y: BuiltYarn, mesh: Mesh | InstancedMesh, fuzz: Mesh | InstancedMesh | null, set: YarnMaterialSet, part: string, copies?: Float32Array): void {
    mesh.name = `yarn:${y.yarn.id}${part ? `#${part}` : ''}`;
    mesh.customDepthMaterial = set.depth;
    mesh.customDistanceMaterial = set.distance;
    mesh.castShadow = true;
    mesh.receiveShadow = true;
    this.group.add(mesh);
    if (fuzz) {
      // The opaque pass casts the whole yarn's shadow (hashed fuzz included). A VSM map draws the
      // meshes that only receive shadows too (three.js), so the fuzz pass is drawn into it as
      // well: with the same hashed materials (the same texels again), not three's own depth
      // material, which would cut the fuzz at its alpha test and cast it near solid.
      fuzz.name = `${mesh.name}:fuzz`;
      fuzz.customDepthMaterial = set.depth;
      fuzz.customDistanceMaterial = set.distance;
      fuzz.castShadow = false;
      fuzz.receiveShadow = true;
      this.group.add(fuzz);
    }
    this.drawn.push(copies ? { yarn: y, mesh, fuzz, copies, inView: Int32Array.from({ length: y.instances!.count }, (_, i) => i) } : { yarn: y, mesh, fuzz });
  }

  /** Where the far view's stand-in for the replicated copies goes (stand-in-frame.ts); null when nothing is replicated. */
  impostorFrame(): ImpostorFrame | null {
    // (asked every frame of a far view: worked out once per fabric)
    if (this.frame === undefined) this.frame = periodFrame(this.drawn);
    return this.frame;
  }

  /** The stand-in frame of a loop-by-loop fabric: its whole front, once (no blocks: every mesh is in the picture). */
  wholeFrame(): ImpostorFrame | null {
    const fabric = this.fabric;
    if (!fabric || this.drawn.length === 0) return null;
    const { min, max } = fabric.bounds;
    const window = { x: min[0], y: min[1], dx: max[0] - min[0], dy: max[1] - min[1] };
    if (!(window.dx > 0 && window.dy > 0)) return null;
    return { window, blocks: [], region: { x0: min[0], x1: max[0], y0: min[1], y1: max[1] }, z: (min[2] + max[2]) / 2, front: max[2], back: min[2] };
  }

  /** Every mesh of the fabric (and fuzz pass). */
  get allMeshes(): (Mesh | InstancedMesh)[] {
    return this.drawn.flatMap((d) => (d.fuzz ? [d.mesh, d.fuzz] : [d.mesh]));
  }

  /** Shows only the copies `blocks[k]` of each instanced mesh k (impostorFrame's block), for the stand-in's picture; cullInstances puts the view's back. */
  showBlock(blocks: readonly number[][]): void {
    this.drawn.forEach((d, k) => {
      const mesh = d.mesh;
      if (!(mesh instanceof InstancedMesh) || !d.copies || !d.inView) return;
      const out = mesh.instanceMatrix.array as Float32Array;
      blocks[k].forEach((i, j) => {
        out.set(d.copies!.subarray(16 * i, 16 * i + 16), 16 * j);
        d.inView![j] = -1; // (the next cull rewrites them)
      });
      mesh.count = blocks[k].length;
      if (d.fuzz instanceof InstancedMesh) d.fuzz.count = mesh.count;
      mesh.instanceMatrix.clearUpdateRanges();
      mesh.instanceMatrix.needsUpdate = true;
    });
  }

  /** The meshes that are not replicated copies (edges, a loop-by-loop fabric): hidden while the stand-in's picture is taken. */
  get plainMeshes(): (Mesh | InstancedMesh)[] {
    return this.drawn.filter((d) => !d.copies).flatMap((d) => (d.fuzz ? [d.mesh, d.fuzz] : [d.mesh]));
  }

  /** The replicated copies' meshes (and their fuzz passes): hidden while the stand-in is drawn (the other meshes are shown or hidden by cullInstances). */
  get copyMeshes(): (Mesh | InstancedMesh)[] {
    return this.drawn.filter((d) => d.copies).flatMap((d) => (d.fuzz ? [d.mesh, d.fuzz] : [d.mesh]));
  }

  /**
   * Level of detail (issue 13 item 8): each instanced patch draws only the copies whose bounds
   * meet `frustum` (grown by `margin` mm, so a copy just outside still casts its shadow in), so a
   * close view of a 1000 × 1000 fabric draws a few copies, not 28,000; each piece of a big
   * loop-by-loop yarn (chunk-geometry.ts) is drawn only when its box does. The instance buffer is
   * rewritten only when the set in view changes. Returns the triangles a frame's
   * main pass now draws of the fabric (every mesh in view, every copy in view, fuzz passes too).
   */
  cullInstances(frustum: Frustum, margin: number): number {
    let triangles = 0;
    for (const d of this.drawn) {
      const mesh = d.mesh;
      const perCopy = drawnTriangles(mesh.geometry) * (d.fuzz ? 2 : 1); // (the fuzz pass draws it again)
      if (!(mesh instanceof InstancedMesh) || !d.copies || !d.inView) {
        // a piece of a big loop-by-loop yarn (long and thin along its course: its box, not a sphere)
        const box = mesh.geometry.boundingBox;
        const seen = !box || frustum.intersectsBox(cullBox.copy(box).expandByScalar(margin));
        mesh.visible = seen;
        if (d.fuzz) d.fuzz.visible = seen;
        if (seen) triangles += perCopy;
        continue;
      }
      const bounds = mesh.geometry.boundingSphere as Sphere;
      const all = d.copies;
      const out = mesh.instanceMatrix.array as Float32Array;
      const total = all.length / 16;
      cullSphere.radius = bounds.radius + margin;
      let n = 0;
      let changed = false;
      for (let i = 0; i < total; i++) {
        const o = 16 * i;
        cullSphere.center.set(bounds.center.x + all[o + 12], bounds.center.y + all[o + 13], bounds.center.z + all[o + 14]);
        if (!frustum.intersectsSphere(cullSphere)) continue;
        if (d.inView[n] !== i) {
          d.inView[n] = i;
          out.set(all.subarray(o, o + 16), 16 * n);
          changed = true;
        }
        n++;
      }
      if (changed || n !== mesh.count) {
        if (n < total) d.inView[n] = -1;
        mesh.count = n;
        if (d.fuzz instanceof InstancedMesh) d.fuzz.count = n;
        mesh.instanceMatrix.clearUpdateRanges();
        mesh.instanceMatrix.addUpdateRange(0, 16 * n);
        mesh.instanceMatrix.needsUpdate = true;
      }
      triangles += perCopy * n;
    }
    return triangles;
  }

  /**
   * Swaps lit/unlit materials without rebuilding geometry; a change of fuzz rendering adds or
   * drops the fuzz-pass meshes (the geometry is kept).
   */
  setLook(look: YarnLook): void {
    if (!this.fabric || (look.unlit === this.look.unlit && look.fuzz === this.look.fuzz)) return;
    if (look.fuzz !== this.look.fuzz) {
      this.setFabric(this.fabric, look);
      return;
    }
    this.look = { ...look };
    // one set a yarn (a big swept yarn is drawn in thousands of pieces; each must not get its own)
    const sets = new Map<BuiltYarn, YarnMaterialSet>();
    for (const { yarn, mesh, fuzz } of this.drawn) {
      let set = sets.get(yarn);
      if (!set) sets.set(yarn, (set = this.materialsOf(yarn, look).set));
      mesh.material = set.material;
      mesh.customDepthMaterial = set.depth;
      mesh.customDistanceMaterial = set.distance;
      if (fuzz && set.fuzz) {
        fuzz.material = set.fuzz;
        fuzz.customDepthMaterial = set.depth;
        fuzz.customDistanceMaterial = set.distance;
      }
    }
  }

  /** Counts and bytes of what the current fabric holds for the GPU. */
  geometryInfo(): FabricGeometryInfo {
    const info: FabricGeometryInfo = {
      meshes: 0,
      instancedMeshes: 0,
      fuzzMeshes: 0,
      instances: 0,
      geometries: this.geometries.size,
      vertexBytes: 0,
      indexBytes: 0,
      sweepBytes: this.swept.bytes,
      instanceBytes: 0,
      bytes: 0,
    };
    info.geometries += this.swept.geometryCount;
    for (const g of this.geometries.values()) {
      for (const a of Object.values(g.attributes)) info.vertexBytes += a.array.byteLength;
      if (g.index) info.indexBytes += g.index.array.byteLength;
    }
    for (const { mesh, fuzz } of this.drawn) {
      if (mesh instanceof InstancedMesh) {
        info.instancedMeshes++;
        info.instances += mesh.instanceMatrix.count; // every copy, in view or not
        info.instanceBytes += mesh.instanceMatrix.array.byteLength;
      } else {
        info.meshes++;
      }
      if (fuzz) info.fuzzMeshes++;
    }
    info.bytes = info.vertexBytes + info.indexBytes + info.sweepBytes + info.instanceBytes;
    return info;
  }

  /** One geometry per MeshData: built yarns that share a mesh share its GPU buffers. */
  private geometryFor(mesh: MeshData, bounds: Box3 | null): BufferGeometry {
    let g = this.geometries.get(mesh);
    if (!g) {
      g = geometryFromMesh(mesh, bounds ?? undefined);
      this.geometries.set(mesh, g);
    }
    return g;
  }

  /** The yarn's materials: the cached set of its kind, or for a GPU-swept yarn its own set of that kind, patched to read its samples. */
  private materialsOf(y: BuiltYarn, look: YarnLook): { key: string; set: YarnMaterialSet } {
    const cached = this.materialFor(y, look);
    if (!y.gpu) return cached;
    return { key: cached.key, set: this.swept.materials(y.gpu, () => this.createSet(y, look)) };
  }

  private createSet(y: BuiltYarn, look: YarnLook): YarnMaterialSet {
    const appearance = this.resolveAppearance(y.yarn.appearance);
    return createYarnMaterial({
      textures: this.textures.get(appearance),
      model: y.yarn.model,
      color: y.yarn.color,
      meanColor: appearance.meanColor,
      coreRatio: appearance.coreRatio,
      unlit: look.unlit,
    }, { ...YARN_MATERIAL_DEFAULTS, alphaMode: look.fuzz });
  }

  private materialFor(y: BuiltYarn, look: YarnLook): { key: string; set: YarnMaterialSet } {
    const { unlit, fuzz } = look;
    const key = `${y.yarn.appearance}|${y.yarn.model}|${y.yarn.color}|${unlit ? 'unlit' : 'lit'}|${fuzz}`;
    let set = this.materials.get(key);
    if (!set) {
      set = this.createSet(y, look);
      this.materials.set(key, set);
    } else {
      // refresh LRU order
      this.materials.delete(key);
      this.materials.set(key, set);
    }
    return { key, set };
  }

  private pruneMaterials(used: Set<string>): void {
    for (const [key, set] of this.materials) {
      if (this.materials.size <= MATERIAL_CACHE_LIMIT) break;
      if (used.has(key)) continue;
      disposeYarnMaterial(set);
      this.materials.delete(key);
    }
    // an appearance the registry no longer knows (a photo's earlier analysis, replaced by the
    // live preview) will not come back: free its materials and textures now.
    for (const [key, set] of this.materials) {
      if (used.has(key) || this.resolvable(appearanceOfKey(key))) continue;
      disposeYarnMaterial(set);
      this.materials.delete(key);
    }
    this.textures.retain(new Set([...this.materials.keys()].map(appearanceOfKey)));
  }

  private resolvable(id: string): boolean {
    try {
      this.resolveAppearance(id);
      return true;
    } catch {
      return false;
    }
  }

  private clearMeshes(): void {
    for (const { mesh, fuzz } of this.drawn) {
      this.group.remove(mesh);
      // an InstancedMesh's dispose frees its instance-matrix buffer on the GPU (the fuzz
      // pass shares it: disposing twice is harmless).
      mesh.dispose();
      if (fuzz) {
        this.group.remove(fuzz);
        fuzz.dispose();
      }
    }
    for (const g of this.geometries.values()) g.dispose();
    for (const g of this.chunks) g.dispose();
    this.swept.clear();
    this.chunks = [];
    this.frame = undefined;
    this.drawn = [];
    this.geometries = new Map();
  }

  dispose(): void {
    this.clearMeshes();
    if (this.fabric) releaseFabric(this.fabric);
    for (const set of this.materials.values()) disposeYarnMaterial(set);
    this.materials.clear();
    this.textures.dispose();
    this.fabric = null;
  }
}
