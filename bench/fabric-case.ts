/**
 * One fabric's bench case, as the family benches (warp-bench.ts, woven-bench.ts) measure it: the
 * first build in a fresh Node process (what a CLI call meets: module load and JIT warm-up of a
 * tiny build excluded, first-touch memory included) and the warm rebuild with recycled storage
 * (a slider), median of several runs.
 */
import { execFileSync } from 'node:child_process';
import { join } from 'node:path';
import type { FabricSpec, FabricStats } from '../src/fabric/spec-types';
import { buildFabric, releaseFabric } from '../src/image/registered-build';
import { medianMs } from './stats';

/** What a family bench reports per fabric. */
export interface FabricBenchResult {
  fabric: string;
  replicated: boolean;
  instances: number;
  storedVertices: number;
  vertices: number;
  controlPoints: number;
  firstBuildMs: number;
  warmMs: number;
  runs: number;
  targetMs: number;
}

/** `fn(arg)` of the bench module `module` (a path from the repository root) in a fresh Node process: its first-build ms. */
export function childFirstBuildMs(module: string, fn: string, arg: string): number {
  const script = `import('./${module}').then((m) => process.stdout.write(String(m.${fn}(${JSON.stringify(arg)}))))`;
  const root = join(import.meta.dirname, '..');
  return Number(execFileSync(process.execPath, ['--import', 'tsx', '-e', script], { cwd: root, encoding: 'utf8' }));
}

/** The first build of this process after a small warm-up build, ms (called in the child). */
export function timedFirstBuild(spec: FabricSpec, warmUp: FabricSpec): number {
  buildFabric(warmUp); // appearances generated, modules loaded
  const t0 = performance.now();
  buildFabric(spec);
  return performance.now() - t0;
}

/**
 * Median warm rebuild of `spec` (the previous fabric released first, as the page does), and the
 * stats. With `alternate`, the runs build it and `spec` by turns (a slider moved back and forth:
 * nothing kept from the last build fits).
 */
export function warmRebuild(spec: FabricSpec, runs: number, alternate?: FabricSpec): { warmMs: number; stats: FabricStats } {
  let built = buildFabric(spec);
  let turn = 0;
  const warmMs = medianMs(runs, () => {
    releaseFabric(built);
    built = buildFabric(alternate && turn++ % 2 === 0 ? alternate : spec);
  });
  const stats = built.stats;
  releaseFabric(built);
  return { warmMs: Math.round(warmMs * 10) / 10, stats };
}
