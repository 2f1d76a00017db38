import { availableParallelism } from 'node:os';
import { Worker } from 'node:worker_threads';
import { emptyExtent, framesFor, mergeExtent, sweepStrandJob, type StrandJob, type StrandOutput } from '../fabric/strand-job';
import { setStrandSweeper, type StrandSweeper } from '../fabric/strand-sweeper';
import { isShared, setSharedStorage } from '../yarn/typed-array-pool';
import { ACTIVE, BY_WORKERS, CONTROL_INTS, FAILED, NEXT, type SweepMessage } from './sweep-protocol';

/**
 * The shared sweep on several threads (issue 14 item 1), for Node builds: the CLI, the bench and
 * whoever builds through them. The pool hands out shared memory (typed-array-pool.ts), so the
 * workers write each strand's vertices in place: nothing is copied or transferred back. The main
 * thread posts the build's strand list to every worker and sweeps too; all claim strands one at
 * a time from one atomic counter, so a worker still starting (a new thread loads the TypeScript
 * first, ~0.3 s) only means the others take more, and a first build never waits for it. The main
 * thread then waits (Atomics.wait: a build is a synchronous call) for the workers that took a
 * strand, and merges their extents. Each strand is swept exactly as on one thread
 * (strand-job.ts), so the meshes are the same to the last bit (tests/unit/fabric/sweep-exact).
 *
 * Not in the browser: SharedArrayBuffer there needs a cross-origin-isolated page, which an embed
 * on a shop's page is not, and the viewer's default GPU sweep has no vertices to write.
 */

/** Below this many samples a build is swept on its own thread: posting it costs more than it saves. */
export const MIN_PARALLEL_SAMPLES = 20_000;
/** The most threads (the main one included) a sweep uses. */
const MAX_THREADS = 8;

export interface ParallelSweeper extends StrandSweeper {
  readonly threads: number;
  /** strands swept so far in shared sweeps, and how many of them the workers swept. */
  readonly swept: { strands: number; byWorkers: number };
  /** resolves when every worker has started (tests; a build never waits for it). */
  ready(): Promise<void>;
  /** stop the workers (tests; a CLI process may simply exit: the workers do not hold it open). */
  close(): Promise<void>;
}

export interface ParallelSweepOptions {
  /** false: the main thread only waits, the workers sweep every strand (tests of the workers' meshes). Default true. */
  mainSweeps?: boolean;
  /** builds of fewer samples are left to the building thread (default MIN_PARALLEL_SAMPLES). */
  minSamples?: number;
}

export function createParallelSweeper(threads: number, options: ParallelSweepOptions = {}): ParallelSweeper {
  const mainSweeps = options.mainSweeps ?? true;
  const minSamples = options.minSamples ?? MIN_PARALLEL_SAMPLES;
  const workers: Worker[] = [];
  const online: Promise<void>[] = [];
  for (let i = 0; i < threads - 1; i++) {
    const w = new Worker(new URL('./sweep-worker-entry.mjs', import.meta.url));
    w.unref();
    // A worker that dies only stops taking strands: the others (the main thread at least) sweep them.
    w.on('error', () => {
      const at = workers.indexOf(w);
      if (at >= 0) workers.splice(at, 1);
    });
    online.push(new Promise((resolve) => w.once('message', () => resolve())));
    workers.push(w);
  }
  const swept = { strands: 0, byWorkers: 0 };
  let frames: Float64Array = new Float64Array(0);

  function sweep(jobs: readonly StrandJob[], outputs: readonly StrandOutput[]): boolean {
    if (workers.length === 0 || samplesOf(jobs) < minSamples || !allShared(jobs, outputs)) return false;
    const control = new Int32Array(new SharedArrayBuffer(4 * CONTROL_INTS));
    const extents = new Float64Array(new SharedArrayBuffer(8 * 6 * outputs.length * workers.length));
    for (let i = 0; i < extents.length; i += 6) extents.set(emptyExtent(), i);
    // (a recursive frame's span starts, small, are copied: the view alone, not a buffer it may lie in)
    const posted = jobs.map(({ output, strand: s, at, index }) => {
      const framing = s.frames.kind === 'recursive' && !isShared(s.frames.starts) ? { ...s.frames, starts: s.frames.starts.slice() } : s.frames;
      return { output, at, index, strand: { positions: s.positions, tangents: s.tangents, offset: s.offset, count: s.count, frames: framing, repeatLength: s.repeatLength, uStart: s.uStart } };
    });
    const out = outputs.map(({ mesh, writeIndices, gpu, section }) => ({ mesh, writeIndices, gpu, section }));
    workers.forEach((w, slot) => w.postMessage({ control, extents, slot, jobs: posted, outputs: out } satisfies SweepMessage));
    if (mainSweeps) {
      for (let i = Atomics.add(control, NEXT, 1); i < jobs.length; i = Atomics.add(control, NEXT, 1)) {
        const job = jobs[i];
        frames = framesFor(frames, job.strand.offset + job.strand.count);
        sweepStrandJob(job, outputs[job.output], frames, outputs[job.output].extent);
      }
    } else {
      // only the workers sweep: wait until they have claimed every strand (a test's sweeper; a minute at most)
      const deadline = Date.now() + 60_000;
      while (Atomics.load(control, NEXT) < jobs.length && Atomics.load(control, FAILED) === 0) {
        if (Date.now() > deadline) throw new Error('the sweep workers took no strands for a minute.');
        Atomics.wait(control, ACTIVE, 0, 1);
      }
    }
    // Every strand is claimed; wait for the workers still sweeping one (they counted themselves in before claiming).
    for (let active = Atomics.load(control, ACTIVE); active !== 0; active = Atomics.load(control, ACTIVE)) Atomics.wait(control, ACTIVE, active);
    if (Atomics.load(control, FAILED) !== 0) throw new Error('a sweep worker failed (see its message above).');
    swept.strands += jobs.length;
    swept.byWorkers += Atomics.load(control, BY_WORKERS);
    for (let slot = 0; slot < workers.length; slot++) outputs.forEach((o, k) => mergeExtent(o.extent, extents, (slot * outputs.length + k) * 6));
    return true;
  }

  return {
    threads,
    swept,
    sweep,
    async ready() {
      await Promise.all(online);
    },
    async close() {
      await Promise.all(workers.splice(0).map((w) => w.terminate()));
    },
  };
}

function samplesOf(jobs: readonly StrandJob[]): number {
  let n = 0;
  for (const j of jobs) n += j.strand.count;
  return n;
}

/** Every array the workers read or write lies in shared memory (a plain one would be copied into the message, or written where no one sees it). */
function allShared(jobs: readonly StrandJob[], outputs: readonly StrandOutput[]): boolean {
  for (const o of outputs) {
    const arrays = o.gpu ? [o.gpu.samples] : [o.mesh.positions, o.mesh.normals, o.mesh.uvs, o.mesh.indices];
    if (!arrays.every(isShared)) return false;
  }
  for (const { strand: s } of jobs) {
    if (!isShared(s.positions) || !isShared(s.tangents)) return false;
  }
  return true;
}

/** Threads the CLI sweeps on: YARNLAB_THREADS if set (1: one thread), else the machine's cores, at most MAX_THREADS. */
export function sweepThreads(env: NodeJS.ProcessEnv = process.env): number {
  const asked = Number(env.YARNLAB_THREADS);
  if (env.YARNLAB_THREADS !== undefined && Number.isInteger(asked) && asked >= 1) return Math.min(asked, MAX_THREADS);
  return Math.min(availableParallelism(), MAX_THREADS);
}

let current: ParallelSweeper | null = null;

/**
 * Sweep every later build in this process on `threads` threads (shared storage on), or on one
 * (off) when threads is 1. Returns the sweeper, null for one thread.
 */
export function installParallelSweep(threads = sweepThreads(), options: ParallelSweepOptions = {}): ParallelSweeper | null {
  void current?.close();
  current = threads > 1 ? createParallelSweeper(threads, options) : null;
  setSharedStorage(current !== null);
  setStrandSweeper(current);
  return current;
}
