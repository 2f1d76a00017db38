/**
 * Messages between the page and the photo worker (photo-worker.ts). No SharedArrayBuffer: a
 * run is cancelled by terminating the worker (photo-client.ts), because analyzeYarnPhoto is one
 * synchronous computation that no message could interrupt. Results come back with their pixel
 * buffers transferred, not copied.
 */
import type { YarnPhotoResult } from '../image/analyze-yarn-photo';
import type { RgbaImage } from '../yarn/appearance';

export interface PhotoCrop {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** What the designer can override; everything left out is chosen automatically. */
export interface PhotoOptions {
  threshold?: number;
  angleDeg?: number;
  crop?: PhotoCrop;
  pxPerMm?: number;
}

export interface AnalyzeRequest {
  type: 'analyze';
  job: number;
  /** identifies the photo: the worker keeps the last decoded photo and skips decoding it again. */
  key: string;
  /** the file itself (a Blob crosses to the worker without copying its bytes). */
  blob: Blob;
  name: string;
  options: PhotoOptions;
}

export type WorkerReply =
  | { type: 'progress'; job: number; fraction: number; stage: string }
  /** sent after each decode: the oriented photo's size and a small copy for the crop picker. */
  | { type: 'decoded'; job: number; key: string; width: number; height: number; preview: RgbaImage; decodeMs: number }
  | { type: 'result'; job: number; result: YarnPhotoResult; analyzeMs: number }
  | { type: 'error'; job: number; message: string; cancelled: boolean };

/** Longest side of the photo preview the worker sends back (the crop picker's thumbnail). */
export const PREVIEW_MAX_SIDE = 512;

/** Every distinct pixel buffer of a result, for the transfer list. */
export function resultBuffers(result: YarnPhotoResult): ArrayBuffer[] {
  const set = new Set<ArrayBuffer>();
  const add = (img: RgbaImage) => {
    if (img.data.buffer instanceof ArrayBuffer) set.add(img.data.buffer);
  };
  for (const m of Object.values(result.appearance.maps)) add(m);
  add(result.binarized);
  add(result.tile);
  return [...set];
}
