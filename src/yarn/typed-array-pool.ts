/**
 * Recycled typed-array storage for fabric geometry.
 *
 * A 100×100 jersey is ~115 MB of vertex and index data. Fresh memory is expensive the first time
 * it is written (page faults and zeroing: ~300 ms for 115 MB on our 2-core VMs, against ~30 ms
 * to write the same data into memory already touched), and a live slider rebuilds the fabric every
 * frame. So builders take their big arrays from this pool, and whoever retires a fabric (the
 * viewer when it replaces one, the benchmark between runs) gives them back.
 *
 * Arrays handed out are NOT zeroed: callers must write every element. Buffers are kept in
 * power-of-two size classes; small arrays bypass the pool.
 *
 * With shared storage on (setSharedStorage, the CLI's parallel sweep: cli/parallel-sweeper.ts)
 * every array, small ones too, lies in a SharedArrayBuffer, so worker threads can write a
 * build's meshes in place. Off (the page: SharedArrayBuffer needs cross-origin isolation, and
 * the build worker transfers its buffers), plain ArrayBuffers.
 */

const MIN_POOLED_BYTES = 1 << 16;
let limitBytes = 768 * 1024 * 1024;
let pooledBytes = 0;
let shared = false;
const free = new Map<number, ArrayBufferLike[]>();
const inPool = new WeakSet<ArrayBufferLike>();
/** buffers this pool handed out, so foreign arrays are never adopted. */
const ours = new WeakSet<ArrayBufferLike>();

/** Hand out SharedArrayBuffer-backed arrays from now on (or plain ones again); the pool is emptied. */
export function setSharedStorage(on: boolean): void {
  if (on && typeof SharedArrayBuffer === 'undefined') throw new Error('SharedArrayBuffer is not available here.');
  if (on !== shared) clearPool();
  shared = on;
}

export function sharedStorage(): boolean {
  return shared;
}

/** Whether an array (or a buffer) lies in shared memory (false where SharedArrayBuffer does not exist). */
export function isShared(a: ArrayBufferView | ArrayBufferLike): boolean {
  const buffer = ArrayBuffer.isView(a) ? a.buffer : a;
  return typeof SharedArrayBuffer !== 'undefined' && buffer instanceof SharedArrayBuffer;
}

function freshBuffer(bytes: number): ArrayBufferLike {
  return shared ? new SharedArrayBuffer(bytes) : new ArrayBuffer(bytes);
}

function sizeClass(bytes: number): number {
  return 2 ** Math.ceil(Math.log2(Math.max(bytes, MIN_POOLED_BYTES)));
}

function takeBuffer(bytes: number): ArrayBufferLike {
  const cls = sizeClass(bytes);
  const list = free.get(cls);
  const reused = list?.pop();
  if (reused) {
    inPool.delete(reused);
    pooledBytes -= cls;
    return reused;
  }
  const fresh = freshBuffer(cls);
  ours.add(fresh);
  return fresh;
}

export function takeFloat32(length: number): Float32Array {
  if (length * 4 < MIN_POOLED_BYTES) return shared ? new Float32Array(freshBuffer(length * 4)) : new Float32Array(length);
  return new Float32Array(takeBuffer(length * 4), 0, length);
}

export function takeFloat64(length: number): Float64Array {
  if (length * 8 < MIN_POOLED_BYTES) return shared ? new Float64Array(freshBuffer(length * 8)) : new Float64Array(length);
  return new Float64Array(takeBuffer(length * 8), 0, length);
}

export function takeUint32(length: number): Uint32Array {
  if (length * 4 < MIN_POOLED_BYTES) return shared ? new Uint32Array(freshBuffer(length * 4)) : new Uint32Array(length);
  return new Uint32Array(takeBuffer(length * 4), 0, length);
}

/**
 * Return arrays' storage to the pool. The arrays (and every view of their buffers) must not be
 * used afterwards. Arrays not from this pool, and buffers already returned, are ignored.
 */
export function giveBack(...arrays: ArrayBufferView[]): void {
  for (const a of arrays) {
    const buffer = a.buffer;
    if (!ours.has(buffer) || inPool.has(buffer) || isShared(buffer) !== shared) continue;
    const cls = buffer.byteLength;
    if (pooledBytes + cls > limitBytes) continue; // let the GC have it
    let list = free.get(cls);
    if (!list) free.set(cls, (list = []));
    list.push(buffer);
    inPool.add(buffer);
    pooledBytes += cls;
  }
}

/** Cap the bytes kept for reuse (0 disables pooling of returned buffers). */
export function setPoolLimit(bytes: number): void {
  limitBytes = Math.max(0, bytes);
  if (pooledBytes > limitBytes) clearPool();
}

export function clearPool(): void {
  free.clear();
  pooledBytes = 0;
}

export function pooledByteCount(): number {
  return pooledBytes;
}

/**
 * Take in buffers another realm's pool handed out: a fabric built in the build worker and
 * retired on the page comes back to the worker transferred (fabric-build-client.ts), as new
 * ArrayBuffer objects this pool never saw. Buffers of a pooled size class join the pool as if
 * this pool had handed them out; others are left to the GC.
 */
export function adoptBuffers(buffers: Iterable<ArrayBuffer>): void {
  for (const buffer of buffers) {
    const bytes = buffer.byteLength;
    if (bytes < MIN_POOLED_BYTES || sizeClass(bytes) !== bytes) continue;
    ours.add(buffer);
    giveBack(new Uint8Array(buffer));
  }
}
