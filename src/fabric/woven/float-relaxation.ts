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
/** how much further off the cloth than its plane a float point may go, in float-plane steps. */
const MAX_DEPTH = 1;
/** samples of one weft this many key points apart or fewer are neighbours along it, not contacts. */
const ALONG = 3;

interface Sample {
  /** the weft (trajectory index), or −1 for a warp's sample (it never moves). */
  weft: number;
  /** a warp sample's yarn radius. */
  radius?: number;
  key: number;
  /** the segment's two key points, and the sample's weight on each. */
  a: number;
  b: number;
  u: number;
}

export function relaxAuxiliaryPoints(trajectories: WeftTrajectory[], cells: WovenCells, dims: WovenDims): void {
  const home = trajectories.map((t) => t.keys.map((k) => k.y));
  const moving = trajectories.map((t) => t.keys.map((k) => k.kind !== 'crossing'));
  const samples: Sample[] = [];
  trajectories.forEach((t, w) => {
    for (let k = 0; k + 1 < t.keys.length; k++) {
      if (!moving[w][k] && !moving[w][k + 1]) continue;
      for (const u of [0, ...U]) samples.push({ weft: w, key: k + u, a: k, b: k + 1, u });
    }
    const last = t.keys.length - 1;
    if (last > 0 && moving[w][last]) samples.push({ weft: w, key: last, a: last - 1, b: last, u: 1 });
  });
  if (samples.length === 0) return;
  const radius = trajectories.map((t) => dims.classRadius[t.cls]);
  // the warps stand still: their samples come after the wefts' (weft −1 − e: never "along" a weft)
  const moving0 = samples.length;
  const warpPos: number[] = [];
  for (let e = 0; e < cells.ends; e++) {
    const arrays = warpKeyArrays(cells.interlacement, cells.classOf, cells.ends, e, 0, cells.picks, dims);
    const rw = dims.warpRadius[e % dims.warpRadius.length];
    for (let k = 0; k + 1 < cells.picks; k++) {
      for (const u of [0, ...U]) {
        samples.push({ weft: -1, key: k + u, a: k, b: k + 1, u, radius: rw });
        const at = warpPos.length;
        warpPos.push(0, 0, 0);
        evaluateInto(arrays, k, u, warpPos, at);
      }
    }
  }
  const pos = new Float64Array(3 * samples.length);
  pos.set(warpPos, 3 * moving0);
  const hash = new SpatialHash(samples.length);
  const cell = 2 * Math.max(...radius) * CLEARANCE;
  const near = new Int32Array(27);
  for (let it = 0; it < ITERATIONS; it++) {
    const arrays = trajectories.map((t) => weftKeyArrays(t.keys, dims, t.cls));
    for (let i = 0; i < moving0; i++) hermitePoint(arrays[samples[i].weft].points, arrays[samples[i].weft].tangents, samples[i].a, samples[i].u, pos, 3 * i);
    hash.build(pos, cell);
    const push = trajectories.map((t) => new Float64Array(t.keys.length));
    const pushZ = trajectories.map((t) => new Float64Array(t.keys.length));
    const hits = trajectories.map((t) => new Float64Array(t.keys.length));
    let moved = false;
    for (let i = 0; i < moving0; i++) {
      const s = samples[i];
      const count = hash.nearKeys(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], cell, near);
      for (let q = 0; q < count; q++) {
        for (let e = hash.start[near[q]]; e < hash.start[near[q] + 1]; e++) {
          const j = hash.entries[e];
          const o = samples[j];
          if ((j <= i && j < moving0) || (o.weft === s.weft && Math.abs(o.key - s.key) <= ALONG)) continue;
          const dx = pos[3 * i] - pos[3 * j];
          const dy = pos[3 * i + 1] - pos[3 * j + 1];
          const dz = pos[3 * i + 2] - pos[3 * j + 2];
          const target = CLEARANCE * (radius[s.weft] + (o.weft < 0 ? o.radius! : radius[o.weft]));
          const d = Math.hypot(dx, dy, dz);
          if (d >= target) continue;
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

function evaluateInto(arrays: { points: Float64Array; tangents: Float64Array }, a: number, u: number, out: number[], at: number): void {
  const tmp = new Float64Array(3);
  hermitePoint(arrays.points, arrays.tangents, a, u, tmp);
  out[at] = tmp[0];
  out[at + 1] = tmp[1];
  out[at + 2] = tmp[2];
}
