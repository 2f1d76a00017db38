import type { GpuSweep } from '../yarn/gpu-sweep';
import type { MeshData } from '../yarn/mesh-data';
import type { FabricSpec, FabricStats, YarnSpec } from './spec-types';

/** What a builder hands to render/ and cli/: meshes per yarn (and per tile patch), plus centerlines for dumps. */
export type YarnRole = 'course' | 'bar' | 'warp' | 'weft';

/**
 * One continuous stretch of yarn in a stored mesh: part of a course (a run of loops of one yarn,
 * or the part of a course inside one tile patch) or a whole course.
 */
export interface YarnPiece {
  /** the fabric row (weft knit: course) it lies in, for the stored copy (instance i adds steps[2i]). */
  course: number;
  /**
   * first sample within its row's chain of samples (weft knit: loop k starts at k·samplesPerLoop),
   * for the stored copy (instance i adds steps[2i + 1]).
   */
  firstSample: number;
  sampleCount: number;
  /** where its vertices start in the yarn's mesh (sampleCount·section points of them, sample-major). */
  firstVertex: number;
  /** its centerline samples, xyz, mm (the stored copy). */
  centerline: Float64Array;
  /**
   * A block's yarn carried up from this course to the next (intarsia turn, layout/yarn-runs.ts);
   * then firstSample is where it leaves the course, and its samples are its own.
   */
  carry?: boolean;
}

/**
 * Where a stored mesh is drawn (minimal-period replication): one translated copy per instance.
 * The stored copy is instance 0 only if steps say (0, 0); it is never drawn by itself.
 */
export interface YarnInstances {
  count: number;
  /** per instance: (row step, sample step) from the stored copy — what its pieces' row and first sample gain; Int32 pairs. */
  steps: Int32Array;
  /** per instance: translation xyz, mm, for the GPU. */
  offsets: Float32Array;
  /** the same translations in double precision (dumps, exports). */
  offsetsMm: Float64Array;
}

export interface BuiltYarn {
  /** the spec's yarn this geometry uses (id, model, widths, appearance, colour). */
  yarn: YarnSpec;
  role: YarnRole;
  /** swept geometry of every piece of this yarn in this mesh, merged (empty where `gpu` holds it instead). */
  mesh: MeshData;
  /** the GPU sweep's samples and section (`mesh.sweep: "gpu"`, the viewer's default): the vertex shader builds the mesh. */
  gpu?: GpuSweep;
  /** sampled centerlines of the stored pieces, xyz triples, mm (= pieces[i].centerline). */
  centerlines: Float64Array[];
  pieces: YarnPiece[];
  /** null: the mesh is drawn once, where it is. Otherwise drawn once per instance. */
  instances: YarnInstances | null;
  /** core radius r, mm. */
  radius: number;
  /** the extent of `mesh` (its Float32 positions exactly), taken while sweeping; absent: read from the positions. */
  meshBounds?: Bounds;
}

export interface Bounds {
  min: [number, number, number];
  max: [number, number, number];
}

export interface BuiltFabric {
  spec: FabricSpec;
  yarns: BuiltYarn[];
  /** axis-aligned bounds of all geometry of the whole fabric (instances included), mm (includes fuzz). */
  bounds: Bounds;
  stats: FabricStats;
  /** pooled arrays besides the meshes (centerline storage) that releaseFabric gives back. */
  storage: ArrayBufferView[];
}
