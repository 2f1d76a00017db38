import { giveBack } from '../yarn/typed-array-pool';
import type { Bounds, BuiltFabric, BuiltYarn } from './built-fabric';
import type { AppearanceInfo } from './family';
import { familyOf } from './families';
import type { FabricSpec, SweepKind, YarnSpec } from './spec-types';
import { sweepStrands } from './sweep-strands';
import { isKeptIndices } from './topology-indices';

export interface BuildOptions {
  /**
   * resolves a yarn's appearance (aspect, core ratio). Required: fabric/ knows no registry
   * (image/registered-build.ts binds the registered appearances for the page, the CLI and tests).
   */
  appearanceOf: (yarn: YarnSpec) => AppearanceInfo;
  /** called now and then during a long build with the share done (0..1), e.g. to post progress from a worker. */
  onProgress?: (fraction: number) => void;
  /** where the meshes are made (default cpu: exports, dumps, the CLI); the viewer asks for the spec's `mesh.sweep`. */
  sweep?: SweepKind;
}

const now = (): number => (typeof performance !== 'undefined' ? performance.now() : Date.now());

/** Bytes of one instance's transform on the GPU (a 4 × 4 float matrix, as InstancedMesh holds it). */
export const INSTANCE_MATRIX_BYTES = 64;

/** Build the whole fabric of a (normalized) spec: the pure function between spec and render/. */
export function buildFabric(spec: FabricSpec, options: BuildOptions): BuiltFabric {
  const resolve = options.appearanceOf;
  // Appearances are resolved (and built-in maps generated, once) before the clock starts:
  // buildMs is the geometry build.
  const appearances = new Map(spec.yarns.map((y) => [y, resolve(y)]));
  const appearanceOf = (yarn: YarnSpec): AppearanceInfo => appearances.get(yarn) ?? resolve(yarn);
  const t0 = now();
  const family = familyOf(spec.kind);
  const plan = family.plan(spec);
  const geometry = family.strands(spec, plan, appearanceOf, options.onProgress);
  const yarns = sweepStrands(spec, geometry, appearanceOf, options.onProgress, options.sweep ?? 'cpu');
  const bounds = fabricBounds(yarns);
  const buildMs = now() - t0;
  let vertices = 0;
  let triangles = 0;
  let storedVertices = 0;
  let geometryBytes = 0;
  let instances = 0;
  for (const y of yarns) {
    const copies = y.instances?.count ?? 1;
    const v = yarnVertexCount(y);
    vertices += v * copies;
    triangles += yarnTriangleCount(y) * copies;
    storedVertices += v;
    geometryBytes += yarnGeometryBytes(y);
    if (y.instances) {
      instances += y.instances.count;
      geometryBytes += y.instances.count * INSTANCE_MATRIX_BYTES;
    }
  }
  const tiles = plan.tiles;
  return {
    spec,
    yarns,
    bounds,
    stats: {
      kind: spec.kind,
      loops: plan.loops,
      yarns: plan.yarnPieces,
      controlPoints: plan.controlPoints,
      vertices,
      triangles,
      replicated: plan.replicated,
      tile: plan.replicated && tiles ? { wales: tiles.wales.tile, courses: tiles.courses.tile } : null,
      buildMs: Math.round(buildMs * 100) / 100,
      period: plan.period ?? plan.grid,
      instances,
      storedVertices,
      geometryBytes,
    },
    storage: geometry.storage,
  };
}

/**
 * Retire a fabric: its typed arrays go back to the pool for the next build. Call it only when
 * nothing reads the fabric any more (e.g. after its GPU buffers were replaced).
 */
export function releaseFabric(fabric: BuiltFabric): void {
  for (const y of fabric.yarns) {
    giveBack(y.mesh.positions, y.mesh.normals, y.mesh.uvs);
    // indices kept for their topology may be in another live fabric too (topology-indices.ts)
    if (!isKeptIndices(y.mesh.indices)) giveBack(y.mesh.indices);
    if (y.gpu) giveBack(y.gpu.samples);
  }
  giveBack(...fabric.storage);
}

/** Vertices of a yarn's mesh (CPU) or of the mesh its GPU sweep makes (every sample's ring). */
export function yarnVertexCount(y: BuiltYarn): number {
  return y.gpu ? y.gpu.sampleCount * y.gpu.pointCount : y.mesh.positions.length / 3;
}

/** Triangles of a yarn's mesh, either way (the GPU's empty quads between strands not counted). */
export function yarnTriangleCount(y: BuiltYarn): number {
  if (!y.gpu) return y.mesh.indices.length / 3;
  let t = 0;
  for (const p of y.pieces) t += p.sampleCount > 1 ? 2 * (p.sampleCount - 1) * (y.gpu.pointCount - 1) : 0;
  return t;
}

/** Bytes a yarn's geometry takes on the GPU: vertex attributes and indices, or the GPU sweep's samples and section. */
export function yarnGeometryBytes(y: BuiltYarn): number {
  if (y.gpu) return y.gpu.samples.byteLength + y.gpu.section.byteLength;
  return y.mesh.positions.byteLength + y.mesh.normals.byteLength + y.mesh.uvs.byteLength + y.mesh.indices.byteLength;
}

/** Bounds of every yarn's mesh, grown by its instances' translations. */
export function fabricBounds(yarns: readonly BuiltYarn[]): Bounds {
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (const y of yarns) {
    if (yarnVertexCount(y) === 0) continue;
    const b = y.meshBounds ?? meshBounds([y.mesh.positions]);
    const o = y.instances?.offsets ?? [0, 0, 0];
    for (let i = 0; i < o.length; i += 3) {
      for (let a = 0; a < 3; a++) {
        min[a] = Math.min(min[a], b.min[a] + o[i + a]);
        max[a] = Math.max(max[a], b.max[a] + o[i + a]);
      }
    }
  }
  if (min[0] === Infinity) return { min: [0, 0, 0], max: [0, 0, 0] };
  return { min, max };
}

export function meshBounds(positionArrays: Float32Array[]): Bounds {
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (const p of positionArrays) {
    for (let i = 0; i < p.length; i += 3) {
      const x = p[i];
      const y = p[i + 1];
      const z = p[i + 2];
      if (x < min[0]) min[0] = x;
      if (x > max[0]) max[0] = x;
      if (y < min[1]) min[1] = y;
      if (y > max[1]) max[1] = y;
      if (z < min[2]) min[2] = z;
      if (z > max[2]) max[2] = z;
    }
  }
  if (min[0] === Infinity) return { min: [0, 0, 0], max: [0, 0, 0] };
  return { min, max };
}
