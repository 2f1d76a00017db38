import { describe, expect, it } from 'vitest';
import { buildFabric, releaseFabric } from '../../../src/image/registered-build';
import type { BuiltFabric } from '../../../src/fabric/built-fabric';
import { parseSpec } from '../../../src/fabric/spec';
import { fabricBuffers } from '../../../src/app/fabric-build-protocol';
import { adoptBuffers, clearPool, pooledByteCount, takeFloat32 } from '../../../src/yarn/typed-array-pool';
import { REGISTERED_APPEARANCES } from '../../../src/image/appearance-registry';

const spec = parseSpec({
  version: 1,
  kind: 'weft-knit',
  wales: 12,
  courses: 9,
  replicate: 'never',
  yarns: [{ id: 'a', model: 'tube' }, { id: 'b', model: 'ribbon' }],
  mesh: { samplesPerLoop: 8, radialSegments: 3 },
}, REGISTERED_APPEARANCES);

describe('fabricBuffers (the build worker transfer list)', () => {
  it('lists every buffer behind the fabric once, shared centerline buffers included', () => {
    const built = buildFabric(spec);
    const buffers = fabricBuffers(built);
    expect(new Set(buffers).size).toBe(buffers.length);
    const expected = new Set<ArrayBuffer>();
    for (const y of built.yarns) {
      for (const a of [y.mesh.positions, y.mesh.normals, y.mesh.uvs, y.mesh.indices, ...y.centerlines, ...y.pieces.map((p) => p.centerline)]) {
        expected.add(a.buffer as ArrayBuffer);
      }
      if (y.instances) expected.add(y.instances.steps.buffer as ArrayBuffer).add(y.instances.offsets.buffer as ArrayBuffer);
    }
    for (const s of built.storage) expected.add(s.buffer as ArrayBuffer);
    for (const b of expected) if (b.byteLength === 0) expected.delete(b); // nothing to transfer
    expect(buffers.length).toBe(expected.size);
    for (const b of buffers) expect(expected.has(b)).toBe(true);
    // the centerlines are views of one buffer: it is listed once, not once per course
    const centerlineBuffers = new Set(built.yarns.flatMap((y) => y.centerlines.map((c) => c.buffer)));
    expect(centerlineBuffers.size).toBeLessThan(built.yarns.reduce((n, y) => n + y.centerlines.length, 0));
    releaseFabric(built);
  });

  it('finds typed arrays wherever they sit (instances) and skips empty buffers', () => {
    const built = buildFabric(spec);
    const steps = new Int32Array([0, 0, 1, 2]);
    const offsets = new Float32Array(6);
    const offsetsMm = new Float64Array(6);
    built.yarns[0].instances = { count: 2, steps, offsets, offsetsMm };
    built.storage.push(new Float32Array(0));
    const buffers = fabricBuffers(built);
    expect(buffers).toContain(steps.buffer);
    expect(buffers).toContain(offsets.buffer);
    expect(buffers).toContain(offsetsMm.buffer);
    expect(buffers.every((b) => b.byteLength > 0)).toBe(true);
  });

  it('is a valid transfer list: the clone equals the fabric and the original is detached', () => {
    const built = buildFabric(spec);
    const positions = Float32Array.from(built.yarns[0].mesh.positions);
    const centerline = Float64Array.from(built.yarns[1].pieces[2].centerline);
    const copy = structuredClone(built, { transfer: fabricBuffers(built) }) as BuiltFabric;
    expect(built.yarns[0].mesh.positions.length).toBe(0);
    expect(Array.from(copy.yarns[0].mesh.positions)).toEqual(Array.from(positions));
    expect(Array.from(copy.yarns[1].pieces[2].centerline)).toEqual(Array.from(centerline));
    // views that shared a buffer still share it on the other side
    expect(copy.yarns[1].pieces[2].centerline).toBe(copy.yarns[1].centerlines[2]);
    expect(copy.yarns[0].centerlines[0].buffer).toBe(copy.yarns[0].centerlines[1].buffer);
    expect(copy.stats).toEqual(built.stats);
  });
});

describe('adoptBuffers (retired worker fabrics back into the worker pool)', () => {
  it('adopts transferred-back buffers of pooled size classes so the next build reuses them', () => {
    clearPool();
    const built = buildFabric(parseSpec({ version: 1, kind: 'weft-knit', wales: 40, courses: 40, replicate: 'never', yarns: [{ id: 'a', model: 'tube' }] }, REGISTERED_APPEARANCES));
    const buffers = fabricBuffers(built);
    // what the page posts back: new ArrayBuffer objects this pool never handed out
    const back = structuredClone(buffers, { transfer: buffers });
    const pooled = back.filter((b) => b.byteLength >= 1 << 16);
    expect(pooled.length).toBeGreaterThan(0);
    const before = pooledByteCount(); // the build's scratch arrays
    adoptBuffers(back);
    expect(pooledByteCount() - before).toBe(pooled.reduce((n, b) => n + b.byteLength, 0));
    const biggest = pooled.reduce((a, b) => (b.byteLength > a.byteLength ? b : a));
    const reused = takeFloat32(biggest.byteLength / 4);
    expect(pooled).toContain(reused.buffer); // an adopted buffer, not fresh memory
    expect(reused.buffer.byteLength).toBe(biggest.byteLength);
    clearPool();
  });

  it('ignores buffers of no size class', () => {
    clearPool();
    adoptBuffers([new ArrayBuffer(1000), new ArrayBuffer((1 << 16) + 4)]);
    expect(pooledByteCount()).toBe(0);
  });
});
