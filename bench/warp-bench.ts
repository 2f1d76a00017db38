/**
 * `npm run bench`, warp-knit part (issue 9 item 12): a 100 × 100 (needles × courses) 4-bar
 * powernet, full mesh (tube, 24 samples a loop, 8 radial segments), its elastane drawn 0.3,
 * replicated by the minimal period (replicate "auto": lapping repeat × threading repeat) and,
 * for comparison, built whole (replicate "never"). Reported for each: the first build in a fresh
 * Node process (what a CLI call meets: module load and JIT warm-up excluded, first-touch memory
 * included) and the warm rebuild with recycled storage (a slider), median of several runs.
 * Target: warm ≤ 150 ms.
 */
import { parseSpec } from '../src/fabric/spec';
import { WARP_KNIT_PRESETS } from '../src/fabric/warp-knit/presets';
import { REGISTERED_APPEARANCES } from '../src/image/appearance-registry';
import { childFirstBuildMs, timedFirstBuild, warmRebuild, type FabricBenchResult } from './fabric-case';

export const WARP_BENCH_TARGET_MS = 150;

export interface WarpBenchResult extends FabricBenchResult {
  replicate: 'auto' | 'never';
}

export function powernetSpec(replicate: 'auto' | 'never' = 'auto') {
  return parseSpec(
    {
      version: 1,
      kind: 'warp-knit',
      wales: 100,
      courses: 100,
      yarns: [
        { id: 'ground', model: 'tube', coreDiameter: 1, appearance: 'builtin:smooth' },
        { id: 'elastane', model: 'tube', coreDiameter: 0.7, appearance: 'builtin:red' },
      ],
      bars: WARP_KNIT_PRESETS.powernet.bars.map((b, i) => ({ ...b, yarn: i < 2 ? 'ground' : 'elastane', draw: i < 2 ? 0 : 0.3 })),
      mesh: { samplesPerLoop: 24, radialSegments: 8 },
      replicate,
    },
    REGISTERED_APPEARANCES,
  );
}

/** The first build of this process, in ms (run as a child: `node bin/… --warp-first-build`). */
export function firstBuildMs(replicate: 'auto' | 'never'): number {
  const spec = powernetSpec(replicate);
  return timedFirstBuild(spec, parseSpec({ ...spec, wales: 2, courses: 2 }, REGISTERED_APPEARANCES));
}

export function runWarpBench(options: { runs?: number } = {}): WarpBenchResult[] {
  return (['auto', 'never'] as const).map((replicate) => runCase(replicate, options.runs ?? 5));
}

function runCase(replicate: 'auto' | 'never', runs: number): WarpBenchResult {
  const first = childFirstBuildMs('bench/warp-bench.ts', 'firstBuildMs', replicate);
  const { warmMs, stats: s } = warmRebuild(powernetSpec(replicate), runs);
  const result: WarpBenchResult = {
    fabric: '100 × 100 4-bar powernet, elastane drawn 0.3',
    replicate,
    replicated: s.replicated,
    instances: s.instances,
    storedVertices: s.storedVertices,
    vertices: s.vertices,
    controlPoints: s.controlPoints,
    firstBuildMs: Math.round(first),
    warmMs,
    runs,
    targetMs: WARP_BENCH_TARGET_MS,
  };
  return result;
}

export function printWarpBench(results: readonly WarpBenchResult[]): void {
  const r0 = results[0];
  process.stdout.write(`\nWarp knit, ${r0.fabric} (tube, 24 samples/loop, 8 radial segments): ${r0.vertices.toLocaleString('en-US')} vertices drawn, ${r0.controlPoints.toLocaleString('en-US')} control points.\n`);
  for (const r of results) {
    const how = r.replicated ? `replicated (${r.instances.toLocaleString('en-US')} instances, ${r.storedVertices.toLocaleString('en-US')} stored vertices)` : 'whole (loop by loop)';
    const target = r.replicate === 'auto' ? `; target ≤ ${r.targetMs} ms${r.warmMs <= r.targetMs ? ', met' : ', NOT met'}` : '';
    process.stdout.write(`  ${how}: first build in a fresh process ${r.firstBuildMs} ms; warm rebuild ${r.warmMs} ms (median of ${r.runs}${target}).\n`);
  }
}
