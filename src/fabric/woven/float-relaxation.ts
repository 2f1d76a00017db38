import { hermitePoint } from '../../loops/hermite';
import { PairList } from '../pair-list';
import { SpatialHash } from '../spatial-hash';
import type { KeyPoint, WeftTrajectory } from './segment-filling';
import type { WovenCells } from './woven-cells';
import { atLevel, relaxationSamples, SAMPLE_SPACING, type FixedSamples, type MovingSamples } from './relaxation-samples';
import { crimp, weftKeyArrays, type WovenDims } from './woven-geometry';

/**
 * Where two region wefts pass through one gap between ends at one pick — one diving to a float,
 * the other coming up from its own, or turning back at a stepped region edge — or a return turns
 * tight round its edge end, the layout of segment-filling.ts can lay yarns through each other.
 * Real yarns push each other aside there. So the auxiliary points (returns, steps, floats; the
 * crossings stay where the weave puts them) are moved a little at a time — along the picks, out
 * from the end they turn at, and floats further off the cloth — until every weft's curve keeps
 * CLEARANCE × (r1 + r2) from every other's and r1 + r2 from what stands still (the warps, the
 * wefts between two crossings, the floats' runs at their levels), as the warp knit's contact
 * relaxation does (contact-relaxation.ts: position-based, Jacobi, candidate pairs found again every
 * REFRESH passes), on the segments that touch an auxiliary point. It stops when nothing is closer
 * than TOUCHING, when no key moves, or when the closest contact has not improved for STALL searches
 * (the bounds hold it). It returns the closest contact it leaves between two wefts, or a weft and a
 * warp: where that is still too close, woven-plan.ts lays the cloth out again another way.
 */
const CLEARANCE = 1.04;
const ITERATIONS = 150;
/**
 * Closer than this × (r1 + r2) is a contact still to part, and keeps its samples active. (A
 * crossing's weft lies on its warp, d = r1 + r2 up to rounding: that is no contact.)
 */
const TOUCHING = 0.95;
/** candidate pairs are found again every REFRESH passes, out to REACH × the target distance. */
const REFRESH = 8;
const REACH = 1.6;
/** searches without progress after which the relaxation stops. */
const STALL = 4;
/** each pass moves a point this many times its averaged push (over-relaxation). */
const STEP = 1.5;
/** how far an auxiliary point may move from where the layout put it: picks, ends, and (on the cloth) crimp heights. */
export const MAX_SHIFT = 0.55;
const MAX_SHIFT_X = 0.5;
const MAX_SHIFT_Z = 0.5;
/** how much further off the cloth than its level a float point may go, in float levels. */
const MAX_DEPTH = 2;
/**
 * Two moving wefts that pass through each other in one gap — both climbing from their floats to
 * neighbouring crossings, from opposite sides — lie side by side there, and a push along their
 * separation only slides them along the gap. Each push also leans this much (× the distance) off
 * the cloth for the deeper of the two, and towards it for the other, so one passes behind.
 */
const DEPTH_LEAN = 0.5;
/** samples of one weft closer than this along it, in (r1 + r2), are neighbours along it, never a contact. */
const ALONG = 2.5;
/** a key that moves less than this (threads, or crimp heights) in a pass stands still: its samples rest. */
const STILL = 1e-4;

/** The chords either side of two samples come at most this much nearer (× r1 + r2) than the samples: pairs further than the closest so far by more are not measured between chords. */
const CHORD_GAIN = 0.2;

/** Where the relaxation left the closest two yarns: their distance over r1 + r2, and the weft keys whose segments they are on (a warp has none). */
export interface RelaxedContact {
  ratio: number;
  keys: Array<{ weft: number; key: number }>;
}

export function relaxAuxiliaryPoints(trajectories: WeftTrajectory[], cells: WovenCells, dims: WovenDims): RelaxedContact {
  // a float's run at its level stays put (float-levels.ts has laid it clear of the others): its dives move
  const movable = trajectories.map((t) => t.keys.map((k, i) => k.kind !== 'crossing' && !atLevel(t.keys, i)));
  const radius = trajectories.map((t) => dims.classHalfWidth[t.cls]);
  const rMax = Math.max(...radius, ...dims.warpHalfWidth);
  const reach = REACH * CLEARANCE * 2 * rMax;
  const maxMove = Math.hypot(MAX_SHIFT_X * dims.sx, MAX_SHIFT * dims.sy);
  const { moving: samples, fixed } = relaxationSamples(trajectories, movable, cells, dims, reach, maxMove);
  const n = samples.weft.length;
  if (n === 0) return { ratio: Infinity, keys: [] };
  const home = trajectories.map((t) => t.keys.map((k) => ({ x: k.x, y: k.y, z: k.z })));
  const fixedHash = new SpatialHash(Math.max(1, fixed.radius.length));
  fixedHash.build(fixed.pos, reach);
  const ranges = trajectories.map((t, w) => keyRanges(samples, w));
  const rangeOf = new Int32Array(n);
  // (samples run weft by weft, along it: so do their ranges)
  for (let i = 0, r = 0; i < n; i++) {
    if (i > 0 && samples.weft[i] !== samples.weft[i - 1]) r = 0;
    while (samples.key[i] >= ranges[samples.weft[i]][r][1]) r++;
    rangeOf[i] = r;
  }
  const offsets = new Int32Array(trajectories.length + 1);
  trajectories.forEach((t, w) => (offsets[w + 1] = offsets[w] + t.keys.length));
  const keyCount = offsets[trajectories.length];
  const pos = new Float64Array(3 * n);
  const hash = new SpatialHash(n);
  const push = new Float64Array(3 * keyCount);
  const hits = new Float64Array(keyCount);
  // Active set: a pass searches pairs only for samples that were in contact, or whose curve
  // moved (a key within one of its segment's: the Hermite tangents look one key further), since
  // the last search; the rest stand where they were and clear all they are near.
  const moved = new Uint8Array(keyCount);
  const movedSince = new Uint8Array(keyCount).fill(1);
  const touched = new Uint8Array(n);
  const active = new Uint8Array(n);
  const layout = new Layout(trajectories, dims, samples, ranges, rangeOf, offsets);
  layout.evaluate(pos, movedSince);
  // (one per hash, kept between the searches: each search clears its own)
  const stamps = [new Int32Array(hash.start.length), new Int32Array(fixedHash.start.length)];
  let pairs: Uint32Array = new Uint32Array(0);
  let fixedNear: Uint32Array = new Uint32Array(0);
  let recheck = false;
  // the worst contact at each search: when it has not got better for STALL searches, what is left is held by the bounds
  let best = 0;
  let stalled = 0;
  for (let it = 0; it < ITERATIONS; it++) {
    const fresh = it % REFRESH === 0 || recheck;
    recheck = false;
    if (fresh) {
      for (let i = 0; i < n; i++) active[i] = touched[i] || curveMoved(samples, i, offsets, movedSince);
      touched.fill(0);
      movedSince.fill(0);
      hash.build(pos, reach);
      pairs = activePairs(samples, pos, { pos, weft: samples.weft, along: samples.along }, hash, reach, radius, active, true, stamps[0]);
      fixedNear = activePairs(samples, pos, fixed, fixedHash, reach, radius, active, false, stamps[1]);
    }
    push.fill(0);
    hits.fill(0);
    let worst = Infinity;
    // lean: the push's tilt in z, × the distance (DEPTH_LEAN); the distance itself is the true one
    const contact = (i: number, qx: number, qy: number, qz: number, sum: number, share: number, clearance: number, lean = 0): void => {
      const dx = pos[3 * i] - qx;
      const dy = pos[3 * i + 1] - qy;
      const dz = pos[3 * i + 2] - qz;
      const target = clearance * sum;
      const d2 = dx * dx + dy * dy + dz * dz;
      if (d2 >= target * target) return;
      const d = Math.sqrt(d2);
      worst = Math.min(worst, d / sum);
      if (d < TOUCHING * sum) touched[i] = 1;
      if (d < 1e-9) return; // coincident: no direction to push in (the neighbours' pushes part them)
      const lz = dz + lean * d;
      const k = (share * (target - d)) / Math.hypot(dx, dy, lz);
      spread(samples, i, offsets, movable, k * dx, k * dy, k * lz, push, hits);
    };
    for (let e = 0; e < pairs.length; e += 2) {
      const i = pairs[e];
      const j = pairs[e + 1];
      const sum = radius[samples.weft[i]] + radius[samples.weft[j]];
      // (the deeper one, or on a tie the first weft, leans back: −z is off the cloth at the back)
      const iDeeper = pos[3 * i + 2] < pos[3 * j + 2] || (pos[3 * i + 2] === pos[3 * j + 2] && samples.weft[i] < samples.weft[j]);
      const lean = iDeeper ? -DEPTH_LEAN : DEPTH_LEAN;
      contact(i, pos[3 * j], pos[3 * j + 1], pos[3 * j + 2], sum, 0.5, CLEARANCE, lean);
      contact(j, pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], sum, 0.5, CLEARANCE, -lean);
    }
    // against what stands still (a warp, a weft between two crossings) the weft moves the whole
    // way, to touching: next to a crossing it lies on that warp, and a margin would push for ever
    for (let e = 0; e < fixedNear.length; e += 2) {
      const i = fixedNear[e];
      const j = fixedNear[e + 1];
      contact(i, fixed.pos[3 * j], fixed.pos[3 * j + 1], fixed.pos[3 * j + 2], radius[samples.weft[i]] + fixed.radius[j], 1, 1);
    }
    if (fresh) {
      stalled = worst > best + 0.002 ? 0 : stalled + 1;
      best = Math.max(best, worst);
      if (stalled >= STALL) break;
    }
    if (worst >= TOUCHING) {
      // every listed contact cleared: done once a fresh search agrees
      if (fresh) break;
      recheck = true;
      continue;
    }
    moved.fill(0);
    let anyMoved = false;
    trajectories.forEach((t, w) => {
      for (let k = 0; k < t.keys.length; k++) {
        const p = offsets[w] + k;
        if (hits[p] === 0) continue;
        if (moveKey(t.keys[k], home[w][k], push, 3 * p, STEP / hits[p], dims, t.cls) < STILL) continue;
        moved[p] = 1;
        movedSince[p] = 1;
        anyMoved = true;
      }
    });
    // what is left is held by the bounds: the next pass would be this one again
    if (!anyMoved) break;
    layout.evaluate(pos, moved);
  }
  // the closest contact as the keys now lie, measured between the chords either side of the two
  // samples (two samples SAMPLE_SPACING apart miss a crossing between them by up to a tenth of
  // r1 + r2): among the samples still in contact or moved since the last search (the rest were
  // clear then and have not moved; what moved next to them is searched)
  for (let i = 0; i < n; i++) active[i] = touched[i] || curveMoved(samples, i, offsets, movedSince);
  hash.build(pos, reach);
  // (only contacts nearer than r1 + r2 count)
  const closest: RelaxedContact = { ratio: Infinity, keys: [] };
  const spacing = 2 * SAMPLE_SPACING * 2 * rMax;
  const movingCurve: Curve = { pos, weft: samples.weft, along: samples.along };
  // (two wefts, or a weft and a warp: a weft's own turn round its edge end is its own business;
  // `other` names the second sample's weft key, a warp's none)
  const consider = (i: number, b: Curve, j: number, sum: number, other: { weft: number; key: number } | null): void => {
    if (b.weft[j] === samples.weft[i]) return;
    if (distance(pos, i, b.pos, j) / sum - CHORD_GAIN >= Math.min(closest.ratio, 1)) return;
    const ratio = chordDistance(movingCurve, i, b, j, spacing) / sum;
    if (ratio < closest.ratio) Object.assign(closest, { ratio, keys: other ? [sampleKey(samples, i), other] : [sampleKey(samples, i)] });
  };
  const all = activePairs(samples, pos, movingCurve, hash, reach, radius, active, true, stamps[0]);
  for (let e = 0; e < all.length; e += 2) consider(all[e], movingCurve, all[e + 1], radius[samples.weft[all[e]]] + radius[samples.weft[all[e + 1]]], sampleKey(samples, all[e + 1]));
  const still = activePairs(samples, pos, fixed, fixedHash, reach, radius, active, false, stamps[1]);
  for (let e = 0; e < still.length; e += 2) {
    const j = still[e + 1];
    consider(still[e], fixed, j, radius[samples.weft[still[e]]] + fixed.radius[j], fixed.weft[j] >= 0 ? { weft: fixed.weft[j], key: fixed.key[j] } : null);
  }
  return closest;
}

/** Samples in curve order: a sample's neighbours in the arrays are its neighbours on the curve when on the same weft and within `spacing` along it (a warp's samples: never). */
type Curve = Pick<FixedSamples, 'pos' | 'weft' | 'along'>;

/** The least distance between the chords to either side of sample i of a and sample j of b (the samples themselves where they have none). */
function chordDistance(a: Curve, i: number, b: Curve, j: number, spacing: number): number {
  const next = (c: Curve, k: number, step: number): number => {
    const m = k + step;
    return m >= 0 && m < c.weft.length && c.weft[k] >= 0 && c.weft[m] === c.weft[k] && Math.abs(c.along[m] - c.along[k]) <= spacing ? m : k;
  };
  let best = distance(a.pos, i, b.pos, j);
  for (const sa of [-1, 1]) {
    const i2 = next(a, i, sa);
    for (const sb of [-1, 1]) {
      const j2 = next(b, j, sb);
      if (i2 !== i || j2 !== j) best = Math.min(best, segmentsDistance(a.pos, i, i2, b.pos, j, j2));
    }
  }
  return best;
}

/** The least distance between segments p[i]–p[i2] and q[j]–q[j2] (3-D; a segment may be a point). */
function segmentsDistance(p: Float64Array, i: number, i2: number, q: Float64Array, j: number, j2: number): number {
  const [ux, uy, uz] = [p[3 * i2] - p[3 * i], p[3 * i2 + 1] - p[3 * i + 1], p[3 * i2 + 2] - p[3 * i + 2]];
  const [vx, vy, vz] = [q[3 * j2] - q[3 * j], q[3 * j2 + 1] - q[3 * j + 1], q[3 * j2 + 2] - q[3 * j + 2]];
  const [rx, ry, rz] = [p[3 * i] - q[3 * j], p[3 * i + 1] - q[3 * j + 1], p[3 * i + 2] - q[3 * j + 2]];
  const aa = ux * ux + uy * uy + uz * uz;
  const ee = vx * vx + vy * vy + vz * vz;
  const f = vx * rx + vy * ry + vz * rz;
  const clamp = (v: number): number => Math.max(0, Math.min(1, v));
  let s = 0;
  let t = 0;
  if (aa <= 1e-12 && ee > 1e-12) t = clamp(f / ee);
  else if (aa > 1e-12) {
    const c = ux * rx + uy * ry + uz * rz;
    if (ee <= 1e-12) s = clamp(-c / aa);
    else {
      const bb = ux * vx + uy * vy + uz * vz;
      const den = aa * ee - bb * bb;
      s = den > 1e-12 ? clamp((bb * f - c * ee) / den) : 0;
      t = (bb * s + f) / ee;
      if (t < 0) [s, t] = [clamp(-c / aa), 0];
      else if (t > 1) [s, t] = [clamp((bb - c) / aa), 1];
    }
  }
  return Math.hypot(rx + s * ux - t * vx, ry + s * uy - t * vy, rz + s * uz - t * vz);
}

function sampleKey(samples: MovingSamples, i: number): { weft: number; key: number } {
  return { weft: samples.weft[i], key: samples.key[i] };
}

function distance(a: Float64Array, i: number, b: Float64Array, j: number): number {
  return Math.hypot(a[3 * i] - b[3 * j], a[3 * i + 1] - b[3 * j + 1], a[3 * i + 2] - b[3 * j + 2]);
}

/** Whether any key sample i's curve depends on (its segment's two and one beyond each) moved. */
function curveMoved(samples: MovingSamples, i: number, offsets: Int32Array, moved: Uint8Array): 0 | 1 {
  const w = samples.weft[i];
  const lo = Math.max(offsets[w], offsets[w] + samples.key[i] - 1);
  const hi = Math.min(offsets[w + 1] - 1, offsets[w] + samples.key[i] + 2);
  for (let p = lo; p <= hi; p++) if (moved[p]) return 1;
  return 0;
}

/** The sampled key ranges laid out (weftKeyArrays), laid out again only where a key moved. */
class Layout {
  private readonly local: Array<Array<{ lo: number; points: Float64Array; tangents: Float64Array }>>;

  constructor(
    private readonly trajectories: readonly WeftTrajectory[],
    private readonly dims: WovenDims,
    private readonly samples: MovingSamples,
    private readonly ranges: Array<Array<[number, number]>>,
    private readonly rangeOf: Int32Array,
    private readonly offsets: Int32Array,
  ) {
    this.local = ranges.map((r) => r.map(([lo]) => ({ lo, points: new Float64Array(0), tangents: new Float64Array(0) })));
  }

  /** Lay out again the ranges a moved key touches (its tangents reach one key beyond), and evaluate their samples. */
  evaluate(pos: Float64Array, moved: Uint8Array): void {
    const dirty = this.ranges.map((r, w) =>
      r.map(([lo, hi]) => {
        const a = Math.max(0, lo - 1) + this.offsets[w];
        const b = Math.min(this.trajectories[w].keys.length - 1, hi + 1) + this.offsets[w];
        for (let p = a; p <= b; p++) if (moved[p]) return true;
        return false;
      }),
    );
    this.trajectories.forEach((t, w) =>
      this.ranges[w].forEach(([lo, hi], r) => {
        if (dirty[w][r]) this.local[w][r] = { lo, ...weftKeyArrays(t.keys, this.dims, t.cls, lo, hi + 1) };
      }),
    );
    const { samples } = this;
    for (let i = 0; i < samples.weft.length; i++) {
      const w = samples.weft[i];
      if (!dirty[w][this.rangeOf[i]]) continue;
      const r = this.local[w][this.rangeOf[i]];
      hermitePoint(r.points, r.tangents, samples.key[i] - r.lo, samples.u[i], pos, 3 * i);
    }
  }
}

/** Move a key by a push in mm (push[o…o + 2]), within its bounds (MAX_SHIFT…): a float point only further off the cloth. Returns how far it moved, in threads. */
function moveKey(key: KeyPoint, home: { x: number; y: number; z: number }, push: Float64Array, o: number, scale: number, dims: WovenDims, cls: number): number {
  const clamp = (v: number, lo: number, hi: number): number => Math.min(hi, Math.max(lo, v));
  const [x, y, z] = [key.x, key.y, key.z];
  key.x = clamp(key.x + (scale * push[o]) / dims.sx, home.x - MAX_SHIFT_X, home.x + MAX_SHIFT_X);
  key.y = clamp(key.y + (scale * push[o + 1]) / dims.sy, home.y - MAX_SHIFT, home.y + MAX_SHIFT);
  if (key.back) {
    const side = Math.sign(key.z);
    const depth = Math.abs(key.z) + (side * scale * push[o + 2]) / dims.zBackStep;
    key.z = side * clamp(depth, Math.abs(home.z), Math.abs(home.z) + MAX_DEPTH);
  } else {
    const h = crimp(dims.rWarp, dims.classRadius[cls]).hWeft;
    key.z = clamp(key.z + (scale * push[o + 2]) / h, home.z - MAX_SHIFT_Z, home.z + MAX_SHIFT_Z);
  }
  return Math.max(Math.abs(key.x - x), Math.abs(key.y - y), Math.abs(key.z - z));
}

/**
 * Pairs (active moving sample i, sample j of `other`) within `reach`, but for a weft's own
 * samples near it along it; `other` being the moving samples themselves (`same`), a pair of two
 * active samples is listed once. `stamp`: one slot per hash table slot (overwritten).
 */
function activePairs(samples: MovingSamples, pos: Float64Array, other: Pick<FixedSamples, 'pos' | 'weft' | 'along'>, hash: SpatialHash, reach: number, radius: readonly number[], active: Uint8Array, same: boolean, stamp: Int32Array): Uint32Array {
  const out = new PairList(1 << 15);
  const keys = new Int32Array(27);
  // a slot two of the 27 cells share is visited once: stamped with the sample that last visited it
  stamp.fill(-1);
  for (let i = 0; i < samples.weft.length; i++) {
    if (!active[i]) continue;
    const w = samples.weft[i];
    hash.nearCells(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], reach, keys);
    for (let c = 0; c < 27; c++) {
      const slot = keys[c];
      if (stamp[slot] === i) continue;
      stamp[slot] = i;
      for (let e = hash.start[slot]; e < hash.start[slot + 1]; e++) {
        const j = hash.entries[e];
        if (same && active[j] && j <= i) continue;
        if (other.weft[j] === w && Math.abs(other.along[j] - samples.along[i]) <= ALONG * 2 * radius[w]) continue;
        if (!within(pos, i, other.pos, j, reach)) continue;
        out.push(i, j);
      }
    }
  }
  return out.view();
}

function within(a: Float64Array, i: number, b: Float64Array, j: number, reach: number): boolean {
  const dx = a[3 * i] - b[3 * j];
  const dy = a[3 * i + 1] - b[3 * j + 1];
  const dz = a[3 * i + 2] - b[3 * j + 2];
  return dx * dx + dy * dy + dz * dz < reach * reach;
}

/** A sample's move shared between its segment's ends that may move, by their weights (the least-squares split, bounded). */
function spread(samples: MovingSamples, i: number, offsets: Int32Array, movable: boolean[][], dx: number, dy: number, dz: number, push: Float64Array, hits: Float64Array): void {
  const w = samples.weft[i];
  const a = samples.key[i];
  const u = samples.u[i];
  const wa = movable[w][a] ? 1 - u : 0;
  const wb = movable[w][a + 1] ? u : 0;
  if (wa === 0 && wb === 0) return;
  // (near a crossing, which stands still, the key moves at most twice the sample's move)
  const total = Math.max(wa * wa + wb * wb, 0.25);
  if (wa !== 0) addPush(offsets[w] + a, wa / total, dx, dy, dz, push, hits);
  if (wb !== 0) addPush(offsets[w] + a + 1, wb / total, dx, dy, dz, push, hits);
}

function addPush(p: number, f: number, dx: number, dy: number, dz: number, push: Float64Array, hits: Float64Array): void {
  push[3 * p] += f * dx;
  push[3 * p + 1] += f * dy;
  push[3 * p + 2] += f * dz;
  hits[p] += 1;
}

/** The merged key ranges [lo, hi] (inclusive) covering weft w's sampled segments. */
function keyRanges(samples: MovingSamples, w: number): Array<[number, number]> {
  const out: Array<[number, number]> = [];
  for (let i = 0; i < samples.weft.length; i++) {
    if (samples.weft[i] !== w) continue;
    const [a, b] = [samples.key[i], samples.key[i] + 1];
    const last = out[out.length - 1];
    if (last && a <= last[1]) last[1] = Math.max(last[1], b);
    else out.push([a, b]);
  }
  return out;
}
