import { appearanceById } from '../image/appearance-registry';
import { giveBack } from '../yarn/typed-array-pool';
import type { Bounds, BuiltFabric } from './built-fabric';
import type { FabricSpec, YarnSpec } from './spec-types';
import { buildWeftKnit, type AppearanceInfo } from './weft-knit/build-weft-knit';

export interface BuildOptions {
  /** resolves a yarn's appearance (aspect, core ratio); defaults to the built-in yarns. */
  appearanceOf?: (yarn: YarnSpec) => AppearanceInfo;
  /** called now and then during a long build with the share done (0..1), e.g. to post progress from a worker. */
  onProgress?: (fraction: number) => void;
}

const now = (): number => (typeof performance !== 'undefined' ? performance.now() : Date.now());

/** Build the whole fabric of a (normalized) spec: the pure function between spec and render/. */
export function buildFabric(spec: FabricSpec, options: BuildOptions = {}): BuiltFabric {
  const resolve = options.appearanceOf ?? ((yarn: YarnSpec) => appearanceById(yarn.appearance));
  // Appearances are resolved (and built-in maps generated, once) before the clock starts:
  // buildMs is the geometry build.
  const appearances = new Map(spec.yarns.map((y) => [y, resolve(y)]));
  const t0 = now();
  const geometry = buildWeftKnit(spec, (yarn) => appearances.get(yarn) ?? resolve(yarn));
  const buildMs = now() - t0;
  let vertices = 0;
  let triangles = 0;
  let pieces = 0;
  for (const y of geometry.yarns) {
    vertices += y.mesh.positions.length / 3;
    triangles += y.mesh.indices.length / 3;
    pieces += y.centerlines.length;
  }
  return {
    spec,
    yarns: geometry.yarns,
    bounds: meshBounds(geometry.yarns.map((y) => y.mesh.positions)),
    stats: {
      kind: spec.kind,
      loops: spec.wales * spec.courses,
      yarns: pieces,
      controlPoints: geometry.controlPoints,
      vertices,
      triangles,
      replicated: false,
      tile: null,
      buildMs: Math.round(buildMs * 100) / 100,
      period: { wales: spec.wales, courses: spec.courses },
      instances: 0,
      storedVertices: vertices,
      geometryBytes: 0,
    },
    storage: geometry.yarns.length > 0 && geometry.yarns[0].centerlines.length > 0 ? [geometry.yarns[0].centerlines[0]] : [],
  };
}

/**
 * Retire a fabric: its typed arrays go back to the pool for the next build. Call it only when
 * nothing reads the fabric any more (e.g. after its GPU buffers were replaced).
 */
export function releaseFabric(fabric: BuiltFabric): void {
  for (const y of fabric.yarns) {
    giveBack(y.mesh.positions, y.mesh.normals, y.mesh.uvs, y.mesh.indices);
  }
  giveBack(...fabric.storage);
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
