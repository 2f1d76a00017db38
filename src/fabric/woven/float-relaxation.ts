import { hermitePoint } from '../../loops/hermite';
import { SpatialHash } from '../spatial-hash';
import type { WeftTrajectory } from './segment-filling';
import type { WovenCells } from './woven-cells';
import { warpKeyArrays, weftKeyArrays, type WovenDims } from './woven-geometry';

/**
 * Where two region wefts pass through one gap between ends at one pick — one diving to a float,
 * the other coming up from its own, or turning back at a stepped region edge — the layout of
 * segment-filling.ts can lay them through each other. Real yarns push each other aside along
 * the warp there. So the auxiliary points (returns, steps, floats; the crossings stay where the
 * weave puts them) are moved along the picks, and floats further off the cloth, a little at a
 * time, until every weft's curve keeps
 * CLEARANCE × (r1 + r2) from every other's — as the warp knit's contact relaxation does, on the
 * few segments that touch an auxiliary point.
 */
const CLEARANCE = 1.04;
const ITERATIONS = 40;
/** samples per segment the contacts are checked at (besides its ends). */
const U = [0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875];
/** an auxiliary point stays within this many picks of where the layout put it (between its rows). */
export const MAX_SHIFT = 0.45;
/** Patterns up to this many cells (48 × 48) are relaxed, the warps standing as obstacles. */
export const RELAXED_CELLS = 2304;
/** how much further off the cloth than its plane a float point may go, in float-plane steps. */
const MAX_DEPTH = 2;
/** samples of one weft closer than this along it, in (r1 + r2), are neighbours along it, never a contact. */
const ALONG = 2.5;

interface Sample {
  /** the weft (trajectory index), or −1 for a warp's sample (it never moves). */
  weft: number;
  /** a warp sample's yarn radius. */
  radius?: number;
  /** the segment's two key points, and the sample's weight on each. */
  a: number;
  b: number;
  u: number;
}

export function relaxAuxiliaryPoints(trajectories: WeftTrajectory[], cells: WovenCells, dims: WovenDims): void {
  // (a known gap, issue 10: beyond RELAXED_CELLS the cost is seconds a build, and the cloth is laid out unrelaxed)
  if (cells.ends * cells.picks > RELAXED_CELLS) return;
  const home = trajectories.map((t) => t.keys.map((k) => k.y));
  const moving = trajectories.map((t) => t.keys.map((k) => k.kind !== 'crossing'));
  const samples: Sample[] = [];
  trajectories.forEach((t, w) => {
    for (let k = 0; k + 1 < t.keys.length; k++) {
      if (!moving[w][k] && !moving[w][k + 1]) continue;
      for (const u of [0, ...U]) samples.push({ weft: w, a: k, b: k + 1, u });
    }
    const last = t.keys.length - 1;
    if (last > 0 && moving[w][last]) samples.push({ weft: w, a: last - 1, b: last, u: 1 });
  });
  if (samples.length === 0) return;
  const radius = trajectories.map((t) => dims.classRadius[t.cls]);
  // the warps stand still: their samples are hashed once
  const warpSamples: Sample[] = [];
  const warpPos: number[] = [];
  for (let e = 0; e < cells.ends; e++) {
    const arrays = warpKeyArrays(cells.interlacement, cells.classOf, cells.ends, e, 0, cells.picks, dims);
    const rw = dims.warpRadius[e % dims.warpRadius.length];
    for (let k = 0; k + 1 < cells.picks; k++) {
      for (const u of [0, ...U]) {
        warpSamples.push({ weft: -1, a: k, b: k + 1, u, radius: rw });
        const at = warpPos.length;
        warpPos.push(0, 0, 0);
        evaluateInto(arrays, k, u, warpPos, at);
      }
    }
  }
  const cell = 2 * Math.max(...radius, ...dims.warpRadius) * CLEARANCE;
  const fixedPos = Float64Array.from(warpPos);
  const fixed = new SpatialHash(warpSamples.length);
  fixed.build(fixedPos, cell);
  const moving0 = samples.length;
  const pos = new Float64Array(3 * moving0);
  const hash = new SpatialHash(moving0);
  const near = new Int32Array(27);
  // each sample's place along its weft (key chords summed, as laid out: the moves are small), for
  // the neighbours-along test
  const chords = trajectories.map((t) => {
    const { points } = weftKeyArrays(t.keys, dims, t.cls);
    const cum = new Float64Array(points.length / 3);
    for (let k = 1; k < cum.length; k++) cum[k] = cum[k - 1] + Math.hypot(points[3 * k] - points[3 * k - 3], points[3 * k + 1] - points[3 * k - 2], points[3 * k + 2] - points[3 * k - 1]);
    return cum;
  });
  const along = (x: Sample): number => chords[x.weft][x.a] + x.u * (chords[x.weft][x.b] - chords[x.weft][x.a]);
  // the key ranges the samples lie on, per weft: only those are laid out again each pass
  const ranges = trajectories.map((t, w) => keyRanges(samples.filter((x) => x.weft === w)));
  // each sample's range, found once
  const rangeOf = Int32Array.from(samples, (x) => ranges[x.weft].findIndex(([lo, hi]) => x.a >= lo && x.b <= hi));
  for (let it = 0; it < ITERATIONS; it++) {
    const local = trajectories.map((t, w) => ranges[w].map(([lo, hi]) => ({ lo, ...weftKeyArrays(t.keys, dims, t.cls, lo, hi + 1) })));
    for (let i = 0; i < moving0; i++) {
      const x = samples[i];
      const r = local[x.weft][rangeOf[i]];
      hermitePoint(r.points, r.tangents, x.a - r.lo, x.u, pos, 3 * i);
    }
    hash.build(pos, cell);
    const push = trajectories.map((t) => new Float64Array(t.keys.length));
    const pushZ = trajectories.map((t) => new Float64Array(t.keys.length));
    const hits = trajectories.map((t) => new Float64Array(t.keys.length));
    let moved = false;
    const contact = (s: Sample, o: Sample, px: number, py: number, pz: number, qx: number, qy: number, qz: number): void => {
      const dx = px - qx;
      const dy = py - qy;
      const dz = pz - qz;
      const target = CLEARANCE * (radius[s.weft] + (o.weft < 0 ? o.radius! : radius[o.weft]));
      const d = Math.hypot(dx, dy, dz);
      if (d >= target) return;
      // apart along the picks and, behind the cloth, in depth: the way they already differ (by
      // weft order when level)
      const l = Math.hypot(dy, dz);
      const ny = l > 1e-9 ? dy / l : s.weft < o.weft ? -1 : 1;
      const nz = l > 1e-9 ? dz / l : 0;
      const need = Math.min(target - d, target);
      moved = true;
      // against a warp the weft moves the whole way
      const share = o.weft < 0 ? 2 : 1;
      spread(s, (share * ny * need) / dims.sy, (share * nz * need) / dims.zBackStep, trajectories, moving, push, pushZ, hits);
      if (o.weft >= 0) spread(o, (-ny * need) / dims.sy, (-nz * need) / dims.zBackStep, trajectories, moving, push, pushZ, hits);
    };
    for (let i = 0; i < moving0; i++) {
      const s = samples[i];
      const [px, py, pz] = [pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]];
      // (a slot two of the 27 cells share is seen twice: the push there counts double, harmlessly)
      hash.nearCells(px, py, pz, cell, near);
      for (let q = 0; q < 27; q++) {
        for (let e = hash.start[near[q]]; e < hash.start[near[q] + 1]; e++) {
          const j = hash.entries[e];
          const o = samples[j];
          if (j <= i || (o.weft === s.weft && Math.abs(along(o) - along(s)) <= ALONG * 2 * radius[s.weft])) continue;
          contact(s, o, px, py, pz, pos[3 * j], pos[3 * j + 1], pos[3 * j + 2]);
        }
      }
      fixed.nearCells(px, py, pz, cell, near);
      for (let q = 0; q < 27; q++) {
        for (let e = fixed.start[near[q]]; e < fixed.start[near[q] + 1]; e++) {
          const j = fixed.entries[e];
          contact(s, warpSamples[j], px, py, pz, fixedPos[3 * j], fixedPos[3 * j + 1], fixedPos[3 * j + 2]);
        }
      }
    }
    if (!moved) return;
    trajectories.forEach((t, w) => {
      for (let k = 0; k < t.keys.length; k++) {
        if (hits[w][k] === 0) continue;
        const key = t.keys[k];
        const y = key.y + push[w][k] / hits[w][k];
        key.y = Math.min(home[w][k] + MAX_SHIFT, Math.max(home[w][k] - MAX_SHIFT, y));
        // a point behind (or in front of) the cloth may only go further off it, by up to MAX_DEPTH steps
        if (key.back) key.z = Math.sign(key.z) * Math.min(1 + MAX_DEPTH, Math.max(1, Math.abs(key.z) + Math.sign(key.z) * (pushZ[w][k] / hits[w][k])));
      }
    });
  }
}

/** Half the move, shared between the sample's segment ends that may move, by their weights. */
function spread(s: Sample, amountY: number, amountZ: number, trajectories: WeftTrajectory[], moving: boolean[][], push: Float64Array[], pushZ: Float64Array[], hits: Float64Array[]): void {
  const wa = moving[s.weft][s.a] ? 1 - s.u : 0;
  const wb = moving[s.weft][s.b] ? s.u : 0;
  const total = wa + wb;
  if (total === 0) return;
  for (const [k, w] of [[s.a, wa], [s.b, wb]] as const) {
    if (w === 0) continue;
    push[s.weft][k] += (0.5 * amountY * w) / total;
    if (trajectories[s.weft].keys[k].back) pushZ[s.weft][k] += (0.5 * amountZ * w) / total;
    hits[s.weft][k] += w / total;
  }
}

/** The merged key ranges [lo, hi] covering each sample's segment a…b. */
function keyRanges(samples: readonly Sample[]): Array<[number, number]> {
  const spans = samples.map((x) => [x.a, x.b] as [number, number]).sort((p, q) => p[0] - q[0]);
  const out: Array<[number, number]> = [];
  for (const [a, b] of spans) {
    const last = out[out.length - 1];
    if (last && a <= last[1]) last[1] = Math.max(last[1], b);
    else out.push([a, b]);
  }
  return out;
}

function evaluateInto(arrays: { points: Float64Array; tangents: Float64Array }, a: number, u: number, out: number[], at: number): void {
  const tmp = new Float64Array(3);
  hermitePoint(arrays.points, arrays.tangents, a, u, tmp);
  out[at] = tmp[0];
  out[at + 1] = tmp[1];
  out[at + 2] = tmp[2];
}
