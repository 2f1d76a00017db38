/**
 * The page's side of the pattern worker (pattern-worker.ts): one pattern at a time; a newer
 * read stops the one in flight (its promise rejects with PatternCancelledError) by terminating
 * the worker, since clustering is one synchronous computation there. Where no worker can be
 * started the image is read on the page (patterns are at most 2000 × 2000 pixels).
 */
import { PatternError, type PatternRegions } from '../image/pattern-image';
import { DESIGNER_PATTERN_COLORS, readPatternImage } from './pattern-decode';
import { WorkerSlot } from './worker-slot';

export interface PatternRequest {
  type: 'pattern';
  job: number;
  blob: Blob;
  name: string;
  maxColors: number;
}

export type PatternReply = { type: 'result'; job: number; regions: PatternRegions } | { type: 'error'; job: number; message: string };

/** A pattern read that a newer one replaced. */
export class PatternCancelledError extends Error {
  constructor() {
    super('The pattern image was replaced by a newer one before it was read.');
    this.name = 'PatternCancelledError';
  }
}

interface Active {
  job: number;
  resolve(regions: PatternRegions): void;
  reject(error: Error): void;
}

export class PatternClient {
  private active: Active | null = null;
  private readonly slot = new WorkerSlot<PatternReply>({
    create: () => new Worker(new URL('./pattern-worker.ts', import.meta.url), { type: 'module', name: 'yarnlab-pattern' }),
    onReply: (reply) => this.onReply(reply),
    takeActive: () => {
      const a = this.active;
      this.active = null;
      return a;
    },
    crashed: () => new PatternError('The pattern image could not be read: the pattern worker stopped unexpectedly.'),
    unreadable: () => new PatternError('The pattern image could not be read: its regions could not be passed back.'),
  });
  private nextJob = 1;
  private noWorker = typeof Worker === 'undefined';

  /** The image's colour regions; rejects with PatternError (one sentence naming the file). */
  read(blob: Blob, name: string, maxColors = DESIGNER_PATTERN_COLORS): Promise<PatternRegions> {
    this.cancel();
    const job = this.nextJob++;
    if (this.noWorker) return this.readHere(blob, name, maxColors, job);
    let worker: Worker;
    try {
      worker = this.slot.get();
    } catch {
      this.noWorker = true; // e.g. a policy forbids workers: read on the page from now on
      return this.readHere(blob, name, maxColors, job);
    }
    return new Promise<PatternRegions>((resolve, reject) => {
      this.active = { job, resolve, reject };
      worker.postMessage({ type: 'pattern', job, blob, name, maxColors } satisfies PatternRequest);
    });
  }

  /** Stops the read in flight, if any. */
  cancel(): void {
    const a = this.active;
    if (!a) return;
    this.active = null;
    this.slot.terminate();
    a.reject(new PatternCancelledError());
  }

  private async readHere(blob: Blob, name: string, maxColors: number, job: number): Promise<PatternRegions> {
    const regions = await readPatternImage(blob, name, maxColors);
    if (job !== this.nextJob - 1) throw new PatternCancelledError();
    return regions;
  }

  private onReply(msg: PatternReply): void {
    const a = this.active;
    if (!a || msg.job !== a.job) return; // a cancelled read's late reply
    this.active = null;
    if (msg.type === 'result') a.resolve(msg.regions);
    else a.reject(new PatternError(msg.message));
  }
}
