/**
 * Relaxes the per-loop corrections of an n/n cable cross (stitch-loops.ts CableShape.offsets):
 * a (1+1) search that, again and again, finds the closest pair of centerlines in a lone n/n right
 * cross between purl borders (cable-6's frame, the chart of tests/unit/fabric/stitch-clearance.test.ts)
 * and nudges the control points of the cross loops near it, keeping a nudge only when the least
 * clearance grows and every loop is still drawn through the right way and the cable's front group
 * stays in front (the test file's own checks). Prints the table to paste into stitch-loops.ts.
 *
 *   npx tsx scripts/relax-cable-offsets.ts <n> [iterations] [seed]
 *
 * Not enough yet for the crosses without a table (issue 12 item 2): 2,500 iterations lift the
 * 4/4 cross from 0.079 to 0.200 × D and the 1/1 cross from 0.164 to 0.589 × D (its interlacing
 * errors 12 → 4); a local search around the closest pair stalls where that pair lies outside
 * the cross's table (a border loop, a course beyond the table's six). Its tables are not used.
 */
import { STITCH_LOOP_DEFAULTS } from '../src/fabric/weft-knit/stitch-loops';
import { defaultWeftLoop } from '../src/fabric/weft-knit/weft-loop';
import { createRng } from '../src/image/prng';
import { cableOrderErrors, clearance, fabric, interlaceErrors, type Fabric } from '../tests/unit/fabric/stitch-geometry';

const n = Number(process.argv[2] ?? 1);
const iterations = Number(process.argv[3] ?? 3000);
const rng = createRng(Number(process.argv[4] ?? 1));
const random = (): number => rng.next();
const gauss = (): number => rng.normal();

const frame = (mid: string): string => `pp${mid}pp`;
const rows = Array.from({ length: 7 }, () => frame('k'.repeat(2 * n)));
rows.splice(3, 0, frame('R'.repeat(2 * n)));
const loop = defaultWeftLoop(1);

const offsets = STITCH_LOOP_DEFAULTS.cable.offsets as (ArrayLike<number> | undefined)[];
const table = offsets[n] ? Float64Array.from(offsets[n]!) : new Float64Array(6 * 2 * n * 24);
offsets[n] = table;

interface Score {
  min: number;
  where: string;
  /** loops drawn through the wrong way, and cable crossings in the wrong group order */
  errors: number;
}

/** The score; the (slow) interlacing checks only when the clearance alone would not rule it out. */
function score(against?: Score): Score {
  const f: Fabric = fabric(rows, loop);
  const { min, where } = clearance(f, 2.2, 1.5);
  if (against && against.errors === 0 && min <= against.min) return { min, where, errors: Infinity };
  return { min, where, errors: interlaceErrors(f).length + cableOrderErrors(f).errors.length };
}

/** fewer interlacing errors first, then more clearance */
const better = (a: Score, b: Score): boolean => a.errors < b.errors || (a.errors === b.errors && a.min > b.min);

let best = score();
console.error(`${n}/${n} start: ${best.min.toFixed(3)} at ${best.where}, ${best.errors} interlacing errors`);

/** The table entries (x, y, z of P2..P8) of cross loops within a course of the courses in `where`. */
function entriesNear(where: string): number[] {
  const courses = [...where.matchAll(/course (\d+)/g)].map((m) => Number(m[1]));
  const f = fabric(rows, loop);
  const out: number[] = [];
  for (let cell = 0; cell < f.topo.stitch.length; cell++) {
    const cross = f.topo.crossCourse[cell];
    if (cross < 0 || f.topo.crossHalf[cell] !== n) continue;
    const c = Math.floor(cell / f.wales);
    if (!courses.some((q) => Math.abs(q - c) <= 1)) continue;
    const slot = c - cross + 3;
    if (slot < 0 || slot >= 6) continue;
    const dir = f.topo.crossTravel[cell] * f.topo.crossLayer[cell] > 0 ? 1 : -1;
    const col = dir > 0 ? f.topo.crossColumn[cell] : n - 1 - f.topo.crossColumn[cell];
    const t = ((slot * 2 + (f.topo.crossLayer[cell] > 0 ? 0 : 1)) * n + col) * 24;
    for (let e = t + 3; e < t + 24; e++) out.push(e);
  }
  return [...new Set(out)];
}

for (let it = 0; it < iterations; it++) {
  const near = entriesNear(best.where);
  if (near.length === 0) break;
  const sigma = 0.08 * (1 - (0.8 * it) / iterations);
  const saved = near.map((e) => table[e]);
  for (const e of near) if (random() < 0.35) table[e] += sigma * gauss();
  const s = score(best);
  if (better(s, best)) {
    best = s;
    if (it % 50 === 0 || s.min > 0.9) console.error(`${it}: ${best.min.toFixed(3)} at ${best.where}`);
  } else {
    near.forEach((e, i) => (table[e] = saved[i]));
  }
  if (best.errors === 0 && best.min >= 0.95) break;
}

console.error(`${n}/${n} end: ${best.min.toFixed(3)} at ${best.where}, ${best.errors} interlacing errors`);
const lines: string[] = [];
for (let r = 0; r < table.length / 24; r++) lines.push('  ' + Array.from(table.subarray(24 * r, 24 * r + 24), (v) => String(Math.round(v * 1000) / 1000)).join(', ') + ',');
console.log(`const CROSS_${n} = Float64Array.from([\n${lines.join('\n')}\n]);`);
