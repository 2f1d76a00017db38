/**
 * `npm run bench`, Table 1 section (issue 4, item 6): the paper's "Plain stitch modeling time"
 * (§5.3) reproduced — loop-by-loop and minimal-period replicated builds of a plain (jersey) fabric
 * at 20×20, 50×50, 100×100 — plus 1000×1000 replicated, with control points, drawn and stored
 * vertices and the GPU bytes of the geometry. Loop-by-loop times come from the jersey section
 * (same spec, same median); this file measures the replicated builds.
 */
import { buildFabric, INSTANCE_MATRIX_BYTES, releaseFabric } from '../src/image/registered-build';
import { parseSpec } from '../src/fabric/spec';
import { SpecError } from '../src/fabric/spec-error';
import type { WeftKnitSpec, FabricStats } from '../src/fabric/spec-types';
import { clearPool, setPoolLimit } from '../src/yarn/typed-array-pool';
import { medianMs } from './stats';
import { loopByLoopTubeGeometry, PAPER_TABLE1, table1Row, type Table1Row } from './table1-format';
import { REGISTERED_APPEARANCES } from '../src/image/appearance-registry';

/** The pool limit the bench restores after a cold (pool off) measurement. */
export const BENCH_POOL_LIMIT = 768 * 1024 * 1024;

/**
 * Table 1's fabric: plain stitch, one tube yarn, 24 samples per loop, 8 radial segments, its
 * courses cut at the sides as in the paper (and as the three.js baselines build them; the
 * default selvedge turns would add 9 samples a course, 0.4 % of the vertices at 100 × 100).
 */
export function plainSpec(n: number, replicate: 'never' | 'always' | 'auto'): WeftKnitSpec {
  return parseSpec({
    version: 1,
    kind: 'weft-knit',
    wales: n,
    courses: n,
    yarns: [{ id: 'a', model: 'tube', coreDiameter: 1.0 }],
    mesh: { samplesPerLoop: 24, radialSegments: 8 },
    replicate,
    seed: 1,
    edges: 'cut',
  }, REGISTERED_APPEARANCES) as WeftKnitSpec;
}

/** A loop-by-loop build measured by the jersey section: median warm ms and the build's stats. */
export interface LoopByLoopResult {
  ms: number;
  stats: FabricStats;
}

export interface Table1Result {
  /** warm replicated runs per median (loop-by-loop: the jersey section's runs). */
  replicatedRuns: number;
  coldRuns: number;
  rows: Table1Row[];
}

export const TABLE1_SIZES = [20, 50, 100, 1000] as const;
/** Warm-up builds before each replicated median: a few more than one, so the JIT has settled on millisecond builds. */
const REPLICATED_WARMUPS = 5;

const ms3 = (x: number): number => Math.round(x * 1000) / 1000;

export function runTable1(loopByLoop: ReadonlyMap<number, LoopByLoopResult>, options: { runs: number; log?: (line: string) => void }): Table1Result {
  // Replicated builds take milliseconds: many runs cost nothing and steady the median on a busy machine.
  const replicatedRuns = Math.max(25, options.runs);
  const coldRuns = Math.max(9, options.runs);
  const rows: Table1Row[] = [];
  for (const n of TABLE1_SIZES) {
    const spec = plainSpec(n, 'always');
    const lbl = loopByLoop.get(n) ?? null;
    const expected = loopByLoopTubeGeometry(n, n, spec.mesh.samplesPerLoop, spec.mesh.radialSegments);
    let note: string | null = null;
    if (!lbl) {
      try {
        plainSpec(n, 'never');
        note = 'not measured';
      } catch (e) {
        if (!(e instanceof SpecError) || !/over the limit/.test(e.message)) throw e;
        note = 'not built: over the vertex limit';
      }
    } else if (lbl.stats.vertices !== expected.vertices || lbl.stats.geometryBytes !== expected.bytes || lbl.stats.triangles * 3 !== expected.indices) {
      throw new Error(`loop-by-loop ${n}×${n}: built ${lbl.stats.vertices} vertices / ${lbl.stats.geometryBytes} B, the formula says ${expected.vertices} / ${expected.bytes} B`);
    }

    let built = buildFabric(spec);
    const replicatedMs = medianMs(
      replicatedRuns,
      () => {
        releaseFabric(built);
        built = buildFabric(spec);
      },
      REPLICATED_WARMUPS,
    );
    releaseFabric(built);
    clearPool();
    setPoolLimit(0);
    const replicatedColdMs = medianMs(
      coldRuns,
      () => {
        releaseFabric(built);
        built = buildFabric(spec);
      },
      REPLICATED_WARMUPS,
    );
    setPoolLimit(BENCH_POOL_LIMIT);
    const s = built.stats;
    releaseFabric(built);
    if (!s.replicated) throw new Error(`replicate "always" built ${n}×${n} loop by loop`);
    if (s.triangles * 3 !== expected.indices) throw new Error(`replicated ${n}×${n} draws ${s.triangles} triangles, loop by loop ${expected.indices / 3}`);
    const paper = PAPER_TABLE1[n];
    if (paper && paper.controlPoints !== s.controlPoints) throw new Error(`${n}×${n}: ${s.controlPoints} control points, the paper ${paper.controlPoints}`);

    rows.push(
      table1Row({
        wales: n,
        courses: n,
        controlPoints: s.controlPoints,
        loopByLoopBuilt: lbl !== null,
        loopByLoopNote: note,
        loopByLoopMs: lbl ? ms3(lbl.ms) : null,
        loopByLoopVertices: lbl ? lbl.stats.vertices : expected.vertices,
        loopByLoopBytes: lbl ? lbl.stats.geometryBytes : expected.bytes,
        replicatedMs: ms3(replicatedMs),
        replicatedColdMs: ms3(replicatedColdMs),
        replicatedVertices: s.vertices,
        storedVertices: s.storedVertices,
        tile: s.tile,
        instances: s.instances,
        replicatedBytes: s.geometryBytes,
        instanceBytes: s.instances * INSTANCE_MATRIX_BYTES,
      }),
    );
    options.log?.(`measured Table 1 ${n}×${n}`);
  }
  return { replicatedRuns, coldRuns, rows };
}
