import { hermiteSampleCount, sampleHermite } from '../../loops/hermite';
import { takeFloat64 } from '../../yarn/typed-array-pool';
import type { AppearanceInfo, FamilyGeometry, Patch, Strand } from '../family';
import { axisBands, type AxisSplit } from '../period/tile-plan';
import type { WovenSpec, YarnSpec } from '../spec-types';
import { baseRepeatLength } from '../sweep-strands';
import { weftTrajectories, type KeyPoint, type WeftTrajectory } from './segment-filling';
import type { WovenCells } from './woven-cells';
import { singleKeyStub, warpKeyArrays, weftKeyArrays } from './woven-geometry';
import type { WovenPlan } from './woven-plan';

/** Samples per key-point segment (a crossing to the next): the knits' samples per loop over 6. */
export function samplesPerCrossing(spec: WovenSpec): number {
  return Math.max(2, Math.round(spec.mesh.samplesPerLoop / 6));
}

interface Sampled {
  positions: Float64Array;
  tangents: Float64Array;
  count: number;
  arc: Float64Array;
}

/** One piece of a yarn to draw: samples [first, last] of a sampled line, and how it moves with the tiles. */
interface Piece {
  line: Sampled;
  first: number;
  last: number;
  yarn: number;
  role: 'warp' | 'weft';
  row: number;
  firstSample: number;
  /** the pick or end it belongs to, for its texture repeat (`repeats`). */
  thread: number;
  /** sample where its thread starts (texture u = 0 there). */
  threadStart: number;
  /** which band of ends and of picks it lies in (replicated: the patch it is drawn with). */
  endBand: number;
  pickBand: number;
  /** a weft piece's class and the direction its first crossing is woven in (+1 rightward). */
  cls: number;
  dir: number;
}

/**
 * A woven fabric's strands: every end a warp yarn the length of the cloth, every weft its key
 * points in order (segment-filling paper: Weft = [P1 … N … Q …], Fab = [Wefts, Warps]) — both
 * cubic Hermite splines (loops/hermite.ts) — framed crossing by crossing, so a tile's yarn is
 * framed as in the whole cloth. The dump lists the wefts first, then the warps.
 *
 * Replicated (plan.replicated): the cloth repeats every period of ends and picks, so a proxy —
 * border, one tile and border on each axis (period/tile-plan.ts) — holds every piece. Its wefts are
 * cut where they cross from one band of ends to the next and at every pick; the warps at every
 * band of picks; each piece drawn at its band's repeats, its place in the dump moved with it.
 */
export function wovenStrands(spec: WovenSpec, plan: WovenPlan, appearanceOf: (yarn: YarnSpec) => AppearanceInfo, onProgress?: (fraction: number) => void): FamilyGeometry {
  const S = samplesPerCrossing(spec);
  const { dims } = plan;
  const tiles = plan.replicated ? plan.tiles : null;
  const E = tiles ? tiles.wales.low + tiles.wales.tile + tiles.wales.high : spec.ends;
  const P = tiles ? tiles.courses.low + tiles.courses.tile + tiles.courses.high : spec.picks;
  const cells = tiles ? cropCells(plan.cells, E, P) : plan.cells;
  const trajectories = plan.trajectories ?? (plan.mode === 'cut' ? cutTrajectories(cells) : weftTrajectories(cells, dims));
  const storage: Float64Array[] = [];
  const scratch: Float64Array[] = [];
  const sample = (points: Float64Array, tangents: Float64Array): Sampled => {
    if (points.length === 3) [points, tangents] = singleKeyStub(points, tangents);
    const count = hermiteSampleCount(points.length / 3, S);
    const positions = takeFloat64(3 * count);
    const outTangents = takeFloat64(3 * count);
    sampleHermite(points, tangents, S, positions, outTangents);
    storage.push(positions);
    scratch.push(outTangents);
    return { positions, tangents: outTangents, count, arc: arcLengths(positions, count) };
  };
  const endBand = bandOf(tiles?.wales ?? null, E);
  const pickBand = bandOf(tiles?.courses ?? null, P);
  const pieces: Piece[] = [];
  const wefts = plan.mode === 'cut' ? spec.picks : trajectories.length;
  // the weft pieces: a pick at a time, and where a pick passes from one band of ends to the next
  trajectories.forEach((t, w) => {
    const { points, tangents } = weftKeyArrays(t.keys, dims, t.cls);
    const line = sample(points, tangents);
    const yarn = cells.classYarn[t.cls];
    let start = 0;
    let pick = t.keys[0].y;
    let j = 0; // the pick's rank among this weft's picks
    let pickStart = 0;
    const pickKeys = [0]; // each pick's first key, by rank
    for (let i = 1; i <= t.keys.length; i++) {
      const k = t.keys[i] as KeyPoint | undefined;
      const newPick = k !== undefined && k.kind === 'crossing' && k.y !== pick;
      const newBand = k !== undefined && k.kind === 'crossing' && !newPick && endBand(k.x) !== endBand(t.keys[start].x);
      if (k !== undefined && !newPick && !newBand) continue;
      const first = t.keys[start];
      // the piece ends on the next piece's first key (shared), or on the line's last sample
      const lastSample = k === undefined ? line.count - 1 : S * i;
      const e = first.x;
      // the dump's order: a key's place along the whole cloth's weft (a pattern is built whole: the
      // key's own). An ordinary pick holds a crossing per end, so pick j starts (ends − E)·j keys
      // later in the whole cloth than in a proxy E ends wide.
      const along = first.dir > 0 ? e : spec.ends - 1 - e;
      const firstSample = plan.mode === 'cut' ? S * e : plan.trajectories ? S * start : S * (pickKeys[j] + j * (spec.ends - E) + along);
      pieces.push({
        line, first: S * start, last: lastSample, yarn, role: 'weft', row: plan.mode === 'cut' ? pick : w, firstSample, thread: pick, threadStart: S * pickStart,
        endBand: endBand(e), pickBand: pickBand(pick), cls: t.cls, dir: first.dir,
      });
      if (newPick) {
        j++;
        pick = k!.y;
        pickStart = i;
        pickKeys.push(i);
      }
      start = i;
    }
    if ((w & 63) === 63) onProgress?.((0.15 * (w + 1)) / trajectories.length);
  });
  // the warps: an end at a time, cut at the bands of picks
  for (let e = 0; e < E; e++) {
    const { points, tangents } = warpKeyArrays(cells.interlacement, cells.classOf, cells.ends, e, 0, P, dims);
    const line = sample(points, tangents);
    const yarn = warpYarn(spec, e);
    const cuts = tiles ? [0, tiles.courses.low, tiles.courses.low + tiles.courses.tile, P].filter((c, i, a) => c < P && (i === 0 || c > a[i - 1])) : [0];
    cuts.forEach((from, c) => {
      const last = c + 1 < cuts.length ? S * cuts[c + 1] : line.count - 1;
      pieces.push({ line, first: S * from, last, yarn, role: 'warp', row: wefts + e, firstSample: S * from, thread: e, threadStart: 0, endBand: endBand(e), pickBand: pickBand(from), cls: -1, dir: 0 });
    });
  }
  onProgress?.(0.25);
  const repeats = textureRepeats(spec, plan, pieces, E, appearanceOf, S);
  const strand = (p: Piece): Strand => {
    const yarnSpec = spec.yarns[p.yarn];
    const repeat = repeats.get(`${p.role} ${p.thread}`) ?? baseRepeatLength(yarnSpec, appearanceOf(yarnSpec));
    // texture u from the thread's start where tiles repeat (a whole number of repeats per tile, so
    // u's fraction is the whole cloth's), along the whole weft where the cloth is built whole
    const from = plan.tiles ? p.line.arc[p.first] - p.line.arc[p.threadStart] : p.line.arc[p.first];
    const u = from / repeat;
    return {
      yarn: p.yarn, role: p.role, positions: p.line.positions, tangents: p.line.tangents, offset: p.first, count: p.last - p.first + 1,
      frames: { kind: yarnSpec.model === 'tube' || yarnSpec.model === 'plied' ? 'rmf' : 'fabric', span: S },
      repeatLength: repeat, uStart: plan.tiles ? u - Math.floor(u) : u, row: p.row, firstSample: p.firstSample,
    };
  };
  const patches: Patch[] = [];
  if (!tiles) patches.push({ strands: pieces.map(strand), instances: null });
  else {
    const endSteps = axisBands(tiles.wales);
    const pickSteps = axisBands(tiles.courses);
    const perTile = keysPerTile(trajectories, tiles.courses, spec.ends - E);
    const groups = new Map<string, Piece[]>();
    for (const p of pieces) {
      // a patch per band of ends and picks, and per weft class and direction: its pieces move alike in the dump
      const g = `${p.role} ${p.cls} ${p.dir} ${p.endBand} ${p.pickBand}`;
      let list = groups.get(g);
      if (!list) groups.set(g, (list = []));
      list.push(p);
    }
    for (const list of groups.values()) {
      const p0 = list[0];
      const instances = [];
      for (const dg of endSteps[p0.endBand].steps) {
        for (const dc of pickSteps[p0.pickBand].steps) {
          instances.push({ ...dumpStep(p0, plan, dg, dc, S, perTile, tiles.courses.tile), x: dg * dims.sx, y: dc * dims.sy });
        }
      }
      patches.push({ strands: list.map(strand), instances });
    }
  }
  return { role: 'weft', patches, storage, scratch };
}

/** How a piece's place in the dump moves when it is drawn dg ends and dc picks on. */
function dumpStep(p: Piece, plan: WovenPlan, dg: number, dc: number, S: number, perTile: Map<number, number>, tile: number): { row: number; sample: number } {
  if (p.role === 'warp') return { row: dg, sample: S * dc };
  if (plan.mode === 'cut') return { row: dc, sample: S * dg };
  return { row: 0, sample: S * ((dc / tile) * perTile.get(p.cls)! + p.dir * dg) };
}

/**
 * Keys a tile of picks adds to each class's weft in the whole cloth (the same for every tile: it is
 * a multiple of the period): its picks' crossings, `extra` more per pick than the proxy's, and the
 * returns and carries between them.
 */
function keysPerTile(trajectories: readonly WeftTrajectory[], axis: AxisSplit, extra: number): Map<number, number> {
  const out = new Map<number, number>();
  for (const t of trajectories) {
    const firstCrossingAt = (pick: number): number => t.keys.findIndex((k) => k.kind === 'crossing' && k.y >= pick);
    const a = firstCrossingAt(axis.low);
    const b = firstCrossingAt(axis.low + axis.tile);
    let picks = 0;
    for (let p = axis.low; p < axis.low + axis.tile; p++) if (t.keys.some((k) => k.kind === 'crossing' && k.y === p)) picks++;
    out.set(t.cls, b - a + picks * extra);
  }
  return out;
}

/** The band (0 low, 1 tile, 2 high — as axisBands lists them) of a position on an axis. */
function bandOf(axis: AxisSplit | null, size: number): (x: number) => number {
  if (!axis) return () => 0;
  const bands = axisBands(axis);
  return (x: number) => {
    const i = Math.min(size - 1, Math.max(0, Math.floor(x)));
    return bands.findIndex((b) => i >= b.from && i < b.to);
  };
}

/**
 * Texture repeats per pick and per end where tiles repeat: the yarn's own repeat stretched so that
 * a tile's length of the thread holds a whole number of them (as the warp knit does per course).
 */
function textureRepeats(spec: WovenSpec, plan: WovenPlan, pieces: Piece[], builtEnds: number, appearanceOf: (yarn: YarnSpec) => AppearanceInfo, S: number): Map<string, number> {
  const out = new Map<string, number>();
  const tiles = plan.tiles;
  if (!tiles) return out;
  for (const p of pieces) {
    const id = `${p.role} ${p.thread}`;
    if (out.has(id)) continue;
    const axis = p.role === 'warp' ? tiles.courses : tiles.wales;
    const line = p.line;
    // the thread's samples at the tile's two boundaries
    const at = (g: number): number => {
      if (p.role === 'warp') return S * g;
      const off = (p.threadStart / S) | 0;
      // a weft's pick runs over the ends in its direction from its start
      return S * (off + (p.dir > 0 ? g : builtEnds - 1 - g));
    };
    const a = at(axis.low);
    const b = at(axis.low + axis.tile);
    const tileArc = Math.abs(line.arc[Math.min(b, line.count - 1)] - line.arc[Math.min(a, line.count - 1)]);
    const base = baseRepeatLength(spec.yarns[p.yarn], appearanceOf(spec.yarns[p.yarn]));
    out.set(id, tileArc > 0 ? tileArc / Math.max(1, Math.round(tileArc / base)) : base);
  }
  return out;
}

function warpYarn(spec: WovenSpec, e: number): number {
  const id = spec.warp.yarns[e % spec.warp.yarns.length];
  return spec.yarns.findIndex((y) => y.id === id);
}

/** The cloth's first ends × picks cells (the proxy: the tile is a multiple of the period, so its cells are the cloth's). */
function cropCells(c: WovenCells, ends: number, picks: number): WovenCells {
  const classOf = new Uint8Array(ends * picks);
  const interlacement = new Int8Array(ends * picks);
  for (let p = 0; p < picks; p++) {
    classOf.set(c.classOf.subarray(p * c.ends, p * c.ends + ends), p * ends);
    interlacement.set(c.interlacement.subarray(p * c.ends, p * c.ends + ends), p * ends);
  }
  return { ...c, ends, picks, classOf, interlacement };
}

/** Shuttleless: every pick its own weft from the left selvedge to the right. */
function cutTrajectories(cells: WovenCells): WeftTrajectory[] {
  const out: WeftTrajectory[] = [];
  for (let p = 0; p < cells.picks; p++) {
    const keys: KeyPoint[] = [];
    for (let e = 0; e < cells.ends; e++) keys.push({ kind: 'crossing', x: e, y: p, z: cells.interlacement[p * cells.ends + e], back: false, dir: 1 });
    out.push({ cls: cells.classOf[p * cells.ends], keys });
  }
  return out;
}

function arcLengths(p: Float64Array, count: number): Float64Array {
  const arc = new Float64Array(count);
  for (let i = 1; i < count; i++) arc[i] = arc[i - 1] + Math.hypot(p[3 * i] - p[3 * i - 3], p[3 * i + 1] - p[3 * i - 2], p[3 * i + 2] - p[3 * i - 1]);
  return arc;
}
