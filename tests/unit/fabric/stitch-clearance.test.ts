import { describe, expect, it } from 'vitest';
import { CHART_PRESETS, CHART_PRESET_NAMES, type ChartPreset } from '../../../src/fabric/weft-knit/chart/chart-presets';
import { clampedUniformKnots, evaluateNurbsDerivative, type NurbsCurve } from '../../../src/loops/nurbs';
import { defaultWeftLoop } from '../../../src/fabric/weft-knit/weft-loop';
import { STITCH_LOOP_DEFAULTS } from '../../../src/fabric/weft-knit/stitch-loops';
import { STITCH, cableOrderErrors, clearance, cableEvery, crossFrame, crossLattice, crossings, fabric, floatErrors, interlaceErrors, loopSamples, narrowestCrossingV, widestSinkerStep, type Fabric } from './stitch-geometry';

/**
 * Yarn–yarn clearance and interlacing of every stitch chart preset (issue 4, scope 2): no
 * interpenetration beyond 10% of the core diameter (centerlines ≥ 0.9·(r₁ + r₂) apart) between
 * courses and where a course passes itself, C¹ joins, and the z order that makes a knit a knit, a
 * purl a purl (drawn through from the back) and a cable a cable (front group in front).
 */

function loopCurve(points: Float64Array, first: number): NurbsCurve {
  return { degree: 3, knots: clampedUniformKnots(9, 3), points: points.subarray(3 * first, 3 * first + 27), weights: null };
}

const presetRows = (name: ChartPreset): readonly string[] => CHART_PRESETS[name];

/** Charts beyond the presets: tuck and miss (plain and in rib). */
const TUCK_MISS: Record<string, readonly string[]> = {
  tuck: ['kkkk', 'ktkk'],
  miss: ['kkkk', 'kskk'],
  'tuck in rib': ['kpkp', 'ktkp'],
  'miss in rib': ['kpkp', 'kskp'],
};

describe('stitch presets: no yarn–yarn interpenetration beyond 10% of the core diameter', () => {
  for (const D of [1, 0.4]) {
    for (const name of CHART_PRESET_NAMES) {
      it(`${name} (D = ${D} mm): centerlines ≥ 0.9·D apart, between courses and along a course`, () => {
        const f = fabric(presetRows(name), defaultWeftLoop(D));
        const { min, where } = clearance(f, 2.2 * D, 1.5 * D);
        expect(min, `${name}: closest at ${where}`).toBeGreaterThanOrEqual(0.9 * D);
      });
    }
  }

  for (const [name, rows] of Object.entries(TUCK_MISS)) {
    it(`${name}: centerlines ≥ 0.9·D apart`, () => {
      const f = fabric(rows, defaultWeftLoop(1));
      const { min, where } = clearance(f, 2.2, 1.5);
      expect(min, `${name}: closest at ${where}`).toBeGreaterThanOrEqual(0.9);
    });
  }

  // A lone n/n cross between purl borders every 8 rows (cable-6's frame), right and left, for
  // every cross size the chart accepts. The corrections of the 1/1 to 6/6 crosses were relaxed on
  // these frames (and on honeycomb and cable-6) by scripts/relax-cable-offsets.ts, the 2/2 to 6/6
  // ones under warps of their own (scripts/search-cable-warp.ts).
  const lone = (sizes: number[]): (readonly [string, string[]])[] =>
    sizes.flatMap((n) => (['R', 'L'] as const).map((x) => [`a lone ${n}/${n} ${x === 'R' ? 'right' : 'left'} cross`, crossFrame(n, x)] as const));
  const clears = (rows: readonly string[], name: string): void => {
    const { min, where } = clearance(fabric(rows, defaultWeftLoop(1)), 2.2, 1.5);
    expect(min, `${name}: closest at ${where}`).toBeGreaterThanOrEqual(0.9);
  };
  const interlaces = (rows: readonly string[]): void => {
    const f = fabric(rows, defaultWeftLoop(1));
    expect(interlaceErrors(f)).toEqual([]);
    const order = cableOrderErrors(f);
    expect(order.errors).toEqual([]);
    expect(order.crossings).toBeGreaterThan(0);
  };
  const SIZES = [1, 2, 3, 4, 5, 6];
  it.each(lone(SIZES))('%s: centerlines ≥ 0.9·D apart', (name, rows) => clears(rows, name));
  // (1/1: the sinker between the cross course's two crossing loops was moved by hand to the front
  // loop's neck and behind the right leg of the loop the back one is drawn through, and held there
  // while the rest relaxed; before, it stopped short of that leg and 4 loops were drawn through
  // the wrong way.)
  it.each(lone(SIZES))('%s: every loop drawn through the right way, the front group in front', (_, rows) => interlaces(rows));

  // One cable crossed again and again, `every` rows apart (a rope; cable-6's frame has 8): from 7
  // rows apart the stacks of two crosses (3 courses each way) do not meet and each is its lone
  // self; closer, a loop lies in both and belongs to the later cross, but a crossing or crossed
  // loop keeps its own (knit-topology.ts). The 1/1 and 2/2 tables were relaxed on ropes too, and
  // 3/3 to 6/6 have rope tables of their own for stacks that meet (scripts/relax-cable-offsets.ts
  // ROPES=…, ROPE_TABLE=1), so the tuning holds from these intervals on:
  const TUNED_FROM = [0, 2, 3, 4, 5, 5, 5];
  const EVERY = [2, 3, 4, 5, 6, 7, 8];
  const cable = (n: number, every: number, cross: 'R' | 'L' = 'R'): readonly [string, string[]] =>
    [`a ${n}/${n} cable crossed ${cross === 'R' ? 'right' : 'left'} every ${every} rows`, cableEvery(n, every).map((r) => r.replaceAll('R', cross))] as const;
  const ropes = (tuned: boolean, cross: 'R' | 'L' = 'R'): (readonly [string, string[]])[] =>
    SIZES.flatMap((n) => EVERY.filter((every) => (every >= TUNED_FROM[n]) === tuned).map((every) => cable(n, every, cross)));
  const tunedRopes = [...ropes(true), ...ropes(true, 'L')];
  it.each(tunedRopes)('%s: centerlines ≥ 0.9·D apart', (name, rows) => clears(rows, name));
  it.each(tunedRopes)('%s: every loop drawn through the right way, the front group in front', (_, rows) => interlaces(rows));
  // KNOWN DEFECTS, issue 12 item 2, kept measuring (`it.fails` turns red the day one clears):
  // closer than that the loops of two stacks crowd and loops are drawn through the wrong way
  // (measured: 2/2 every 2 rows 0.01·D; 3/3 every 2–3 rows, 4/4 to 6/6 every 2–4 rows 0.00–0.08·D).
  // The common ropes cross n/n every 2n rows or so.
  it.fails.each(ropes(false))('%s: centerlines ≥ 0.9·D apart', (name, rows) => clears(rows, name));
  it.fails.each(ropes(false))('%s: every loop drawn through the right way, the front group in front', (_, rows) => interlaces(rows));

  // Crosses side by side (lattices: a left and a right cross that touch, crossed again half a
  // repeat over; honeycomb is 2/2's, every 4 rows): the outer loops of two crosses are mirror
  // images across the wale line between them, so a loop reaching past it meets its mirror
  // there, whatever its depth (the lone tables reach past: 0.00–0.02·D). The loops of a cross
  // with a cross beside it take a lattice table (KnitTopology.crossLattice), relaxed with each
  // cross held within its wales (scripts/relax-cable-offsets.ts LATTICE_TABLE=1), tuned from:
  const LATTICE_FROM = [0, 3, 3, 4, 6, 8, 8];
  const lattice = (n: number, every: number): readonly [string, string[]] => [`a ${n}/${n} lattice crossed every ${every} rows`, crossLattice(n, every)] as const;
  const tunedLattices = SIZES.flatMap((n) => [LATTICE_FROM[n], LATTICE_FROM[n] + 4].map((every) => lattice(n, every)));
  tunedLattices.push(lattice(1, 2)); // 1/1 every 2 rows too (a closer 1/1 lattice, crossed on every right-side row)
  it.each(tunedLattices)('%s: centerlines ≥ 0.9·D apart', (name, rows) => clears(rows, name));
  it.each(tunedLattices)('%s: every loop drawn through the right way, the front group in front', (_, rows) => interlaces(rows));
  // KNOWN DEFECTS, issue 12 item 2 (`it.fails` until one clears): closer, the stacks crowd as a
  // rope's do (measured: 2/2 every 2 rows 0.07·D with loops drawn through the wrong way, 5/5
  // every 6 rows 0.57·D).
  const untunedLattices = [lattice(2, 2), lattice(5, 6), lattice(6, 6)];
  it.fails.each(untunedLattices)('%s: centerlines ≥ 0.9·D apart', (name, rows) => clears(rows, name));

  // The look of a cross at fabric scale, measured: the course through the cross may stretch past
  // the cable's edge by at most a stitch (a sinker step of 2 wales: a hole one stitch wide, as
  // beside the crosses of the real swatch in ../shared/references/), and a crossing loop keeps
  // its V (legs opening at least 22°, half the jersey loop's 44°) instead of shearing into two
  // strands side by side.
  const holes = (rows: readonly string[]): void => {
    const { step, where } = widestSinkerStep(fabric(rows, defaultWeftLoop(1)), defaultWeftLoop(1).width);
    expect(step, `widest step at ${where}`).toBeLessThanOrEqual(2);
  };
  const keepsV = (rows: readonly string[]): void => {
    const { degrees, where } = narrowestCrossingV(fabric(rows, defaultWeftLoop(1)));
    expect(degrees, `narrowest V at ${where}`).toBeGreaterThanOrEqual(22);
  };
  const honeycomb = ['honeycomb', CHART_PRESETS.honeycomb] as const;
  const cable6 = ['cable-6', CHART_PRESETS['cable-6']] as const;
  const tuned = [...lone(SIZES), honeycomb, cable6, ...tunedRopes, ...tunedLattices];
  it.each(tuned)('%s: no hole beside the cross wider than a stitch', (_, rows) => holes(rows));
  it.each(tuned)('%s: the crossing loops keep their V', (_, rows) => keepsV(rows));
  it('jersey has no hole, and the measures see a sheared cross', () => {
    const f = fabric(['k'], defaultWeftLoop(1));
    expect(widestSinkerStep(f, 4).step).toBeCloseTo(1, 6);
    expect(widestSinkerStep(f, 1.9).step).toBeGreaterThan(2);
    // 6/6 without its warp and table (the shared warp shears a long cross): flat strands, a hole, loops crowding and drawn through the wrong way
    const cable = STITCH_LOOP_DEFAULTS.cable;
    const [warp, table] = [cable.sizes[6], cable.offsets[6]];
    (cable.sizes as unknown[])[6] = undefined;
    (cable.offsets as unknown[])[6] = undefined;
    try {
      const sheared = fabric(crossFrame(6), defaultWeftLoop(1));
      expect(narrowestCrossingV(sheared).degrees).toBeLessThan(22);
      expect(widestSinkerStep(sheared, 4).step).toBeGreaterThan(2);
      expect(clearance(sheared, 2.2, 1.5).min).toBeLessThan(0.9);
      expect(interlaceErrors(sheared).length).toBeGreaterThan(0);
    } finally {
      (cable.sizes as unknown[])[6] = warp;
      (cable.offsets as unknown[])[6] = table;
    }
  });

  // Charts whose wales turn from knit to purl inside ribbed courses (the rib-under-purl and
  // rib-over-purl shapes, searched on these: scripts/search-stitch-shapes.ts): double moss, a basketweave, double seed, and a
  // 2 × 3 checkerboard; and seed's shape (the other kind above and below) in wider blocks.
  it.each([
    ['double moss', ['kkpp', 'kkpp', 'ppkk', 'ppkk']],
    ['basketweave 4 × 2', ['kkkkpppp', 'kkkkpppp', 'ppppkkkk', 'ppppkkkk']],
    ['double seed', ['kp', 'kp', 'pk', 'pk']],
    ['checkerboard 2 × 3', ['kkpp', 'kkpp', 'kkpp', 'ppkk', 'ppkk', 'ppkk']],
    ['seed in 2-stitch blocks', ['kkpp', 'ppkk']],
    ['seed in 3-stitch blocks', ['kkkppp', 'pppkkk']],
  ])('%s: centerlines ≥ 0.9·D apart, every loop drawn through the right way', (name, rows) => {
    const f = fabric(rows, defaultWeftLoop(1));
    const { min, where } = clearance(f, 2.2, 1.5);
    expect(min, `${name}: closest at ${where}`).toBeGreaterThanOrEqual(0.9);
    expect(interlaceErrors(f)).toEqual([]);
  });

  it('the check can fail: shallow loops collide', () => {
    const f = fabric(presetRows('rib-1x1'), { ...defaultWeftLoop(1), depth: 0.3 });
    expect(clearance(f, 2.2, 1.5).min).toBeLessThan(0.9);
  });
});

describe('stitch presets: joins and interlacing', () => {
  it('every loop join of every preset is C¹ (equal first derivatives of the two 9-point NURBS)', () => {
    const end = new Float64Array(3);
    const start = new Float64Array(3);
    for (const name of CHART_PRESET_NAMES) {
      const f = fabric(presetRows(name), defaultWeftLoop(1));
      let joins = 0;
      for (let c = 0; c < f.courses; c++) {
        for (let k = 0; k + 1 < f.wales; k++) {
          const first = c * f.pointsPerCourse + 8 * k;
          evaluateNurbsDerivative(loopCurve(f.points, first), 1, end);
          evaluateNurbsDerivative(loopCurve(f.points, first + 8), 0, start);
          const scale = Math.hypot(end[0], end[1], end[2]);
          expect(scale, `${name} course ${c} join ${k}`).toBeGreaterThan(1e-6);
          for (let i = 0; i < 3; i++) expect(Math.abs(end[i] - start[i]), `${name} course ${c} join ${k}`).toBeLessThan(1e-9 * Math.max(1, scale));
          joins++;
        }
      }
      expect(joins).toBe(f.courses * (f.wales - 1));
    }
  });

  it('every knit loop is drawn through from the back and every purl loop from the front, in every preset', () => {
    for (const name of CHART_PRESET_NAMES) {
      const f = fabric(presetRows(name), defaultWeftLoop(1));
      expect(interlaceErrors(f), name).toEqual([]);
    }
  });

  it('a purl loop’s legs pass BEHIND the head they are drawn through, a knit loop’s in front (rib, garter, seed)', () => {
    for (const name of ['rib-1x1', 'garter', 'seed'] as const) {
      const f = fabric(presetRows(name), defaultWeftLoop(1));
      const { topo, wales } = f;
      let purl = 0;
      let knit = 0;
      for (let b = 0; b < topo.stitch.length; b++) {
        const x = topo.drawnBy[b];
        if (x < 0) continue;
        // X's legs (the middle of the loop, away from its sinkers) against B's head.
        const legs = crossings(loopSamples(f, Math.floor(x / wales), x % wales, 0.12, 0.88), loopSamples(f, Math.floor(b / wales), b % wales, 0.3, 0.7));
        expect(legs.length, `${name}: legs of ${x} over the head of ${b}`).toBe(2);
        for (const q of legs) {
          if (topo.stitch[x] === STITCH.purl) {
            expect(q.za, `${name}: purl leg behind the head`).toBeLessThan(q.zb - 0.5);
            purl++;
          } else {
            expect(q.za, `${name}: knit leg in front of the head`).toBeGreaterThan(q.zb + 0.5);
            knit++;
          }
        }
      }
      expect(purl).toBeGreaterThan(0);
      expect(knit).toBeGreaterThan(0);
    }
  });

  it('rib: the knit wales stand in front of the purl wales; garter and seed alternate', () => {
    const meanZ = (f: Fabric, pick: (stitch: number, c: number, k: number) => boolean): number => {
      let sum = 0;
      let count = 0;
      for (let c = 0; c < f.courses; c++)
        for (let k = 0; k < f.wales; k++) {
          if (!pick(f.topo.stitch[c * f.wales + k], c, k)) continue;
          const s = loopSamples(f, c, k, 0.2, 0.8);
          for (let i = 2; i < s.length; i += 3) sum += s[i];
          count += s.length / 3;
        }
      return sum / count;
    };
    const rib = fabric(presetRows('rib-2x2'), defaultWeftLoop(1));
    expect(meanZ(rib, (s) => s === STITCH.knit) - meanZ(rib, (s) => s === STITCH.purl)).toBeGreaterThan(1);
    // Garter: courses alternate knit and purl; seed: a checkerboard.
    const garter = fabric(presetRows('garter'), defaultWeftLoop(1));
    expect(Array.from({ length: 4 }, (_, c) => garter.topo.stitch[c * garter.wales])).toEqual([0, 1, 0, 1]);
    const seed = fabric(presetRows('seed'), defaultWeftLoop(1));
    expect([0, 1, seed.wales, seed.wales + 1].map((i) => seed.topo.stitch[i])).toEqual([0, 1, 1, 0]);
  });

  it('cables: the crossing loops travel sideways and the front group passes in front of the back group', () => {
    for (const name of ['cable-6', 'honeycomb'] as const) {
      const f = fabric(presetRows(name), defaultWeftLoop(1), 8, 16);
      const order = cableOrderErrors(f);
      expect(order.crossings, name).toBeGreaterThan(10);
      expect(order.errors, name).toEqual([]);
      // The crossed loops' heads sit over the needles of the loops that draw through them.
      const { topo, wales } = f;
      let crossed = 0;
      for (let b = 0; b < topo.stitch.length; b++) {
        const x = topo.drawnBy[b];
        if (x < 0 || x % wales === b % wales) continue;
        const head = loopSamples(f, Math.floor(b / wales), b % wales, 0.5, 0.5);
        const travel = head[0] - ((b % wales) + 0.5) * 4;
        const wanted = ((x % wales) - (b % wales)) * 4;
        expect(Math.abs(travel - wanted), `${name}: head of ${b}`).toBeLessThan(Math.abs(wanted) * 0.6);
        expect(Math.sign(travel)).toBe(Math.sign(wanted));
        crossed++;
      }
      expect(crossed).toBeGreaterThan(0);
    }
  });

  it('the checks can fail: a fabric seen from the back (z mirrored) reads knit as purl and flips the cable', () => {
    for (const name of ['rib-1x1', 'cable-6'] as const) {
      const f = fabric(presetRows(name), defaultWeftLoop(1), 8, 16);
      for (let i = 2; i < f.positions.length; i += 3) f.positions[i] = -f.positions[i];
      expect(interlaceErrors(f).length, name).toBeGreaterThan(0);
      if (name === 'cable-6') expect(cableOrderErrors(f).errors.length).toBeGreaterThan(0);
    }
  });
});

describe('tuck and miss', () => {
  for (const [name, rows] of Object.entries(TUCK_MISS)) {
    it(`${name}: tucks are caught with the held loop, floats run behind it`, () => {
      const f = fabric(rows, defaultWeftLoop(1));
      expect(interlaceErrors(f), name).toEqual([]);
      const floats = floatErrors(f);
      expect(floats.errors, name).toEqual([]);
      if (name.startsWith('miss')) expect(floats.floats).toBeGreaterThan(0);
    });
  }
});
