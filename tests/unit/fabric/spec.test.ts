import type { WeftKnitSpec } from '../../../src/fabric/spec-types';
import { describe, expect, it } from 'vitest';
import { SpecError, applyOverride, defaultSpec, parseSpec } from '../../../src/fabric/spec';
import { REGISTERED_APPEARANCES } from '../../../src/image/appearance-registry';
import { buildFabric, releaseFabric } from '../../../src/image/registered-build';

const MINIMAL = {
  version: 1,
  kind: 'weft-knit',
  wales: 20,
  courses: 20,
  yarns: [{ id: 'a', model: 'tube', coreDiameter: 1.0 }],
  mesh: { samplesPerLoop: 24, radialSegments: 8 },
  replicate: 'never',
  seed: 1,
};

function messageOf(input: unknown): string {
  try {
    parseSpec(input, REGISTERED_APPEARANCES);
  } catch (e) {
    expect(e).toBeInstanceOf(SpecError);
    return (e as Error).message;
  }
  throw new Error('expected the spec to be rejected');
}

describe('FabricSpec v1', () => {
  it('accepts the minimal document of the foundation issue as a 20×20 jersey with defaults', () => {
    const spec = parseSpec(MINIMAL, REGISTERED_APPEARANCES);
    expect(spec.wales).toBe(20);
    expect(spec.courses).toBe(20);
    expect(spec.yarns[0]).toMatchObject({ id: 'a', model: 'tube', coreDiameter: 1, appearance: 'builtin:fuzzy', color: '#ffffff' });
    // fuzzWidth "auto": from the appearance's core ratio k (builtin:fuzzy, k = 0.34): D·(1/k − 1)/2
    expect(spec.yarns[0].fuzzWidth).toBeCloseTo((1 / 0.34 - 1) / 2, 2);
    expect((spec as WeftKnitSpec).loop).toEqual({ width: 4, height: 3.3, depth: 1 });
    expect(spec.render).toEqual({ view: 'front', lighting: 'vsm', background: '#1e2226', fuzz: 'soft' });
  });

  it('takes the fuzz width from the appearance unless given: same core, longer fuzz, wider yarn', () => {
    const smooth = parseSpec({ ...MINIMAL, yarns: [{ id: 'a', coreDiameter: 2, appearance: 'builtin:smooth' }] }, REGISTERED_APPEARANCES).yarns[0];
    const fuzzy = parseSpec({ ...MINIMAL, yarns: [{ id: 'a', coreDiameter: 2, appearance: 'builtin:fuzzy', fuzzWidth: 'auto' }] }, REGISTERED_APPEARANCES).yarns[0];
    expect(smooth.coreDiameter).toBe(fuzzy.coreDiameter);
    expect(fuzzy.fuzzWidth).toBeGreaterThan(smooth.fuzzWidth);
    expect(parseSpec({ ...MINIMAL, yarns: [{ id: 'a', fuzzWidth: 0.25 }] }, REGISTERED_APPEARANCES).yarns[0].fuzzWidth).toBe(0.25);
    expect(messageOf({ ...MINIMAL, yarns: [{ id: 'a', appearance: 'photo:nope' }] })).toContain('yarns[0].appearance "photo:nope" is not loaded');
  });

  it('accepts ribbon and grooved-ribbon models', () => {
    for (const model of ['ribbon', 'grooved-ribbon']) {
      expect(parseSpec({ ...MINIMAL, yarns: [{ id: 'a', model, coreDiameter: 1 }] }, REGISTERED_APPEARANCES).yarns[0].model).toBe(model);
    }
  });

  it('keeps a flattened yarn\'s flatness, and leaves a round one without the key', () => {
    const spec = parseSpec({ ...MINIMAL, yarns: [{ id: 'a', model: 'tube', flatness: 0.5 }, { id: 'b', model: 'plied', flatness: 1 }] }, REGISTERED_APPEARANCES);
    expect(spec.yarns[0].flatness).toBe(0.5);
    expect('flatness' in spec.yarns[1]).toBe(false);
  });

  it('is idempotent: a normalized spec parses to itself', () => {
    expect(parseSpec(JSON.parse(JSON.stringify(defaultSpec(REGISTERED_APPEARANCES))), REGISTERED_APPEARANCES)).toEqual(defaultSpec(REGISTERED_APPEARANCES));
  });

  it('is idempotent with a user chart (its normalized "preset" is null)', () => {
    const spec = parseSpec({ ...MINIMAL, chart: { rows: ['ppRRpp', 'ppkkpp'] } }, REGISTERED_APPEARANCES);
    expect(parseSpec(JSON.parse(JSON.stringify(spec)), REGISTERED_APPEARANCES)).toEqual(spec);
  });

  it.each([
    [{ ...MINIMAL, wales: -3 }, 'wales must be an integer 1–2000, got -3.'],
    [{ ...MINIMAL, courses: 2.5 }, 'courses must be an integer 1–2000, got 2.5.'],
    [{ ...MINIMAL, version: 2 }, 'version must be 1, got 2.'],
    [{ ...MINIMAL, colour: 'red' }, 'colour is not a known key'],
    [{ ...MINIMAL, yarns: [{ id: 'a', model: 'rope', coreDiameter: 1 }] }, 'yarns[0].model must be one of "tube", "ribbon", "grooved-ribbon", "plied", got "rope".'],
    [{ ...MINIMAL, yarns: [{ id: 'a', coreDiameter: 0 }] }, 'yarns[0].coreDiameter must be a number 0.05–20, got 0.'],
    [{ ...MINIMAL, yarns: [{ id: 'a' }, { id: 'a' }] }, 'yarns[1].id "a" is used by an earlier yarn'],
    [{ ...MINIMAL, yarns: [{ id: 'a', model: 'tube', flatness: 0.1 }] }, 'yarns[0].flatness must be a number 0.2–1, got 0.1.'],
    [{ ...MINIMAL, yarns: [{ id: 'a', model: 'ribbon', flatness: 0.5 }] }, 'yarns[0].flatness is for "model": "tube" or "plied" only; this yarn\'s model is "ribbon"'],
    [{ ...MINIMAL, yarns: [{ id: 'a', colr: 1 }] }, 'yarns[0].colr is not a known key'],
    [{ ...MINIMAL, yarns: [] }, 'yarns must be an array of 1–16 yarns'],
    [{ ...MINIMAL, mesh: { samplesPerLoop: 2 } }, 'mesh.samplesPerLoop must be an integer 4–128, got 2.'],
    [{ ...MINIMAL, render: { view: 'top' } }, 'render.view must be one of "front", "back", "side", "iso", got "top".'],
    [{ ...MINIMAL, loop: { width: 'wide' } }, 'loop.width must be a number 0.05–200, got "wide".'],
    [{ version: 1, kind: 'woven', weave: 'twill 1/1' }, 'weave "twill 1/1" is not a weave: a twill needs at least 3 ends'],
    [{ version: 1, kind: 'woven', ends: 10, wales: 12 }, 'ends is 10 but wales is 12'],
    [{ version: 1, kind: 'woven', weave: { rows: ['+-', '+'] } }, 'weave.rows: row 2 has 1 cells, row 1 has 2'],
    [{ ...MINIMAL, wales: 2000, courses: 2000 }, 'over the limit of 60,000,000 for the GPU sweep in a loop-by-loop build'],
    [{ ...MINIMAL, wales: 500, courses: 500, mesh: { sweep: 'cpu' } }, 'over the limit of 20,000,000 for a CPU mesh (mesh.sweep "cpu")'],
    [{ ...MINIMAL, mesh: { sweep: 'webgpu' } }, 'mesh.sweep must be one of "gpu", "cpu", got "webgpu".'],
    [[1, 2], 'the spec must be a JSON object, got an array.'],
  ])('rejects %j with one sentence naming the path', (input, expected) => {
    const message = messageOf(input);
    expect(message).toContain(expected);
    expect(message.split(/\.\s/).length).toBe(1); // one sentence
  });

  it('a fabric the GPU sweep may draw but a CPU mesh could not hold: the viewer takes it, a CPU build says why not in one sentence', () => {
    // 260 × 260 loop by loop, 36 samples a loop, tube of 9 ring points: 21.9 M vertices (20 M < it ≤ 60 M)
    const doc = { version: 1, kind: 'weft-knit', wales: 260, courses: 260, replicate: 'never', edges: 'cut', yarns: [{ id: 'a', model: 'tube' }], mesh: { samplesPerLoop: 36 } };
    const spec = parseSpec(doc, REGISTERED_APPEARANCES);
    expect(spec.mesh.sweep).toBe('gpu');
    expect(() => parseSpec({ ...doc, mesh: { samplesPerLoop: 36, sweep: 'cpu' } }, REGISTERED_APPEARANCES)).toThrow(/21,904,740 vertices, over the limit of 20,000,000 for a CPU mesh/);
    expect(() => buildFabric(spec)).toThrow(SpecError);
    expect(() => buildFabric(spec)).toThrow(/21,904,740 vertices, over the limit of 20,000,000 for a CPU mesh \(exports, dumps and builds outside the viewer\); the viewer's GPU sweep draws it, up to 60,000,000;/);
    const drawn = buildFabric(spec, { sweep: 'gpu' });
    expect(drawn.stats.vertices).toBe(21_904_740);
    releaseFabric(drawn);
  });

  it('applies --set overrides with dotted and indexed paths', () => {
    const a = applyOverride(MINIMAL, 'wales=100');
    expect(parseSpec(a, REGISTERED_APPEARANCES).wales).toBe(100);
    const b = applyOverride(MINIMAL, 'yarns[0].model=ribbon');
    expect(parseSpec(b, REGISTERED_APPEARANCES).yarns[0].model).toBe('ribbon');
    const c = applyOverride(MINIMAL, 'render.view=side');
    expect(parseSpec(c, REGISTERED_APPEARANCES).render.view).toBe('side');
    expect(MINIMAL.wales).toBe(20); // input not modified
    expect(() => applyOverride(MINIMAL, 'wales')).toThrow(/key=value/);
  });
});
