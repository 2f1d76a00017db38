/**
 * Relaxes the per-loop corrections of n/n cable crosses (stitch-loops.ts CableShape.offsets,
 * stored in src/fabric/weft-knit/cable-offsets.json, and the rope tables CableShape.ropeOffsets,
 * ROPE_TABLE=1 below) by contact relaxation, the way real yarns
 * push each other aside: every pass builds the training fabrics, samples every loop's NURBS
 * densely, finds the pairs of samples closer than TARGET × D (on different courses, or on one
 * course far apart along it), and moves each sample of a pair half the overlap apart (all of it
 * when the other one cannot move). A sample's move is spread over the control points it depends
 * on in proportion to their basis weights (least squares; a shared sinker P1 = (P8 + P2′) / 2
 * passes its share to the two), and only the table entries of the cross's loops take it: every
 * loop that uses an entry (all crosses of the size, left and right, in every training fabric)
 * pools its moves there, averaged per pass, each step capped. The warp under the table and every
 * other loop stay as they are. Each pass also opens the V of a crossing loop whose legs open less
 * than 26° (its shoulders P4, P6 move apart) and draws in a stack loop whose sinkers lie more than
 * 1.95 wales apart (its sinker ends P2, P8 move together), so the relaxation does not buy
 * clearance with flat strands or holes. Every 10 passes the interlacing is checked: a stretch
 * that adds loops drawn through the wrong way (or group-order errors) is undone and the step
 * halved. What is kept is the least clearance (segment to segment, the test's measure) less a
 * penalty for a V under 23° or a sinker step over 2 wales. At the end it reports those measures
 * and the errors, and writes the best table it kept.
 *
 * Training fabrics: a lone n/n right cross and a lone n/n left cross between purl borders
 * (cable-6's frame), the presets using that size (honeycomb 2/2, cable-6 3/3) and, with
 * ROPES=every,…, the size's cable crossed right every so many rows (stitch-geometry.ts cableEvery).
 *
 *   [FREEZE=entry,…] [CHECK=passes] [ROPES=rows,…] [ROPE_TABLE=1] npx tsx scripts/relax-cable-offsets.ts <n> [passes] [target] [step] [honeycomb weight] [V rate]
 *
 * It continues from the stored table (a zero table for a size without one); a size with its own
 * warp (CROSS_WARPS, found by scripts/search-cable-warp.ts) is relaxed from a zero table under
 * that warp. The stored tables came from (the numbers are the least clearance, × D):
 * - 2/2 under its warp, `2 300 1.08 3 3` then `2 200 1.08 3 3` from zero (lone 0.23 → 0.95,
 *   honeycomb 0.14 → 0.91; V's 25 → 26°, honeycomb's widest sinker step 2.03 → 1.94); then on
 *   ropes `ROPES=4 … 2 20 1.08 3 3`, `ROPES=4,7 … 2 40 1.08 3 3`, and with the stack rule of 1/1's
 *   `CHECK=2 ROPES=3,4,7 … 2 60 1.08 3 3` and `CHECK=2 ROPES=3,4,5,6,7 … 2 40 1.08 3 3` (crossed
 *   every 4 rows 0.74 → 0.96, every 3 to 8 ≥ 0.94; honeycomb 0.91, lone ≥ 0.91);
 * - 3/3 under its warp, `3 40` then `3 200` from zero before this script opened V's (0.14 →
 *   0.93, but V 26 → 18°), then `3 150` (0.93, V 26°);
 * - 4/4 under its warp, `4 150 1.08 3 2 0` from zero with the V's left alone (0.01 → 0.88, V 20
 *   → 14°; opening them from the start added loops drawn through the wrong way) then
 *   `4 150 1.08 3 2 0.001` (0.91, V 25°);
 * - 5/5 under its warp (V 11°), `5 150 1.08 3 2 0` from zero (0.01 → 0.87, V 9°), `5 200 1.08 3 2
 *   0.001` (V 23 → 26° at 0.84) then `5 200 1.15 3 2 0.001` (0.91, V 26°);
 * - 1/1 `1 200` from zero (0.15 → 0.95, but 4 loops drawn through the wrong way in each frame:
 *   the sinker between the cross course's two crossing loops stopped short of the right leg of the
 *   loop the back one is drawn through); then that sinker moved by hand to the front loop's neck
 *   and behind, entries 189 (the back crossing loop's P8) and 147 (the front one's P2) + (0.4, 0,
 *   −0.5), 186 and 150 (their P7, P3) + 0.2 in x (0 errors, 0.20), and `FREEZE=189,147 CHECK=2 …
 *   1 60` (0.93, V 26°, no errors). Then on ropes: `FREEZE=189,147 CHECK=2 ROPES=4 … 1 30`, and
 *   after a crossing or crossed loop kept its own cross where stacks meet (knit-topology.ts)
 *   `FREEZE=189,147 CHECK=2 ROPES=2,3,4 … 1 60` and `FREEZE=189,147 CHECK=2 ROPES=2,3,4,7 … 1 60`
 *   (crossed every 2 rows 0.19 → 0.94, every 4 0.81 → 0.96, lone 0.93; V 26°, no errors).
 * - 6/6 under its warp (from `npx tsx scripts/search-cable-warp.ts 6 400 <5/5's warp> 11 20`: V
 *   7.7°, no errors), `CHECK=2 … 6 150 1.08 3 2 0` then `… 6 300 1.08 3 2 0` from zero (0.00 →
 *   0.79, the V's left alone), `V_KEEP=0 CHECK=2 … 6 300 1.15 3 2 0` (0.92, V 4°: clearance kept
 *   whatever the V), then `CHECK=2 … 6 200 1.15 3 2 0.002` (0.92, V 26°, sinker step 1.95). Under
 *   the shared warp (0.01, 28 loops drawn through the wrong way) the first passes already added
 *   interlacing errors, so nothing was kept there.
 * CHECK (passes between interlacing checks, 10), V_KEEP (the V under which what is kept pays a
 * penalty, 23°) and ROPES (above) may be set in the environment. (3/3's one table relaxed on
 * ropes every 6 and 7 rows reached 0.92·D there, but cable-6's cross then left larger holes
 * beside it: not kept.) Instead, with ROPE_TABLE=1 the size's rope table is relaxed
 * (cable-rope-offsets.json, as its difference from the lone table to 0.001: the loops of stacks
 * that meet, KnitTopology.crossRope), on the ROPES alone, from the size's lone table; the lone
 * crosses keep theirs. The rope tables came from:
 * - 3/3: `ROPE_TABLE=1 CHECK=2 ROPES=5,6 … 3 60` (every 6 rows 0.86 → 0.95, every 5 0.18 → 0.95),
 *   then `ROPE_TABLE=1 CHECK=2 ROPES=4,5,6 … 3 100` (every 4 0.02 → 0.95);
 * - 4/4, 5/5, 6/6: `ROPE_TABLE=1 CHECK=2 ROPES=5,6 … <n> 80` (every 5 rows 0.34, 0.53, 0.04 →
 *   0.93, 0.94, 0.93; every 6 0.91, 0.80, 0.55 → 0.93, 0.94, 0.93);
 * all with V 26°, sinker steps ≤ 1.96 wales and no loop drawn through the wrong way.
 * With LATTICE_TABLE=1 the size's lattice table is relaxed likewise (cable-lattice-offsets.json:
 * the loops of a cross with a cross beside it, KnitTopology.crossLattice), on the LATTICES
 * (stitch-geometry.ts crossLattice) alone. Two crosses side by side are mirror images across the
 * wale line between them, so every sample of a lattice loop past half a TARGET from its cross's
 * edge lines is also pushed back inside (pairs of samples cannot part a loop from its mirror once
 * it is past the line). Every lattice table starts from its size's lone table (0.00–0.02·D, the
 * loops of the lone tables reach past the line; 5/5 and 6/6 also drew 6 and 16 loops through the
 * wrong way). They came from `LATTICE_TABLE=1 CHECK=2 LATTICES=… npx tsx
 * scripts/relax-cable-offsets.ts <n> <passes>` with:
 * - 1/1: `4,8 … 1 60`, `2,4,8 … 1 60` then `2,3,4,8 … 1 60` (every 2 to 12 rows ≥ 0.96);
 * - 2/2: `3,4,6,8 … 2 60` (every 3 rows 0.63 → 0.96, honeycomb 0.91 → 0.96);
 * - 3/3: `6,8 … 3 80` before the edge lines (0.00 → 0.94), then `4,6,8 … 3 60` (every 4 rows
 *   0.02 → 0.94, every 6 to 12 0.96);
 * - 4/4: `8 … 4 40` then `6,8 … 4 40` (every 6 to 12 rows 0.96);
 * - 5/5: `10 … 5 60` (every 8 to 14 rows 0.92);
 * - 6/6: `12 … 6 60` then `12 … 6 80` (every 8 to 16 rows 0.92);
 * V 26°, sinker steps ≤ 1.96 wales, no loop drawn through the wrong way.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import '../src/fabric/weft-knit/cable-table-data';
import { ropeTable } from '../src/fabric/weft-knit/cable-tables';
import { STITCH_LOOP_DEFAULTS, crossTableEntry, crossTableOf, crossTableRow, type CrossTableRow } from '../src/fabric/weft-knit/stitch-loops';
import { defaultWeftLoop } from '../src/fabric/weft-knit/weft-loop';
import { basisFunctions, clampedUniformKnots, findSpanIn } from '../src/loops/nurbs';
import { cableEvery, crossLattice, crossMeasures, crossTrainingCharts, fabric, legOpening, type Fabric } from '../tests/unit/fabric/stitch-geometry';

const n = Number(process.argv[2] ?? 3);
const passes = Number(process.argv[3] ?? 300);
const TARGET = Number(process.argv[4] ?? 1.08);
/** over-relaxation of the averaged moves, and the largest step of an entry per pass (loop units) */
const STEP = Number(process.argv[5] ?? 3);
const MAX_STEP = 0.05;
/** samples per loop: a few tenths of D apart, so sample-to-sample distances are close to the curve's */
const M = 96;
/** a shared sinker's move is taken by P8 and P2′ only up to this weight (no blow-up where they barely matter) */
const MIN_WEIGHT = 0.3;

/**
 * ROPE_TABLE=1: relax the size's rope table (CableShape.ropeOffsets: the loops of stacks that meet)
 * on the ROPES alone, not its lone table; LATTICE_TABLE=1 its lattice table (latticeOffsets: the
 * loops of a cross with a cross beside it) on the LATTICES alone.
 */
const CONTEXT = process.env.LATTICE_TABLE === '1' ? 'lattice' : process.env.ROPE_TABLE === '1' ? 'rope' : 'lone';
/** a rope or lattice table: trained on its own fabrics alone, stored as its difference from the lone table */
const DIFF_TABLE = CONTEXT !== 'lone';
const FILE = { lone: 'src/fabric/weft-knit/cable-offsets.json', rope: 'src/fabric/weft-knit/cable-rope-offsets.json', lattice: 'src/fabric/weft-knit/cable-lattice-offsets.json' }[CONTEXT];
const loop = defaultWeftLoop(1);
const { width: w, height: h, depth: d } = loop;
// (honeycomb counted twice unless told: its crosses meet, so its contacts weigh more than a lone cross's)
const train = DIFF_TABLE ? [] : crossTrainingCharts(n, Number(process.argv[6] ?? 2)).map((chart) => chart.rows);
// ROPES=4,6: a cable of the size crossed again every 4 (and 6) rows, right, trained on too
if (CONTEXT !== 'lattice') for (const every of (process.env.ROPES ?? '').split(',').filter((v) => v !== '').map(Number)) train.push(cableEvery(n, every));
// LATTICES=8,10: the size's crosses side by side (stitch-geometry.ts crossLattice), crossed every 8 (and 10) rows
if (CONTEXT !== 'rope') for (const every of (process.env.LATTICES ?? '').split(',').filter((v) => v !== '').map(Number)) train.push(crossLattice(n, every));

const stored = JSON.parse(readFileSync(FILE, 'utf8')) as Record<string, number[]>;
// (a rope or lattice table is stored as its difference from the size's lone table, and without a stored one starts from it)
const lone = STITCH_LOOP_DEFAULTS.cable.offsets[n];
const table = DIFF_TABLE ? ropeTable(lone, stored[n] ?? new Array<number>(6 * 2 * n * 24).fill(0)) : Float64Array.from(stored[n] ?? new Array<number>(6 * 2 * n * 24).fill(0));
const cable = STITCH_LOOP_DEFAULTS.cable;
({ lone: cable.offsets, rope: cable.ropeOffsets, lattice: cable.latticeOffsets }[CONTEXT] as (ArrayLike<number> | undefined)[])[n] = table;
/** Whether the loop at `cell` takes the table relaxed here (crossTableOf: a lattice's loops take the lattice table, a rope's the rope table, where the size has one). */
const takesTable = (f: Fabric, cell: number): boolean => f.topo.crossHalf[cell] === n && crossTableOf(cable, f.topo, cell, n) === table;

/** FREEZE=i,j,…: table entries (a point's x index; its y and z too) the contacts do not move (a shape fixed by hand, e.g. 1/1's cross-course sinker). */
const frozen = new Set((process.env.FREEZE ?? '').split(',').filter((v) => v !== '').map(Number));

const knots = clampedUniformKnots(9, 3);
const basis = new Float64Array(4);

/** The table entry (its x; y and z follow) of control point i (1..7) of a loop, and the mirror sign; −1 when none. */
function entryOf(f: Fabric, cell: number, i: number): [number, number] {
  const row = takesTable(f, cell) && i >= 1 && i <= 7 ? crossTableRow(f.topo, cell, Math.floor(cell / f.wales)) : null;
  return row === null ? [-1, 0] : [crossTableEntry(row, i), row.dir];
}

interface Measure { min: number; errors: number; where: string; v: number; step: number; score: number }

function measure(): Measure {
  let min = Infinity;
  let errors = 0;
  let where = '';
  let v = 180;
  let step = 0;
  for (const rows of train) {
    const m = crossMeasures(fabric(rows, loop, 8, 8), w);
    if (m.clearance < min) [min, where] = [m.clearance, `${rows.find((r) => /[LR]/.test(r))} of ${rows.length} rows: ${m.where}`];
    errors += m.errors;
    v = Math.min(v, m.v);
    step = Math.max(step, m.step);
  }
  // What is kept: the least clearance, less a penalty for a crossing loop's V under V_KEEP or a sinker step over 2 wales.
  const score = min - 0.1 * Math.max(0, V_KEEP - v) - 5 * Math.max(0, step - 2);
  return { min, errors, where, v, step, score };
}

/** A stack loop's sinkers (P1 to P1 of the next loop) more than STEP_PUSH wales apart are drawn together each pass. */
const STEP_PUSH = 1.95;

/**
 * Draw in every stack loop of the size whose sinkers lie more than STEP_PUSH wales apart (a
 * hole beside the cross): its sinker ends P2 and P8 move toward each other in x.
 */
function narrowSteps(f: Fabric, maxMove: number): void {
  forEachStackLoop(f, (row, a) => {
    const span = Math.abs(f.points[a + 24] - f.points[a]) / w;
    if (span <= STEP_PUSH) return;
    const move = Math.min(maxMove, 0.02 * (span - STEP_PUSH));
    const sign = row.dir * Math.sign(f.points[a + 24] - f.points[a]);
    table[crossTableEntry(row, 1)] += sign * move;
    table[crossTableEntry(row, 7)] -= sign * move;
  });
}

/** Every stack loop of the size that has a table row: the row and the index of its P1's x in f.points. */
function forEachStackLoop(f: Fabric, visit: (row: CrossTableRow, a: number) => void): void {
  for (let cell = 0; cell < f.topo.stitch.length; cell++) {
    if (!takesTable(f, cell)) continue;
    const c = Math.floor(cell / f.wales);
    const row = crossTableRow(f.topo, cell, c);
    if (row !== null) visit(row, 3 * (c * f.pointsPerCourse + 8 * (cell % f.wales)));
  }
}

/** A crossing loop's legs must open at least this much (degrees, the test's 22° and a margin); V_PUSH: those under it are opened each pass. */
const V_KEEP = Number(process.env.V_KEEP ?? 23);
const V_PUSH = 26;
/** how fast an under-open V is opened (loop widths a pass per degree missing; 0: not at all). */
const V_RATE = Number(process.argv[7] ?? 0.004);

/**
 * Open the V of every crossing loop (the lone right cross's loops: the left cross uses the same
 * rows mirrored) whose legs P2→P4 and P8→P6 open less than V_PUSH: its shoulders P4 and P6 move
 * apart in x, in proportion to what is missing.
 */
function openVs(f: Fabric, maxMove: number): void {
  if (V_RATE === 0) return;
  forEachStackLoop(f, (row, a) => {
    const angle = legOpening(f.points, a);
    if (angle >= V_PUSH) return;
    const move = Math.min(maxMove, V_RATE * (V_PUSH - angle));
    table[crossTableEntry(row, 3)] -= row.dir * move;
    table[crossTableEntry(row, 5)] += row.dir * move;
  });
}

/** One pass over a training fabric: the moves its contacts ask of the table entries, added to grad/hits. */
function collect(f: Fabric, grad: Float64Array, hits: Float64Array): void {
  const W = f.wales;
  const ppc = f.pointsPerCourse;
  const N = f.courses * W * M;
  const pos = new Float64Array(3 * N);
  const arc = new Float64Array(N);
  const ctrl = new Int32Array(4 * N);
  const weight = new Float64Array(4 * N);
  for (let s = 0; s < N; s++) {
    const c = Math.floor(s / (W * M));
    const k = Math.floor(s / M) % W;
    const u = ((s % M) + 0.5) / M;
    const span = findSpanIn(8, 3, knots, u);
    basisFunctions(span, u, 3, knots, basis);
    for (let q = 0; q < 4; q++) {
      const p = c * ppc + 8 * k + span - 3 + q;
      ctrl[4 * s + q] = p;
      weight[4 * s + q] = basis[q];
      for (let a = 0; a < 3; a++) pos[3 * s + a] += basis[q] * f.points[3 * p + a];
    }
    if (s % (W * M) > 0) arc[s] = arc[s - 1] + Math.hypot(pos[3 * s] - pos[3 * s - 3], pos[3 * s + 1] - pos[3 * s - 2], pos[3 * s + 2] - pos[3 * s - 1]);
  }
  const entry = new Int32Array(f.courses * ppc).fill(-1);
  const mirror = new Int8Array(f.courses * ppc);
  for (let cell = 0; cell < f.topo.stitch.length; cell++) {
    for (let i = 1; i < 8; i++) {
      const [e, dir] = entryOf(f, cell, i);
      const p = Math.floor(cell / W) * ppc + 8 * (cell % W) + i;
      if (e >= 0) [entry[p], mirror[p]] = [e, dir];
    }
  }
  const depends = (s: number, visit: (p: number, wt: number) => void): void => {
    for (let q = 0; q < 4; q++) {
      const p = ctrl[4 * s + q];
      const local = p % ppc;
      if (local % 8 === 0 && local > 0 && local < ppc - 1) {
        visit(p - 1, weight[4 * s + q] / 2);
        visit(p + 1, weight[4 * s + q] / 2);
      } else visit(p, weight[4 * s + q]);
    }
  };
  const movable = (s: number): boolean => {
    let m = false;
    depends(s, (p) => (m ||= entry[p] >= 0));
    return m;
  };
  const push = (s: number, dx: number, dy: number, dz: number): void => {
    let ww = 0;
    depends(s, (p, wt) => (ww += entry[p] >= 0 ? wt * wt : 0));
    depends(s, (p, wt) => {
      const e = entry[p];
      if (e < 0) return;
      const share = wt / Math.max(ww, MIN_WEIGHT);
      grad[e] += (mirror[p] * share * dx) / w;
      grad[e + 1] += (share * dy) / h;
      grad[e + 2] += (share * dz) / d;
      hits[e / 3]++;
    });
  };
  // Crosses side by side are mirror images across the wale line between them, so a loop that
  // reaches past that line meets its mirror there whatever its depth: the loops of a lattice's
  // cross are kept within its wales, half a TARGET from each line (pairs of samples cannot see
  // this: past the line, the pair's push drives them further over).
  if (CONTEXT === 'lattice') {
    const span = 2 * n * w;
    for (let s = 0; s < N; s++) {
      const c = Math.floor(s / (W * M));
      const k = Math.floor(s / M) % W;
      if (!takesTable(f, c * W + k) || !movable(s)) continue;
      const left = Math.floor((k * w) / span) * span;
      const x = pos[3 * s];
      const over = Math.max(0, left + TARGET / 2 - x) - Math.max(0, x - (left + span - TARGET / 2));
      if (over !== 0) push(s, over, 0, 0);
    }
  }
  const cell = TARGET * 1.2;
  const grid = new Map<string, number[]>();
  const key = (s: number, a = 0, b = 0, g = 0): string => `${Math.floor(pos[3 * s] / cell) + a},${Math.floor(pos[3 * s + 1] / cell) + b},${Math.floor(pos[3 * s + 2] / cell) + g}`;
  for (let s = 0; s < N; s++) {
    const list = grid.get(key(s));
    if (list) list.push(s);
    else grid.set(key(s), [s]);
  }
  for (let s = 0; s < N; s++) {
    const course = Math.floor(s / (W * M));
    for (let a = -1; a <= 1; a++)
      for (let b = -1; b <= 1; b++)
        for (let g = -1; g <= 1; g++) {
          for (const t of grid.get(key(s, a, b, g)) ?? []) {
            if (t <= s || (Math.floor(t / (W * M)) === course && arc[t] - arc[s] < 2.2)) continue;
            const dx = pos[3 * t] - pos[3 * s];
            const dy = pos[3 * t + 1] - pos[3 * s + 1];
            const dz = pos[3 * t + 2] - pos[3 * s + 2];
            const dist = Math.hypot(dx, dy, dz);
            if (dist >= TARGET || dist < 1e-9) continue;
            const ms = movable(s);
            const mt = movable(t);
            if (!ms && !mt) continue;
            const over = (TARGET - dist) / (ms && mt ? 2 : 1) / dist;
            if (ms) push(s, -over * dx, -over * dy, -over * dz);
            if (mt) push(t, over * dx, over * dy, over * dz);
          }
        }
  }
}

function save(): void {
  // Read again: another size may have been relaxed (and written) meanwhile.
  const stored = JSON.parse(readFileSync(FILE, 'utf8')) as Record<string, number[]>;
  stored[n] = DIFF_TABLE ? Array.from(table, (v, i) => Math.round((v - (lone?.[i] ?? 0)) * 1e3) / 1e3 + 0) : Array.from(table, (v) => Math.round(v * 1e4) / 1e4);
  const sizes = Object.keys(stored).sort((a, b) => Number(a) - Number(b));
  const rows = (v: number[]): string => Array.from({ length: v.length / 24 }, (_, r) => '    ' + v.slice(24 * r, 24 * r + 24).join(', ')).join(',\n');
  writeFileSync(FILE, `{\n${sizes.map((s) => `  "${s}": [\n${rows(stored[s])}\n  ]`).join(',\n')}\n}\n`);
}

const before = measure();
console.error(`${n}/${n} start: clearance ${before.min.toFixed(3)} × D at ${before.where}, ${before.errors} interlacing errors`);
// Checked every CHECK passes: a stretch that adds interlacing errors is undone and the step halved.
const CHECK = Number(process.env.CHECK ?? 10);
let kept = { ...before, table: Float64Array.from(table) };
let maxStep = MAX_STEP;
const grad = new Float64Array(table.length);
const hits = new Float64Array(table.length / 3);
for (let pass = 0; pass < passes; pass++) {
  grad.fill(0);
  hits.fill(0);
  for (const rows of train) collect(fabric(rows, loop, 8, 8), grad, hits);
  for (let e = 0; e < table.length; e++) {
    if (frozen.has(e - (e % 3))) continue;
    const count = hits[Math.floor(e / 3)];
    if (count > 0) table[e] += Math.max(-maxStep, Math.min(maxStep, (STEP * grad[e]) / count));
  }
  // (one build of the fabrics for both: opening a V moves the shoulders, which the sinker steps do not depend on)
  const moved = train.map((rows) => fabric(rows, loop, 8, 8));
  openVs(moved[0], maxStep);
  for (const f of moved) narrowSteps(f, maxStep);
  if (pass % CHECK === CHECK - 1) {
    const m = measure();
    if (m.errors > kept.errors) {
      table.set(kept.table);
      maxStep /= 2;
    } else if (m.errors < kept.errors || m.score > kept.score) kept = { ...m, table: Float64Array.from(table) };
    console.error(`${pass + 1}: clearance ${m.min.toFixed(3)} × D, V ${m.v.toFixed(1)}°, sinker step ${m.step.toFixed(2)}, ${m.errors} errors; kept ${kept.min.toFixed(3)} (${kept.v.toFixed(1)}°), step ${maxStep}`);
  }
}
table.set(kept.table);
const after = measure();
console.error(`${n}/${n} end: clearance ${after.min.toFixed(3)} × D at ${after.where}, V ${after.v.toFixed(1)}°, sinker step ${after.step.toFixed(2)}, ${after.errors} interlacing errors`);
save();
