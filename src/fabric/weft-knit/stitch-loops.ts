import { SHAPE_P, type WeftLoopParams } from '../../loops/weft-loop';
import { Stitch } from '../chart/stitch-chart';
import type { KnitTopology } from './knit-topology';

/**
 * Control points of every stitch of a course from the knit topology (§4.2–4.3 of the
 * fuzzy-yarn paper: nine points per loop, P9 shared with the next loop's P1, so 8W + 1 per course).
 *
 * Knit and purl share the jersey loop shape of weft-loop.ts with mirrored sides: a knit loop's legs
 * are in front (+z) and its sinkers behind, a purl loop the opposite; the head's side is set by
 * the stitch that draws through it (behind a knit, in front of a purl), and a loop that was held
 * (tuck or miss above it) is stretched up to the course that finally draws through it. Where a knit
 * and a purl meet, the shared sinker point sits mid-depth, which keeps the join C¹ (the z steps
 * P8→P9 and P1→P2 are equal). Cables displace the neck and the head sideways by half the cross
 * each and lift the front group (−: lower the back group) by `cableDepth`, giving the crossing
 * loops a smooth S in z. A miss is a float: the yarn runs straight along the course baseline
 * behind the held loop. A tuck is a low loop caught behind the legs of the loop drawing through it.
 */
export interface StitchLoopOptions {
  /** z offset of the cable groups in units of the loop depth. */
  cableDepth: number;
}

export const STITCH_LOOP_DEFAULTS: StitchLoopOptions = { cableDepth: 1.3 };

const [P1, P2, P3, P4, P5, P6, P7, P8] = SHAPE_P;

/** Stitch sign of a cell: +1 knit-like (legs in front), −1 purl. */
function sideOf(stitch: number): number {
  return stitch === Stitch.Purl ? -1 : 1;
}

/**
 * Write the 8W+1 control points of course `c` into `out` (xyz triples from point `offset`).
 * `x0`, `y0`: where wale 0 of course 0 sits; every course is one course height above the last.
 */
export function writeStitchCourse(
  out: Float64Array,
  offset: number,
  topo: KnitTopology,
  c: number,
  loop: WeftLoopParams,
  options: StitchLoopOptions = STITCH_LOOP_DEFAULTS,
): void {
  const { width: w, height: h, depth: d } = loop;
  const W = topo.wales;
  const yc = c * h;
  const zCable = options.cableDepth * d;
  let o = offset * 3;
  const put = (x: number, y: number, z: number): void => {
    out[o++] = x;
    out[o++] = y;
    out[o++] = z;
  };
  for (let k = 0; k < W; k++) {
    const cell = c * W + k;
    const stitch = topo.stitch[cell];
    const s = sideOf(stitch);
    const left = k > 0 ? sideOf(topo.stitch[cell - 1]) : s;
    const xk = k * w;
    // P1: the sinker shared with the previous loop, mid-depth between the two sides.
    const z1 = ((left + s) / 2) * P1[2] * d;
    put(xk + P1[0] * w, yc + P1[1] * h, z1);
    if (stitch === Stitch.Miss) {
      // A float: straight along the baseline, behind the held loop of this needle.
      for (let i = 1; i < 8; i++) put(xk + (i / 8) * w, yc, -d);
      continue;
    }
    const headRise = (topo.headCourse[cell] - c - 1) * h; // a held loop stretches up
    const neckX = topo.neckShift[cell] * w;
    const neckZ = topo.neckLayer[cell] * zCable;
    const headX = topo.headShift[cell] * w;
    const headZ = topo.headLayer[cell] * zCable;
    const headSide = topo.headSide[cell];
    if (stitch === Stitch.Tuck) {
      // Tuck: legs behind the held loop, head caught low behind the drawing loop's legs.
      const t = topo.tuckSide[cell] || 1;
      put(xk + P2[0] * w, yc, -s * d);
      put(xk + P3[0] * w, yc + P3[1] * h, -1.6 * d);
      put(xk + P4[0] * w, yc + headRise + 0.8 * h, -1.6 * d);
      put(xk + 0.5 * w, yc + headRise + 1.25 * h, -t * 1.6 * d);
      put(xk + P6[0] * w, yc + headRise + 0.8 * h, -1.6 * d);
      put(xk + P7[0] * w, yc + P7[1] * h, -1.6 * d);
      put(xk + P8[0] * w, yc, -s * d);
      continue;
    }
    put(xk + P2[0] * w, yc + P2[1] * h, P2[2] * s * d);
    put(xk + P3[0] * w + neckX, yc + P3[1] * h, P3[2] * s * d + neckZ);
    put(xk + P4[0] * w + headX, yc + P4[1] * h + headRise, P4[2] * d + headZ);
    put(xk + P5[0] * w + headX, yc + P5[1] * h + headRise, P5[2] * headSide * d + headZ);
    put(xk + P6[0] * w + headX, yc + P6[1] * h + headRise, P6[2] * d + headZ);
    put(xk + P7[0] * w + neckX, yc + P7[1] * h, P7[2] * s * d + neckZ);
    put(xk + P8[0] * w, yc + P8[1] * h, P8[2] * s * d);
  }
  const last = sideOf(topo.stitch[c * W + W - 1]);
  out[o] = W * w;
  out[o + 1] = yc;
  out[o + 2] = last * P1[2] * d;
}
