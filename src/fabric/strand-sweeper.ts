import type { StrandJob, StrandOutput } from './strand-job';

/**
 * Who sweeps a build's strands (issue 14 item 1). By default the building thread does, strand
 * after strand. A host with threads to spare installs a sweeper that shares the strands out
 * (cli/parallel-sweeper.ts: worker threads over shared memory, in the CLI and the bench); fabric/
 * stays free of any thread API. A sweeper must leave every output exactly as the sequential sweep
 * would (each strand is independent: strand-job.ts), extents included.
 */
export interface StrandSweeper {
  /**
   * Sweep every job into its output, or return false (nothing written) to leave it to the
   * building thread, e.g. for a small fabric or storage other threads cannot write.
   */
  sweep(jobs: readonly StrandJob[], outputs: readonly StrandOutput[]): boolean;
}

let installed: StrandSweeper | null = null;

/** Install (or, with null, remove) the sweeper every later build uses. */
export function setStrandSweeper(sweeper: StrandSweeper | null): void {
  installed = sweeper;
}

export function strandSweeper(): StrandSweeper | null {
  return installed;
}
