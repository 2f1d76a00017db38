/**
 * The page's side of the photo worker: one job at a time. A new job cancels the one in flight
 * by terminating the worker (the analysis is one synchronous computation there, so no message
 * could reach it) and starting a fresh one; an idle worker is kept, with its decoded photo, so
 * a threshold or crop change on the same photo skips decoding.
 */
import type { YarnPhotoResult } from '../image/analyze-yarn-photo';
import { PhotoCancelledError, PhotoError } from '../image/photo-error';
import type { RgbaImage } from '../yarn/appearance';
import type { AnalyzeRequest, PhotoOptions, WorkerReply } from './photo-protocol';
import { WorkerSlot } from './worker-slot';

export interface PhotoJob {
  key: string;
  blob: Blob;
  name: string;
  options: PhotoOptions;
  onProgress?(fraction: number, stage: string): void;
  onDecoded?(photo: { width: number; height: number; preview: RgbaImage }): void;
}

export interface AnalyzedPhoto {
  result: YarnPhotoResult;
  analyzeMs: number;
  /** decode time in the worker (ms), when this job decoded the photo (null: it was cached). */
  decodeMs: number | null;
  /** performance.now() when the job was posted and when its result reached the page. */
  postedAt: number;
  receivedAt: number;
}

interface Active {
  job: number;
  spec: PhotoJob;
  decodeMs: number | null;
  postedAt: number;
  resolve(value: AnalyzedPhoto): void;
  reject(error: Error): void;
}

export class PhotoClient {
  private active: Active | null = null;
  private readonly slot = new WorkerSlot<WorkerReply>({
    create: () => new Worker(new URL('./photo-worker.ts', import.meta.url), { type: 'module', name: 'yarnlab-photo' }),
    onReply: (reply) => this.onReply(reply),
    takeActive: () => {
      const a = this.active;
      this.active = null;
      return a;
    },
    crashed: () => new PhotoError('The photo could not be analysed: the photo worker stopped unexpectedly.'),
    unreadable: () => new PhotoError('The photo could not be analysed: its result could not be read.'),
  });
  private nextJob = 1;

  get busy(): boolean {
    return this.active !== null;
  }

  /** Analyses `job` in the worker; a later call (or cancel()) rejects this one with PhotoCancelledError. */
  analyze(job: PhotoJob): Promise<AnalyzedPhoto> {
    this.cancel();
    const worker = this.slot.get();
    return new Promise<AnalyzedPhoto>((resolve, reject) => {
      const id = this.nextJob++;
      this.active = { job: id, spec: job, decodeMs: null, postedAt: performance.now(), resolve, reject };
      const msg: AnalyzeRequest = { type: 'analyze', job: id, key: job.key, blob: job.blob, name: job.name, options: job.options };
      worker.postMessage(msg);
    });
  }

  /** Stops the job in flight, if any (its promise rejects with PhotoCancelledError). */
  cancel(): void {
    const a = this.active;
    if (!a) return;
    this.active = null;
    this.slot.terminate();
    a.reject(new PhotoCancelledError());
  }

  dispose(): void {
    this.cancel();
    this.slot.terminate();
  }



  private onReply(msg: WorkerReply): void {
    const a = this.active;
    if (!a || msg.job !== a.job) return; // a cancelled job's late message
    switch (msg.type) {
      case 'progress':
        a.spec.onProgress?.(msg.fraction, msg.stage);
        return;
      case 'decoded':
        a.decodeMs = msg.decodeMs;
        a.spec.onDecoded?.({ width: msg.width, height: msg.height, preview: msg.preview });
        return;
      case 'result':
        this.active = null;
        a.resolve({ result: msg.result, analyzeMs: msg.analyzeMs, decodeMs: a.decodeMs, postedAt: a.postedAt, receivedAt: performance.now() });
        return;
      case 'error':
        this.active = null;
        a.reject(msg.cancelled ? new PhotoCancelledError() : new PhotoError(msg.message));
        return;
    }
  }
}
