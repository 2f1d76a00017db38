/**
 * Searches the own-frame shapes of stitch-loops.ts (StitchLoopOptions.shapes) the way they were
 * found: a (1+1) evolution strategy over P2, P3, P4, the head's y and z and the rib layer of the
 * chosen shapes (mirror-symmetric loops, so 12 numbers a shape), maximizing the least centerline
 * clearance over the training charts (the test's measure, tests/unit/fabric/stitch-geometry.ts),
 * a chart with a loop drawn through the wrong way scoring below any without. Prints the shapes.
 *
 *   npx tsx scripts/search-stitch-shapes.ts <shape indices, e.g. 5,6> <chart rows; charts>… [--iterations N] [--seed S]
 *
 * e.g. the rib-under-purl and rib-over-purl shapes on double moss, a basketweave, double seed and
 * a 2 × 3 checkerboard (seed 1), and seed's shape on seed in 1-, 2- and 3-stitch blocks (seed 2):
 *
 *   npx tsx scripts/search-stitch-shapes.ts 5,6 kkpp,kkpp,ppkk,ppkk kkkkpppp,kkkkpppp,ppppkkkk,ppppkkkk kp,kp,pk,pk kkpp,kkpp,kkpp,ppkk,ppkk,ppkk --iterations 1500 --seed 1
 *   npx tsx scripts/search-stitch-shapes.ts 7 pk,kp kkpp,ppkk kkkppp,pppkkk --iterations 1500 --seed 2
 */
import { STITCH_LOOP_DEFAULTS, symmetricShape, type StitchShape } from '../src/fabric/weft-knit/stitch-loops';
import { defaultWeftLoop } from '../src/fabric/weft-knit/weft-loop';
import { createRng } from '../src/image/prng';
import { clearance, fabric, interlaceErrors } from '../tests/unit/fabric/stitch-geometry';

const args = process.argv.slice(2);
const option = (name: string, fallback: number): number => {
  const i = args.indexOf(name);
  return i < 0 ? fallback : Number(args.splice(i, 2)[1]);
};
const iterations = option('--iterations', 1500);
const rng = createRng(option('--seed', 1));
const [indices, ...charts] = args;
const shapeIndices = indices.split(',').map(Number);
const trainingCharts = charts.map((c) => c.split(','));
const loop = defaultWeftLoop(1);
const shapes = STITCH_LOOP_DEFAULTS.shapes as StitchShape[];

type Shape12 = number[];
const read = (i: number): Shape12 => {
  const P = shapes[i].points;
  return [...P[1], ...P[2], ...P[3], P[4][1], P[4][2], shapes[i].ribLayer];
};
const write = (i: number, v: Shape12): void => {
  shapes[i] = { points: symmetricShape([v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]], [v[9], v[10]]), ribLayer: v[11] };
};
const apply = (v: number[]): void => shapeIndices.forEach((s, j) => write(s, v.slice(12 * j, 12 * j + 12)));

function score(): { value: number; detail: string } {
  let value = Infinity;
  const parts: string[] = [];
  for (const rows of trainingCharts) {
    const f = fabric(rows, loop);
    const min = clearance(f, 2.2, 1.5).min;
    const errors = interlaceErrors(f).length;
    value = Math.min(value, Math.min(min, 1) - (errors > 0 ? 1 + 0.05 * errors : 0));
    parts.push(`${rows.join('/')}: ${min.toFixed(3)} × D, ${errors} errors`);
  }
  return { value, detail: parts.join('; ') };
}

let x = shapeIndices.flatMap(read);
let best = score();
console.error(`start ${best.detail}`);
let sigma = 0.05;
for (let it = 0; it < iterations; it++) {
  const y = x.map((v) => (rng.next() < 0.3 ? v + sigma * rng.normal() : v));
  apply(y);
  const s = score();
  if (s.value > best.value) {
    [x, best] = [y, s];
    sigma *= 1.5;
  } else {
    apply(x);
    sigma *= Math.pow(1.5, -0.25);
  }
  sigma = Math.max(0.005, Math.min(0.3, sigma));
}
console.error(`end ${best.detail}`);
const r = (v: number): number => Math.round(v * 1000) / 1000;
for (const [j, s] of shapeIndices.entries()) {
  const v = x.slice(12 * j, 12 * j + 12).map(r);
  console.log(`shape ${s}: { points: symmetricShape([${v.slice(0, 3).join(', ')}], [${v.slice(3, 6).join(', ')}], [${v.slice(6, 9).join(', ')}], [${v[9]}, ${v[10]}]), ribLayer: ${v[11]} }`);
}
