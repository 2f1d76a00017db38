/**
 * `npm run bench`, woven part (issue 10 item 8): a 200 × 200 (ends × picks) 2/2 twill, replicated
 * by its minimal period (replicate "auto") and built whole (replicate "never"), and a segment
 * filling fabric from a 200 × 200 pattern (presets.ts's disc and bands: not periodic, always
 * whole). Tubes, 24 samples a loop (4 per crossing), 8 radial segments. First build in a fresh
 * process and warm rebuild, as fabric-case.ts measures them. Target: warm ≤ 250 ms. A pattern's
 * relaxed layout is kept for a rebuild that changes no geometry (woven-plan.ts): the plain warm
 * rebuild measures that (a colour or fuzz slider); the sett case changes the ends' spacing every
 * rebuild, so its layout is relaxed afresh each time.
 */
import { parseSpec } from '../src/fabric/spec';
import type { FabricSpec } from '../src/fabric/spec-types';
import { segmentFillingDocument } from '../src/fabric/woven/presets';
import { REGISTERED_APPEARANCES } from '../src/image/appearance-registry';
import { childFirstBuildMs, timedFirstBuild, warmRebuild, type FabricBenchResult } from './fabric-case';

export const WOVEN_BENCH_TARGET_MS = 250;
const MESH = { samplesPerLoop: 24, radialSegments: 8 };

export type WovenCase = 'twill-auto' | 'twill-never' | 'segment-filling' | 'segment-filling-sett';

export type WovenBenchResult = FabricBenchResult;

export function wovenBenchSpec(which: WovenCase, size = 200): FabricSpec {
  if (which === 'segment-filling' || which === 'segment-filling-sett') return parseSpec({ ...segmentFillingDocument(size), mesh: MESH }, REGISTERED_APPEARANCES);
  const yarns = [
    { id: 'warp', model: 'tube', coreDiameter: 0.5, appearance: 'builtin:cotton' },
    { id: 'weft', model: 'tube', coreDiameter: 0.5, appearance: 'builtin:red' },
  ];
  return parseSpec({ version: 1, kind: 'woven', ends: size, picks: size, yarns, weave: 'twill 2/2', mesh: MESH, replicate: which === 'twill-auto' ? 'auto' : 'never' }, REGISTERED_APPEARANCES);
}

/** The first build of this process, in ms (run as a child by childFirstBuildMs). */
export function firstBuildMs(which: WovenCase): number {
  return timedFirstBuild(wovenBenchSpec(which), wovenBenchSpec(which, 8));
}

const LABEL: Record<WovenCase, string> = {
  'twill-auto': '200 × 200 twill 2/2, replicated',
  'twill-never': '200 × 200 twill 2/2, whole',
  'segment-filling': '200 × 200 segment filling (3 regions, floats), whole',
  'segment-filling-sett': '200 × 200 segment filling, the sett changed every rebuild (the layout relaxed again)',
};

/** The segment filling bench fabric with its ends 5 % further apart (a sett slider moved). */
function widerSett(spec: FabricSpec): FabricSpec {
  const woven = spec as FabricSpec & { warp: { spacing: number } };
  return { ...woven, warp: { ...woven.warp, spacing: woven.warp.spacing * 1.05 } } as FabricSpec;
}

export function runWovenBench(options: { runs?: number } = {}): WovenBenchResult[] {
  const runs = options.runs ?? 5;
  return (Object.keys(LABEL) as WovenCase[]).map((which) => {
    const firstBuild = childFirstBuildMs('bench/woven-bench.ts', 'firstBuildMs', which);
    const spec = wovenBenchSpec(which);
    const { warmMs, stats } = warmRebuild(spec, runs, which === 'segment-filling-sett' ? widerSett(spec) : undefined);
    return { fabric: LABEL[which], replicated: stats.replicated, instances: stats.instances, storedVertices: stats.storedVertices, vertices: stats.vertices, controlPoints: stats.controlPoints, firstBuildMs: Math.round(firstBuild), warmMs, runs, targetMs: WOVEN_BENCH_TARGET_MS };
  });
}

export function printWovenBench(results: readonly WovenBenchResult[]): void {
  process.stdout.write(`\nWoven (tube, 4 samples per crossing, 8 radial segments; target warm ≤ ${WOVEN_BENCH_TARGET_MS} ms):\n`);
  for (const r of results) {
    const how = r.replicated ? `${r.instances.toLocaleString('en-US')} instances, ${r.storedVertices.toLocaleString('en-US')} stored vertices` : `${r.storedVertices.toLocaleString('en-US')} vertices`;
    process.stdout.write(`  ${r.fabric} (${how}, ${r.vertices.toLocaleString('en-US')} drawn): first build in a fresh process ${r.firstBuildMs} ms; warm rebuild ${r.warmMs} ms (median of ${r.runs}${r.warmMs <= r.targetMs ? ', met' : ', NOT met'}).\n`);
  }
}
