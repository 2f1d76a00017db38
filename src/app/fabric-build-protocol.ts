/**
 * Messages between the page and the fabric build worker (fabric-build-worker.ts), issue 4
 * item 7. The page parses the spec (parseSpec reads the appearance registry) and sends the
 * normalized spec with, per yarn, the two numbers of its appearance the builder needs; the
 * worker runs buildFabric and sends the BuiltFabric back with every typed array TRANSFERRED,
 * not copied. Retired fabrics go back the same way (`recycle`) so the worker's typed-array pool
 * reuses their memory. No SharedArrayBuffer: a build is cancelled by terminating the worker,
 * since buildFabric is one synchronous computation no message could interrupt.
 */
import type { BuildOptions } from '../fabric/build';
import type { BuiltFabric } from '../fabric/built-fabric';
import type { FabricSpec } from '../fabric/spec-types';

/** What buildFabric needs of a yarn's appearance (`{ aspect, coreRatio }`). */
export type BuildAppearance = ReturnType<NonNullable<BuildOptions['appearanceOf']>>;

export interface BuildRequest {
  type: 'build';
  job: number;
  spec: FabricSpec;
  /** per spec yarn (by id): its appearance's aspect and core ratio. */
  appearances: Array<{ id: string; info: BuildAppearance }>;
}

/** Storage of a retired worker-built fabric, transferred back for the worker's pool. */
export interface RecycleRequest {
  type: 'recycle';
  buffers: ArrayBuffer[];
}

export type BuildWorkerRequest = BuildRequest | RecycleRequest;

export type BuildWorkerReply =
  | { type: 'progress'; job: number; fraction: number }
  | { type: 'result'; job: number; fabric: BuiltFabric }
  | { type: 'error'; job: number; message: string };

/** Smallest share of the work between two progress messages (fewer messages, same bar). */
export const PROGRESS_STEP = 0.01;

/**
 * Every distinct ArrayBuffer behind the typed arrays of `fabric` (mesh attributes, piece
 * centerlines — views that may share one buffer —, storage, instance steps and offsets, and
 * whatever typed arrays the builder adds later: the object is walked, not listed by field).
 * A buffer appears once: a transfer list naming one twice throws. Empty buffers are left
 * out (nothing to save, and a detached buffer cannot be transferred).
 */
export function fabricBuffers(fabric: BuiltFabric): ArrayBuffer[] {
  const buffers = new Set<ArrayBuffer>();
  const seen = new Set<object>();
  const stack: unknown[] = [fabric.yarns, fabric.storage];
  while (stack.length > 0) {
    const node = stack.pop();
    if (node === null || typeof node !== 'object' || seen.has(node)) continue;
    seen.add(node);
    if (ArrayBuffer.isView(node)) {
      const buffer = node.buffer;
      if (buffer instanceof ArrayBuffer && buffer.byteLength > 0) buffers.add(buffer);
      continue;
    }
    if (node instanceof ArrayBuffer) {
      if (node.byteLength > 0) buffers.add(node);
      continue;
    }
    if (Array.isArray(node)) {
      for (const item of node) if (item !== null && typeof item === 'object') stack.push(item);
      continue;
    }
    for (const value of Object.values(node)) if (value !== null && typeof value === 'object') stack.push(value);
  }
  return [...buffers];
}
