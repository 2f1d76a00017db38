import { SpecError } from '../spec-error';
import { barError, barRef } from './bar-ref';
import type { Movement } from './chain-notation';
import { layerPlan, type BarLayers } from './lapping-layers';
import { lappingMode } from './needle-space';
import { combinedRepeat } from './repeat';

/**
 * Lapping analysis (issue 9 item 2): per course of the fabric's lapping repeat and per bar, the
 * overlap and underlap, whether the course is stitched, the lapping mode c of Table I and the
 * layers of Eq. 1–3.
 *
 * Rules:
 * - Course k of a bar overlaps from a(k) to b(k) and underlaps from b(k) to a(k+1), the next
 *   course of the bar's own chain, wrapping over its repeat.
 * - A course whose overlap spans at least one needle space (a ≠ b) is stitched: the guide laps
 *   around the needle(s) between a and b (more than one space laps several needles, as written).
 *   A course with a = b is not an overlap: the yarn is laid in for that course.
 * - A bar is a stitching bar when at least one of its courses is stitched, an inlay bar when none
 *   is (underlaps only; the paper's Fig. 2-b / Table II). A stitching bar's non-stitched course
 *   has no overlap or arm layer in that course (null), like an inlay's.
 * - The fabric's lapping repeat is the lcm of the bars' chain lengths (at most MAX_LAPPING_REPEAT).
 * - At least one bar must stitch, and every inlay bar must lie behind (have a larger i than) some
 *   stitching bar: Eq. 1 puts bar i's underlap on layer i, so an inlay in front of every stitching
 *   bar would lie outside all their underlaps and nothing would trap it.
 * - Two needle beds (cycles = 2, chain-notation.ts): a course is a front-bed and a back-bed
 *   knitting cycle, and the movements list one per cycle. Each bed is a single-bed fabric of its
 *   own: Eq. 1–3 count the bars present on that bed — those that overlap on it, and on the front
 *   bed the inlay bars — from the bar nearest it (GB1 for the front bed, the last bar for the
 *   back bed: the guides swing between the beds), and a cycle on a bed where the bar never overlaps is idle (the guide
 *   only swings past; no loop, no inlay). A bar that overlaps on both beds joins them (the pile
 *   of a spacer fabric, Fig. 14). The back bed needs at least one overlap.
 */

/** What the analysis needs of a bar: its name and chain movements, bars listed front (GB1) to back. */
export interface LappedBar {
  name: string;
  movements: readonly Movement[];
}

export interface CourseLap {
  /** 1-based knitting cycle of the fabric's lapping repeat (the course, on one needle bed). */
  course: number;
  /** the needle bed of this cycle: 0 front, 1 back. */
  bed: 0 | 1;
  /** on a bed where the bar never overlaps: nothing is formed (layers are then meaningless). */
  idle: boolean;
  /** 1-based course of the bar's own chain that this course uses. */
  chainCourse: number;
  overlap: Movement;
  /** [b(k), a(k+1)]. */
  underlap: Movement;
  stitched: boolean;
  /** Table I lapping mode: 1 overlaps right to left, −1 left to right; null when not stitched. */
  c: 1 | -1 | null;
  /** Closed lap: the underlap goes back the way the overlap came; open: onward or no underlap. null when not stitched. */
  lap: 'open' | 'closed' | null;
  layers: BarLayers;
}

export interface BarLapping {
  name: string;
  /** i of Eq. 1–3: 1 for the front bar. */
  barNumber: number;
  role: 'stitching' | 'inlay';
  /** The bar's layers (Eq. 1–3) on the first bed it is present on; overlap and arm null for an inlay bar. */
  layers: BarLayers;
  /** Per needle bed, the bar's layers there, null where it is not present. */
  layersByBed: Array<BarLayers | null>;
  /** One per course of the fabric's lapping repeat. */
  courses: CourseLap[];
}

export interface LappingAnalysis {
  /** The fabric's lapping repeat in knitting cycles (courses × cycles): lcm of the chain lengths. */
  courses: number;
  /** knitting cycles per course: 1, or 2 on two needle beds. */
  cycles: 1 | 2;
  /** T + 2S (of the front bed). */
  layerCount: number;
  /** per bed, T + 2S of the bars present there. */
  layerCounts: number[];
  stitchingBars: number;
  bars: BarLapping[];
}

/** The longest combined lapping repeat, in courses. */
export const MAX_LAPPING_REPEAT = 4096;

/** Is this course an overlap (stitched)? a ≠ b: it spans at least one needle space. */
export function isOverlap([a, b]: Movement): boolean {
  return a !== b;
}

/** An inlay chain: no course overlaps. */
export function isInlayChain(movements: readonly Movement[]): boolean {
  return !movements.some(isOverlap);
}

/** The fabric's lapping repeat in knitting cycles: the lcm of the bars' chain lengths (counted in courses in the message: 4096 on one bed, 2048 on two). */
export function lappingRepeat(bars: readonly LappedBar[], base = 'bars', cycles: 1 | 2 = 1): number {
  return cycles * combinedRepeat(bars.map((b) => b.movements.length / cycles), MAX_LAPPING_REPEAT / cycles, base, "the bars' chains", 'courses');
}

/** Analyse the lapping of bars listed front (GB1) to back. `base` is their JSON path, for errors; `cycles` 2 on two needle beds. */
export function analyseLapping(bars: readonly LappedBar[], base = 'bars', cycles: 1 | 2 = 1): LappingAnalysis {
  if (bars.length === 0) throw new SpecError(base, `${base} lists no guide bar; give at least one, e.g. { "name": "GB1", "chain": "1-0/1-2//" }.`);
  bars.forEach((bar, k) => {
    if (bar.movements.length === 0) throw barError(barRef(k, bar.name, base), 'chain', null, 'the chain has no course.');
  });
  const onBed = (bar: LappedBar, bed: number): boolean => bar.movements.some((m, i) => i % cycles === bed && isOverlap(m));
  const stitching = bars.map((bar) => !isInlayChain(bar.movements));
  const front = stitching.indexOf(true);
  if (front < 0) {
    throw new SpecError(base, `${base}: no bar overlaps a needle (every course has a = b, so every bar is an inlay and no loop is formed); give at least one bar a movement such as "1-0".`);
  }
  if (front > 0) {
    throw barError(barRef(0, bars[0].name, base), 'chain', null, 'this inlay bar (no course overlaps) lies in front of every stitching bar, so nothing traps its yarn; move it behind a stitching bar or give it an overlap.');
  }
  if (cycles === 2 && !bars.some((bar) => onBed(bar, 0))) {
    throw new SpecError(base, `${base}: no bar overlaps on the front needle bed (every course's a-b has a = b), so the fabric has one bed; give a bar a front-bed overlap such as "1-0-0-0", or set "beds": 1 and write the back bed's laps as a-b.`);
  }
  if (cycles === 2) {
    // the front bed holds the inlays: one of them in front of every bar that stitches there is trapped by nothing
    const first = bars.findIndex((bar, k) => onBed(bar, 0) || !stitching[k]);
    if (!onBed(bars[first], 0)) throw barError(barRef(first, bars[first].name, base), 'chain', null, 'this inlay bar lies in front of every bar that stitches on the front bed, where inlays lie, so nothing traps its yarn; move it behind one or give it an overlap.');
  }
  if (cycles === 2 && !bars.some((bar) => onBed(bar, 1))) {
    throw new SpecError(base, `${base}: no bar overlaps on the back needle bed (every course's c-d has c = d), so the fabric has one bed; set "beds": 1, or give a bar a back-bed overlap such as "1-0-0-1".`);
  }
  const repeat = lappingRepeat(bars, base, cycles);
  // each bed's layers (Eq. 1–3) over the bars present on it, counted from the bar nearest that
  // bed: GB1 on the front bed, the last bar on the back bed (the machine's guides lie between the beds)
  const layersByBed: Array<Array<BarLayers | null>> = [];
  const layerCounts: number[] = [];
  let plan = layerPlan(stitching);
  for (let bed = 0; bed < cycles; bed++) {
    const order = bars.map((_, k) => k);
    if (bed === 1) order.reverse();
    const present = order.filter((k) => cycles === 1 || onBed(bars[k], bed) || (!stitching[k] && bed === 0));
    const bedPlan = layerPlan(present.map((k) => (cycles === 1 ? stitching[k] : onBed(bars[k], bed))));
    if (bed === 0) plan = bedPlan;
    const mine: Array<BarLayers | null> = bars.map(() => null);
    present.forEach((k, j) => (mine[k] = bedPlan.layers[j]));
    layersByBed.push(mine);
    layerCounts.push(bedPlan.layerCount);
  }
  return {
    courses: repeat,
    cycles,
    layerCount: plan.layerCount,
    layerCounts,
    stitchingBars: plan.stitchingBars,
    bars: bars.map((bar, k) => {
      const mine = layersByBed.map((l) => l[k]);
      return {
        name: bar.name,
        barNumber: k + 1,
        role: stitching[k] ? 'stitching' : 'inlay',
        layers: (mine.find((l) => l !== null) ?? null)!,
        layersByBed: mine,
        courses: coursesOf(bar.movements, repeat, mine, cycles),
      };
    }),
  };
}

function coursesOf(movements: readonly Movement[], repeat: number, layersByBed: ReadonlyArray<BarLayers | null>, cycles: 1 | 2): CourseLap[] {
  const n = movements.length;
  const out: CourseLap[] = [];
  for (let k = 0; k < repeat; k++) {
    const overlap = movements[k % n];
    const [a, b] = overlap;
    const nextA = movements[(k + 1) % n][0];
    const stitched = isOverlap(overlap);
    const bed = (k % cycles) as 0 | 1;
    const layers = layersByBed[bed];
    out.push({
      course: k + 1,
      bed,
      idle: layers === null,
      chainCourse: (k % n) + 1,
      overlap,
      underlap: [b, nextA],
      stitched,
      c: lappingMode(overlap),
      lap: stitched ? lapKind(b - a, nextA - b) : null,
      layers: layers === null ? { underlap: 0, overlap: null, arm: null } : stitched ? { ...layers } : { underlap: layers.underlap, overlap: null, arm: null },
    });
  }
  return out;
}

/** Closed when the underlap shogs opposite to the overlap before it; open when onward or absent (Spencer §23). */
function lapKind(overlapShift: number, underlapShift: number): 'open' | 'closed' {
  return Math.sign(underlapShift) === -Math.sign(overlapShift) ? 'closed' : 'open';
}

/** One knitting cycle of a bar in the laps dump. */
interface LapsEntry {
  overlap: [number, number];
  underlap: [number, number];
  stitched: boolean;
  layers: { underlap: number | null; overlap: number | null; arm: number | null };
}

/**
 * `yarnlab build --dump laps` (DESIGN.md): exactly these keys, needle numbers as written. On two
 * needle beds each course's entry is its front-bed cycle, with `back` the back-bed cycle (an
 * extension); an idle cycle (the bar never overlaps on that bed) has all layers null.
 */
export interface LapsDump {
  bars: {
    name: string;
    courses: Array<{ course: number } & LapsEntry & { back?: LapsEntry }>;
  }[];
}

function lapsEntry(c: CourseLap): LapsEntry {
  return {
    overlap: [c.overlap[0], c.overlap[1]],
    underlap: [c.underlap[0], c.underlap[1]],
    stitched: c.stitched,
    layers: c.idle ? { underlap: null, overlap: null, arm: null } : { underlap: c.layers.underlap, overlap: c.layers.overlap, arm: c.layers.arm },
  };
}

/** The laps dump of bars listed front (GB1) to back: one entry per course of the fabric's lapping repeat. */
export function lapsDump(bars: readonly LappedBar[], base = 'bars', cycles: 1 | 2 = 1): LapsDump {
  const analysis = analyseLapping(bars, base, cycles);
  return {
    bars: analysis.bars.map((bar) => {
      const courses: LapsDump['bars'][number]['courses'] = [];
      for (let k = 0; k < bar.courses.length; k += cycles) {
        const entry = { course: k / cycles + 1, ...lapsEntry(bar.courses[k]) };
        courses.push(cycles === 2 ? { ...entry, back: lapsEntry(bar.courses[k + 1]) } : entry);
      }
      return { name: bar.name, courses };
    }),
  };
}
