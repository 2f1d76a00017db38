import type { LoopFrameKind } from '../loops/loop-frames';
import type { YarnAppearance } from '../yarn/appearance';
import type { YarnRole } from './built-fabric';
import type { Period } from './period/minimal-period';
import type { TilePlan } from './period/tile-plan';
import type { FabricSpec, YarnSpec } from './spec-types';

/**
 * The seam every fabric family shares (DESIGN.md "Fabric families"). A family plans its build
 * (period, tiles, whole-fabric figures) and lays its yarns out as strands — centerline samples
 * with how to frame and texture them — patch by patch; the shared build (sweep-strands.ts)
 * sweeps them into pooled meshes and instances the patches. The model to copy is three.js's one
 * small virtual surface (Curve.getPoint) with everything else derived once in the base.
 * Families never import each other; shared code never imports a family (families.ts does).
 */

/** What a builder needs to know of a yarn's appearance (the rest is for render/). */
export type AppearanceInfo = Pick<YarnAppearance, 'aspect' | 'coreRatio'>;

export interface FamilyPlan {
  /** smallest period of the structure (grid steps); null when it has none a fabric could show. */
  period: Period | null;
  /** how the fabric would be tiled (null: no tile fits between the borders), whatever `replicate` says. */
  tiles: TilePlan | null;
  /** whether this build replicates (spec.replicate, the size, and whether a tile fits). */
  replicated: boolean;
  /** whole-fabric figures for the stats (DESIGN.md `--stats`), however little is built. */
  loops: number;
  controlPoints: number;
  /** continuous yarn pieces of the whole fabric (the dump's entries). */
  yarnPieces: number;
  /** the structure grid's size, reported as the period when there is none. */
  grid: { wales: number; courses: number };
}

/** One continuous stretch of one yarn, ready to frame and sweep. */
export interface Strand {
  /** index into spec.yarns. */
  yarn: number;
  /** the arrays hold this strand at samples [offset, offset + count). */
  positions: Float64Array;
  tangents: Float64Array;
  offset: number;
  count: number;
  /**
   * How the strand is framed, span by span so that a tile's frames are the whole fabric's:
   * loop-frames.ts a loop each (`span` samples), or the warp-knit paper's recursive rotation frame
   * with its yarn's twist (Eq. 8–14, Fig. 13) between the samples `starts` lists (a course each).
   */
  frames: { kind: LoopFrameKind; span: number } | { kind: 'recursive'; twistPerMm: number; starts: Uint32Array };
  /** texture u: repeats along the strand, and where it starts (in repeats). */
  repeatLength: number;
  uStart: number;
  /** where the piece sits in the fabric's row order (the dump's order), for the stored copy. */
  row: number;
  firstSample: number;
  /** a yarn carried between rows (an intarsia turn): its own entry in the dump. */
  carry?: boolean;
  /** the strand's role where a family's yarns have several (woven: warp or weft); else FamilyGeometry.role. */
  role?: YarnRole;
}

/** Where one copy of a patch is drawn: its translation (mm) and how its pieces' dump order moves. */
export interface PatchInstance {
  /** added to each piece's row (Strand.row) and first sample (Strand.firstSample) in the dump. */
  row: number;
  sample: number;
  x: number;
  y: number;
}

/** A piece of the fabric built once and drawn at each instance (or once, where it is). */
export interface Patch {
  strands: Strand[];
  /** null: drawn once where it is. */
  instances: PatchInstance[] | null;
}

export interface FamilyGeometry {
  role: YarnRole;
  patches: Patch[];
  /** pooled arrays the strands' centerlines view: kept alive with the fabric. */
  storage: ArrayBufferView[];
  /** pooled arrays needed only while sweeping (tangents, arc lengths). */
  scratch: ArrayBufferView[];
}

export interface FabricFamily<S extends FabricSpec = FabricSpec, P extends FamilyPlan = FamilyPlan> {
  kind: S['kind'];
  plan(spec: S): P;
  /** the strands of every patch; report progress up to `onProgress(0.25)` (the sweep does the rest). */
  strands(spec: S, plan: P, appearanceOf: (yarn: YarnSpec) => AppearanceInfo, onProgress?: (fraction: number) => void): FamilyGeometry;
}
