import { buildFabric, releaseFabric } from '../src/image/registered-build';
import { clearPool, setPoolLimit } from '../src/yarn/typed-array-pool';
import { installParallelSweep } from '../src/cli/parallel-sweeper';
import { catmullRomTubeBaseline, nurbsTubeBaseline } from './baselines';
import { medianMs } from './stats';
import { printPhotoBench, runPhotoBench } from './photo-bench';
import { printResponsivenessBench, runResponsivenessBench } from './responsiveness-bench';
import { printWarpBench, runWarpBench } from './warp-bench';
import { printWovenBench, runWovenBench } from './woven-bench';
import { ensureBuiltPage } from '../src/cli/built-page';
import { printBundleBench, runBundleBench } from './bundle-size';
import { BENCH_POOL_LIMIT, plainSpec, runTable1, type LoopByLoopResult, type Table1Result } from './table1';
import { PAPER_TABLE1, table1Markdown, table1MemoryLine, table1TargetLines } from './table1-format';

/**
 * `npm run bench`: Table 1 of the fuzzy-yarn paper (plain stitch) on this machine. First loop by
 * loop: our full build (NURBS sampling, frames, sweep into typed arrays) against three.js
 * NURBSCurve + TubeGeometry and CatmullRomCurve3 + TubeGeometry over the same control points and
 * tessellation, all in this one process. Then Table 1 itself (bench/table1.ts): loop-by-loop and
 * replicated times next to the paper's, vertices and GPU bytes, and 1000×1000 replicated.
 * Tube model, 24 samples per loop, 8 radial segments.
 */
const SIZES = [20, 50, 100] as const;

export interface BenchRow {
  size: string;
  controlPoints: number;
  vertices: number;
  /** rebuild with recycled storage (the previous fabric retired): the live-slider case, swept on `threads` threads. */
  yarnlabMs: number;
  /** the same rebuild swept on one thread (YARNLAB_THREADS=1). */
  yarnlabOneThreadMs: number;
  /** build into fresh memory (pool off): first-touch page faults of the ~70 MB of vertices and centerlines at 100×100 (the topology's indices are kept). */
  yarnlabColdMs: number;
  nurbsTubeMs: number;
  catmullRomTubeMs: number;
  speedupVsNurbsTube: number;
  speedupVsCatmullRomTube: number;
  coldSpeedupVsNurbsTube: number;
  coldSpeedupVsCatmullRomTube: number;
  paperLoopByLoopMs: number;
  /** the same fabric for the GPU sweep (mesh.sweep "gpu", the viewer's default): the CPU work it needs — strands, frames, packed samples — warm. */
  gpuSweepMs: number;
  /** what the GPU sweep uploads: samples, frames and section (against the CPU mesh's geometry bytes). */
  gpuSweepBytes: number;
  cpuMeshBytes: number;
}

/** Warm-up builds before a warm median: enough for the sweep workers' JIT too (a slider rebuilds many times). */
const WARMUPS = 5;

/** Median warm rebuild of a spec (the previous fabric retired each time). */
function warmRebuildMs(spec: ReturnType<typeof plainSpec>, runs: number): number {
  let built = buildFabric(spec);
  const ms = medianMs(runs, () => {
    releaseFabric(built);
    built = buildFabric(spec);
  }, WARMUPS);
  releaseFabric(built);
  return ms;
}

/** The jersey rows (`jersey[]` of `bench --json`), and the loop-by-loop builds Table 1 reuses. */
export function runJerseyBench(runs: number, log?: (line: string) => void): { rows: BenchRow[]; loopByLoop: Map<number, LoopByLoopResult>; threads: number } {
  const rows: BenchRow[] = [];
  const loopByLoop = new Map<number, LoopByLoopResult>();
  const threads = installParallelSweep()?.threads ?? 1;
  // The process's first builds run unoptimized code: a few whole builds first, so the smallest size is not measured on them.
  for (let i = 0; i < WARMUPS; i++) releaseFabric(buildFabric(plainSpec(SIZES[SIZES.length - 1], 'never')));
  for (const n of SIZES) {
    const spec = plainSpec(n, 'never');
    let built = buildFabric(spec);
    const yarnlabMs = medianMs(runs, () => {
      releaseFabric(built);
      built = buildFabric(spec);
    }, WARMUPS);
    loopByLoop.set(n, { ms: yarnlabMs, stats: built.stats });
    releaseFabric(built);
    clearPool();
    setPoolLimit(0);
    const yarnlabColdMs = medianMs(runs, () => {
      releaseFabric(built);
      built = buildFabric(spec);
    });
    setPoolLimit(BENCH_POOL_LIMIT);
    const cpuMeshBytes = built.stats.geometryBytes;
    releaseFabric(built);
    let gpu = buildFabric(spec, { sweep: 'gpu' });
    const gpuSweepMs = medianMs(runs, () => {
      releaseFabric(gpu);
      gpu = buildFabric(spec, { sweep: 'gpu' });
    }, WARMUPS);
    const gpuSweepBytes = gpu.stats.geometryBytes;
    releaseFabric(gpu);
    const r = spec.yarns[0].coreDiameter / 2;
    const baselineRuns = n >= 100 ? Math.max(5, Math.min(runs, 5)) : runs;
    const nurbs = nurbsTubeBaseline(n, n, spec.loop, r, spec.mesh.samplesPerLoop, spec.mesh.radialSegments);
    const nurbsTubeMs = medianMs(baselineRuns, () => nurbsTubeBaseline(n, n, spec.loop, r, spec.mesh.samplesPerLoop, spec.mesh.radialSegments));
    const catmullRomTubeMs = medianMs(baselineRuns, () => catmullRomTubeBaseline(n, n, spec.loop, r, spec.mesh.samplesPerLoop, spec.mesh.radialSegments));
    if (nurbs.vertices !== built.stats.vertices || nurbs.controlPoints !== built.stats.controlPoints) {
      throw new Error(`baseline and build disagree at ${n}×${n}: ${nurbs.vertices} vs ${built.stats.vertices} vertices`);
    }
    rows.push({
      size: `${n}x${n}`,
      controlPoints: built.stats.controlPoints,
      vertices: built.stats.vertices,
      yarnlabMs: round(yarnlabMs),
      yarnlabOneThreadMs: NaN,
      yarnlabColdMs: round(yarnlabColdMs),
      nurbsTubeMs: round(nurbsTubeMs),
      catmullRomTubeMs: round(catmullRomTubeMs),
      speedupVsNurbsTube: round(nurbsTubeMs / yarnlabMs),
      speedupVsCatmullRomTube: round(catmullRomTubeMs / yarnlabMs),
      coldSpeedupVsNurbsTube: round(nurbsTubeMs / yarnlabColdMs),
      coldSpeedupVsCatmullRomTube: round(catmullRomTubeMs / yarnlabColdMs),
      paperLoopByLoopMs: PAPER_TABLE1[n].loopByLoopMs,
      gpuSweepMs: round(gpuSweepMs),
      gpuSweepBytes,
      cpuMeshBytes,
    });
    log?.(`measured ${n}×${n}`);
  }
  // The one-thread rebuilds last (as warm a JIT as the threaded ones had), then back to the threads the CLI sweeps on.
  installParallelSweep(1);
  for (const [i, n] of SIZES.entries()) rows[i].yarnlabOneThreadMs = round(warmRebuildMs(plainSpec(n, 'never'), runs));
  installParallelSweep(threads);
  return { rows, loopByLoop, threads };
}

export async function runBench(options: { json: boolean; runs?: number }): Promise<BenchRow[]> {
  const runs = options.runs ?? 5;
  const { rows, loopByLoop, threads } = runJerseyBench(runs, options.json ? undefined : (line) => process.stderr.write(line + '\n'));
  const table1 = runTable1(loopByLoop, { runs, log: options.json ? undefined : (line) => process.stderr.write(line + '\n') });
  const photo = runPhotoBench({ runs });
  const warp = runWarpBench({ runs });
  const woven = runWovenBench({ runs });
  const responsiveness = await runResponsivenessBench();
  const bundle = runBundleBench(await ensureBuiltPage((line) => process.stderr.write(line + '\n')));
  if (options.json) {
    const t1 = { ...table1, loopByLoopRuns: runs, markdown: table1Markdown(table1.rows), targets: table1TargetLines(table1.rows), memory: table1MemoryLine(table1.rows) };
    process.stdout.write(JSON.stringify({ runs, threads, machine: `${process.platform} ${process.arch}, node ${process.version}`, jersey: rows, table1: t1, photo, warp, woven, responsiveness, bundle }, null, 2) + '\n');
  } else {
    printTable(rows, runs, threads);
    printTable1(table1, runs);
    printPhotoBench(photo);
    printWarpBench(warp);
    printWovenBench(woven);
    printResponsivenessBench(responsiveness);
    printBundleBench(bundle);
  }
  return rows;
}

function round(x: number): number {
  return Math.round(x * 10) / 10;
}

function printTable(rows: BenchRow[], runs: number, threads: number): void {
  const header = ['size', 'control pts', 'vertices', 'yarnlab ms', '1 thread ms', 'cold ms', 'NURBSCurve+Tube ms', 'CatmullRom+Tube ms', '× NURBS', '× CatmullRom', '× NURBS cold', '× CR cold', 'paper ms', 'GPU sweep ms', 'GPU sweep MB', 'CPU mesh MB'];
  const mb = (b: number): string => (b / 1e6).toFixed(1);
  const lines = rows.map((r) =>
    [r.size, r.controlPoints, r.vertices, r.yarnlabMs, r.yarnlabOneThreadMs, r.yarnlabColdMs, r.nurbsTubeMs, r.catmullRomTubeMs, r.speedupVsNurbsTube, r.speedupVsCatmullRomTube, r.coldSpeedupVsNurbsTube, r.coldSpeedupVsCatmullRomTube, r.paperLoopByLoopMs, r.gpuSweepMs, mb(r.gpuSweepBytes), mb(r.cpuMeshBytes)].map(String),
  );
  const widths = header.map((h, i) => Math.max(h.length, ...lines.map((l) => l[i].length)));
  const fmt = (cells: string[]): string => cells.map((c, i) => c.padStart(widths[i])).join('  ');
  process.stdout.write(`Jersey, loop by loop (tube, 24 samples/loop, 8 radial segments), median of ${runs} runs after ${WARMUPS} warm-up builds (cold: one).\n`);
  process.stdout.write(`yarnlab ms: rebuild with recycled storage (the live-slider case), swept on ${threads} thread${threads === 1 ? '' : 's'} (1 thread ms: on one); cold ms: into fresh memory (first-touch page faults included; a topology's indices, written once, are kept).\n`);
  process.stdout.write('GPU sweep ms: the build for the viewer\'s default mesh.sweep "gpu" (strands, frames, packed samples; the vertex shader makes the mesh), warm; MB: what each path uploads.\n');
  process.stdout.write(fmt(header) + '\n' + lines.map(fmt).join('\n') + '\n');
}

function printTable1(t: Table1Result, runs: number): void {
  process.stdout.write(
    '\nTable 1 of the fuzzy-yarn paper, plain stitch (tube, 24 samples/loop, 8 radial segments), ours next to the paper\'s.\n' +
      `LbL ms: loop by loop ("replicate": "never"), the warm median of ${runs} runs above. ` +
      `repl. ms: minimal-period replication ("replicate": "always"; "auto" builds 20×20 loop by loop, 400 ≤ 500 loops, as the paper does), ` +
      `warm median of ${t.replicatedRuns} runs; cold: median of ${t.coldRuns} into fresh memory (pool cleared and off).\n` +
      'GPU MB (10^6 B): vertex attributes (32 B a vertex) + Uint32 indices + 64 B per instance matrix; drawn vertices count every instance.\n\n',
  );
  process.stdout.write(table1Markdown(t.rows) + '\n');
  for (const line of table1TargetLines(t.rows)) process.stdout.write(line + '\n');
  process.stdout.write(table1MemoryLine(t.rows) + '\n\n');
}
