/**
 * The fabric build worker (issue 4 item 7): runs buildFabric for large specs off the main
 * thread so the page keeps drawing frames while a 1000 × 1000 fabric is built. The worker
 * cannot see the page's appearance registry, so the page sends each yarn's `{ aspect,
 * coreRatio }` with the (already normalized) spec. Results go back with their typed arrays
 * transferred; retired fabrics come back (`recycle`) and their storage joins this worker's
 * typed-array pool, so repeated big builds reuse memory instead of faulting in fresh pages.
 */
import '../fabric/weft-knit/cable-table-data'; // the worker builds every spec it is sent: the cross tables with it
import { buildFabric } from '../image/registered-build';
import type { YarnSpec } from '../fabric/spec-types';
import { adoptBuffers } from '../yarn/typed-array-pool';
import { PROGRESS_STEP, fabricBuffers } from './fabric-build-protocol';
import type { BuildAppearance, BuildRequest, BuildWorkerReply, BuildWorkerRequest } from './fabric-build-protocol';

declare const self: DedicatedWorkerGlobalScope;

function post(msg: BuildWorkerReply, transfer: Transferable[] = []): void {
  self.postMessage(msg, transfer);
}

function build(req: BuildRequest): void {
  const info = new Map<string, BuildAppearance>(req.appearances.map((a) => [a.id, a.info]));
  const appearanceOf = (yarn: YarnSpec): BuildAppearance => {
    const hit = info.get(yarn.id);
    if (!hit) throw new Error(`yarns: yarn "${yarn.id}" reached the build worker without its appearance.`);
    return hit;
  };
  let posted = 0;
  const fabric = buildFabric(req.spec, {
    appearanceOf,
    sweep: req.spec.mesh.sweep,
    onProgress: (fraction) => {
      if (!(fraction >= posted + PROGRESS_STEP) || fraction >= 1) return;
      posted = fraction;
      post({ type: 'progress', job: req.job, fraction });
    },
  });
  post({ type: 'result', job: req.job, fabric }, fabricBuffers(fabric));
}

self.onmessage = (event: MessageEvent<BuildWorkerRequest>) => {
  const req = event.data;
  if (req?.type === 'recycle') {
    adoptBuffers(req.buffers);
    return;
  }
  if (req?.type !== 'build') return;
  try {
    build(req);
  } catch (error) {
    const message = error instanceof Error ? error.message.split('\n')[0] : String(error);
    post({ type: 'error', job: req.job, message });
  }
};
