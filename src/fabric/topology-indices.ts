import type { CrossSection } from '../yarn/cross-section';
import { sharedStorage } from '../yarn/typed-array-pool';

/**
 * A CPU mesh's triangle indices, written once per topology and reused (issue 14 item 1): they
 * depend only on the section's point count and its strands' sample counts, not on where the
 * samples lie, so a slider that moves the loops, or a batch of renders of one structure, keeps
 * them. The last few topologies are kept. A kept array may be in several live fabrics at once,
 * so releaseFabric does not give it back to the pool (isKeptIndices); one transferred away
 * (the page's build worker posts its meshes) is detached and simply written again next time.
 */
const KEPT_TOPOLOGIES = 8;
const kept = new Map<string, Uint32Array>();
const keptArrays = new WeakSet<Uint32Array>();

/** The key of a mesh's topology: its section's point count and its strands' sample counts, in order. */
export function topologyKey(section: CrossSection, counts: readonly number[]): string {
  return `${section.pointCount}:${counts.join(',')}`;
}

/** The kept indices of this topology, if any are kept and still attached. */
export function keptIndices(key: string, length: number): Uint32Array | undefined {
  const a = kept.get(key);
  if (a === undefined) return undefined;
  if (a.length !== length || isShared(a) !== sharedStorage()) {
    // detached by a transfer (length 0), or kept before the pool turned to (or from) shared memory: write them afresh
    kept.delete(key);
    keptArrays.delete(a);
    return undefined;
  }
  // most recently used last, so the oldest is the first evicted
  kept.delete(key);
  kept.set(key, a);
  return a;
}

/** Keep freshly written indices of this topology (evicting the least recently used beyond KEPT_TOPOLOGIES). */
export function keepIndices(key: string, indices: Uint32Array): void {
  kept.set(key, indices);
  keptArrays.add(indices);
  while (kept.size > KEPT_TOPOLOGIES) {
    const [oldKey, oldArray] = kept.entries().next().value!;
    kept.delete(oldKey);
    // it may still be in a live fabric: from now on releasing that fabric gives it back
    keptArrays.delete(oldArray);
  }
}

const isShared = (a: Uint32Array): boolean => typeof SharedArrayBuffer !== 'undefined' && a.buffer instanceof SharedArrayBuffer;

export function isKeptIndices(a: Uint32Array): boolean {
  return keptArrays.has(a);
}

/** Forget every kept topology (the bench's first-build measure; tests). */
export function forgetTopologies(): void {
  for (const a of kept.values()) keptArrays.delete(a);
  kept.clear();
}
