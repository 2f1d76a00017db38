/**
 * The page's side of the fabric build worker: one build at a time. A new build (or cancel())
 * stops the one in flight by terminating the worker — buildFabric is one synchronous
 * computation there, so no message could reach it — and the next build starts a fresh worker;
 * an idle worker is kept warm (with its typed-array pool) for the next build. A retired
 * worker-built fabric is posted back (recycle()) with its buffers transferred, so the worker
 * builds the next big fabric into memory it has already touched.
 */
import type { BuiltFabric } from '../fabric/built-fabric';
import type { FabricSpec } from '../fabric/spec-types';
import { fabricBuffers } from './fabric-build-protocol';
import type { BuildRequest, BuildWorkerReply, RecycleRequest } from './fabric-build-protocol';
import { WorkerSlot } from './worker-slot';

/** The build in flight was stopped by a newer one (or cancel()). */
export class BuildCancelledError extends Error {
  constructor() {
    super('The fabric build was cancelled.');
    this.name = 'BuildCancelledError';
  }
}

/** The typed-array pool's smallest pooled buffer (typed-array-pool.ts); smaller ones are not worth posting back. */
const MIN_RECYCLED_BYTES = 1 << 16;

interface Active {
  job: number;
  resolve(fabric: BuiltFabric): void;
  reject(error: Error): void;
  onProgress?: (fraction: number) => void;
}

export class FabricBuildClient {
  private active: Active | null = null;
  private readonly slot = new WorkerSlot<BuildWorkerReply>({
    create: () => new Worker(new URL('./fabric-build-worker.ts', import.meta.url), { type: 'module', name: 'yarnlab-build' }),
    onReply: (reply) => this.onReply(reply),
    takeActive: () => {
      const a = this.active;
      this.active = null;
      return a;
    },
    crashed: () => new Error('The fabric could not be built: the build worker stopped unexpectedly (out of memory?).'),
    unreadable: () => new Error('The fabric could not be built: its geometry could not be read from the build worker.'),
  });
  private nextJob = 1;

  get busy(): boolean {
    return this.active !== null;
  }

  /**
   * Builds `spec` in the worker; `appearances` gives each yarn's `{ aspect, coreRatio }` (the
   * worker has no appearance registry). A later build() or cancel() rejects this one with
   * BuildCancelledError; a build error rejects with the builder's sentence.
   */
  build(spec: FabricSpec, appearances: BuildRequest['appearances'], onProgress?: (fraction: number) => void): Promise<BuiltFabric> {
    this.cancel();
    const worker = this.slot.get();
    return new Promise<BuiltFabric>((resolve, reject) => {
      const job = this.nextJob++;
      this.active = { job, resolve, reject, onProgress };
      const msg: BuildRequest = { type: 'build', job, spec, appearances };
      worker.postMessage(msg);
    });
  }

  /** Stops the build in flight, if any (its promise rejects with BuildCancelledError). */
  cancel(): void {
    const a = this.active;
    if (!a) return;
    this.active = null;
    this.slot.terminate();
    a.reject(new BuildCancelledError());
  }

  /**
   * Hands a retired worker-built fabric's storage back to the worker's pool. Its typed arrays
   * are transferred (detached here): call it only when nothing reads the fabric any more.
   */
  recycle(fabric: BuiltFabric): void {
    const buffers = fabricBuffers(fabric).filter((b) => b.byteLength >= MIN_RECYCLED_BYTES);
    if (buffers.length === 0) return;
    let worker: Worker;
    try {
      worker = this.slot.get();
    } catch {
      return; // no worker: the GC takes them
    }
    const msg: RecycleRequest = { type: 'recycle', buffers };
    try {
      worker.postMessage(msg, buffers);
    } catch {
      // a buffer could not be transferred (already detached): the GC takes them
    }
  }

  dispose(): void {
    this.cancel();
    this.slot.terminate();
  }



  private onReply(msg: BuildWorkerReply): void {
    const a = this.active;
    if (!a || msg.job !== a.job) return; // a cancelled job's late message
    switch (msg.type) {
      case 'progress':
        a.onProgress?.(msg.fraction);
        return;
      case 'result':
        this.active = null;
        a.resolve(msg.fabric);
        return;
      case 'error':
        this.active = null;
        a.reject(new Error(msg.message));
        return;
    }
  }
}
