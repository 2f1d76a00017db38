/**
 * Searches the warp of one cable cross size (stitch-loops.ts CrossWarp, CROSS_WARPS) before its
 * relaxation: a random walk (steps shrinking) over the warp's parameters on the training
 * fabrics of scripts/relax-cable-offsets.ts (a lone n/n right and left cross between purl
 * borders, and the presets using the size), without the size's relaxed table. The score wants no
 * loop drawn through the wrong way and no group-order error, every crossing loop's legs opening
 * at least 25° unless told (stitch-geometry.ts narrowestCrossingV), no sinker step over 1.9 wales
 * (widestSinkerStep), then the most clearance (what the relaxation has to do is less). It prints
 * every improvement; the last line's warp goes into CROSS_WARPS, then
 * `npx tsx scripts/relax-cable-offsets.ts <n> …` from a zero table (remove the size's table from
 * cable-offsets.json first).
 *
 *   npx tsx scripts/search-cable-warp.ts <n> [iterations] [start warp as JSON] [seed] [V wanted, degrees: 25]
 */
import { STITCH_LOOP_DEFAULTS, crossWarp, type CrossWarp } from '../src/fabric/weft-knit/stitch-loops';
import { defaultWeftLoop } from '../src/fabric/weft-knit/weft-loop';
import { crossMeasures, crossTrainingCharts, fabric } from '../tests/unit/fabric/stitch-geometry';

const n = Number(process.argv[2] ?? 3);
const iterations = Number(process.argv[3] ?? 200);
const cable = STITCH_LOOP_DEFAULTS.cable;
/** Step scale of each parameter (a whole step at the start of the walk). */
const SCALE: Record<keyof CrossWarp, number> = { center: 1, spread: 2, lift: 3, drop: 1, liftSpread: 1, stagger: 0.3, bend: 1, loopShare: 1 };
const KEYS = Object.keys(SCALE) as (keyof CrossWarp)[];
const given = process.argv[4] ? (JSON.parse(process.argv[4]) as CrossWarp) : crossWarp(cable, n);
const start = Object.fromEntries(KEYS.map((k) => [k, given[k]])) as unknown as CrossWarp;
let seed = Number(process.argv[5] ?? 11);
const V_TARGET = Number(process.argv[6] ?? 25);
const random = (): number => (seed = (seed * 16807) % 2147483647) / 2147483647;

(cable.offsets as unknown[])[n] = undefined;
const sizes = cable.sizes as (CrossWarp | undefined)[];
const loop = defaultWeftLoop(1);
const train = crossTrainingCharts(n);

function score(warp: CrossWarp): { score: number; line: string } {
  sizes[n] = warp;
  let total = 0;
  let line = '';
  for (const { name, rows } of train) {
    const { clearance: min, errors, v, step } = crossMeasures(fabric(rows, loop), loop.width);
    total += -10 * errors - 5 * Math.max(0, V_TARGET - v) - 20 * Math.max(0, step - 1.9) + 4 * Math.min(min, 1);
    line += `  ${name}: V ${v.toFixed(1)}° step ${step.toFixed(2)} errors ${errors} clearance ${min.toFixed(3)}`;
  }
  return { score: total, line };
}

const round = (warp: CrossWarp): CrossWarp => Object.fromEntries(Object.entries(warp).map(([k, x]) => [k, Math.round((x as number) * 1e4) / 1e4])) as unknown as CrossWarp;
let best = start;
let kept = score(best);
console.log(`start ${kept.score.toFixed(2)}${kept.line}`);
for (let it = 0; it < iterations; it++) {
  const scale = 0.15 * (1 - it / iterations) + 0.02;
  const next = { ...best };
  for (const key of KEYS) if (random() < 0.5) next[key] += (random() - 0.5) * 2 * scale * SCALE[key];
  next.bend = Math.min(1, Math.max(0, next.bend));
  next.loopShare = Math.min(1, Math.max(0, next.loopShare));
  next.liftSpread = Math.max(0.05, next.liftSpread);
  next.spread = Math.max(0.5, next.spread);
  const r = score(next);
  if (r.score > kept.score) {
    best = next;
    kept = r;
    console.log(`${it} ${r.score.toFixed(2)} ${JSON.stringify(round(next))}${r.line}`);
  }
}
