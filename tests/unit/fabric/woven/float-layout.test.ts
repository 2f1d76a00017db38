/**
 * How a pattern's floats lie behind the cloth before the contact relaxation (src/fabric/woven/
 * float-levels.ts, float-ends.ts): a float over a few cells inside a long float's span lies
 * nearer the cloth than the long one; neighbouring rows' floats of one weft do not stack a level
 * a row; a float's keys between its ends stay on the straight run from end to end, its ends
 * FLOAT_OFFSET off their picks; and a float end leaves a gap where another weft turns back for
 * the other side of its pick when that side is free, unless its run would then pass over another
 * weft's turn or float end.
 */
import { describe, expect, it } from 'vitest';
import { parseSpec } from '../../../../src/fabric/spec';
import type { WovenSpec } from '../../../../src/fabric/spec-types';
import { dodgeTurns } from '../../../../src/fabric/woven/float-ends';
import { assignFloatLevels, polylineDistance } from '../../../../src/fabric/woven/float-levels';
import { segmentFillingDocument } from '../../../../src/fabric/woven/presets';
import { FLOAT_OFFSET, weftTrajectories, type KeyPoint, type WeftTrajectory } from '../../../../src/fabric/woven/segment-filling';
import { wovenCells } from '../../../../src/fabric/woven/woven-cells';
import { wovenDims } from '../../../../src/fabric/woven/woven-geometry';
import { REGISTERED_APPEARANCES } from '../../../../src/image/appearance-registry';
import { patternDoc } from './woven-docs';

/** The layout before relaxation: trajectories, float ends dodged (optionally), levels. */
function laidOut(doc: Record<string, unknown>, dodge = true): { spec: WovenSpec; trajectories: WeftTrajectory[] } {
  const spec = parseSpec(doc, REGISTERED_APPEARANCES) as WovenSpec;
  const cells = wovenCells(spec);
  const dims = wovenDims(spec, cells.classYarn);
  const trajectories = weftTrajectories(cells, dims);
  if (dodge) dodgeTurns(trajectories);
  assignFloatLevels(trajectories, dims);
  return { spec, trajectories };
}

/** Every float of a weft: its keys off the cloth between two crossings, with those crossings. */
function floatsOf(t: WeftTrajectory): Array<{ P: KeyPoint; keys: KeyPoint[]; Q: KeyPoint }> {
  const out: Array<{ P: KeyPoint; keys: KeyPoint[]; Q: KeyPoint }> = [];
  for (let a = 1; a < t.keys.length; a++) {
    if (!t.keys[a].back || t.keys[a - 1].kind !== 'crossing') continue;
    let b = a;
    while (b + 1 < t.keys.length && t.keys[b + 1].back) b++;
    if (b + 1 < t.keys.length) out.push({ P: t.keys[a - 1], keys: t.keys.slice(a, b + 1), Q: t.keys[b + 1] });
    a = b;
  }
  return out;
}

const levelOf = (keys: KeyPoint[]): number => (keys.length > 2 ? -keys[1].z - 1 : 0);

describe('float levels', () => {
  it('a float over a few cells inside a long float\'s span lies nearer the cloth than the long one', () => {
    // in every row: a, then b floating over c's four cells, then a again: a floats over all of b and c
    const row = 'aa' + 'bbbbbb' + 'cccc' + 'bbbbbb' + 'aa';
    const { spec, trajectories } = laidOut(patternDoc([row, row, row]));
    const classes = Object.keys(spec.regions!.key);
    const of = (s: string): WeftTrajectory => trajectories[classes.indexOf(s)];
    const long = floatsOf(of('a')).filter((f) => f.P.y === f.Q.y);
    const short = floatsOf(of('b')).filter((f) => f.P.y === f.Q.y);
    expect(long.length).toBeGreaterThan(0);
    expect(short.length).toBeGreaterThan(0);
    for (const l of long) for (const s of short.filter((f) => f.P.y === l.P.y)) expect(levelOf(l.keys)).toBeGreaterThan(levelOf(s.keys));
  });

  it('neighbouring rows of one weft floating across the same region do not stack a level a row (Fig. 10 preset, 100 × 100)', () => {
    const { trajectories } = laidOut(segmentFillingDocument(100));
    const deepest = Math.max(...trajectories.flatMap((t) => t.keys.filter((k) => k.back).map((k) => Math.abs(k.z))));
    // three wefts, the band floating behind the ground floating behind the disc: a few levels, not a hundred
    expect(deepest).toBeLessThanOrEqual(6);
  });

  it('the distance between two polylines in the plane', () => {
    const xy = (...v: number[]): Float64Array => Float64Array.from(v);
    expect(polylineDistance(xy(0, 0, 2, 2), xy(0, 2, 2, 0))).toBe(0);
    expect(polylineDistance(xy(0, 0, 4, 0), xy(1, 1, 3, 1))).toBeCloseTo(1, 12);
    expect(polylineDistance(xy(0, 0, 1, 0, 1, 3), xy(3, 2))).toBeCloseTo(2, 12);
  });
});

describe('float ends', () => {
  // seeded patterns of overlapping rectangles, plain and twill regions
  const patterns: string[][] = [];
  let seed = 31;
  const rnd = (): number => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
  for (let n = 0; n < 20; n++) {
    const [W, H] = [8 + Math.floor(rnd() * 12), 6 + Math.floor(rnd() * 10)];
    const g = Array.from({ length: H }, () => Array<string>(W).fill('a'));
    for (let r = 0; r < 4; r++) {
      const [x0, y0, w, h] = [Math.floor(rnd() * W), Math.floor(rnd() * H), 1 + Math.floor((rnd() * W) / 2), 1 + Math.floor((rnd() * H) / 2)];
      const c = 'bcd'[Math.floor(rnd() * 3)];
      for (let y = y0; y < Math.min(H, y0 + h); y++) for (let x = x0; x < Math.min(W, x0 + w); x++) g[y][x] = c;
    }
    patterns.push(g.map((r) => r.join('')));
  }

  it.each(patterns.map((p, i) => [i, p]))('pattern %i: each float runs straight between its ends, each end FLOAT_OFFSET off its crossing\'s pick', (_i, rows) => {
    const { trajectories } = laidOut(patternDoc(rows as string[], { b: 'twill 2/1' }));
    for (const t of trajectories) {
      for (const { P, keys, Q } of floatsOf(t)) {
        if (keys[0].z > 0) continue; // a carry in front of the cloth
        const [first, last] = [keys[0], keys[keys.length - 1]];
        expect(Math.abs(Math.abs(first.y - P.y) - FLOAT_OFFSET)).toBeLessThan(1e-9);
        expect(Math.abs(Math.abs(last.y - Q.y) - FLOAT_OFFSET)).toBeLessThan(1e-9);
        for (const k of keys.slice(1, -1)) {
          // on the segment first → last in the plane (cross product zero, between the ends)
          const cross = (last.x - first.x) * (k.y - first.y) - (last.y - first.y) * (k.x - first.x);
          expect(Math.abs(cross), `(${k.x}, ${k.y}) off the run (${first.x}, ${first.y}) → (${last.x}, ${last.y})`).toBeLessThan(1e-9);
        }
      }
    }
  });

  it.each(patterns.map((p, i) => [i, p]))('pattern %i: a float end shares no gap between picks with another weft\'s turn where the other side of its pick is free', (_i, rows) => {
    const { trajectories } = laidOut(patternDoc(rows as string[], { b: 'twill 2/1' }));
    const turns = trajectories.flatMap((t, w) => t.keys.filter((k) => k.kind === 'return' || k.kind === 'step').map((k) => ({ w, x: k.x, gap: Math.floor(k.y) })));
    // what else passes a gap: other wefts' float ends (the other side is free when neither is there)
    const ends = trajectories.flatMap((t, w) => floatsOf(t).flatMap(({ P, keys, Q }) => [{ w, x: (keys[0].x + P.x) / 2, gap: Math.floor(keys[0].y) }, { w, x: (keys[keys.length - 1].x + Q.x) / 2, gap: Math.floor(keys[keys.length - 1].y) }]));
    const turnIn = (w: number, x: number, gap: number): boolean => turns.some((o) => o.w !== w && o.gap === gap && Math.abs(o.x - x) < 0.6);
    const free = (w: number, x: number, gap: number): boolean => !turnIn(w, x, gap) && !ends.some((o) => o.w !== w && o.gap === gap && Math.abs(o.x - x) < 0.6);
    // …unless its run, straight from the other side to its far end, would then pass over another
    // weft's turn or float end (within 0.3 picks, 0.6 ends or more from its own ends) that it did not pass before
    const marks: Array<{ w: number; x: number; y: number }> = [];
    trajectories.forEach((t, w) => {
      for (const k of t.keys) if (k.kind === 'return' || k.kind === 'step') marks.push({ w, x: k.x, y: k.y });
      for (const { P, keys, Q } of floatsOf(t)) {
        for (const [end, crossing] of [[keys[0], P], [keys[keys.length - 1], Q]] as const) if (end.z <= 0) marks.push({ w, x: (end.x + crossing.x) / 2, y: end.y });
      }
    });
    const passesOver = (w: number, end: KeyPoint, far: KeyPoint, y: number): boolean =>
      marks.some((o) => {
        if (o.w === w || o.x < Math.min(end.x, far.x) + 0.6 || o.x > Math.max(end.x, far.x) - 0.6) return false;
        const at = (y0: number): number => y0 + ((o.x - end.x) / (far.x - end.x)) * (far.y - y0);
        return Math.abs(at(y) - o.y) < 0.3 && Math.abs(at(end.y) - o.y) >= 0.3;
      });
    trajectories.forEach((t, w) => {
      for (const { P, keys, Q } of floatsOf(t)) {
        for (const [end, crossing] of [[keys[0], P], [keys[keys.length - 1], Q]] as const) {
          const far = keys[0] === end ? keys[keys.length - 1] : keys[0];
          if (end.z > 0 || end.x === far.x) continue;
          const x = (end.x + crossing.x) / 2;
          const here = Math.floor(end.y);
          const there = Math.floor(2 * crossing.y - end.y);
          if (!(turnIn(w, x, here) && free(w, x, there))) continue;
          expect(passesOver(w, end, far, 2 * crossing.y - end.y), `float end (${end.x}, ${end.y}) of weft ${w} beside a turn`).toBe(true);
        }
      }
    });
  });

  it('without the dodge, such a float end does meet a turn (the check above can fail)', () => {
    const met = patterns.some((rows) => {
      const { trajectories } = laidOut(patternDoc(rows, { b: 'twill 2/1' }), false);
      const turns = trajectories.flatMap((t, w) => t.keys.filter((k) => k.kind === 'return' || k.kind === 'step').map((k) => ({ w, x: k.x, gap: Math.floor(k.y) })));
      return trajectories.some((t, w) => floatsOf(t).some(({ P, keys }) => keys[0].z < 0 && turns.some((o) => o.w !== w && o.gap === Math.floor(keys[0].y) && Math.abs(o.x - (keys[0].x + P.x) / 2) < 0.6)));
    });
    expect(met).toBe(true);
  });
});
