/**
 * Where a fabric is built (issue 4 item 7): small builds stay synchronous on the main thread,
 * so a slider drag shows its fabric in the same frame (FabricController.applyLive); large ones
 * go to the build worker, so the page keeps drawing frames while they run.
 *
 * The decision is made before building, from an estimate of the builder's work in "units":
 *
 *   units = courses · (wales · samplesPerLoop + 1) · (section points + 4)
 *
 * over the loops built one by one (see Replication below) — centerline samples (as spec.ts
 * counts them) times the cost of one sample: its swept
 * section points (vertices) plus about four vertices' worth of per-sample work (NURBS
 * evaluation, frame, ring bookkeeping). Measured with `npx tsx` on the 2-core dev VM, loop by
 * loop builds cost 17–25 ns per unit across tube (radialSegments 3 and 8), ribbon and grooved
 * ribbon at 20×20 to 300×300 loops, e.g. 100×100 grooved ribbon at 24 samples per loop ≈ 1.9 M
 * units ≈ 40 ms, 300×300 tube (3 segments, 8 samples) ≈ 5.8 M units ≈ 150 ms.
 *
 * WORKER_BUILD_THRESHOLD = 1.5 M units ≈ 30 ms there: about two frames at 60 Hz, the most a
 * live drag should stall. Every control range of the designer's panel at its default mesh
 * (up to 50 × 50 loops) stays well under it; a 100 × 100 fabric at the default mesh goes to the
 * worker. A worker build costs one message round trip (a few ms, the arrays are transferred,
 * not copied), so the threshold only has to keep the live cases synchronous.
 *
 * Replication (`replicate` "auto" above 500 loops, or "always"): the builder builds only a
 * small proxy fabric — border strips + one tile on each axis — loop by loop and instances the
 * tile (src/fabric/period/tile-plan.ts), so a 1000 × 1000 fabric costs about as much as a
 * 30 × 30 one. knitPlan tells, from the spec alone, whether a build replicates and how large
 * its proxy is (parseSpec runs it too, for the size limit); the estimate counts the proxy.
 */
import { proxySize } from '../fabric/period/tile-plan';
import type { FabricSpec, YarnModel } from '../fabric/spec-types';
import { familyOf } from '../fabric/families';
import { pliedPointCount } from '../yarn/plied';

/** Estimated work units above which a build runs in the worker (see the file comment). */
export const WORKER_BUILD_THRESHOLD = 1_500_000;

/** Per-sample work besides the section's vertices, in vertices' worth (measured, see above). */
const SAMPLE_OVERHEAD = 4;

/** Vertices a swept section has per centerline sample (the builder's current sections). */
export function sectionPointsOf(model: YarnModel, radialSegments: number, plies = 3): number {
  if (model === 'tube') return radialSegments + 1;
  if (model === 'plied') return pliedPointCount(plies, radialSegments);
  if (model === 'ribbon') return 2;
  return 4; // grooved ribbon: the hexagon's core edges and the two fuzz tips
}

/** Loops the builder builds one by one: the whole fabric, or the proxy of a replicated build. */
export function builtLoops(spec: FabricSpec): { wales: number; courses: number } {
  const plan = familyOf(spec.kind).plan(spec);
  return plan.replicated && plan.tiles ? proxySize(plan.tiles) : { wales: spec.wales, courses: spec.courses };
}

/** Estimated builder work for `spec`, in units (see the file comment). */
export function estimateBuildWork(spec: FabricSpec): number {
  const { wales, courses } = builtLoops(spec);
  const samples = courses * (wales * spec.mesh.samplesPerLoop + 1);
  let points = 0;
  for (const y of spec.yarns) points += sectionPointsOf(y.model, spec.mesh.radialSegments, y.plies);
  const meanPoints = points / Math.max(1, spec.yarns.length);
  return samples * (meanPoints + SAMPLE_OVERHEAD);
}

/** Whether `spec` should be built in the worker rather than synchronously on the page. */
export function buildsInWorker(spec: FabricSpec): boolean {
  return estimateBuildWork(spec) > WORKER_BUILD_THRESHOLD;
}
