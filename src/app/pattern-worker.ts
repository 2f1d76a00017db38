/**
 * The pattern worker: decodes a dropped pattern image and divides it into colour regions
 * (pattern-decode.ts) off the main thread — a 2000 × 2000 pattern is 4 M pixels to cluster —
 * so the page keeps drawing. One request at a time; the page stops a superseded one by
 * terminating the worker (pattern-client.ts).
 */
import { PatternError } from '../image/pattern-image';
import { readPatternImage } from './pattern-decode';
import type { PatternReply, PatternRequest } from './pattern-client';

declare const self: DedicatedWorkerGlobalScope;

self.onmessage = (event: MessageEvent<PatternRequest>) => {
  const req = event.data;
  if (req?.type !== 'pattern') return;
  readPatternImage(req.blob, req.name, req.maxColors).then(
    (regions) => self.postMessage({ type: 'result', job: req.job, regions } satisfies PatternReply),
    (error: unknown) => {
      const message = error instanceof PatternError ? error.message : `${req.name} could not be read as a pattern (${error instanceof Error ? error.message.split('\n')[0] : String(error)}).`;
      self.postMessage({ type: 'error', job: req.job, message } satisfies PatternReply);
    },
  );
};
