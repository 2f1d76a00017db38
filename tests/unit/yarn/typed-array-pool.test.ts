import { describe, expect, it } from 'vitest';
import { buildFabric, releaseFabric } from '../../../src/image/registered-build';
import { parseSpec } from '../../../src/fabric/spec';
import { clearPool, giveBack, pooledByteCount, setSharedStorage, takeFloat32, takeFloat64, takeUint32 } from '../../../src/yarn/typed-array-pool';
import { REGISTERED_APPEARANCES } from '../../../src/image/appearance-registry';

describe('typed-array pool', () => {
  it('recycles a returned buffer for the next request of its size class', () => {
    clearPool();
    const a = takeFloat32(100_000);
    expect(a.length).toBe(100_000);
    const buffer = a.buffer;
    giveBack(a);
    expect(pooledByteCount()).toBeGreaterThan(0);
    const b = takeFloat32(90_000);
    expect(b.buffer).toBe(buffer);
    expect(pooledByteCount()).toBe(0);
  });

  it('ignores foreign arrays and double returns', () => {
    clearPool();
    giveBack(new Float32Array(1_000_000));
    expect(pooledByteCount()).toBe(0);
    const a = takeUint32(50_000);
    giveBack(a);
    const once = pooledByteCount();
    giveBack(a);
    expect(pooledByteCount()).toBe(once);
  });

  it('a rebuild into recycled (dirty) storage equals a build into fresh memory', () => {
    const big = parseSpec({ version: 1, kind: 'weft-knit', wales: 12, courses: 12, yarns: [{ id: 'a', model: 'tube' }, { id: 'b', model: 'grooved-ribbon' }] }, REGISTERED_APPEARANCES);
    const small = parseSpec({ version: 1, kind: 'weft-knit', wales: 9, courses: 11, yarns: [{ id: 'a', model: 'grooved-ribbon' }, { id: 'b', model: 'tube' }] }, REGISTERED_APPEARANCES);
    clearPool();
    const fresh = buildFabric(small);
    const first = buildFabric(big);
    releaseFabric(first);
    const recycled = buildFabric(small);
    expect(recycled.yarns.length).toBe(fresh.yarns.length);
    recycled.yarns.forEach((y, i) => {
      const f = fresh.yarns[i];
      expect(Array.from(y.mesh.positions)).toEqual(Array.from(f.mesh.positions));
      expect(Array.from(y.mesh.normals)).toEqual(Array.from(f.mesh.normals));
      expect(Array.from(y.mesh.uvs)).toEqual(Array.from(f.mesh.uvs));
      expect(Array.from(y.mesh.indices)).toEqual(Array.from(f.mesh.indices));
      expect(y.centerlines.map((c) => Array.from(c))).toEqual(f.centerlines.map((c) => Array.from(c)));
    });
  });

  it('hands out shared memory while shared storage is on, small arrays too, and pools only the kind in use', () => {
    const plain = takeFloat32(100_000);
    setSharedStorage(true);
    try {
      const big = takeFloat64(100_000);
      const small = takeUint32(10);
      expect(big.buffer).toBeInstanceOf(SharedArrayBuffer);
      expect(small.buffer).toBeInstanceOf(SharedArrayBuffer);
      giveBack(plain); // taken before: a plain buffer must not come out of a shared pool
      expect(pooledByteCount()).toBe(0);
      giveBack(big);
      expect(pooledByteCount()).toBeGreaterThan(0);
      expect(takeFloat64(90_000).buffer).toBe(big.buffer);
    } finally {
      setSharedStorage(false);
    }
    expect(pooledByteCount()).toBe(0);
    expect(takeFloat32(10).buffer).toBeInstanceOf(ArrayBuffer);
  });
});
