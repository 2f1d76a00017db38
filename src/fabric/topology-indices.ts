import type { CrossSection } from '../yarn/cross-section';
import { isShared, sharedStorage } from '../yarn/typed-array-pool';

/**
 * A CPU mesh's triangle indices, written once per topology and reused (issue 14 item 1): they
 * depend only on the section's point count and its strands' sample counts, not on where the
 * samples lie, so a slider that moves the loops, or a batch of renders of one structure, keeps
 * them. The last few topologies are kept. A kept array may be in several live fabrics at once,
 * so releaseFabric does not give it back to the pool (isKeptIndices); one transferred away
 * (the page's build worker posts its meshes) is detached and simply written again next time.
 */
const KEPT_TOPOLOGIES = 8;
/** …and at most this many bytes of them (a 100 × 100 jersey's are 46 MB, a 300 × 300 one's 415 MB: not kept). */
const KEPT_BYTES = 256 * 1024 * 1024;
let keptBytes = 0;
/** each kept array with its size when kept (a transfer detaches it to 0 bytes) */
const kept = new Map<string, { a: Uint32Array; bytes: number }>();
const keptArrays = new WeakSet<Uint32Array>();

/** The key of a mesh's topology: its section's point count and its strands' sample counts, in order. */
export function topologyKey(section: CrossSection, counts: readonly number[]): string {
  return `${section.pointCount}:${counts.join(',')}`;
}

/** The kept indices of this topology, if any are kept and still attached. */
export function keptIndices(key: string, length: number): Uint32Array | undefined {
  const k = kept.get(key);
  if (k === undefined) return undefined;
  if (k.a.length !== length || isShared(k.a) !== sharedStorage()) {
    // detached by a transfer (length 0), or kept before the pool turned to (or from) shared memory: write them afresh
    drop(key);
    return undefined;
  }
  // most recently used last, so the oldest is the first evicted
  kept.delete(key);
  kept.set(key, k);
  return k.a;
}

/** Keep freshly written indices of this topology (evicting the least recently used beyond KEPT_TOPOLOGIES or KEPT_BYTES). */
export function keepIndices(key: string, indices: Uint32Array): void {
  if (indices.byteLength > KEPT_BYTES || kept.has(key)) return;
  kept.set(key, { a: indices, bytes: indices.byteLength });
  keptArrays.add(indices);
  keptBytes += indices.byteLength;
  while (kept.size > KEPT_TOPOLOGIES || keptBytes > KEPT_BYTES) drop(kept.keys().next().value!);
}

/** Forget a kept array: it may still be in a live fabric, and from now on releasing that fabric gives it back to the pool. */
function drop(key: string): void {
  const k = kept.get(key)!;
  kept.delete(key);
  keptArrays.delete(k.a);
  keptBytes -= k.bytes;
}

export function isKeptIndices(a: Uint32Array): boolean {
  return keptArrays.has(a);
}

/** Forget every kept topology (the bench's first-build measure; tests). */
export function forgetTopologies(): void {
  for (const key of [...kept.keys()]) drop(key);
}
