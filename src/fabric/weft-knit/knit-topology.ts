import { Stitch, type CableCross } from './chart/stitch-chart';

/**
 * Who is drawn through whom: a needle-bed pass over the stitch grid (course by course, as the
 * machine knits). Each needle holds the loops waiting to be knocked over; a knit or purl stitch
 * draws its new loop through all of them (§4.3 of the fuzzy-yarn paper: "each loop … interlaced
 * with the loops in the rows above and below"), a tuck adds its yarn to the held loops, a miss
 * leaves the needle alone (the yarn floats). Cable rows first permute which needle's loops each
 * new loop is drawn through.
 *
 * The result fixes, per cell, everything the loop geometry needs: how high the loop's head
 * reaches (a held loop is stretched over the courses it was held), which side its head passes
 * (decided by the stitch that draws through it: behind a knit, in front of a purl), what kind of
 * loop it is drawn through, and how its neck and head are displaced by a cable crossing. A cross
 * also leans the loops next to it in the wale (the loop under the crossed loop, the loop over the
 * crossing loop), so stitch-loops.ts can spread the travel over three courses as a real cable does.
 */
export interface KnitTopology {
  wales: number;
  courses: number;
  /** Stitch per cell (course-major). */
  stitch: Uint8Array;
  /** course of the loop that draws through this one; `courses` when nothing does (top edge). */
  headCourse: Int32Array;
  /** +1 when the loop's head passes behind the drawing loop (it is knit), −1 in front (purl). */
  headSide: Int8Array;
  /** x shift of the head (mm units of wale spacing) toward the loop drawing through it. */
  headShift: Float32Array;
  /** z offset of the head in units of the cable depth (+1 front group, −1 back group). */
  headLayer: Int8Array;
  /** x shift of the neck (wale units): where the loop it is drawn through sits. */
  neckShift: Float32Array;
  /** z layer of the neck (+1 front group of a cable, −1 back group). */
  neckLayer: Int8Array;
  /** +1 when this tuck is caught by a knit (lies behind its legs), −1 by a purl. */
  tuckSide: Int8Array;
  /** side of the loop a knit or purl is drawn through (+1 knit-like, −1 purl); 0 when none (bottom edge). */
  belowSide: Int8Array;
  /** cell of the knit or purl loop drawn through this one; −1 when none (still on the needle at the top edge). */
  drawnBy: Int32Array;
  /** cell of the (oldest) loop this knit or purl is drawn through; −1 when none. */
  below: Int32Array;
  /**
   * Cable stacks: a cross moves a whole column of loops (the crossed loop and the loops under it,
   * the crossing loop and the loops over it, CROSS_REACH each way) from one set of needles to
   * another. crossCourse is the course of the cross (−1: the loop is in no cable stack),
   * crossTravel the wales the stack moves (signed, +x), crossLayer its group (+1 front, −1 back).
   */
  crossCourse: Int32Array;
  crossTravel: Float32Array;
  crossLayer: Int8Array;
  /** the stack's column within its group (0 … half − 1, left to right before the cross). */
  crossColumn: Int8Array;
  /** stitches per group of that cross (2 for 2/2, 3 for 3/3). */
  crossHalf: Int8Array;
  /**
   * 1 where the loop's cross has another cross of its cable 6 rows away or closer (a rope): their
   * stacks meet, and the loop takes its size's rope table where there is one (stitch-loops.ts).
   */
  crossRope: Uint8Array;
  /**
   * 1 where the loop's cross has another cross beside it in its course (a lattice, as honeycomb):
   * its outer loops meet that cross's instead of a knit or purl border, and the loop takes its
   * size's lattice table where there is one (stitch-loops.ts).
   */
  crossLattice: Uint8Array;
}

/** Numbers kept per crossing loop met: new loop, old loop, travel, layer, column, half, beside. */
const CROSS_FIELDS = 7;

/** Loops of a cable stack marked on each side of a cross (see KnitTopology.crossCourse). */
export const CROSS_REACH = 3;

export interface StitchSource {
  wales: number;
  courses: number;
  stitchAt(course: number, wale: number): Stitch;
  /** cable crosses starting in this course, columns in fabric wales. */
  cablesAt(course: number): readonly CableCross[];
}

export function knitTopology(src: StitchSource): KnitTopology {
  const { wales, courses } = src;
  const n = wales * courses;
  const topo: KnitTopology = {
    wales,
    courses,
    stitch: new Uint8Array(n),
    headCourse: new Int32Array(n).fill(courses),
    headSide: new Int8Array(n),
    headShift: new Float32Array(n),
    headLayer: new Int8Array(n),
    neckShift: new Float32Array(n),
    neckLayer: new Int8Array(n),
    tuckSide: new Int8Array(n),
    belowSide: new Int8Array(n),
    drawnBy: new Int32Array(n).fill(-1),
    below: new Int32Array(n).fill(-1),
    crossCourse: new Int32Array(n).fill(-1),
    crossTravel: new Float32Array(n),
    crossLayer: new Int8Array(n),
    crossColumn: new Int8Array(n),
    crossHalf: new Int8Array(n),
    crossRope: new Uint8Array(n),
    crossLattice: new Uint8Array(n),
  };
  // Crosses met on the way: [new loop, old loop, travel, layer, column, half, beside] each.
  const crosses: number[] = [];
  // held[w]: cells (course·wales + wale) of loops on needle w, waiting to be knocked over.
  let held: number[][] = Array.from({ length: wales }, () => []);
  const source = new Int32Array(wales);
  const layer = new Int8Array(wales);
  const column = new Int8Array(wales);
  const half = new Int8Array(wales);
  const beside = new Uint8Array(wales);
  const crossAt = new Int32Array(wales);
  for (let c = 0; c < courses; c++) {
    // Cable rows: the new loop at needle w is drawn through the loops from needle source[w].
    for (let w = 0; w < wales; w++) source[w] = w;
    layer.fill(0);
    beside.fill(0);
    const cables = src.cablesAt(c);
    // (crossAt: 1 + the index of the cross each wale of this course is in, 0 for none)
    crossAt.fill(0);
    cables.forEach((x, i) => crossAt.fill(i + 1, x.column, x.column + 2 * x.half));
    for (const [i, cross] of cables.entries()) {
      const a = cross.column;
      const h = cross.half;
      for (let i = 0; i < h; i++) {
        column[a + h + i] = i;
        column[a + i] = i;
        half[a + h + i] = h;
        half[a + i] = h;
        // the left group moves right by h, the right group moves left by h
        source[a + h + i] = a + i;
        source[a + i] = a + h + i;
        // direction +1 (R): the left group (moving right) crosses in front
        layer[a + h + i] = cross.direction;
        layer[a + i] = -cross.direction as -1 | 1;
      }
      // a cross whose neighbour wale is another cross's (a lattice)
      const right = a + 2 * h;
      const other = (w: number): boolean => w >= 0 && w < wales && crossAt[w] !== 0 && crossAt[w] !== i + 1;
      if (other(a - 1) || other(right)) beside.fill(1, a, right);
    }
    const next: number[][] = held.map((_, w) => held[source[w]]);
    for (let w = 0; w < wales; w++) {
      const cell = c * wales + w;
      const stitch = src.stitchAt(c, w);
      topo.stitch[cell] = stitch;
      if (stitch === Stitch.Knit || stitch === Stitch.Purl) {
        const side = stitch === Stitch.Knit ? 1 : -1;
        const shift = source[w] - w; // wales from the new loop to the loops it is drawn through
        for (const old of next[w]) {
          topo.headCourse[old] = c;
          topo.drawnBy[old] = cell;
          if (topo.stitch[old] === Stitch.Tuck) topo.tuckSide[old] = side;
          topo.headSide[old] = side;
          // The crossing is shared: the old head moves half-way toward the new loop, the new neck half-way back.
          topo.headShift[old] = -shift / 2;
          topo.headLayer[old] = layer[w];
          if (shift !== 0) crosses.push(cell, old, -shift, layer[w], column[w], half[w], beside[w]);
        }
        const first = next[w][0];
        if (first !== undefined) {
          // (A cross in the first course has no old loops to cross: its loops stay plain.)
          topo.below[cell] = first;
          // The kind of loop it is drawn through: the needle's old loop (a tuck held with it does not count).
          for (const old of next[w]) {
            if (topo.stitch[old] !== Stitch.Tuck) {
              topo.belowSide[cell] = topo.stitch[old] === Stitch.Purl ? -1 : 1;
              break;
            }
          }
          topo.neckShift[cell] = shift / 2;
          topo.neckLayer[cell] = layer[w];
        }
        next[w] = [cell];
      } else if (stitch === Stitch.Tuck) {
        next[w] = [...next[w], cell];
      }
      // Miss: the needle keeps its loops; the yarn floats past.
    }
    held = next;
  }
  // Cable stacks: from each cross, down through the loops under the crossed one and up through
  // the loops over the crossing one. Where the stacks of crosses a few rows apart meet, a later
  // cross takes the loop, except a crossing or crossed loop of another cross (its own course or
  // the one under it): those keep their cross, or a cable crossed every 2 or 3 rows would lose its
  // crosses to the stacks of the next.
  const stacks: Stacks = { own: new Uint8Array(n), owner: new Int32Array(n).fill(-1), rope: new Uint8Array(crosses.length / CROSS_FIELDS) };
  const ends = new Int32Array((2 * crosses.length) / CROSS_FIELDS).fill(-1);
  const lattice = new Uint8Array(crosses.length / CROSS_FIELDS);
  for (let i = 0; i < crosses.length; i += CROSS_FIELDS) {
    const [xNew, xOld, travel, group, col, size, besideCross] = crosses.slice(i, i + CROSS_FIELDS);
    const course = Math.floor(xNew / wales);
    const x = i / CROSS_FIELDS;
    lattice[x] = besideCross;
    let cell = xOld;
    for (let j = 0; j < CROSS_REACH && cell >= 0; j++, cell = topo.below[cell]) markStack(topo, stacks, x, cell, course, travel, group, col, size, j === 0);
    ends[2 * x] = cell; // the loop under the stack
    for (let j = 0, cell = xNew; j < CROSS_REACH && cell >= 0; j++, cell = topo.drawnBy[cell]) {
      markStack(topo, stacks, x, cell, course, travel, group, col, size, j === 0);
      ends[2 * x + 1] = topo.drawnBy[cell]; // the loop over it
    }
  }
  // A stack whose next loop up or down is another cross's (stacks that touch or overlap) is a rope's.
  for (let x = 0; x < ends.length / 2; x++) {
    for (const end of [ends[2 * x], ends[2 * x + 1]]) {
      const other = end >= 0 ? stacks.owner[end] : -1;
      if (other >= 0 && other !== x) stacks.rope[x] = stacks.rope[other] = 1;
    }
  }
  for (let cell = 0; cell < n; cell++) {
    const owner = stacks.owner[cell];
    if (owner < 0) continue;
    topo.crossRope[cell] = stacks.rope[owner];
    topo.crossLattice[cell] = lattice[owner];
  }
  // Loops still on the needles at the top edge: free heads, shaped as if the fabric went on the
  // way it came (the stitch below stands in for the missing one above), so the edge course looks
  // like the ones inside. Likewise the first course is shaped as if drawn through loops like the
  // ones of the second course.
  const sideOfStitch = (s: number): number => (s === Stitch.Purl ? -1 : 1);
  const isLoop = (s: number): boolean => s === Stitch.Knit || s === Stitch.Purl;
  for (let i = 0; i < n; i++) {
    if (topo.headCourse[i] === courses) {
      const s = topo.stitch[i];
      const under = i - wales;
      topo.headSide[i] = sideOfStitch(under >= 0 && isLoop(topo.stitch[under]) ? topo.stitch[under] : s);
      if (s === Stitch.Tuck) topo.tuckSide[i] = 1;
    }
  }
  for (let w = 0; w < wales && courses > 1; w++) {
    const over = topo.stitch[wales + w];
    if (isLoop(topo.stitch[w]) && isLoop(over)) topo.belowSide[w] = sideOfStitch(over);
  }
  return topo;
}

/** Stack marking: crossing and crossed loops (own), the cross each loop is marked with (owner), crosses of a rope. */
interface Stacks {
  own: Uint8Array;
  owner: Int32Array;
  rope: Uint8Array;
}

/**
 * Marks `cell` in the stack of cross `x` (at `course`), unless it is already a crossing or crossed
 * loop (`own`) and this is not its own cross's; two crosses that meet in a loop are a rope's.
 */
function markStack(topo: KnitTopology, stacks: Stacks, x: number, cell: number, course: number, travel: number, group: number, col: number, size: number, crossing: boolean): void {
  const other = stacks.owner[cell];
  if (other >= 0 && other !== x) stacks.rope[x] = stacks.rope[other] = 1;
  if (stacks.own[cell] && !crossing) return;
  if (crossing) stacks.own[cell] = 1;
  stacks.owner[cell] = x;
  topo.crossCourse[cell] = course;
  topo.crossTravel[cell] = travel;
  topo.crossLayer[cell] = group;
  topo.crossColumn[cell] = col;
  topo.crossHalf[cell] = size;
}
