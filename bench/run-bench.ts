import { buildFabric, releaseFabric } from '../src/fabric/build';
import { clearPool, setPoolLimit } from '../src/yarn/typed-array-pool';
import { parseSpec } from '../src/fabric/spec';
import { catmullRomTubeBaseline, nurbsTubeBaseline } from './baselines';
import { medianMs } from './stats';
import { printPhotoBench, runPhotoBench } from './photo-bench';

/**
 * `npm run bench`: Table 1 of the fuzzy-yarn paper (plain stitch, loop by loop) on this machine:
 * our full build (NURBS sampling, frames, sweep into typed arrays) against three.js NURBSCurve +
 * TubeGeometry and CatmullRomCurve3 + TubeGeometry over the same control points and tessellation,
 * all in this one process. Tube model, 24 samples per loop, 8 radial segments.
 */
const SIZES = [20, 50, 100] as const;
/** Table 1 of the fuzzy-yarn paper, loop-by-loop modelling time (ms). */
const PAPER_MS: Record<number, number> = { 20: 163, 50: 733, 100: 3627 };

export interface BenchRow {
  size: string;
  controlPoints: number;
  vertices: number;
  /** rebuild with recycled storage (the previous fabric retired): the live-slider case. */
  yarnlabMs: number;
  /** build into fresh memory (pool off): includes first-touch page faults of ~115 MB at 100×100. */
  yarnlabColdMs: number;
  nurbsTubeMs: number;
  catmullRomTubeMs: number;
  speedupVsNurbsTube: number;
  speedupVsCatmullRomTube: number;
  coldSpeedupVsNurbsTube: number;
  coldSpeedupVsCatmullRomTube: number;
  paperLoopByLoopMs: number;
}

export async function runBench(options: { json: boolean; runs?: number }): Promise<BenchRow[]> {
  const runs = options.runs ?? 5;
  const rows: BenchRow[] = [];
  for (const n of SIZES) {
    const spec = parseSpec({
      version: 1,
      kind: 'weft-knit',
      wales: n,
      courses: n,
      yarns: [{ id: 'a', model: 'tube', coreDiameter: 1.0 }],
      mesh: { samplesPerLoop: 24, radialSegments: 8 },
      replicate: 'never',
      seed: 1,
    });
    let built = buildFabric(spec);
    const yarnlabMs = medianMs(runs, () => {
      releaseFabric(built);
      built = buildFabric(spec);
    });
    releaseFabric(built);
    clearPool();
    setPoolLimit(0);
    const yarnlabColdMs = medianMs(runs, () => {
      releaseFabric(built);
      built = buildFabric(spec);
    });
    setPoolLimit(768 * 1024 * 1024);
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
      yarnlabColdMs: round(yarnlabColdMs),
      nurbsTubeMs: round(nurbsTubeMs),
      catmullRomTubeMs: round(catmullRomTubeMs),
      speedupVsNurbsTube: round(nurbsTubeMs / yarnlabMs),
      speedupVsCatmullRomTube: round(catmullRomTubeMs / yarnlabMs),
      coldSpeedupVsNurbsTube: round(nurbsTubeMs / yarnlabColdMs),
      coldSpeedupVsCatmullRomTube: round(catmullRomTubeMs / yarnlabColdMs),
      paperLoopByLoopMs: PAPER_MS[n],
    });
    if (!options.json) process.stderr.write(`measured ${n}×${n}\n`);
  }
  const photo = runPhotoBench({ runs });
  if (options.json) {
    process.stdout.write(JSON.stringify({ runs, machine: `${process.platform} ${process.arch}, node ${process.version}`, jersey: rows, photo }, null, 2) + '\n');
  } else {
    printTable(rows, runs);
    printPhotoBench(photo);
  }
  return rows;
}

function round(x: number): number {
  return Math.round(x * 10) / 10;
}

function printTable(rows: BenchRow[], runs: number): void {
  const header = ['size', 'control pts', 'vertices', 'yarnlab ms', 'cold ms', 'NURBSCurve+Tube ms', 'CatmullRom+Tube ms', '× NURBS', '× CatmullRom', '× NURBS cold', '× CR cold', 'paper ms'];
  const lines = rows.map((r) =>
    [r.size, r.controlPoints, r.vertices, r.yarnlabMs, r.yarnlabColdMs, r.nurbsTubeMs, r.catmullRomTubeMs, r.speedupVsNurbsTube, r.speedupVsCatmullRomTube, r.coldSpeedupVsNurbsTube, r.coldSpeedupVsCatmullRomTube, r.paperLoopByLoopMs].map(String),
  );
  const widths = header.map((h, i) => Math.max(h.length, ...lines.map((l) => l[i].length)));
  const fmt = (cells: string[]): string => cells.map((c, i) => c.padStart(widths[i])).join('  ');
  process.stdout.write(`Jersey, loop by loop (tube, 24 samples/loop, 8 radial segments), median of ${runs} runs after a warm-up.\n`);
  process.stdout.write('yarnlab ms: rebuild with recycled storage (the live-slider case); cold ms: into fresh memory (first-touch page faults included).\n');
  process.stdout.write(fmt(header) + '\n' + lines.map(fmt).join('\n') + '\n');
}
