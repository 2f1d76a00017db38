/**
 * The three.js objects of one BuiltFabric: one mesh per built yarn, wrapping its MeshData
 * typed arrays in BufferAttributes without copying. Rebuilding replaces (and disposes) the
 * geometries; textures are cached per appearance id and materials per
 * (appearance, model, tint, lit/unlit), so dragging a slider only re-uploads vertex data.
 */
import { Box3, BufferAttribute, BufferGeometry, Group, Mesh, Sphere, Vector3 } from 'three';
import { releaseFabric } from '../fabric/build';
import type { BuiltFabric, BuiltYarn } from '../fabric/built-fabric';
import type { YarnAppearance } from '../yarn/appearance';
import { TextureCache } from './textures';
import { createYarnMaterial, disposeYarnMaterial } from './yarn-material';
import type { YarnMaterialSet } from './yarn-material';

export type AppearanceResolver = (id: string) => YarnAppearance;

/** materials kept beyond the ones in use, so toggling a preset back does not recompile. */
const MATERIAL_CACHE_LIMIT = 24;

export function geometryFromYarn(y: BuiltYarn, fabricBounds?: Box3): BufferGeometry {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(y.mesh.positions, 3));
  g.setAttribute('normal', new BufferAttribute(y.mesh.normals, 3));
  g.setAttribute('uv', new BufferAttribute(y.mesh.uvs, 2));
  g.setIndex(new BufferAttribute(y.mesh.indices, 1));
  if (fabricBounds) {
    // the builder already knows the bounds; skip a pass over every vertex.
    g.boundingBox = fabricBounds.clone();
    g.boundingSphere = fabricBounds.getBoundingSphere(new Sphere());
  } else {
    g.computeBoundingBox();
    g.computeBoundingSphere();
  }
  return g;
}

/** material keys start with the appearance id (ids never contain '|'). */
function appearanceOfKey(key: string): string {
  return key.slice(0, key.indexOf('|'));
}

export class FabricScene {
  readonly group = new Group();
  private readonly textures = new TextureCache();
  private readonly materials = new Map<string, YarnMaterialSet>();
  private meshes: Mesh[] = [];
  private unlit = false;
  private fabric: BuiltFabric | null = null;

  constructor(private readonly resolveAppearance: AppearanceResolver) {
    this.group.name = 'fabric';
  }

  get current(): BuiltFabric | null {
    return this.fabric;
  }

  /** Replaces the meshes with those of `fabric`; `unlit` selects the Fig. 9a material. */
  setFabric(fabric: BuiltFabric, unlit: boolean): void {
    const previous = this.fabric;
    this.clearMeshes();
    // The old geometry is disposed: its typed arrays go back to the pool for the next rebuild
    // (fresh memory is what makes a live slider rebuild slow, see typed-array-pool.ts).
    if (previous && previous !== fabric) releaseFabric(previous);
    this.fabric = fabric;
    this.unlit = unlit;
    const box = new Box3(new Vector3(...fabric.bounds.min), new Vector3(...fabric.bounds.max));
    const used = new Set<string>();
    for (const y of fabric.yarns) {
      if (y.mesh.indices.length === 0) continue;
      const { key, set } = this.materialFor(y, unlit);
      used.add(key);
      const mesh = new Mesh(geometryFromYarn(y, box), set.material);
      mesh.name = `yarn:${y.yarn.id}`;
      mesh.customDepthMaterial = set.depth;
      mesh.customDistanceMaterial = set.distance;
      mesh.castShadow = true;
      mesh.receiveShadow = true;
      this.meshes.push(mesh);
      this.group.add(mesh);
    }
    this.pruneMaterials(used);
  }

  /** Swaps lit/unlit materials without rebuilding geometry. */
  setUnlit(unlit: boolean): void {
    if (!this.fabric || unlit === this.unlit) return;
    this.unlit = unlit;
    const yarns = this.fabric.yarns.filter((y) => y.mesh.indices.length > 0);
    yarns.forEach((y, i) => {
      const { set } = this.materialFor(y, unlit);
      const mesh = this.meshes[i];
      mesh.material = set.material;
      mesh.customDepthMaterial = set.depth;
      mesh.customDistanceMaterial = set.distance;
    });
  }

  private materialFor(y: BuiltYarn, unlit: boolean): { key: string; set: YarnMaterialSet } {
    const key = `${y.yarn.appearance}|${y.yarn.model}|${y.yarn.color}|${unlit ? 'unlit' : 'lit'}`;
    let set = this.materials.get(key);
    if (!set) {
      const appearance = this.resolveAppearance(y.yarn.appearance);
      set = createYarnMaterial({
        textures: this.textures.get(appearance),
        model: y.yarn.model,
        color: y.yarn.color,
        meanColor: appearance.meanColor,
        coreRatio: appearance.coreRatio,
        unlit,
      });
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
    for (const m of this.meshes) {
      this.group.remove(m);
      m.geometry.dispose();
    }
    this.meshes = [];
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
