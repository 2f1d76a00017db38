import type { MeshData } from '../yarn/mesh-data';
import type { FabricSpec, FabricStats, YarnSpec } from './spec-types';

/** What a builder hands to render/ and cli/: one mesh per yarn, plus centerlines for dumps. */
export type YarnRole = 'course' | 'bar' | 'warp' | 'weft';

export interface BuiltYarn {
  /** the spec's yarn this geometry uses (id, model, widths, appearance, colour). */
  yarn: YarnSpec;
  role: YarnRole;
  /** swept geometry of every piece of this yarn in the fabric, merged. */
  mesh: MeshData;
  /** sampled centerlines, one Float64Array of xyz triples per continuous piece (e.g. per course), mm. */
  centerlines: Float64Array[];
  /** core radius r, mm. */
  radius: number;
}

export interface Bounds {
  min: [number, number, number];
  max: [number, number, number];
}

export interface BuiltFabric {
  spec: FabricSpec;
  yarns: BuiltYarn[];
  /** axis-aligned bounds of all geometry, mm (includes fuzz). */
  bounds: Bounds;
  stats: FabricStats;
}
