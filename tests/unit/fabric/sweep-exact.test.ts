/**
 * The shared sweep, to the last bit (issue 14 item 1): whatever is done to make the build faster
 * (bounds taken while sweeping, indices written once per topology, no per-sample allocation),
 * every family's fabrics keep exactly the vertices, normals, uvs, indices and bounds they had
 * before. sweep-exact.json holds SHA-256 hashes of those bytes, written by the build of
 * cbb9662 (before the speed work) with `YARNLAB_WRITE_SWEEP_HASHES=1 npx vitest run
 * tests/unit/fabric/sweep-exact.test.ts`; a change that moves one float by one ulp fails here.
 * The one hash written since is cable-6's, when its 3/3 cross changed shape (issue 12: the
 * crossing loops lean along the cable instead of shearing), not the sweep.
 */
import { createHash } from 'node:crypto';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { MODEL_YARNS as yarns } from '../yarn/model-yarns';
import { buildFabric, releaseFabric } from '../../../src/image/registered-build';
import { parseSpec } from '../../../src/fabric/spec';
import { WARP_KNIT_PRESETS } from '../../../src/fabric/warp-knit/presets';
import { REGISTERED_APPEARANCES } from '../../../src/image/appearance-registry';
import type { BuiltFabric } from '../../../src/fabric/built-fabric';
import { GPU_SAMPLE_FLOATS } from '../../../src/yarn/gpu-sweep';
import { installParallelSweep, type ParallelSweeper } from '../../../src/cli/parallel-sweeper';

const mesh = { samplesPerLoop: 16, radialSegments: 6 };
const knit = (extra: Record<string, unknown>): Record<string, unknown> => ({ version: 1, kind: 'weft-knit', wales: 14, courses: 12, yarns: [yarns[0]], mesh, ...extra });

const CASES: Array<[string, Record<string, unknown>]> = [
  ['jersey tube, cut edges', knit({ edges: 'cut', replicate: 'never' })],
  ['jersey grooved ribbon, selvedge', knit({ yarns: [yarns[1]], replicate: 'never' })],
  ['jersey ribbon, replicated', knit({ yarns: [yarns[2]], wales: 30, courses: 30, replicate: 'always' })],
  ['jersey plied, 24 samples, 8 segments', knit({ yarns: [yarns[3]], mesh: { samplesPerLoop: 24, radialSegments: 8 }, replicate: 'never' })],
  ['cable-6 in stripes of two yarns', knit({ wales: 20, courses: 16, yarns: yarns.slice(0, 2), chart: { preset: 'cable-6' }, stripes: ['a', 'a', 'b'], replicate: 'never' })],
  ['seed, intarsia blocks', knit({ wales: 16, courses: 12, yarns: yarns.slice(0, 2), chart: { preset: 'seed' }, blocks: { rows: ['aaaabbbb', 'bbbbaaaa'], key: { a: 'a', b: 'b' } } })],
  ...(['tricot', 'powernet'] as const).map((name): [string, Record<string, unknown>] => [
    `warp-knit ${name}`,
    { version: 1, kind: 'warp-knit', wales: 12, courses: 14, yarns, bars: WARP_KNIT_PRESETS[name].bars.map((b, i) => ({ ...b, yarn: yarns[i % yarns.length].id, twist: i === 1 ? 1.5 : 0 })), mesh },
  ]),
  ['woven twill 2/2, two weft yarns turning', { version: 1, kind: 'woven', ends: 20, picks: 18, yarns, weave: 'twill 2/2', warp: { yarns: ['a', 'd'] }, weft: { yarns: ['b', 'c'], selvedge: 'turn' }, mesh }],
  ['woven satin 5, replicated', { version: 1, kind: 'woven', ends: 40, picks: 40, yarns, weave: 'satin 5', warp: { yarns: ['a'] }, weft: { yarns: ['c'] }, mesh, replicate: 'always' }],
];

function hashOf(f: BuiltFabric): string {
  const h = createHash('sha256');
  for (const y of f.yarns) {
    // a GPU sweep's samples without the row padding, which nothing writes or reads
    for (const a of [y.mesh.positions, y.mesh.normals, y.mesh.uvs, y.mesh.indices, ...(y.gpu ? [y.gpu.samples.subarray(0, y.gpu.sampleCount * GPU_SAMPLE_FLOATS)] : [])]) h.update(new Uint8Array(a.buffer, a.byteOffset, a.byteLength));
    h.update(JSON.stringify(y.pieces.map((p) => [p.course, p.firstSample, p.sampleCount, p.firstVertex])));
  }
  h.update(JSON.stringify(f.bounds));
  return h.digest('hex');
}

const file = join(import.meta.dirname, 'sweep-exact.json');
const stored = JSON.parse(readFileSync(file, 'utf8')) as Record<string, string>;
const written: Record<string, string> = {};

describe('the sweep keeps every vertex to the last bit', () => {
  it.each(CASES)('%s', (name, doc) => {
    const spec = parseSpec(doc, REGISTERED_APPEARANCES);
    // twice: a rebuild into recycled storage (and any cached indices) is the first build's bytes
    const first = buildFabric(spec);
    const a = hashOf(first);
    releaseFabric(first);
    const second = buildFabric(spec);
    const b = hashOf(second);
    releaseFabric(second);
    expect(b).toBe(a);
    written[name] = a;
    if (process.env.YARNLAB_WRITE_SWEEP_HASHES) writeFileSync(file, JSON.stringify({ ...stored, ...written }, null, 2) + '\n');
    else expect(a, `${name}: the bytes differ from the build before the speed work`).toBe(stored[name]);
  });

  it('the hash sees one ulp', () => {
    const f = buildFabric(parseSpec(CASES[0][1], REGISTERED_APPEARANCES));
    const before = hashOf(f);
    const p = f.yarns[0].mesh.positions;
    new Uint32Array(p.buffer, p.byteOffset, p.length)[p.length >> 1]++; // the next float
    expect(hashOf(f)).not.toBe(before);
    releaseFabric(f);
  });
});

describe('on worker threads (cli/parallel-sweeper.ts), the sweep is the same to the last bit', () => {
  let sweeper: ParallelSweeper;
  beforeAll(async () => {
    // the workers sweep every strand (the main thread only waits), whatever the fabric's size
    sweeper = installParallelSweep(3, { mainSweeps: false, minSamples: 0 })!;
    await sweeper.ready();
  });
  afterAll(() => {
    installParallelSweep(1);
  });

  it.each(CASES)('%s', (name, doc) => {
    const spec = parseSpec(doc, REGISTERED_APPEARANCES);
    const before = { ...sweeper.swept };
    const f = buildFabric(spec);
    const strands = f.yarns.reduce((n, y) => n + y.pieces.length, 0);
    expect(f.yarns[0].mesh.positions.buffer).toBeInstanceOf(SharedArrayBuffer);
    expect(hashOf(f), `${name}: the workers' bytes differ from the one-thread build's`).toBe(stored[name]);
    releaseFabric(f);
    expect(sweeper.swept.strands - before.strands).toBe(strands);
    expect(sweeper.swept.byWorkers - before.byWorkers).toBe(strands);
  });

  it.each(CASES.filter((_, i) => i % 3 === 1))('the GPU sweep\'s samples of %s', (_name, doc) => {
    const spec = parseSpec(doc, REGISTERED_APPEARANCES);
    const threaded = buildFabric(spec, { sweep: 'gpu' });
    const a = hashOf(threaded);
    releaseFabric(threaded);
    installParallelSweep(1);
    const here = buildFabric(spec, { sweep: 'gpu' });
    const b = hashOf(here);
    releaseFabric(here);
    sweeper = installParallelSweep(3, { mainSweeps: false, minSamples: 0 })!;
    expect(a).toBe(b);
  });
});
