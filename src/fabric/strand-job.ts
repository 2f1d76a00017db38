import { FRAME_STRIDE } from '../loops/frames';
import { loopFrames, recursiveSpanFrames } from '../loops/loop-frames';
import type { CrossSection } from '../yarn/cross-section';
import { packSweepInto, type GpuSweep } from '../yarn/gpu-sweep';
import type { MeshData } from '../yarn/mesh-data';
import { sweepInto, sweepRingsInto } from '../yarn/sweep';
import type { Strand } from './family';

/**
 * One strand's share of the shared sweep (sweep-strands.ts): its frames, loop by loop, then its
 * section swept along it (or its samples packed for the GPU sweep) at its place in its yarn's
 * mesh. A strand depends on nothing but its own samples, so strands may be swept in any order and
 * on any thread (strand-sweeper.ts) and the mesh is the same to the last bit.
 */
export type StrandInput = Pick<Strand, 'positions' | 'tangents' | 'offset' | 'count' | 'frames' | 'repeatLength' | 'uStart'>;

export interface StrandJob {
  /** index of the output (one yarn's mesh) it is swept into. */
  output: number;
  strand: StrandInput;
  /** its first sample in the output (vertex at × pointCount), and its first index. */
  at: number;
  index: number;
}

/** Where a yarn's strands are swept: its CPU mesh, or its GPU samples; the section; the extent written (min xyz, max xyz). */
export interface StrandOutput {
  mesh: MeshData;
  /** false where the mesh's indices are already written (topology-indices.ts): only the vertices are swept. */
  writeIndices: boolean;
  gpu?: GpuSweep;
  section: CrossSection;
  extent: Float64Array;
}

/** A fresh extent: merged into by every strand swept (Float64 min xyz, max xyz). */
export function emptyExtent(): Float64Array {
  return Float64Array.of(Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity);
}

/** Merge extent `b` into `a` (min and max do not depend on the order: any split gives the same bounds). */
export function mergeExtent(a: Float64Array, b: ArrayLike<number>, at = 0): void {
  for (let k = 0; k < 3; k++) {
    if (b[at + k] < a[k]) a[k] = b[at + k];
    if (b[at + 3 + k] > a[3 + k]) a[3 + k] = b[at + 3 + k];
  }
}

/** Frame scratch of a thread, grown to hold `samples` frames (strands write their frames at their own sample offsets). */
export function framesFor(scratch: Float64Array, samples: number): Float64Array {
  return scratch.length >= samples * FRAME_STRIDE ? scratch : new Float64Array(Math.max(samples, 2 * scratch.length / FRAME_STRIDE) * FRAME_STRIDE);
}

/** Frame and sweep one strand into `output`, its extent merged into `extent`. `frames` must hold strand.offset + strand.count frames. */
export function sweepStrandJob(job: StrandJob, output: Omit<StrandOutput, 'extent'>, frames: Float64Array, extent: Float64Array): void {
  const s = job.strand;
  if (s.frames.kind === 'recursive') recursiveSpanFrames(s.positions, s.tangents, s.count, frames, s.frames.starts, s.frames.twistPerMm, s.offset);
  else loopFrames(s.positions, s.tangents, s.count, frames, s.frames.span, s.frames.kind, s.offset);
  const texture = { repeatLength: s.repeatLength, uStart: s.uStart };
  if (output.gpu) packSweepInto(output.gpu, job.at, s.positions, frames, s.count, output.section, texture, s.offset, extent);
  else if (output.writeIndices) sweepInto(output.mesh, job.at * output.section.pointCount, job.index, s.positions, frames, s.count, output.section, texture, s.offset, extent);
  else sweepRingsInto(output.mesh, job.at * output.section.pointCount, s.positions, frames, s.count, output.section, texture, s.offset, extent);
}
