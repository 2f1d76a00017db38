import { parentPort } from 'node:worker_threads';
import { emptyExtent, framesFor, sweepStrandJob } from '../fabric/strand-job';
import { ACTIVE, BY_WORKERS, FAILED, NEXT, type SweepMessage } from './sweep-protocol';

/**
 * A sweep worker thread (parallel-sweeper.ts): claims strands of a build until none are left,
 * sweeping each in place into the shared meshes, then leaves its extents in its slot. A message
 * that arrives after the main thread has claimed every strand finds nothing to do.
 */
let frames: Float64Array = new Float64Array(0);

// tell the main thread this worker is up (ParallelSweeper.ready)
parentPort!.postMessage('online');

parentPort!.on('message', (m: SweepMessage) => {
  const { control, jobs, outputs } = m;
  Atomics.add(control, ACTIVE, 1);
  try {
    const local = outputs.map(() => emptyExtent());
    let swept = 0;
    for (let i = Atomics.add(control, NEXT, 1); i < jobs.length; i = Atomics.add(control, NEXT, 1)) {
      const job = jobs[i];
      frames = framesFor(frames, job.strand.offset + job.strand.count);
      sweepStrandJob(job, outputs[job.output], frames, local[job.output]);
      swept++;
    }
    if (swept > 0) {
      m.extents.set(local.flatMap((e) => [...e]), m.slot * outputs.length * 6);
      Atomics.add(control, BY_WORKERS, swept);
    }
  } catch (e) {
    // the main thread, blocked until ACTIVE drops, sees FAILED and throws; the reason goes to stderr
    Atomics.store(control, FAILED, 1);
    process.stderr.write(`sweep worker: ${e instanceof Error ? e.message : String(e)}\n`);
  } finally {
    Atomics.sub(control, ACTIVE, 1);
    Atomics.notify(control, ACTIVE);
  }
});
