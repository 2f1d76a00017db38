import { describe, expect, it } from 'vitest';
import { buildFabric, releaseFabric } from '../../../src/image/registered-build';
import { defaultSpec, parseSpec } from '../../../src/fabric/spec';
import type { FabricSpec } from '../../../src/fabric/spec-types';
import { WORKER_BUILD_THRESHOLD, builtLoops, buildsInWorker, estimateBuildWork, sectionPointsOf } from '../../../src/app/build-estimate';
import { REGISTERED_APPEARANCES } from '../../../src/image/appearance-registry';

function spec(over: Record<string, unknown>): FabricSpec {
  return parseSpec({ version: 1, kind: 'weft-knit', ...over }, REGISTERED_APPEARANCES);
}

describe('build estimate (main thread or worker)', () => {
  it('counts the section points the builder sweeps', () => {
    for (const [model, rs] of [['tube', 3], ['tube', 8], ['ribbon', 8], ['grooved-ribbon', 8]] as const) {
      // (cut edges: the courses alone; the selvedge turns add 4 % here, which the estimate leaves out)
      const s = spec({ wales: 6, courses: 5, replicate: 'never', edges: 'cut', yarns: [{ id: 'a', model }], mesh: { samplesPerLoop: 8, radialSegments: rs } });
      const built = buildFabric(s);
      expect(built.stats.vertices).toBe(s.courses * (s.wales * 8 + 1) * sectionPointsOf(model, rs));
      releaseFabric(built);
    }
  });

  it('keeps the default sample and every panel-sized fabric at the default mesh on the main thread', () => {
    expect(buildsInWorker(defaultSpec(REGISTERED_APPEARANCES))).toBe(false);
    for (const replicate of ['never', 'auto']) {
      expect(buildsInWorker(spec({ wales: 50, courses: 50, replicate }))).toBe(false);
      expect(buildsInWorker(spec({ wales: 50, courses: 50, replicate, yarns: [{ id: 'a', model: 'tube' }] }))).toBe(false);
    }
  });

  it('sends big loop-by-loop builds to the worker', () => {
    expect(buildsInWorker(spec({ wales: 100, courses: 100, replicate: 'never' }))).toBe(true);
    const big = spec({ wales: 300, courses: 300, replicate: 'never', yarns: [{ id: 'a', model: 'tube' }], mesh: { samplesPerLoop: 8, radialSegments: 3 } });
    expect(estimateBuildWork(big)).toBe(300 * (300 * 8 + 1) * (4 + 4));
    expect(buildsInWorker(big)).toBe(true);
    expect(buildsInWorker(spec({ wales: 50, courses: 50, replicate: 'never', mesh: { samplesPerLoop: 128, radialSegments: 32 }, yarns: [{ id: 'a', model: 'tube' }] }))).toBe(true);
  });

  it('counts only the proxy fabric of a replicated build, so a 1000 × 1000 stays cheap', () => {
    const cheap = { yarns: [{ id: 'a', model: 'tube' }], mesh: { samplesPerLoop: 8, radialSegments: 3 } };
    const never = spec({ wales: 1000, courses: 1000, replicate: 'never', ...cheap, mesh: { samplesPerLoop: 4, radialSegments: 3 } });
    expect(builtLoops(never)).toEqual({ wales: 1000, courses: 1000 });
    expect(buildsInWorker(never)).toBe(true);
    const auto = spec({ wales: 1000, courses: 1000, replicate: 'auto', ...cheap });
    const proxy = builtLoops(auto);
    expect(proxy.wales * proxy.courses).toBeLessThan(2500);
    expect(estimateBuildWork(auto)).toBeLessThan(WORKER_BUILD_THRESHOLD);
    const built = buildFabric(auto);
    expect(built.stats.replicated).toBe(true);
    expect(built.stats.storedVertices).toBeLessThanOrEqual(estimateBuildWork(auto));
    releaseFabric(built);
    // below the paper's 500 loops "auto" builds loop by loop
    const small = spec({ wales: 20, courses: 20, replicate: 'auto' });
    expect(builtLoops(small)).toEqual({ wales: 20, courses: 20 });
  });
});
