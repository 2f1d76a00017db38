import { describe, expect, it } from 'vitest';
import { buildFabric, releaseFabric } from '../../../src/image/registered-build';
import { parseSpec } from '../../../src/fabric/spec';
import { forgetTopologies, isKeptIndices } from '../../../src/fabric/topology-indices';
import { sweepIndexCount, sweepIndicesInto } from '../../../src/yarn/sweep';
import { clearPool, giveBack, pooledByteCount, takeUint32 } from '../../../src/yarn/typed-array-pool';
import { REGISTERED_APPEARANCES } from '../../../src/image/appearance-registry';

/** Indices written once per topology and reused (issue 14 item 1): the same triangles, never recycled under a live fabric. */
const spec = (extra: Record<string, unknown>) => parseSpec({ version: 1, kind: 'weft-knit', wales: 30, courses: 20, yarns: [{ id: 'a', model: 'tube' }], replicate: 'never', ...extra }, REGISTERED_APPEARANCES);

/** The triangles of a mesh of these strands, written afresh. */
function freshIndices(counts: number[], P: number): number[] {
  const section = { pointCount: P } as Parameters<typeof sweepIndexCount>[1];
  const out = new Uint32Array(counts.reduce((n, c) => n + sweepIndexCount(c, section), 0));
  let v = 0;
  let i = 0;
  for (const c of counts) {
    sweepIndicesInto(out, v, i, c, P);
    v += c * P;
    i += sweepIndexCount(c, section);
  }
  return Array.from(out);
}

describe('kept topology indices', () => {
  it('a fabric of the same topology gets the same index array, with the triangles a fresh sweep writes', () => {
    forgetTopologies();
    const a = buildFabric(spec({}));
    // the loops move (a slider), the topology does not
    const b = buildFabric(spec({ loop: { height: 5 } }));
    expect(b.yarns[0].mesh.indices).toBe(a.yarns[0].mesh.indices);
    expect(isKeptIndices(b.yarns[0].mesh.indices)).toBe(true);
    const P = b.yarns[0].mesh.positions.length / 3 / b.yarns[0].pieces.reduce((n, p) => n + p.sampleCount, 0);
    expect(Array.from(b.yarns[0].mesh.indices)).toEqual(freshIndices(b.yarns[0].pieces.map((p) => p.sampleCount), P));
    expect(b.yarns[0].mesh.positions).not.toBe(a.yarns[0].mesh.positions);
    releaseFabric(a);
    releaseFabric(b);
  });

  it('another topology gets its own; a released fabric does not give kept indices to the pool', () => {
    forgetTopologies();
    clearPool();
    const a = buildFabric(spec({}));
    const c = buildFabric(spec({ wales: 31 }));
    expect(c.yarns[0].mesh.indices).not.toBe(a.yarns[0].mesh.indices);
    const kept = a.yarns[0].mesh.indices;
    releaseFabric(a);
    // the pool took the vertices and centerlines, not the indices another build of this topology will reuse
    expect(pooledByteCount()).toBeGreaterThan(0);
    const taken = Array.from({ length: 8 }, () => takeUint32(kept.length));
    expect(taken.some((t) => t.buffer === kept.buffer)).toBe(false);
    giveBack(...taken);
    const again = buildFabric(spec({}));
    expect(again.yarns[0].mesh.indices).toBe(kept);
    releaseFabric(again);
    releaseFabric(c);
  });

  it('indices transferred away (the page\'s build worker posts them) are written again', () => {
    forgetTopologies();
    const a = buildFabric(spec({}));
    const expected = Array.from(a.yarns[0].mesh.indices);
    structuredClone(a.yarns[0].mesh.indices.buffer, { transfer: [a.yarns[0].mesh.indices.buffer as ArrayBuffer] });
    expect(a.yarns[0].mesh.indices.length).toBe(0);
    const b = buildFabric(spec({}));
    expect(Array.from(b.yarns[0].mesh.indices)).toEqual(expected);
    releaseFabric(b);
  });

  it('keeps the last 8 topologies at most, and forgets the oldest', () => {
    forgetTopologies();
    const first = buildFabric(spec({ wales: 10 }));
    const kept = first.yarns[0].mesh.indices;
    releaseFabric(first);
    for (let w = 11; w <= 18; w++) releaseFabric(buildFabric(spec({ wales: w })));
    expect(isKeptIndices(kept)).toBe(false);
    const again = buildFabric(spec({ wales: 10 }));
    expect(again.yarns[0].mesh.indices).not.toBe(kept);
    releaseFabric(again);
  });
});
