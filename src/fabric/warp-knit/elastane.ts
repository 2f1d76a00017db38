import type { WarpKnitSpec } from '../spec-types';
import { mod } from '../../math/modulo';
import type { WarpPlan } from './warp-plan';
import { isThreaded } from './threading';
import { needleSpaceX } from './needle-space';

/**
 * Loop deformation by elastane (warp-knit paper, "Loop deformation behavior", Fig. 6): the loops
 * are mass points, one per needle and course; the ground holds them with springs along the wale,
 * along the course and across (rest length as knitted), and every underlap of an elastane bar
 * (a bar with draw > 0) is a spring from the loop it leaves to the loop it reaches, whose rest
 * length is the elastane's: (1 − draw) × the laid length. Relaxed to equilibrium, the mass points
 * give a deformation that moves every control point (bilinear between the loops around it).
 *
 * The structure is periodic, so the equilibrium is too: the unknowns are the moves of one period
 * of loops (period.wales needles × period.courses courses, springs wrapping around) and the
 * fabric's contraction along x and y (sx, sy) — the fabric as a whole draws in, each repeat alike,
 * which keeps replication exact. The spring energy Σ k (|pj − pi| − L)² is minimized by gradient
 * descent from the undeformed fabric, a fixed number of steps (deterministic, a few ms).
 */
export interface Deformation {
  sx: number;
  sy: number;
  /** needles and courses of the periodic cell. */
  needles: number;
  courses: number;
  /** per cell loop (needle-major within a course), its move [dx, dy], mm. */
  moves: Float64Array;
}

/** Where a guide's yarn is in each course, as a (fractional) needle: its loop's needle, or the one its inlay arc turns round. */
export type Anchors = (bar: number, guide: number, courses: number) => number[];

const STEPS = 2000;
/** Spring constants: the ground's along wales and courses, across (shear), and the elastane's. */
const GROUND = 1;
/** …a wale of loops, drawn through one another, hardly shortens: stiffer along it */
const WALE = 4;
const SHEAR = 0.5;
const ELASTANE = 1;

interface Spring {
  n1: number;
  c1: number;
  n2: number;
  c2: number;
  rest: number;
  k: number;
}

/** The elastane's equilibrium for the spec, or null when no bar draws. */
export function elastaneDeformation(spec: WarpKnitSpec, plan: WarpPlan, pitch: number, courseHeight: number, anchors: Anchors): Deformation | null {
  if (!spec.bars.some((b) => b.draw > 0)) return null;
  const needles = plan.period?.wales ?? 1;
  const courses = plan.lapping.courses; // one needle bed: a cycle is a course
  const P = pitch;
  const H = courseHeight;
  const springs: Spring[] = [];
  const dist = (n1: number, c1: number, n2: number, c2: number): number => Math.hypot((n2 - n1) * P, (c2 - c1) * H);
  for (let c = 0; c < courses; c++) {
    for (let n = 0; n < needles; n++) {
      springs.push({ n1: n, c1: c, n2: n + 1, c2: c, rest: P, k: GROUND }, { n1: n, c1: c, n2: n, c2: c + 1, rest: H, k: WALE });
      springs.push({ n1: n, c1: c, n2: n + 1, c2: c + 1, rest: dist(0, 0, 1, 1), k: SHEAR }, { n1: n, c1: c, n2: n - 1, c2: c + 1, rest: dist(0, 0, 1, 1), k: SHEAR });
    }
  }
  // one period of guides of every drawing bar, as inside the fabric (every threaded guide built):
  // each underlap a spring, from course c's loop to course c + 1's
  spec.bars.forEach((bar, k) => {
    if (bar.draw <= 0) return;
    for (let g = 0; g < needles; g++) {
      if (!isThreaded(plan.bars[k].threading, g)) continue;
      const at = anchors(k, g, courses + 1);
      for (let c = 0; c < courses; c++) {
        const laid = dist(at[c], c, at[c + 1], c + 1);
        springs.push({ n1: at[c], c1: c, n2: at[c + 1], c2: c + 1, rest: (1 - bar.draw) * laid, k: ELASTANE });
      }
    }
  });
  return relax(springs, needles, courses, P, H);
}


function relax(springs: readonly Spring[], needles: number, courses: number, P: number, H: number): Deformation {
  const cells = needles * courses;
  const moves = new Float64Array(2 * cells);
  const force = new Float64Array(2 * cells);
  // a spring end at a fractional needle pulls on the two loops beside it, by their share: per
  // spring end two (loop, weight) pairs, the second weight 0 at a whole needle
  const loops = new Int32Array(4 * springs.length);
  const weights = new Float64Array(4 * springs.length);
  springs.forEach((s, i) => {
    for (const [e, n, c] of [[0, s.n1, s.c1], [1, s.n2, s.c2]]) {
      const n0 = Math.floor(n);
      const row = mod(c, courses) * needles;
      loops[4 * i + 2 * e] = row + mod(n0, needles);
      loops[4 * i + 2 * e + 1] = row + mod(n0 + 1, needles);
      weights[4 * i + 2 * e] = 1 - (n - n0);
      weights[4 * i + 2 * e + 1] = n - n0;
    }
  });
  let sx = 1;
  let sy = 1;
  let weight = 0;
  for (const s of springs) weight += s.k;
  // a stable step: below 1 / (the stiffest loop's total spring constant)
  const stiffness = new Float64Array(cells);
  springs.forEach((s, i) => {
    for (let q = 0; q < 4; q++) stiffness[loops[4 * i + q]] += s.k * weights[4 * i + q];
  });
  let stiffest = 0;
  for (const k of stiffness) stiffest = Math.max(stiffest, k);
  const STEP = 0.5 / stiffest;
  for (let step = 0; step < STEPS; step++) {
    force.fill(0);
    let gx = 0;
    let gy = 0;
    for (let i = 0; i < springs.length; i++) {
      const s = springs[i];
      let dx = sx * (s.n2 - s.n1) * P;
      let dy = sy * (s.c2 - s.c1) * H;
      for (let q = 0; q < 4; q++) {
        const sign = q < 2 ? -1 : 1;
        const l = loops[4 * i + q];
        const w = weights[4 * i + q] * sign;
        dx += w * moves[2 * l];
        dy += w * moves[2 * l + 1];
      }
      const len = Math.hypot(dx, dy);
      if (len < 1e-12) continue;
      const f = (s.k * (len - s.rest)) / len; // > 0: stretched, pulls the ends together
      for (let q = 0; q < 4; q++) {
        const l = loops[4 * i + q];
        const w = weights[4 * i + q] * (q < 2 ? 1 : -1);
        force[2 * l] += w * f * dx;
        force[2 * l + 1] += w * f * dy;
      }
      // dE/dsx = Σ k (len − L)/len · dx · (x0₂ − x0₁), likewise y
      gx += f * dx * (s.n2 - s.n1) * P;
      gy += f * dy * (s.c2 - s.c1) * H;
    }
    let mx = 0;
    let my = 0;
    for (let i = 0; i < cells; i++) {
      moves[2 * i] += STEP * force[2 * i];
      moves[2 * i + 1] += STEP * force[2 * i + 1];
      mx += moves[2 * i];
      my += moves[2 * i + 1];
    }
    // the moves have no mean (that would be a translation of the whole fabric)
    for (let i = 0; i < cells; i++) {
      moves[2 * i] -= mx / cells;
      moves[2 * i + 1] -= my / cells;
    }
    sx -= (STEP * gx) / (weight * P * P);
    sy -= (STEP * gy) / (weight * H * H);
  }
  return { sx, sy, needles, courses, moves };
}

/** Where the deformation takes the point (x, y), given as fractional needle n and course c of the undeformed fabric. */
export function deformPoint(d: Deformation, n: number, c: number, x: number, y: number, out: Float64Array, o: number): void {
  const n0 = Math.floor(n);
  const c0 = Math.floor(c);
  const fn = n - n0;
  const fc = c - c0;
  let dx = 0;
  let dy = 0;
  for (let j = 0; j < 2; j++) {
    for (let i = 0; i < 2; i++) {
      const w = (i ? fn : 1 - fn) * (j ? fc : 1 - fc);
      if (w === 0) continue;
      const cell = mod(c0 + j, d.courses) * d.needles + mod(n0 + i, d.needles);
      dx += w * d.moves[2 * cell];
      dy += w * d.moves[2 * cell + 1];
    }
  }
  // needle numbers grow along −x (needle-space.ts): a move toward higher needles is one toward −x
  out[o] = d.sx * x + needleSpaceX(1) * dx;
  out[o + 1] = d.sy * y + dy;
}
