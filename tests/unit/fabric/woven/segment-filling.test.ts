/**
 * Segment filling insertion (paper 001, Methods; src/fabric/woven/segment-filling.ts): Eq. 1 picks
 * the next row's start Q from the previous row's last point P, Eq. 2 places the auxiliary point N
 * between them, and each region class is woven by one continuous weft, row by row from the
 * bottom, turning back at a region edge (a return, outside the edge end) or floating across the
 * back to cells further away (Fig. 6b, Fig. 10's back view). The trajectories are checked on
 * hand-made patterns, on the segment filling preset and on random patterns, against the pattern
 * itself (which cell is whose), and in the built fabric's dump (one continuous entry per weft).
 */
import { fc, test } from '@fast-check/vitest';
import { describe, expect, it } from 'vitest';
import { dumpCenterlines } from '../../../../src/fabric/centerline-dump';
import { parseSpec } from '../../../../src/fabric/spec';
import type { WovenSpec } from '../../../../src/fabric/spec-types';
import { segmentFillingDocument } from '../../../../src/fabric/woven/presets';
import { FLOAT_OFFSET, auxiliaryPoint, nextRowStart, rowSegments, type KeyPoint, type WeftTrajectory } from '../../../../src/fabric/woven/segment-filling';
import { MAX_SHIFT } from '../../../../src/fabric/woven/float-relaxation';
import { namedWeave, type Weave } from '../../../../src/fabric/woven/weaves';
import { wovenCells } from '../../../../src/fabric/woven/woven-cells';
import { wovenPlan } from '../../../../src/fabric/woven/woven-plan';
import { samplesPerCrossing } from '../../../../src/fabric/woven/woven-strands';
import { REGISTERED_APPEARANCES, appearanceById } from '../../../../src/image/appearance-registry';
import { buildFabric, releaseFabric } from '../../../../src/image/registered-build';
import { patternDoc } from './woven-docs';

const specOf = (doc: Record<string, unknown>): WovenSpec => parseSpec(doc, REGISTERED_APPEARANCES) as WovenSpec;
const trajectoriesOf = (spec: WovenSpec): WeftTrajectory[] => wovenPlan(spec).trajectories!;
const crossings = (t: WeftTrajectory): KeyPoint[] => t.keys.filter((k) => k.kind === 'crossing');
/** The pattern's symbol at (end, pick): rows are written top row first, pick 0 at the bottom. */
const symbolAt = (rows: string[], e: number, p: number): string => rows[rows.length - 1 - p][e];
const symbolOf = (spec: WovenSpec, t: WeftTrajectory): string => Object.keys(spec.regions!.key)[t.cls];

/** The keys between two consecutive crossings of a weft that lie in different rows (the row change). */
function rowChanges(t: WeftTrajectory): Array<{ P: KeyPoint; Q: KeyPoint; between: KeyPoint[] }> {
  const out: Array<{ P: KeyPoint; Q: KeyPoint; between: KeyPoint[] }> = [];
  let last = -1;
  t.keys.forEach((k, i) => {
    if (k.kind !== 'crossing') return;
    if (last >= 0 && t.keys[last].y !== k.y) out.push({ P: t.keys[last], Q: k, between: t.keys.slice(last + 1, i) });
    last = i;
  });
  return out;
}

describe('Eq. 1: the next row starts at Qm or Qn, whichever end is nearer P', () => {
  // the next row's cells run from Qm = 3 to Qn = 9
  it.each([
    ['P left of Qm', 1, 'Qm'],
    ['P exactly at Qm', 3, 'Qm'],
    ['P between, nearer Qm', 4, 'Qm'],
    ['P between, just nearer Qm', 5.99, 'Qm'],
    ['P exactly midway (a tie goes to Qm)', 6, 'Qm'],
    ['P between, just nearer Qn', 6.01, 'Qn'],
    ['P between, nearer Qn', 8, 'Qn'],
    ['P exactly at Qn', 9, 'Qn'],
    ['P right of Qn', 12, 'Qn'],
  ] as const)('%s (X_P = %d): %s', (_case, xP, start) => {
    expect(nextRowStart(xP, 3, 9)).toBe(start);
  });

  it('a one-cell row (Qm = Qn) starts there whichever side P is on', () => {
    for (const xP of [0, 5, 9]) expect(nextRowStart(xP, 5, 5)).toBe(xP <= 5 ? 'Qm' : 'Qn');
  });
});

describe('Eq. 2: the auxiliary point N between P and Q', () => {
  it('lies midway between P and Q in X and Y', () => {
    const n = auxiliaryPoint({ x: 3, y: 7, z: 1 }, { x: 8, y: 10, z: -1 });
    expect([n.x, n.y]).toEqual([5.5, 8.5]);
  });

  it('Z_P·Z_Q < 0: on the mid-plane, (Z_P + Z_Q)/2 = 0 (the yarn passes the cloth there)', () => {
    expect(auxiliaryPoint({ x: 0, y: 4, z: 1 }, { x: 0, y: 5, z: -1 }).z).toBe(0);
    expect(auxiliaryPoint({ x: 0, y: 4, z: -1 }, { x: 1, y: 5, z: 1 }).z).toBe(0);
  });

  it('Z_P·Z_Q > 0: on the other face, −(Z_P + Z_Q)/2 (round the edge thread, not through it)', () => {
    expect(auxiliaryPoint({ x: 0, y: 4, z: 1 }, { x: 0, y: 5, z: 1 }).z).toBe(-1);
    expect(auxiliaryPoint({ x: 0, y: 4, z: -1 }, { x: 0, y: 5, z: -1 }).z).toBe(1);
  });

  it('reads the paper\'s Z_N = ±(Y_P + Y_Q)/2 as the misprint for Z it documents: picks far up change nothing', () => {
    // read literally, rows 40 and 41 would put N 40.5 in front of or behind the cloth
    for (const [zp, zq, zn] of [[1, -1, 0], [1, 1, -1], [-1, -1, 1]]) {
      const n = auxiliaryPoint({ x: 2, y: 40, z: zp }, { x: 2, y: 41, z: zq });
      expect([n.x, n.y, n.z]).toEqual([2, 40.5, zn]);
    }
  });
});

describe('row segments', () => {
  it('are a class\'s runs of cells in one row, left to right', () => {
    const cells = wovenCells(specOf(patternDoc(['abbaab', 'aaaaaa'])));
    // pick 1 is the top row "abbaab"; class 0 is "a"
    expect(rowSegments(cells, 0, 1)).toEqual([{ pick: 1, from: 0, to: 0 }, { pick: 1, from: 3, to: 4 }]);
    expect(rowSegments(cells, 1, 1)).toEqual([{ pick: 1, from: 1, to: 2 }, { pick: 1, from: 5, to: 5 }]);
    expect(rowSegments(cells, 1, 0)).toEqual([]);
  });
});

describe('returns at a region edge', () => {
  // two regions side by side: a on ends 0–2, b on ends 3–5, six picks
  const rows = Array.from({ length: 6 }, () => 'aaabbb');
  const spec = specOf(patternDoc(rows));
  const dims = wovenPlan(spec).dims;
  const [a, b] = trajectoriesOf(spec);

  it('every row change of a full-height region is one return (kind "return"), between the two rows', () => {
    for (const t of [a, b]) {
      const changes = rowChanges(t);
      expect(changes).toHaveLength(5);
      for (const { P, Q, between } of changes) {
        expect(between.map((k) => k.kind)).toEqual(['return']);
        expect(Q.y).toBe(P.y + 1);
        // Eq. 2's Y midpoint, moved at most MAX_SHIFT along the warp where wefts press (float-relaxation.ts)
        expect(Math.abs(between[0].y - (P.y + 0.5))).toBeLessThanOrEqual(MAX_SHIFT);
        expect(between[0].back).toBe(false);
      }
    }
  });

  it('a return lies outside the edge end it turns round, clear of it, and short of the next region\'s edge end', () => {
    const clear = (dims.rWarp + dims.rWeft) / dims.sx; // centre to centre, in ends
    for (const [t, left, right] of [[a, 0, 2], [b, 3, 5]] as const) {
      for (const { P, Q, between } of rowChanges(t)) {
        const n = between[0];
        // the weft reverses there
        expect(Q.dir).toBe(-P.dir);
        const edge = P.dir > 0 ? right : left;
        expect(P.x).toBe(edge);
        expect(Q.x).toBe(edge);
        const out = (n.x - edge) * P.dir;
        expect(out, `return at (${n.x}, ${n.y}) turns outside end ${edge}`).toBeGreaterThanOrEqual(clear - 1e-12);
        // between a and b the two returns share one gap: each stays on its side of the gap's middle
        if (edge === 2 || edge === 3) expect(out).toBeLessThanOrEqual(0.5);
      }
    }
  });

  it('Eq. 2 decides the side: on the mid-plane where P and Q are on opposite faces, on the other face otherwise', () => {
    for (const t of [a, b]) {
      for (const { P, Q, between } of rowChanges(t)) {
        const n = between[0];
        expect(n.z).toBe(P.z * Q.z < 0 ? 0 : -P.z);
      }
    }
  });

  it('a return reverses the weft: the next row\'s first crossing travels back, and the return turns round that end from the side the weft came from', () => {
    // a diagonal band "a": each row of it one end to the right of the row below
    const diagonal = ['ooooaaaa', 'oooaaaao', 'ooaaaaoo', 'oaaaaooo'];
    const s = specOf(patternDoc(diagonal));
    for (const t of trajectoriesOf(s)) {
      for (const { P, Q, between } of rowChanges(t)) {
        for (const n of between.filter((k) => k.kind === 'return')) {
          const where = `${symbolOf(s, t)}: from (${P.x}, ${P.y}) dir ${P.dir} via return (${n.x.toFixed(2)}, ${n.y}) to (${Q.x}, ${Q.y}) dir ${Q.dir}`;
          expect(Q.dir, where).toBe(-P.dir);
          // it turns round Q's end (the next row's first), past it on the side P travelled to
          expect((n.x - Q.x) * P.dir, where).toBeGreaterThan(0);
          expect(Math.abs(n.x - Q.x), where).toBeLessThan(1);
        }
      }
    }
  });

  it('a weft that carries on the same way into the next row does not double back through a return', () => {
    // "a" steps one end to the right and carries on rightward: ends 0–3 on pick 0, 4–7 on pick 1
    const s = specOf(patternDoc(['bbbbaaaa', 'aaaabbbb']));
    const a0 = trajectoriesOf(s).find((t) => symbolOf(s, t) === 'a')!;
    const [{ P, Q, between }] = rowChanges(a0);
    expect([P.x, P.dir, Q.x, Q.dir]).toEqual([3, 1, 4, 1]);
    for (const n of between) expect(n.x, `${n.kind} at x = ${n.x.toFixed(2)} between ends 3 and 4`).toBeLessThanOrEqual(Q.x);
  });
});

describe('floats behind the cloth', () => {
  it('between two segments of one row: float keys behind the cloth, inside the gap', () => {
    // a on both sides of b in every row
    const s = specOf(patternDoc(['aabbbbaa', 'aabbbbaa']));
    const a = trajectoriesOf(s).find((t) => symbolOf(s, t) === 'a')!;
    let sawFloat = false;
    for (let i = 1; i < a.keys.length; i++) {
      const [P, Q] = [a.keys[i - 1], a.keys[i]];
      if (P.kind !== 'crossing' || Q.kind === 'crossing') continue;
      let j = i;
      while (a.keys[j].kind !== 'crossing') j++;
      const next = a.keys[j];
      if (next.y !== P.y) continue; // a row change
      sawFloat = true;
      for (const k of a.keys.slice(i, j)) {
        expect(k.kind).toBe('float');
        expect(k.back).toBe(true);
        // on its pick, or FLOAT_OFFSET off it (leaving and arriving), and relaxed at most MAX_SHIFT
        expect(Math.abs(k.y - P.y)).toBeLessThanOrEqual(FLOAT_OFFSET + MAX_SHIFT);
        expect(k.x).toBeGreaterThan(Math.min(P.x, next.x));
        expect(k.x).toBeLessThan(Math.max(P.x, next.x));
      }
    }
    expect(sawFloat).toBe(true);
  });

  it('between non-adjacent rows (Fig. 6b): the weft floats across the back, it does not return', () => {
    // "a" on picks 0–3 and 7–10, "b" on picks 4–6 in between, all across the cloth
    const rows = [...Array(4).fill('aaaa'), ...Array(3).fill('bbbb'), ...Array(4).fill('aaaa')];
    const s = specOf(patternDoc(rows));
    const a = trajectoriesOf(s).find((t) => symbolOf(s, t) === 'a')!;
    const jump = rowChanges(a).find(({ P, Q }) => Q.y - P.y > 1)!;
    expect([jump.P.y, jump.Q.y]).toEqual([3, 7]);
    expect(jump.between.length).toBeGreaterThan(0);
    for (const k of jump.between) {
      expect(k.kind, `key at (${k.x.toFixed(2)}, ${k.y}, ${k.z}) between picks 3 and 7`).toBe('float');
      expect(k.back).toBe(true);
    }
    // every other row change of "a" is a return
    for (const { P, Q, between } of rowChanges(a)) if (Q.y === P.y + 1) expect(between.map((k) => k.kind)).toEqual(['return']);
  });
});

describe('row changes that are neither a return nor a step', () => {
  it('a row Eq. 1 starts an end behind P, travelling P\'s way: a short float behind the cloth, not a step through the end', () => {
    // b: pick 0 on ends 6–7 (rightward), pick 1 on ends 6–11 — Eq. 1 starts it at 6 (nearer 7), rightward again
    const s = specOf(patternDoc(['aaaaaabbbbbba', 'aaaaaabbaaaaa']));
    const b = trajectoriesOf(s).find((t) => symbolOf(s, t) === 'b')!;
    const [change] = rowChanges(b);
    expect([change.P.x, change.P.dir, change.Q.x, change.Q.dir]).toEqual([7, 1, 6, 1]);
    expect(change.between.length).toBeGreaterThan(0);
    for (const k of change.between) expect([k.kind, k.back]).toEqual(['float', true]);
  });

  it('a weft carried to a row far up goes beyond the selvedge only from the edge end', () => {
    // b ends pick 0 one end short of the right edge (c holds the edge end), and comes back on pick 4
    const rows = ['aaaaabbbbb', 'aaaaaaaaaa', 'aaaaaaaaaa', 'aaaaaaaaaa', 'aaaaabbbbc'];
    const s = specOf(patternDoc(rows));
    const b = trajectoriesOf(s).find((t) => symbolOf(s, t) === 'b')!;
    const jump = rowChanges(b).find(({ P, Q }) => Q.y - P.y > 1)!;
    expect(jump.P.x).toBe(8);
    // it leaves under the edge end (behind c's crossing there), not out past it over c's cell
    expect(jump.between[0].x).toBeLessThanOrEqual(9);
    for (const k of jump.between) expect(k.back).toBe(true);
  });
});

/**
 * The trajectory invariants on any pattern: every cell is crossed once, by its own class's weft,
 * with its weave's interlacement; rows bottom to top, each row in one direction; the next row
 * starts where Eq. 1 says; segments of one row joined by floats behind the cloth.
 */
function checkTrajectories(spec: WovenSpec, rows: string[]): void {
  const ends = rows[0].length;
  const picks = rows.length;
  const trajectories = trajectoriesOf(spec);
  const symbols = Object.keys(spec.regions!.key);
  const weaves = new Map<string, Weave>(symbols.map((s) => [s, namedWeave(spec.regions!.key[s].weave.preset!) as Weave]));
  // one weft per symbol present, each once
  expect(trajectories.map((t) => symbolOf(spec, t)).sort()).toEqual([...new Set(rows.join(''))].sort());
  const covered = new Map<string, string>();
  for (const t of trajectories) {
    const sym = symbolOf(spec, t);
    const mine = crossings(t);
    for (const k of mine) {
      const cell = `${k.x},${k.y}`;
      expect(covered.has(cell), `cell ${cell} crossed twice`).toBe(false);
      covered.set(cell, sym);
      expect(Number.isInteger(k.x) && Number.isInteger(k.y)).toBe(true);
      expect(symbolAt(rows, k.x, k.y), `cell ${cell} belongs to ${symbolAt(rows, k.x, k.y)}, crossed by ${sym}'s weft`).toBe(sym);
      // Y_nij: the region's weave there (repeated from the bottom-left corner of the cloth)
      const w = weaves.get(sym)!;
      expect(k.z).toBe(w.cells[(k.y % w.picks) * w.ends + (k.x % w.ends)]);
      expect(k.back).toBe(false);
    }
    // all of its class's cells
    let count = 0;
    for (let p = 0; p < picks; p++) for (let e = 0; e < ends; e++) if (symbolAt(rows, e, p) === sym) count++;
    expect(mine).toHaveLength(count);
    // rows bottom to top, each row woven one way, its crossings in order
    for (let i = 1; i < mine.length; i++) {
      const [P, Q] = [mine[i - 1], mine[i]];
      expect(Q.y).toBeGreaterThanOrEqual(P.y);
      if (Q.y === P.y) {
        expect(Q.dir).toBe(P.dir);
        expect(Math.sign(Q.x - P.x)).toBe(P.dir);
      }
    }
    // the first row from the left; then Eq. 1 from the previous row's last crossing
    expect(mine[0].x).toBe(Math.min(...mine.filter((k) => k.y === mine[0].y).map((k) => k.x)));
    for (const { P, Q } of rowChanges(t)) {
      const xs = [...rows[picks - 1 - Q.y]].flatMap((c, e) => (c === sym ? [e] : []));
      const [qm, qn] = [Math.min(...xs), Math.max(...xs)];
      const start = P.x <= qm || (P.x < qn && (P.x - qm) ** 2 - (P.x - qn) ** 2 <= 0) ? qm : qn;
      expect(Q.x, `row ${Q.y} of ${sym} after (${P.x}, ${P.y})`).toBe(start);
      // woven from there to the row's other end (a one-cell row has no direction of its own)
      if (qm !== qn) expect(Q.dir).toBe(start === qm ? 1 : -1);
    }
    // within a row: neighbouring ends follow each other, a gap is floated behind the cloth
    t.keys.forEach((k, i) => {
      if (k.kind === 'crossing') return;
      let a = i;
      while (t.keys[a].kind !== 'crossing') a--;
      let b = i;
      while (t.keys[b].kind !== 'crossing') b++;
      if (t.keys[a].y === t.keys[b].y) expect([k.kind, k.back]).toEqual(['float', true]);
      else expect(['return', 'step', 'float']).toContain(k.kind);
    });
    for (let i = 1; i < t.keys.length; i++) {
      const [P, Q] = [t.keys[i - 1], t.keys[i]];
      if (P.kind === 'crossing' && Q.kind === 'crossing' && P.y === Q.y) expect(Math.abs(Q.x - P.x)).toBe(1);
    }
  }
  expect(covered.size).toBe(ends * picks);
}

/**
 * In the built fabric: one dump entry per weft, from its first key to its last, continuous: no
 * step between consecutive points longer than twice the thread spacing — or, on a long float
 * (S samples between two key points far apart), twice that segment's chord over S.
 */
function checkDump(spec: WovenSpec): void {
  const plan = wovenPlan(spec);
  const f = buildFabric({ ...spec, replicate: 'never' });
  const dump = dumpCenterlines(f, (id) => appearanceById(id).meanColor);
  releaseFabric(f);
  const wefts = dump.yarns.filter((y) => y.role === 'weft');
  const trajectories = plan.trajectories!;
  expect(wefts).toHaveLength(trajectories.length);
  expect(dump.yarns.filter((y) => y.role === 'warp')).toHaveLength(spec.ends);
  const { sx, sy } = plan.dims;
  const S = samplesPerCrossing(spec);
  for (const t of trajectories) {
    const id = spec.regions!.key[symbolOf(spec, t)].yarn;
    const entries = wefts.filter((y) => y.id === id);
    expect(entries, `${id} is one dump entry`).toHaveLength(1);
    const pts = entries[0].points;
    expect(pts).toHaveLength((t.keys.length - 1) * S + 1);
    for (let i = 1; i < pts.length; i++) {
      const [a, b] = [t.keys[Math.floor((i - 1) / S)], t.keys[Math.floor((i - 1) / S) + 1]];
      const chord = Math.hypot((b.x - a.x) * sx, (b.y - a.y) * sy);
      const step = Math.hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1], pts[i][2] - pts[i - 1][2]);
      expect(step, `${id}: the step to point ${i}`).toBeLessThanOrEqual(2 * Math.max(sx, sy, chord / S));
    }
    const [first, last] = [t.keys[0], t.keys[t.keys.length - 1]];
    expect(pts[0][0]).toBeCloseTo(first.x * sx, 4);
    expect(pts[0][1]).toBeCloseTo(first.y * sy, 4);
    expect(pts[pts.length - 1][0]).toBeCloseTo(last.x * sx, 4);
    expect(pts[pts.length - 1][1]).toBeCloseTo(last.y * sy, 4);
    // the dump's y never goes down by more than a return's wobble: rows bottom to top
    for (let i = 1; i < pts.length; i++) expect(pts[i][1]).toBeGreaterThanOrEqual(pts[i - 1][1] - sy);
  }
}

describe('the segment filling preset', () => {
  const doc = segmentFillingDocument();
  const spec = specOf(doc);
  const rows = spec.regions!.rows;

  it('has three wefts (ground, disc, band), the band in two places apart joined by floats', () => {
    const trajectories = trajectoriesOf(spec);
    expect(trajectories.map((t) => symbolOf(spec, t))).toEqual(['a', 'b', 'c']);
    const band = trajectories[2];
    expect(band.keys.some((k) => k.kind === 'float' && k.back)).toBe(true);
  });

  it('every cell is crossed once by its region\'s weft; rows bottom to top; Eq. 1 starts', () => {
    checkTrajectories(spec, rows);
  });

  it('each weft is one continuous dump entry', () => {
    checkDump(spec);
  });
});

describe('random patterns', () => {
  const SETTINGS = { seed: 7, numRuns: 60 };
  const pattern = fc
    .record({ ends: fc.integer({ min: 1, max: 9 }), picks: fc.integer({ min: 1, max: 9 }), symbols: fc.constantFrom('ab', 'abc', 'abcd') })
    .chain(({ ends, picks, symbols }) =>
      fc.tuple(
        fc.array(fc.array(fc.constantFrom(...symbols), { minLength: ends, maxLength: ends }).map((r) => r.join('')), { minLength: picks, maxLength: picks }),
        fc.array(fc.constantFrom('plain', 'twill 2/1', 'twill 3/1 S', 'basket 2', 'satin 5'), { minLength: symbols.length, maxLength: symbols.length }),
      ).map(([rows, weaves]) => ({ rows, weaves: Object.fromEntries([...symbols].map((s, i) => [s, weaves[i]])) })),
    );

  test.prop([pattern], SETTINGS)('every cell crossed once by its own class\'s weft, rows bottom to top, Eq. 1 starts', ({ rows, weaves }) => {
    checkTrajectories(specOf(patternDoc(rows, weaves)), rows);
  });

  test.prop([pattern], SETTINGS)('every return reverses the weft and turns round the next row\'s first end, on the side it was travelling to', ({ rows, weaves }) => {
    const spec = specOf(patternDoc(rows, weaves));
    for (const t of trajectoriesOf(spec)) {
      for (const { P, Q, between } of rowChanges(t)) {
        for (const n of between.filter((k) => k.kind === 'return')) {
          const where = `${symbolOf(spec, t)}: (${P.x}, ${P.y}) dir ${P.dir} → return (${n.x.toFixed(2)}, ${n.y}) → (${Q.x}, ${Q.y}) dir ${Q.dir}`;
          expect(Q.dir, where).toBe(-P.dir);
          expect((n.x - Q.x) * P.dir, where).toBeGreaterThan(0);
        }
      }
    }
  });

  test.prop([pattern], { seed: 11, numRuns: 25 })('each weft is one continuous entry of the built fabric\'s dump', ({ rows, weaves }) => {
    // one-cell regions and single picks have tests of their own below (they do not build at all)
    const counts = new Map<string, number>();
    for (const c of rows.join('')) counts.set(c, (counts.get(c) ?? 0) + 1);
    fc.pre(rows.length > 1 && [...counts.values()].every((n) => n > 1));
    checkDump(specOf(patternDoc(rows, weaves)));
  });
});

describe('the smallest patterns build', () => {
  // a weft of one key point (a one-cell region) or a warp of one (a single pick) is still a yarn
  it.each([
    ['a one-cell region inside another', ['aaa', 'aba', 'aaa']],
    ['a single pick', ['aabb']],
    ['a single cell', ['a']],
  ])('%s', (_name, rows) => {
    const spec = specOf(patternDoc(rows));
    const f = buildFabric(spec);
    const dump = dumpCenterlines(f, (id) => appearanceById(id).meanColor);
    releaseFabric(f);
    expect(dump.yarns.filter((y) => y.role === 'warp')).toHaveLength(rows[0].length);
    expect(dump.yarns.filter((y) => y.role === 'weft').map((y) => y.id).sort()).toEqual([...new Set(rows.join(''))].map((s) => `y-${s}`).sort());
    for (const y of dump.yarns) expect(y.points.length, `${y.role} ${y.id}`).toBeGreaterThan(0);
  });
});
