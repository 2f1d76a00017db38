import { Stitch, type CableCross } from '../chart/stitch-chart';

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
 * (decided by the stitch that draws through it: behind a knit, in front of a purl), and how its
 * neck and head are displaced by a cable crossing.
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
}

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
  };
  // held[w]: cells (course·wales + wale) of loops on needle w, waiting to be knocked over.
  let held: number[][] = Array.from({ length: wales }, () => []);
  const source = new Int32Array(wales);
  const layer = new Int8Array(wales);
  for (let c = 0; c < courses; c++) {
    // Cable rows: the new loop at needle w is drawn through the loops from needle source[w].
    for (let w = 0; w < wales; w++) source[w] = w;
    layer.fill(0);
    for (const cross of src.cablesAt(c)) {
      const a = cross.column;
      const h = cross.half;
      for (let i = 0; i < h; i++) {
        // the left group moves right by h, the right group moves left by h
        source[a + h + i] = a + i;
        source[a + i] = a + h + i;
        // direction +1 (R): the left group (moving right) crosses in front
        layer[a + h + i] = cross.direction;
        layer[a + i] = -cross.direction as -1 | 1;
      }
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
          if (topo.stitch[old] === Stitch.Tuck) topo.tuckSide[old] = side;
          topo.headSide[old] = side;
          // The crossing is shared: the old head moves half-way toward the new loop, the new neck half-way back.
          topo.headShift[old] = -shift / 2;
          topo.headLayer[old] = layer[w];
        }
        topo.neckShift[cell] = shift / 2;
        topo.neckLayer[cell] = layer[w];
        next[w] = [cell];
      } else if (stitch === Stitch.Tuck) {
        next[w] = [...next[w], cell];
      }
      // Miss: the needle keeps its loops; the yarn floats past.
    }
    held = next;
  }
  // Loops still on the needles at the top edge: free heads, on their own side.
  for (let i = 0; i < n; i++) {
    if (topo.headCourse[i] === courses) {
      const s = topo.stitch[i];
      topo.headSide[i] = s === Stitch.Purl ? -1 : 1;
      if (s === Stitch.Tuck) topo.tuckSide[i] = 1;
    }
  }
  return topo;
}
