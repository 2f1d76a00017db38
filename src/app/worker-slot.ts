/**
 * One lazily started worker that serves one job at a time (the build, photo and pattern clients).
 * A worker that crashes, or whose reply cannot be read, is terminated and the job in flight is
 * rejected with the client's sentence; the next job starts a fresh worker. The client makes the
 * Worker itself, so that `new Worker(new URL('./x.ts', import.meta.url))` stays a literal Vite
 * bundles.
 */
export interface WorkerSlotOptions<Reply> {
  create: () => Worker;
  onReply: (reply: Reply) => void;
  /** the job in flight, cleared: the slot rejects it when the worker fails. */
  takeActive: () => { reject: (error: Error) => void } | null;
  /** the sentences for a worker that stopped, and for a reply that could not be read. */
  crashed: () => Error;
  unreadable: () => Error;
}

export class WorkerSlot<Reply> {
  private worker: Worker | null = null;

  constructor(private readonly options: WorkerSlotOptions<Reply>) {}

  /** The worker, started on first use. */
  get(): Worker {
    if (this.worker) return this.worker;
    const o = this.options;
    const worker = o.create();
    worker.onmessage = (event: MessageEvent<Reply>) => o.onReply(event.data);
    worker.onerror = (event: ErrorEvent) => {
      event.preventDefault();
      this.fail(worker, o.crashed());
    };
    worker.onmessageerror = () => this.fail(worker, o.unreadable());
    this.worker = worker;
    return worker;
  }

  /** Stops the worker (a cancelled job, a disposed client); the next get() starts another. */
  terminate(): void {
    this.worker?.terminate();
    this.worker = null;
  }

  private fail(worker: Worker, error: Error): void {
    if (worker !== this.worker) return;
    this.terminate();
    this.options.takeActive()?.reject(error);
  }
}
