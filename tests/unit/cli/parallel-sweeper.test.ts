import { afterAll, describe, expect, it } from 'vitest';
import { installParallelSweep, MIN_PARALLEL_SAMPLES, sweepThreads } from '../../../src/cli/parallel-sweeper';
import { buildFabric, releaseFabric } from '../../../src/image/registered-build';
import { parseSpec } from '../../../src/fabric/spec';
import { setSharedStorage } from '../../../src/yarn/typed-array-pool';
import { REGISTERED_APPEARANCES } from '../../../src/image/appearance-registry';

/** When the CLI's sweep goes to worker threads and when it stays on the building thread (the meshes themselves: fabric/sweep-exact.test.ts). */
const jersey = (wales: number, courses: number) => parseSpec({ version: 1, kind: 'weft-knit', wales, courses, yarns: [{ id: 'a', model: 'tube' }], replicate: 'never' }, REGISTERED_APPEARANCES);
const samplesOf = (f: ReturnType<typeof buildFabric>) => f.yarns.reduce((n, y) => n + y.pieces.reduce((m, p) => m + p.sampleCount, 0), 0);

describe('parallel sweep', () => {
  afterAll(() => {
    installParallelSweep(1);
  });

  it('YARNLAB_THREADS sets the threads (1 to 8); anything else means every core, at most 8', () => {
    expect(sweepThreads({ YARNLAB_THREADS: '1' })).toBe(1);
    expect(sweepThreads({ YARNLAB_THREADS: '3' })).toBe(3);
    expect(sweepThreads({ YARNLAB_THREADS: '99' })).toBe(8);
    const cores = sweepThreads({});
    expect(cores).toBeGreaterThanOrEqual(1);
    expect(cores).toBeLessThanOrEqual(8);
    for (const bad of ['0', '-2', '1.5', 'many', '']) expect(sweepThreads({ YARNLAB_THREADS: bad })).toBe(cores);
  });

  it('one thread installs no sweeper and plain storage', () => {
    expect(installParallelSweep(1)).toBeNull();
    const f = buildFabric(jersey(4, 4));
    expect(f.yarns[0].mesh.positions.buffer).toBeInstanceOf(ArrayBuffer);
    releaseFabric(f);
  });

  it('a fabric under MIN_PARALLEL_SAMPLES, or storage the workers cannot see, is swept on the building thread', async () => {
    const sweeper = installParallelSweep(2, { mainSweeps: false })!;
    await sweeper.ready();
    const small = buildFabric(jersey(10, 10));
    expect(samplesOf(small)).toBeLessThan(MIN_PARALLEL_SAMPLES);
    expect(sweeper.swept.strands).toBe(0);
    releaseFabric(small);
    // plain storage (as on the page): the workers would write where no one sees it
    setSharedStorage(false);
    const big = buildFabric(jersey(60, 30));
    expect(samplesOf(big)).toBeGreaterThan(MIN_PARALLEL_SAMPLES);
    expect(sweeper.swept.strands).toBe(0);
    expect(big.yarns[0].mesh.positions.buffer).toBeInstanceOf(ArrayBuffer);
    releaseFabric(big);
    setSharedStorage(true);
    const shared = buildFabric(jersey(60, 30));
    expect(sweeper.swept.byWorkers).toBe(shared.yarns[0].pieces.length);
    releaseFabric(shared);
  });
});
