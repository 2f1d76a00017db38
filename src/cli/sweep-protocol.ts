import type { StrandJob, StrandOutput } from '../fabric/strand-job';

/**
 * What the parallel sweep (parallel-sweeper.ts) posts to each sweep worker (sweep-worker.ts) for
 * one build. Every typed array in it lies in shared memory, so the message shares it instead of
 * copying it; the strands are claimed one at a time from `control[NEXT]` by the main thread and
 * the workers alike, and `control[ACTIVE]` counts the workers still sweeping.
 */
export interface SweepMessage {
  control: Int32Array;
  /** per worker slot and output, the extent (min xyz, max xyz) of what that worker swept. */
  extents: Float64Array;
  slot: number;
  jobs: StrandJob[];
  outputs: Omit<StrandOutput, 'extent'>[];
}

/**
 * control[NEXT]: the next job to claim; control[ACTIVE]: workers inside a sweep; control[FAILED]:
 * 1 if a worker threw; control[BY_WORKERS]: strands the workers swept.
 */
export const NEXT = 0;
export const ACTIVE = 1;
export const FAILED = 2;
export const BY_WORKERS = 3;
export const CONTROL_INTS = 4;
